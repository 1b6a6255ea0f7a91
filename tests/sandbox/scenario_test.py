#!/usr/bin/env python3
"""Whole-scenario test: run stringnet, check the logs independently, check the expectations.

usage: scenario_test.py --stringnet EXE --check-run check_run.py --scenario S.json --out DIR
                        [--run-args "..."] [--check-args "..."] [--outcome herded|breached|timeout]
                        [--splits "5+13,6+7"] [--nets "5,6,7"] [--closest-safe] [--ratios-below-one]
                        [--events "stall,gathering_replanned=stall"]  (each logged at least once;
                        type=reason also matches the event's reason)
                        [--captured N] [--attacker-splits "4+4"]
                        [--min-string-contacts N]   (ticks with an attacker touching a string)
                        [--speed-bound X]   (largest ‖v‖/v̄ of either team, default 1.02)
                        [--seeds A..B --jitter M]   (a sweep of jittered runs instead of one run)
Exits 0 when every expectation holds; prints what failed otherwise.
"""
import argparse
import csv
import json
import math
import os
import shlex
import subprocess
import sys


def run(cmd):
    print("+", " ".join(shlex.quote(c) for c in cmd), flush=True)
    return subprocess.run(cmd).returncode


def load(path):
    with open(path) as f:
        return json.load(f)


def parse_sizes(spec):
    """The split sizes of a spec such as "5+13,6+7": one sorted list per split ([[5, 13], [6, 7]])."""
    return [sorted(int(x) for x in s.split("+")) for s in spec.split(",")]


def final_nets(out_dir):
    """Closed nets (cycles of the string graph) at the last logged time, with their member ids."""
    rows = list(csv.DictReader(open(os.path.join(out_dir, "strings.csv"))))
    if not rows:
        return []
    t_last = max(float(r["t"]) for r in rows)
    adj = {}
    for r in rows:
        if abs(float(r["t"]) - t_last) > 1e-9:
            continue
        a, b = int(r["a"]), int(r["b"])
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    nets, seen = [], set()
    for s in sorted(adj):
        if s in seen or len(adj[s]) != 2:
            continue
        cyc, prev, cur, ok = [s], s, adj[s][0], True
        seen.add(s)
        while cur != s:
            if len(adj.get(cur, [])) != 2 or cur in seen:
                ok = False
                break
            seen.add(cur)
            cyc.append(cur)
            nxt = adj[cur][0] if adj[cur][0] != prev else adj[cur][1]
            prev, cur = cur, nxt
        if ok and len(cyc) >= 3:
            nets.append(cyc)
    return nets


def check_single(args, scenario, out_dir, failures):
    summary = load(os.path.join(out_dir, "summary.json"))
    if args.outcome and summary["outcome"] != args.outcome:
        failures.append(f"outcome {summary['outcome']}, expected {args.outcome}")
    captured = summary["attackers"].get("captured", 0)
    if args.captured is not None and captured != args.captured:
        failures.append(f"{captured} attackers captured, expected {args.captured}")
    if summary.get("string_crossings", 0) != 0:
        failures.append(f"{summary['string_crossings']} string crossings")
    if summary.get("nonfinite_states", 0) != 0:
        failures.append("non-finite states")
    # Controls within ū and speeds within v̄ (2%, or --speed-bound) for both teams
    # (v̄ = sqrt(ū/C_D), T21 eq (1)-(3)).
    for team in ("attacker", "defender"):
        u_max = scenario[team + "s"]["u_max"]
        if summary["max_control"][team] > u_max:
            failures.append(f"{team} control {summary['max_control'][team]} above u_max {u_max}")
        if summary["max_speed_ratio"][team] > args.speed_bound:
            failures.append(f"{team} speed {summary['max_speed_ratio'][team]:.4f} v_bar")
    if args.ratios_below_one:
        for k, v in summary["critical_ratios"].items():
            if v >= 1.0:
                failures.append(f"critical ratio {k} = {v:.3f} >= 1")
    if args.min_string_contacts is not None:
        with open(os.path.join(out_dir, "contacts.csv")) as f:
            ticks = {row["t"] for row in csv.DictReader(f)}
        if len(ticks) < args.min_string_contacts:
            failures.append(f"{len(ticks)} ticks of string contact, expected at least "
                            f"{args.min_string_contacts}")
    if args.events:
        events = [json.loads(line) for line in open(os.path.join(out_dir, "events.jsonl"))]
        for want in args.events.split(","):
            kind, _, reason = want.partition("=")
            if not any(e["type"] == kind and (not reason or e.get("reason") == reason) for e in events):
                failures.append(f"no {want} event")
    if args.splits:
        want = parse_sizes(args.splits)
        got = [sorted(c["size"] for c in s["children"]) for s in summary.get("splits", [])]
        if got != want:
            failures.append(f"identified splits {got}, expected {want}")
    if args.attacker_splits:
        want = parse_sizes(args.attacker_splits)
        got = [sorted(s["sizes"]) for s in summary.get("attacker_splits", [])]
        if got != want:
            failures.append(f"attacker splits {got}, expected {want}")
    if args.nets or args.closest_safe:
        nets = final_nets(out_dir)
        sizes = sorted(len(n) for n in nets)
        if args.nets:
            want = sorted(int(x) for x in args.nets.split(","))
            if sizes != want:
                failures.append(f"closed nets of sizes {sizes} at the end, expected {want}")
        if args.closest_safe:
            check_closest_safe(scenario, out_dir, summary, failures)
        if args.safe_by_size:
            check_safe_by_size(scenario, out_dir, nets, args.safe_by_size, failures)
    return summary


