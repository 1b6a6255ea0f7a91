#!/usr/bin/python3
"""The table of docs/evaluation.md from sweep folders made with
`--compare herding.method=single,multi`: one line per family and method with the herded share
and its Wilson interval (all runs and feasible runs), the feasible share, the failure causes, the
median t_end, and the paired difference multi - single with Newcombe's interval.

Usage: sweep_table.py SWEEP_DIR...   (prints Markdown)"""
import json
import sys
from pathlib import Path


def pct(x):
    return f"{100 * x:.1f}"


def interval(ci):
    return f"[{pct(ci[0])}, {pct(ci[1])}]"


def main(dirs):
    print("| family | method | runs | herded % [95 % CI] | feasible % | herded % of feasible "
          "[95 % CI] | herded with every invariant % [95 % CI] | failure causes | "
          "median t_end [s] | multi − single, points [95 % CI] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for d in dirs:
        s = json.loads((Path(d) / "summary.json").read_text())
        comp = s.get("comparison")
        for c in s["combinations"]:
            method = c["settings"].get("herding.method", "multi")
            causes = ", ".join(f"{k} {v}" for k, v in sorted(c["causes"].items())) or "–"
            t = c["t_end"]["median"] if c["t_end"] else float("nan")
            diff = ""
            if comp and method == comp["second"]:
                diff = (f"{100 * comp['difference']:+.1f} "
                        f"[{100 * comp['difference_ci95'][0]:+.1f}, "
                        f"{100 * comp['difference_ci95'][1]:+.1f}] ({comp['pairs']} pairs)")
            print(f"| {s['name']} | {method} | {c['runs']} | {pct(c['herded_share'])} "
                  f"{interval(c['herded_ci95'])} | {pct(c['feasible_share'])} | "
                  f"{pct(c['herded_share_feasible'])} {interval(c['herded_ci95_feasible'])} | "
                  f"{pct(c['herded_with_invariants_share'])} "
                  f"{interval(c['herded_with_invariants_ci95'])} | "
                  f"{causes} | {t:.0f} | {diff} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
