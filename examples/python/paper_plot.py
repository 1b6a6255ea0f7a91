"""Runs the paper scenario (CDC 2020, 18 attackers against 18 defenders) from Python and plots
the trajectories with matplotlib (Debian python3-matplotlib) into OUT/trajectories.png.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/paper_plot.py [T_MAX] [OUT]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stringnet  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "..", "assets", "scenarios", "paper_18v18.json")


def main(t_max=200.0, out="out/python_paper"):
    sc = stringnet.load_scenario(PAPER, overrides={"time.t_max": t_max})
    sim = stringnet.Simulation(sc)
    track = []
    while not sim.finished:
        sim.step(25)
        track.append(sim.state()["positions"])
    track = np.array(track)  # (T, N, 2)
    state = sim.state()
    fig, ax = plt.subplots(figsize=(8, 8))
    for circle, color in [(sc.protected_area, "tab:red")] + [(s, "tab:green")
                                                             for s in sc.safe_areas]:
        ax.add_patch(plt.Circle(circle[:2], circle[2], color=color, alpha=0.25))
    for i in range(track.shape[1]):
        color = "tab:red" if state["team"][i] == 0 else "tab:blue"
        ax.plot(track[:, i, 0], track[:, i, 1], color=color, lw=0.7)
    for a, b in state["strings"]:
        ax.plot(*state["positions"][[a, b]].T, color="navy", lw=2)
    ax.set_aspect("equal")
    ax.set_title(f"{sc.name}: {sim.outcome} at t = {sim.time:.1f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "trajectories.png")
    fig.savefig(path, dpi=100)
    print(f"{sc.name}: {sim.outcome} at t = {sim.time:.1f} s -> {path}")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(float(args[0]) if args else 200.0, args[1] if len(args) > 1 else "out/python_paper")
