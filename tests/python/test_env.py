"""The Gymnasium-style and PettingZoo-style environments."""
import numpy as np

from stringnet.env import HerdingEnv, ParallelHerdingEnv

SHORT = {"time.t_max": 60}


def test_random_defenders_episode_to_termination(paper):
    import stringnet
    env = HerdingEnv(stringnet.load_scenario(paper, overrides=SHORT), side="defenders",
                     frame_skip=10)
    obs, info = env.reset(seed=5)
    assert obs.shape == env.observation_space.shape and obs.dtype == np.float32
    assert env.action_space.shape == (18, 2)
    steps, total = 0, 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        steps += 1
        total += reward
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        if terminated or truncated:
            break
        assert steps <= 60 / (10 * 0.02)
    assert info["outcome"] in ("herded", "breached", "timeout")
    assert terminated == (info["outcome"] != "timeout")
    if truncated:
        assert abs(info["t"] - 60) < 1e-6


def test_reset_with_a_seed_repeats(paper):
    env = HerdingEnv(paper, side="attackers", frame_skip=5)
    first = [env.reset(seed=11)[0]]
    actions = [env.action_space.sample() for _ in range(20)]
    first += [env.step(a)[0] for a in actions]
    second = [env.reset(seed=11)[0]] + [env.step(a)[0] for a in actions]
    assert all(np.array_equal(a, b) for a, b in zip(first, second))
    assert not np.array_equal(first[0], first[-1])  # the attackers moved


def test_attackers_driven_towards_p_breach_and_reward_sign(paper):
    # Every attacker pushed straight at P: the defenders, still gathering, cannot stop all.
    import stringnet
    sc = stringnet.load_scenario(paper, overrides={"time.t_max": 300})
    env = HerdingEnv(sc, side="attackers", frame_skip=25)
    obs, _ = env.reset(seed=1)
    px, py_ = sc.protected_area[:2]
    breached, rewards = 0, []
    while True:
        s = env._ep.state["positions"][: sc.n_attackers]
        d = np.array([px, py_]) - s
        u = d / np.linalg.norm(d, axis=1, keepdims=True)
        obs, reward, terminated, truncated, info = env.step(u)
        breached += info["breached"]
        rewards.append(reward)
        if terminated or truncated:
            break
    assert breached > 0 and info["outcome"] == "breached"
    assert sum(rewards) > 0  # the attackers' reward: breaches and progress away from S


def test_parallel_env_api(paper):
    env = ParallelHerdingEnv(paper, frame_skip=10, max_steps=5)
    obs, infos = env.reset(seed=2)
    assert set(obs) == set(env.possible_agents) and len(env.possible_agents) == 36
    a = env.possible_agents[0]
    assert obs[a].shape == env.observation_space(a).shape
    steps = 0
    while env.agents:
        actions = {ag: env.action_space(ag).sample() for ag in env.agents
                   if ag.startswith("defender")}
        obs, rewards, terms, truncs, infos = env.step(actions)
        steps += 1
        assert rewards["attacker_0"] == -rewards["defender_0"]
    assert steps == 5 and all(truncs.values())
