"""Drives the attackers of the paper scenario with a random policy through stringnet.env
(the defenders run StringNet herding) and prints the episode's return and outcome.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_attackers.py [SEED] [T_MAX]
"""
import os
import sys

import stringnet
from stringnet.env import HerdingEnv

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "..", "assets", "scenarios", "paper_18v18.json")


def main(seed=0, t_max=120.0):
    sc = stringnet.load_scenario(PAPER, overrides={"time.t_max": t_max})
    env = HerdingEnv(sc, side="attackers", frame_skip=10)
    obs, info = env.reset(seed=seed)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        steps += 1
        if terminated or truncated:
            break
    print(f"seed {seed}: {info['outcome']} at t = {info['t']:.1f} s after {steps} steps, "
          f"attackers' return {total:.3f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(int(args[0]) if args else 0, float(args[1]) if len(args) > 1 else 120.0)