def check_closest_safe(scenario, out_dir, summary, failures):
    """Each group ends in the safe area closest to where its herding started."""
    safes = scenario["safe_areas"]
    rows = list(csv.DictReader(open(os.path.join(out_dir, "trajectory.csv"))))
    start, end = {}, {}
    for r in rows:
        if r["team"] != "defender" or r["phase"] not in ("herding", "done"):
            continue
        g = int(r["group"])
        t = float(r["t"])
        p = (float(r["x"]), float(r["y"]))
        start.setdefault(g, {}).setdefault(t, []).append(p)
        end.setdefault(g, {})[t] = end.get(g, {}).get(t, []) + [p]
    for g in start:
        t0 = min(start[g])
        t1 = max(end[g])
        c0 = centroid(start[g][t0])
        c1 = centroid(end[g][t1])
        near = min(range(len(safes)), key=lambda m: dist(c0, safes[m]["center"]))
        if dist(c1, safes[near]["center"]) > safes[near]["radius"]:
            failures.append(f"group {g} did not end in its closest safe area S{near + 1}")


def check_safe_by_size(scenario, out_dir, nets, spec, failures):
    """The closed net of each size ends inside the named safe area (1-based)."""
    rows = list(csv.DictReader(open(os.path.join(out_dir, "trajectory.csv"))))
    t_last = max(float(r["t"]) for r in rows)
    pos = {int(r["id"]): (float(r["x"]), float(r["y"])) for r in rows
           if r["team"] == "defender" and abs(float(r["t"]) - t_last) < 1e-9}
    want = dict((int(a), int(b)) for a, b in (x.split(":") for x in spec.split(",")))
    for net in nets:
        m = want.get(len(net))
        if m is None:
            continue
        c = centroid([pos[j] for j in net])
        safe = scenario["safe_areas"][m - 1]
        if dist(c, safe["center"]) > safe["radius"]:
            failures.append(f"the net of {len(net)} ended at ({c[0]:.0f}, {c[1]:.0f}), not in S{m}")


def centroid(ps):
    return (sum(p[0] for p in ps) / len(ps), sum(p[1] for p in ps) / len(ps))


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stringnet", required=True)
    ap.add_argument("--check-run", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--run-args", default="")
    ap.add_argument("--check-args", default="")
    ap.add_argument("--outcome")
    ap.add_argument("--splits")
    ap.add_argument("--attacker-splits", help='e.g. "4+4": the attackers\' own split events')
    ap.add_argument("--nets")
    ap.add_argument("--events")
    ap.add_argument("--captured", type=int, help="attackers captured (summary attackers.captured)")
    ap.add_argument("--speed-bound", type=float, default=1.02,
                    help="largest ‖v‖/v̄ allowed for either team (default 1.02)")
    ap.add_argument("--min-string-contacts", type=int,
                    help="ticks with an attacker touching a string (contacts.csv), at least")
    ap.add_argument("--closest-safe", action="store_true")
    ap.add_argument("--ratios-below-one", action="store_true")
    ap.add_argument("--safe-by-size", help='e.g. "5:2,6:1,7:1": the net of 5 ends in S2, ...')
    ap.add_argument("--seeds")
    ap.add_argument("--jitter", type=float, default=0.0)
    args = ap.parse_args()
    scenario = load(args.scenario)
    failures = []
    if args.seeds:
        # A sweep of jittered runs: every run must meet the single-run expectations.
        cmd = [args.stringnet, "sweep", args.scenario, "--seeds", args.seeds, "--jobs", "2",
               "--keep-runs", "--out", args.out,
               "--set", f"attackers.position_jitter={args.jitter}",
               "--set", f"defenders.position_jitter={args.jitter}"] + shlex.split(args.run_args)
        if run(cmd) != 0:
            failures.append("sweep failed")
        runs_dir = os.path.join(args.out, "runs")
        for d in sorted(os.listdir(runs_dir)) if os.path.isdir(runs_dir) else []:
            rd = os.path.join(runs_dir, d)
            doc = load(os.path.join(rd, "scenario.json"))
            if run([sys.executable, args.check_run, os.path.join(rd, "scenario.json"), rd]
                   + shlex.split(args.check_args)) != 0:
                failures.append(f"{d}: check_run failed")
            f = []
            check_single(args, doc, rd, f)
            failures += [f"{d}: {x}" for x in f]
    else:
        cmd = [args.stringnet, "run", args.scenario, "--out", args.out, "--quiet"] + shlex.split(args.run_args)
        if run(cmd) != 0:
            failures.append("run failed")
        else:
            if run([sys.executable, args.check_run, args.scenario, args.out] + shlex.split(args.check_args)) != 0:
                failures.append("check_run failed")
            check_single(args, scenario, args.out, failures)
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("scenario expectations hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
