#!/usr/bin/python3
"""Plots the per-stage cost of `scenario_bench --scene N` (one CSV line per size, as the bench
prints it, with a first column naming the defender controller) against the agents a side.

    for n in 24 96 384 1000 2000; do build/tests/bench/scenario_bench --scene $n --defenders plain \
        | tail -1 | sed 's/^/plain,/'; done > scale.csv
    /usr/bin/python3 tests/bench/plot_scale.py scale.csv --out docs/img/scale_stages.png

Needs python3-matplotlib. One panel per defender controller, ms per tick per stage, log-log.
"""
import argparse
import csv
import sys
from collections import defaultdict

STAGES = ["perceive", "allocate", "control", "act", "step", "observe", "record"]
FIELDS = ["controller", "agents", "ticks"] + STAGES + [
    "non_step_over_step", "rtf", "maxrss_mb", "log", "first_tick_s", "threads"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_scale.py: needs python3-matplotlib", file=sys.stderr)
        return 1
    runs = defaultdict(list)
    with open(a.csv, newline="") as f:
        for r in csv.DictReader(f, fieldnames=FIELDS):
            runs[r["controller"]].append(r)
    fig, axes = plt.subplots(1, len(runs), figsize=(5.5 * len(runs), 4.2), squeeze=False)
    for ax, (name, rows) in zip(axes[0], sorted(runs.items())):
        rows.sort(key=lambda r: int(r["agents"]))
        n = [int(r["agents"]) for r in rows]
        for s in STAGES:
            y = [max(float(r[s]), 1e-5) for r in rows]
            ax.plot(n, y, marker="o", lw=2.5 if s == "step" else 1.2,
                    color="black" if s == "step" else None, label=s)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("agents a side (N v N)")
        ax.set_ylabel("ms per tick")
        ax.set_title(f"defenders: {name}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
