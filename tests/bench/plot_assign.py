#!/usr/bin/python3
"""Plots assign_bench's CSV as C20 Fig. 2: run time of the assignment solvers and the % error of
the hierarchical costs, against the number of swarms, one curve per N_a.

    /usr/bin/python3 tests/bench/plot_assign.py assign_results.csv --out docs/img/assign_runtime.png \
        [--error-out docs/img/assign_cost_error.png] [--title-suffix "..."]

Needs numpy and python3-matplotlib. %E = 100 (J_hierarchical − J_exact) / J_exact per instance;
the error figure has one panel per hierarchical variant (`hierarchical_paper`: C20 Algorithm 1 as
is; `hierarchical`: Algorithm 1 + our local search) with the mean per (N_a, K) and, dashed, the
largest, and the 2% (median) and 5% (worst case) targets.
"""
import argparse
import csv
import sys
from collections import defaultdict

import numpy as np


def load(path):
    rows = defaultdict(dict)  # (agents, swarms, instance) -> solver -> (status, cost, ms)
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (int(r["agents"]), int(r["swarms"]), int(r["instance"]))
            rows[key][r["solver"]] = (r["status"], float(r["cost"]), float(r["solve_ms"]))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--out", required=True, help="run-time figure (PNG)")
    ap.add_argument("--error-out", default="", help="cost-error figure (PNG); default: beside --out")
    ap.add_argument("--title-suffix", default="")
    args = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = load(args.csv)
    agents = sorted({a for (a, k, i) in rows if a != 300})
    times = defaultdict(lambda: defaultdict(list))  # (agents, solver) -> K -> [ms]
    variants = ("hierarchical_paper", "hierarchical")
    errors = {v: defaultdict(lambda: defaultdict(list)) for v in variants}  # variant -> agents -> K -> [%E]
    for (a, k, i), by_solver in rows.items():
        if a not in agents:
            continue
        for solver, (status, cost, ms) in by_solver.items():
            times[(a, solver)][k].append(ms)
        if "exact" in by_solver:
            opt = by_solver["exact"][1]
            for v in variants:
                if v in by_solver:
                    errors[v][a][k].append(100.0 * (by_solver[v][1] - opt) / opt)

    colors = dict(zip(agents, ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]))
    styles = {"milp": ("o", "-"), "exact": ("s", "--"), "hierarchical_paper": ("v", "-."),
              "hierarchical": ("^", ":")}
    fig, ax = plt.subplots(figsize=(7, 5.5), dpi=120)
    for a in agents:
        for solver in ("milp", "exact", "hierarchical_paper", "hierarchical"):
            series = times.get((a, solver))
            if not series:
                continue
            ks = sorted(series)
            marker, line = styles[solver]
            ax.semilogy(ks, [np.mean(series[k]) for k in ks], marker=marker, linestyle=line,
                        color=colors[a], markersize=4, label=f"{solver}, N_a = {a}")
    ax.set_xlabel("number of swarms N_ac")
    ax.set_ylabel("mean solve time [ms] (thread CPU)")
    ax.set_title("Run-time for assignment algorithms" + args.title_suffix)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    fig.tight_layout()
    fig.savefig(args.out)

    error_out = args.error_out or args.out.replace(".png", "_error.png")
    titles = {"hierarchical_paper": "C20 Algorithm 1 as is (hierarchical_paper)",
              "hierarchical": "Algorithm 1 + local search, ours (hierarchical)"}
    shown = [v for v in variants if any(errors[v][a] for a in agents)]
    fig, axes = plt.subplots(1, len(shown), figsize=(5.5 * len(shown), 4), dpi=120, sharey=True,
                             squeeze=False)
    for ax, v in zip(axes[0], shown):
        for a in agents:
            ks = sorted(errors[v][a])
            if not ks:
                continue
            ax.plot(ks, [np.mean(errors[v][a][k]) for k in ks], "o-", color=colors[a], markersize=4,
                    label=f"mean, N_a = {a}")
            ax.plot(ks, [np.max(errors[v][a][k]) for k in ks], "x--", color=colors[a], markersize=4,
                    label=f"max, N_a = {a}")
        ax.axhline(5.0, color="black", linewidth=0.8, linestyle=":", label="5% (worst-case target)")
        ax.axhline(2.0, color="gray", linewidth=0.8, linestyle=":", label="2% (median target)")
        ax.set_xlabel("number of swarms N_ac")
        ax.set_title(titles[v], fontsize=9)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("% error in the cost (vs the optimum)")
    axes[0][-1].legend(fontsize=6, ncol=2)
    fig.suptitle("% Error in the costs of the assignment algorithms" + args.title_suffix, fontsize=10)
    fig.tight_layout()
    fig.savefig(error_out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
