"""Gymnasium- and PettingZoo-style environments on a stringnet Simulation (docs/python.md).

HerdingEnv follows the Gymnasium API (and subclasses gymnasium.Env when gymnasium is
importable); ParallelHerdingEnv follows the PettingZoo parallel API. Neither package is needed.

Observation (float32, the same layout for both sides): for every agent, attackers first (by id)
then defenders (by id), (x − x_P, y − y_P) / L and (vx, vy) / v̄ of its team; then one flag per
attacker, 1 while it is in play, 0 once it breached P or was first herded. L is the scenario's
length scale: the largest distance from P's centre to an agent at t = 0 (of the first episode)
or to a safe area's far edge.

Action: (n_side, 2) in [−1, 1], times ū of the side [m/s²] (the loop clamps ‖u‖ to ū).

Reward of the defenders per step: +1 per attacker herded and −1 per attacker that breached P in
the step, plus the progress Φ_before − Φ_after with Φ the mean, over the attackers in play, of
the distance to the closest safe area's centre over L. The attackers get the opposite (zero sum).

terminated: the outcome is herded or breached; truncated: timeout (t_max) or max_steps env steps.
"""

import numpy as np

from ._stringnet import Simulation, load_scenario

try:
    import gymnasium
    _EnvBase = gymnasium.Env
except ImportError:
    gymnasium = None
    _EnvBase = object

