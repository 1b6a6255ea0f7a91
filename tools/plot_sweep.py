#!/usr/bin/python3
"""summary.png of a sweep folder (docs/evaluation.md): the herded share per combination with its
Wilson 95 % interval (over all runs and over the feasible ones), and the distribution of t_end
per combination. Reads DIR/summary.json and DIR/results.csv; writes DIR/summary.png.

Run by /usr/bin/python3 (Debian's python3-matplotlib), as `stringnet sweep` does."""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def label(settings):
    return ", ".join(f"{k.split('.')[-1]}={v}" for k, v in settings.items()) or "all runs"


def main(folder):
    folder = Path(folder)
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    keys = summary.get("keys", [])
    combos = summary["combinations"]
    names = [label(c["settings"]) for c in combos]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    width = 0.38
    for offset, (share, ci, what) in enumerate(
        [
            ("herded_share", "herded_ci95", "all runs"),
            ("herded_share_feasible", "herded_ci95_feasible", "feasible runs"),
        ]
    ):
        xs = [i + (offset - 0.5) * width for i in range(len(combos))]
        ys = [c[share] for c in combos]
        lo = [max(0.0, c[share] - c[ci][0]) for c in combos]  # rounding: never below 0
        hi = [max(0.0, c[ci][1] - c[share]) for c in combos]
        ax1.bar(xs, ys, width, yerr=[lo, hi], capsize=4, label=what, alpha=0.85)
    ax1.set_xticks(range(len(combos)))
    ax1.set_xticklabels(names, rotation=20, ha="right")
    ax1.set_ylim(0, 1.05)
    ax1.set_ylabel("herded share (Wilson 95 % interval)")
    n = combos[0]["runs"] if combos else 0
    ax1.set_title(f"{summary.get('name', '')}: {n} runs per combination")
    ax1.legend(loc="lower right")

    series = []
    for c in combos:
        t = [
            float(r["t_end"])
            for r in rows
            if r["outcome"] != "error" and all(r[k] == c["settings"][k] for k in keys)
        ]
        series.append(t if t else [0.0])
    ax2.boxplot(series, whis=(10, 90), showfliers=True)
    ax2.set_xticks(range(1, len(combos) + 1))
    ax2.set_xticklabels(names, rotation=20, ha="right")
    ax2.set_ylabel("t_end [s] (box: quartiles, whiskers: 10th-90th percentile)")
    ax2.set_title("end of run")
    comparison = summary.get("comparison")
    if comparison:
        lo, hi = comparison["difference_ci95"]
        fig.suptitle(
            f"paired difference {comparison['difference_is']}: {comparison['difference']:+.3f} "
            f"[{lo:+.3f}, {hi:+.3f}] (Newcombe, {comparison['pairs']} pairs)"
        )
    fig.tight_layout()
    fig.savefig(folder / "summary.png", dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_sweep.py SWEEP_DIR")
    main(sys.argv[1])
