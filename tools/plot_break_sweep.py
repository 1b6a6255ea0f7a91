#!/usr/bin/env python3
"""Plots break-tension sweeps (docs/barrier-physics.md "Breaking strings in the paper run").

Usage: plot_break_sweep.py OUT.png LABEL=SWEEP_DIR [LABEL=SWEEP_DIR ...]

Each SWEEP_DIR is a `stringnet sweep --set strings.break_tension=...` folder; its results.csv
(docs/evaluation.md) gives per run the break tension, the strings that broke and the herded
attackers. Left: breaks against the break tension; right: attackers herded.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(sweep_dir):
    with open(os.path.join(sweep_dir, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("strings.break_tension")]
    rows.sort(key=lambda r: float(r["strings.break_tension"]))
    return ([float(r["strings.break_tension"]) for r in rows],
            [int(r["string_breaks"]) for r in rows], [int(r["herded"]) for r in rows])


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        print(__doc__, file=sys.stderr)
        return 2
    fig, (ax_b, ax_h) = plt.subplots(1, 2, figsize=(10, 3.8))
    for arg in argv[2:]:
        label, folder = arg.split("=", 1)
        tension, breaks, herded = read(folder)
        ax_b.plot(tension, [max(b, 0.5) for b in breaks], "o-", label=label)
        ax_h.plot(tension, herded, "o-", label=label)
    ax_b.set_xscale("log")
    ax_b.set_yscale("log")
    ax_b.set_xlabel("strings.break_tension [N]")
    ax_b.set_ylabel("strings broken in the run (0 drawn at 0.5)")
    ax_h.set_xscale("log")
    ax_h.set_xlabel("strings.break_tension [N]")
    ax_h.set_ylabel("attackers herded (of 18)")
    ax_h.set_ylim(0, 19)
    for ax in (ax_b, ax_h):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Paper run (CDC 2020 §V) with breaking strings")
    fig.tight_layout()
    fig.savefig(argv[1], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
