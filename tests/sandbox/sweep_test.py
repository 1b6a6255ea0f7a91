#!/usr/bin/env python3
"""The sweep contract (docs/evaluation.md), through the stringnet executable:

  rows      4 seeds x 2 values: 8 rows with the columns, a summary whose shares match the rows
  resume    SIGINT stops a sweep with the rows done; --resume runs only the missing ones
  abort     a child that aborts (STRINGNET_ABORT_SEED) is an error row; the others are kept
  generate  two generate calls give identical files, each a valid scenario
  shard     4 shards through GNU parallel, merged, equal the unsharded sweep
  bad       malformed families and seed lists are exit 2 naming the field

Usage: sweep_test.py --stringnet EXE --family FAMILY.json --work DIR CASE
Exit 77 (skipped) when GNU parallel is missing for `shard`."""
import argparse
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

COLUMNS = [
    "seed", "feasible", "outcome", "cause", "herded", "breached", "captured", "crossings",
    "t_end", "t_first_identification", "nets", "max_string_length", "string_breaks",
    "peak_tension", "ratio_dd", "ratio_da", "ratio_aa", "speed_ratio_a", "speed_ratio_d",
    "invariants", "wall_s",
]
Z = 1.959963984540054


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def run(args, env=None, expect=None):
    p = subprocess.run(args, capture_output=True, text=True, env=env)
    if expect is not None and p.returncode != expect:
        fail(f"{' '.join(map(str, args))}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def rows_of(folder):
    with open(Path(folder) / "results.csv", newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def wilson(k, n):
    # Wilson score interval, written out independently of sweep.cpp.
    if n == 0:
        return [0.0, 1.0]
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return [max(0.0, c - h), min(1.0, c + h)]


def case_rows(a):
    out = a.work / "rows"
    shutil.rmtree(out, ignore_errors=True)
    run([a.stringnet, "sweep", "--family", a.family, "--seeds", "1..2,3,4",
         "--set", "herding.method=single,multi", "--out", out], expect=0)
    header, rows = rows_of(out)
    expected = COLUMNS[:1] + ["herding.method"] + COLUMNS[1:]
    check(header == expected, f"header {header}")
    check(len(rows) == 8, f"{len(rows)} rows")
    check(sorted((r["seed"], r["herding.method"]) for r in rows)
          == sorted((str(s), m) for s in range(1, 5) for m in ("single", "multi")),
          "one row per seed and value")
    for r in rows:
        check(r["outcome"] in ("herded", "breached", "timeout"), f"outcome {r['outcome']}")
        check((r["cause"] == "") == (r["outcome"] == "herded"), f"cause {r['cause']!r}")
        if r["outcome"] == "breached":
            check(r["cause"].startswith("breach_"), r["cause"])
        check(r["feasible"] in ("0", "1"), r["feasible"])
    # invariants: recomputed from the row's own figures and the member's string limit
    members = a.work / "rows_members"
    shutil.rmtree(members, ignore_errors=True)
    run([a.stringnet, "generate", a.family, "--seeds", "1..4", "--out", members], expect=0)
    limit = {p.stem.rsplit("_", 1)[1]: json.loads(p.read_text())["strings"]["max_length"]
             for p in members.glob("*.json")}
    for r in rows:
        ratios = [r[k] for k in ("ratio_dd", "ratio_da", "ratio_aa")]
        kept = (r["crossings"] == "0" and all(x != "" and float(x) < 1 for x in ratios)
                and all(float(r[k]) <= 1.02 for k in ("speed_ratio_a", "speed_ratio_d"))
                and float(r["max_string_length"]) <= 1.01 * limit[r["seed"]])
        check(r["invariants"] == ("1" if kept else "0"), f"invariants of {r}")
    summary = json.loads((out / "summary.json").read_text())
    check(len(summary["combinations"]) == 2, "two combinations")
    for c in summary["combinations"]:
        mine = [r for r in rows if r["herding.method"] == c["settings"]["herding.method"]]
        herded = sum(r["outcome"] == "herded" for r in mine)
        feasible = [r for r in mine if r["feasible"] == "1"]
        hf = sum(r["outcome"] == "herded" for r in feasible)
        check(c["runs"] == 4 and c["herded"] == herded, f"counts {c}")
        check(abs(c["herded_share"] - herded / 4) < 1e-12, "herded_share")
        check(all(abs(x - y) < 1e-12 for x, y in zip(c["herded_ci95"], wilson(herded, 4))), "ci")
        kept = sum(r["outcome"] == "herded" and r["invariants"] == "1" for r in mine)
        check(c["herded_with_invariants"] == kept, "herded_with_invariants")
        check(all(abs(x - y) < 1e-12
                  for x, y in zip(c["herded_with_invariants_ci95"], wilson(kept, 4))),
              "herded_with_invariants ci")
        check(c["feasible_runs"] == len(feasible), "feasible_runs")
        check(all(abs(x - y) < 1e-12
                  for x, y in zip(c["herded_ci95_feasible"], wilson(hf, len(feasible)))),
              "feasible ci")
        causes = {}
        for r in mine:
            if r["cause"]:
                causes[r["cause"]] = causes.get(r["cause"], 0) + 1
        check(c["causes"] == causes, f"causes {c['causes']} vs {causes}")
        t = sorted(float(r["t_end"]) for r in mine)
        check(abs(c["t_end"]["median"] - (t[1] + t[2]) / 2) < 1e-9, "median t_end")
    check((out / "summary.png").stat().st_size > 1000, "summary.png")
    # A sweep on a scenario without random input warns that the seeds change nothing.
    gen = a.work / "rows_gen"
    run([a.stringnet, "generate", a.family, "--seeds", "5", "--out", gen], expect=0)
    p = run([a.stringnet, "sweep", next(gen.glob("*.json")), "--seeds", "1,2",
             "--out", a.work / "rows_plain"], expect=0)
    check("no random input" in p.stderr, "warning on a scenario without random input")


def case_resume(a):
    out = a.work / "resume"
    shutil.rmtree(out, ignore_errors=True)
    args = [a.stringnet, "sweep", "--family", a.family, "--seeds", "1..8", "--jobs", "1",
            "--out", out]
    p = subprocess.Popen(args, stderr=subprocess.PIPE, text=True)
    csv_path = out / "results.csv"
    deadline = time.time() + 120
    while time.time() < deadline:
        if csv_path.exists() and len(csv_path.read_text().splitlines()) >= 3:  # header + 2 rows
            break
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    check(p.returncode == 130, f"interrupted sweep exit {p.returncode}: {err}")
    _, first = rows_of(out)
    check(2 <= len(first) < 8, f"{len(first)} rows after the interrupt")
    check(json.loads((out / "summary.json").read_text())["all"]["runs"] == len(first),
          "summary of the rows done")
    p = run(args + ["--resume"], expect=0)
    check(f"{len(first)} of 8 rows done, {8 - len(first)} to run" in p.stderr, p.stderr)
    _, rows = rows_of(out)
    check(sorted(int(r["seed"]) for r in rows) == list(range(1, 9)), "every seed once")
    check(rows[: len(first)] == first, "the rows done are kept as they were")
    p = run(args + ["--resume"], expect=0)
    check("8 of 8 rows done, 0 to run" in p.stderr, "nothing left to run")


def case_abort(a):
    out = a.work / "abort"
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ, STRINGNET_ABORT_SEED="2")
    run([a.stringnet, "sweep", "--family", a.family, "--seeds", "1..3", "--out", out], env=env,
        expect=1)
    _, rows = rows_of(out)
    by_seed = {r["seed"]: r for r in rows}
    check(sorted(by_seed) == ["1", "2", "3"], "three rows")
    check(by_seed["2"]["outcome"] == "error", "the aborted run is an error row")
    check(by_seed["2"]["cause"].startswith("error: killed by signal 6"), by_seed["2"]["cause"])
    check(all(by_seed[s]["outcome"] != "error" for s in ("1", "3")), "the other rows ran")
    s = json.loads((out / "summary.json").read_text())
    check(s["all"]["errors"] == 1 and s["all"]["causes"].get("error") == 1, "error counted")


def case_generate(a):
    one, two = a.work / "gen1", a.work / "gen2"
    for d in (one, two):
        shutil.rmtree(d, ignore_errors=True)
        run([a.stringnet, "generate", a.family, "--seeds", "1..5,9", "--out", d], expect=0)
    names = sorted(p.name for p in one.iterdir())
    check(names == sorted(p.name for p in two.iterdir()) and len(names) == 6, f"files {names}")
    for n in names:
        check((one / n).read_bytes() == (two / n).read_bytes(), f"{n} differs")
        run([a.stringnet, "validate", one / n], expect=0)
    docs = [json.loads((one / n).read_text()) for n in names]
    check(len({json.dumps(d["attackers"]["positions"]) for d in docs}) == 6, "seeds differ")


def case_shard(a):
    parallel = shutil.which("parallel")
    if not parallel:
        print("SKIP: GNU parallel is not installed (scripts/setup installs it)")
        sys.exit(77)
    base = a.work / "shard"
    shutil.rmtree(base, ignore_errors=True)
    common = ["--family", str(a.family), "--seeds", "1..6", "--set", "herding.method=single,multi"]
    run([a.stringnet, "sweep", *common, "--out", base / "whole"], expect=0)
    # The GNU parallel line of docs/evaluation.md.
    run([parallel, "-j", "2", str(a.stringnet), "sweep", *common, "--shard", "{}/4",
         "--out", str(base / "shard{}"), ":::", "0", "1", "2", "3"], expect=0)
    shard_rows = [rows_of(base / f"shard{i}")[1] for i in range(4)]
    check(sorted(len(r) for r in shard_rows) == [3, 3, 3, 3], "12 rows in 4 shards of 3")
    run([a.stringnet, "sweep", "merge", *[base / f"shard{i}" for i in range(4)],
         "--out", base / "merged"], expect=0)

    def canonical(folder):
        header, rows = rows_of(folder)
        return header, sorted(tuple(r[c] for c in header if c != "wall_s") for r in rows)

    check(canonical(base / "merged") == canonical(base / "whole"), "merged rows differ")
    merged = json.loads((base / "merged" / "summary.json").read_text())
    whole = json.loads((base / "whole" / "summary.json").read_text())
    check(merged == whole, "merged summary differs from the unsharded one")


def case_bad(a):
    good = json.loads(Path(a.family).read_text())
    cases = [
        (lambda d: d["attackers"].__setitem__("count", [6, 4]), "attackers.count", "lo must"),
        (lambda d: d["attackers"].__setitem__("count", [4]), "attackers.count", "range"),
        (lambda d: d["splits"].__setitem__("count", [0, 5]), "splits.count", "within"),
        (lambda d: d["safe_areas"].__setitem__("radius", [60, "x"]), "safe_areas.radius[1]",
         "number"),
        (lambda d: d["strings"].__setitem__("model", ["string"]), "strings.model[0]", "one of"),
        (lambda d: d["defenders"].__setitem__("distanse", [1, 2]), "defenders.distanse",
         "unknown key"),
        (lambda d: d.pop("safe_areas"), "safe_areas", "missing"),
        (lambda d: d["scenario"]["time"].__setitem__("dt", -1), "scenario.time.dt", "> 0"),
    ]
    for i, (edit, field, problem) in enumerate(cases):
        d = json.loads(json.dumps(good))
        edit(d)
        path = a.work / f"bad_family_{i}.json"
        path.write_text(json.dumps(d))
        for cmd in (["generate", path, "--seeds", "1", "--out", a.work / "bad_out"],
                    ["sweep", "--family", path, "--seeds", "1", "--out", a.work / "bad_out"]):
            p = run([a.stringnet, *cmd], expect=2)
            check(f"{path}: {field}: " in p.stderr and problem in p.stderr,
                  f"case {i}: {p.stderr.strip()}")
    for seeds in ["1-3", "3..1", "1,,2", "a", "1..2,2", ""]:
        p = run([a.stringnet, "sweep", "--family", a.family, "--seeds", seeds,
                 "--out", a.work / "bad_out"], expect=2)
        check("--seeds" in p.stderr, f"seeds {seeds!r}: {p.stderr}")
    for bad in ["4/4", "1", "-1/2", "a/b"]:
        p = run([a.stringnet, "sweep", "--family", a.family, "--seeds", "1", "--shard", bad,
                 "--out", a.work / "bad_out"], expect=2)
        check("--shard" in p.stderr, f"shard {bad!r}: {p.stderr}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stringnet", required=True, type=Path)
    ap.add_argument("--family", required=True, type=Path)
    ap.add_argument("--work", required=True, type=Path)
    ap.add_argument("case", choices=["rows", "resume", "abort", "generate", "shard", "bad"])
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    globals()["case_" + a.case](a)
    print("ok")


if __name__ == "__main__":
    main()