class Box:
    """A box space like gymnasium.spaces.Box: shape, low, high, dtype, sample(), contains()."""

    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self.seed(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        lo = np.maximum(self.low, -1e6)
        hi = np.minimum(self.high, 1e6)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

def _box(low, high, shape):
    if gymnasium is not None:
        return gymnasium.spaces.Box(low, high, shape, np.float32)
    return Box(low, high, shape)

_SIDES = ("attackers", "defenders")

class _Episode:
    """The simulation of one episode and the bookkeeping of the observation and reward."""

    def __init__(self, scenario, frame_skip, max_steps):
        # A Scenario, or a path or dict for load_scenario.
        self.scenario = scenario if hasattr(scenario, "document") else load_scenario(scenario)
        sc = self.scenario
        self.frame_skip = frame_skip
        self.max_steps = max_steps
        self.na, self.nd = sc.n_attackers, sc.n_defenders
        self.p = np.array(sc.protected_area[:2])
        self.safe = np.array([s[:2] for s in sc.safe_areas]).reshape(-1, 2)
        self.v_scale = np.array([sc.v_max_attackers] * self.na + [sc.v_max_defenders] * self.nd)
        self.u_max = {"attackers": sc.u_max_attackers, "defenders": sc.u_max_defenders}
        self.sim = None

    def start(self, seed):
        self.sim = Simulation(self.scenario, seed=seed)
        self.steps = 0
        self.in_play = np.ones(self.na, dtype=bool)
        s = self.sim.state()
        if not hasattr(self, "length"):
            r = np.linalg.norm(s["positions"] - self.p, axis=1)
            far = [np.linalg.norm(np.array(a[:2]) - self.p) + a[2] for a in self.scenario.safe_areas]
            self.length = float(max(list(r) + far + [self.scenario.protected_area[2]]))
        self.state = s
        self.phi = self._phi(s)

    def _phi(self, s):
        if not self.in_play.any() or len(self.safe) == 0:
            return 0.0
        a = s["positions"][: self.na][self.in_play]
        d = np.linalg.norm(a[:, None, :] - self.safe[None, :, :], axis=2).min(axis=1)
        return float(d.mean() / self.length)

    def observation(self):
        s = self.state
        pos = (s["positions"] - self.p) / self.length
        vel = s["velocities"] / self.v_scale[:, None]
        per_agent = np.concatenate([pos, vel], axis=1)
        return np.concatenate([per_agent.ravel(), self.in_play]).astype(np.float32)

    def obs_size(self):
        return 4 * (self.na + self.nd) + self.na

    def advance(self, controls):
        """controls: {side: (n_side, 2) in [−1, 1]}; returns (defender reward, terminated,
        truncated, info)."""
        herded = breached = 0
        for k in range(self.frame_skip):
            for side, u in controls.items():
                self.sim.set_controls(side, np.asarray(u, dtype=np.float64) * self.u_max[side])
            self.sim.step()
            for e in self.sim.events():
                if e["type"] in ("herded", "capture", "breach") and self.in_play[e["attacker"]]:
                    self.in_play[e["attacker"]] = False
                    herded += e["type"] in ("herded", "capture")
                    breached += e["type"] == "breach"
            if self.sim.finished:
                break
        self.steps += 1
        self.state = self.sim.state()
        phi = self._phi(self.state)
        reward = herded - breached + (self.phi - phi)
        self.phi = phi
        outcome = self.sim.outcome
        terminated = outcome in ("herded", "breached")
        truncated = outcome == "timeout" or (self.max_steps is not None
                                             and self.steps >= self.max_steps)
        info = {"t": self.sim.time, "outcome": outcome, "herded": herded, "breached": breached}
        return reward, terminated, truncated and not terminated, info

class HerdingEnv(_EnvBase):
    """One side (side="defenders" or "attackers") acts; the other runs its registered
    controller. frame_skip ticks per step; max_steps env steps at most (None: t_max only)."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario, side="defenders", render_mode=None, frame_skip=1,
                 max_steps=None):
        if side not in _SIDES:
            raise ValueError(f'side must be "attackers" or "defenders", got "{side}"')
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f'render_mode must be None or "rgb_array", got "{render_mode}"')
        self.side = side
        self.render_mode = render_mode
        self._ep = _Episode(scenario, frame_skip, max_steps)
        n = self._ep.na if side == "attackers" else self._ep.nd
        self.action_space = _box(-1.0, 1.0, (n, 2))
        self.observation_space = _box(-np.inf, np.inf, (self._ep.obs_size(),))
        self._rng = np.random.default_rng(self._ep.scenario.seed)

    def reset(self, seed=None, options=None):
        """A new episode; seed (default: drawn from the env's generator) seeds the scenario."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self.action_space.seed(seed)
        self._ep.start(seed if seed is not None else int(self._rng.integers(2**31)))
        return self._ep.observation(), {"t": 0.0}

    def step(self, action):
        reward, terminated, truncated, info = self._ep.advance({self.side: action})
        if self.side == "attackers":
            reward = -reward
        return self._ep.observation(), float(reward), terminated, truncated, info

    def render(self):
        return self._ep.sim.render() if self.render_mode == "rgb_array" else None

    def close(self):
        self._ep.sim = None

class ParallelHerdingEnv:
    """PettingZoo parallel API: agents "attacker_i" and "defender_j". A team whose agents all
    have an action in step() is driven by them; otherwise it runs its registered controller.
    Each agent observes its own (x, y, vx, vy) (scaled as in the observation above) followed by
    the whole observation; its reward is its team's."""

    metadata = {"render_modes": ["rgb_array"], "name": "stringnet_herding_v0"}

    def __init__(self, scenario, render_mode=None, frame_skip=1, max_steps=None):
        self.render_mode = render_mode
        self._ep = _Episode(scenario, frame_skip, max_steps)
        self.possible_agents = ([f"attacker_{i}" for i in range(self._ep.na)]
                                + [f"defender_{j}" for j in range(self._ep.nd)])
        self.agents = []
        self._obs_space = _box(-np.inf, np.inf, (4 + self._ep.obs_size(),))
        self._act_space = _box(-1.0, 1.0, (2,))
        self._rng = np.random.default_rng(self._ep.scenario.seed)

    def observation_space(self, agent):
        return self._obs_space

    def action_space(self, agent):
        return self._act_space

    def _observations(self):
        full = self._ep.observation()
        return {a: np.concatenate([full[4 * k:4 * k + 4], full])
                for k, a in enumerate(self.possible_agents)}

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self._ep.start(seed if seed is not None else int(self._rng.integers(2**31)))
        self.agents = list(self.possible_agents)
        obs = self._observations()
        return obs, {a: {} for a in self.agents}

    def step(self, actions):
        controls = {}
        for side, prefix, n in (("attackers", "attacker_", self._ep.na),
                                ("defenders", "defender_", self._ep.nd)):
            names = [f"{prefix}{i}" for i in range(n)]
            if all(a in actions for a in names):
                controls[side] = np.array([actions[a] for a in names], dtype=np.float64)
        reward, terminated, truncated, info = self._ep.advance(controls)
        obs = self._observations()
        agents = self.agents
        rewards = {a: float(-reward if a.startswith("attacker") else reward) for a in agents}
        terms = {a: terminated for a in agents}
        truncs = {a: truncated for a in agents}
        infos = {a: dict(info) for a in agents}
        if terminated or truncated:
            self.agents = []
        return {a: obs[a] for a in agents}, rewards, terms, truncs, infos

    def render(self):
        return self._ep.sim.render() if self.render_mode == "rgb_array" else None

    def close(self):
        self._ep.sim = None

__all__ = ["Box", "HerdingEnv", "ParallelHerdingEnv"]
