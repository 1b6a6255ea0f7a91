#!/usr/bin/python3
"""Mutation test of the scenario loader and the run (docs/scenario-format.md "Limits").

Makes N mutated copies of the given scenarios (deleted keys, swapped types, extreme and non-finite
numbers, huge arrays, fields that contradict each other), deterministically from --seed, and puts
each through `stringnet validate` and, when valid, a short `stringnet run` (--t-max, no render).
Every case must exit 0 or 2 within --timeout seconds: a crash (signal), a hang or exit 1 is a
failure. The failing files are kept in OUT/failures/; exit status 1 when any case failed.

  mutation_test.py --stringnet build/stringnet --out DIR [--cases 1000] [--seed 1] [--jobs 2]
                   SCENARIO.json...
"""
import argparse
import concurrent.futures
import copy
import json
import os
import random
import shutil
import subprocess
import sys

# Numbers at and beyond the limits a run can represent, and the usual suspects.
EXTREME = [0, -1, 1, 0.5, -0.0, 1e-300, 5e-324, 1e-12, 1e-6, 1e6, 1e9, 1e12, 1.0000001e12,
           1e15, 1e200, -1e200, 1e308, -1e308, 2 ** 31, 2 ** 31 - 1, -(2 ** 31) - 1, 2 ** 53 + 1,
           2 ** 63 - 1, 2 ** 64 - 1, 32768, 32769, 65536, 8192, 8194, 10000, 10001]
# Tokens that are not JSON numbers (the text of the file is edited): a parse error or "finite".
NON_FINITE = ["1e999", "-1e999", "NaN", "Infinity", "-Infinity", "nan", "1e-999"]
OTHER_TYPES = ["7.2", "", "ideal", True, False, None, [], {}, [1, 2], [[1, 2]], {"x": 1}]


def paths(value, prefix=()):
    """Every (path, value) of a JSON document, the root excluded."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield prefix + (k,), v
            yield from paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield prefix + (i,), v
            yield from paths(v, prefix + (i,))


def parent_of(doc, path):
    at = doc
    for p in path[:-1]:
        at = at[p]
    return at


def set_at(doc, path, value):
    parent_of(doc, path)[path[-1]] = value


def numeric_paths(doc):
    return [p for p, v in paths(doc) if isinstance(v, (int, float)) and not isinstance(v, bool)]


def mutate_delete(rng, doc):
    p = rng.choice(list(paths(doc)))
    parent = parent_of(doc, p)
    del parent[p[-1]]


def mutate_type(rng, doc):
    p = rng.choice(list(paths(doc)))
    set_at(doc, p, copy.deepcopy(rng.choice(OTHER_TYPES + EXTREME)))


def mutate_extreme(rng, doc):
    nums = numeric_paths(doc)
    if nums:
        set_at(doc, rng.choice(nums), rng.choice(EXTREME))


def mutate_scale(rng, doc):
    nums = numeric_paths(doc)
    if nums:
        p = rng.choice(nums)
        v = parent_of(doc, p)[p[-1]]
        set_at(doc, p, v * 10.0 ** rng.randint(-15, 15) * rng.choice([1, -1]))


def mutate_huge_array(rng, doc):
    team = rng.choice(["attackers", "defenders"])
    section = doc.setdefault(team, {}) if isinstance(doc.get(team, {}), dict) else {}
    n = rng.choice([101, 10001, 100000])  # beyond the limits of docs/scenario-format.md
    kind = rng.choice(["positions", "velocities", "spawn", "split_plan", "safe_areas"])
    if kind == "positions":
        section.pop("spawn", None)
        section["positions"] = [[rng.uniform(-3e4, 3e4), rng.uniform(-3e4, 3e4)] for _ in range(n)]
    elif kind == "velocities":
        section["velocities"] = [[0.0, 1.0]] * n
    elif kind == "spawn":
        section.pop("positions", None)
        section["spawn"] = {"center": [0.0, 5000.0], "count": rng.choice([n, 10 ** 6, 2 ** 31]),
                            "spacing": rng.choice([1.0, 1e-9, 1e4])}
    elif kind == "split_plan":
        section["split_plan"] = [{"trigger": {"time": 1.0}, "swarm": list(range(n)),
                                  "into": [list(range(n // 2)), list(range(n // 2, n))]}]
    else:
        doc["safe_areas"] = [{"center": [1000.0 + i, 0.0], "radius": 1.0} for i in range(n)]


def mutate_contradict(rng, doc):
    """Fields that are fine alone but contradict each other."""
    choice = rng.randrange(8)
    time = doc.get("time") if isinstance(doc.get("time"), dict) else None
    strings = doc.get("strings") if isinstance(doc.get("strings"), dict) else None
    attackers = doc.get("attackers") if isinstance(doc.get("attackers"), dict) else None
    if choice == 0 and time:  # a step longer than the run
        time["dt"] = rng.choice([100.0, 1e4, 0.5])
    elif choice == 1 and strings:  # attach beyond the longest string
        strings["attach_distance"] = strings.get("max_length", 40) * 2
    elif choice == 2 and attackers:  # more velocities than agents
        attackers["velocities"] = [[0.0, 0.0]] * 3
    elif choice == 3 and attackers:  # spawn and positions together
        attackers["spawn"] = {"center": [0.0, 800.0], "count": 5, "spacing": 10.0}
    elif choice == 4 and attackers and isinstance(doc.get("protected_area"), dict):
        doc["protected_area"]["radius"] = 1e4  # every attacker starts inside P
    elif choice == 5 and time:  # fast agents, long steps
        time["dt"] = rng.choice([0.1, 0.5, 1.0])
    elif choice == 6 and strings:  # rope with heavy parameters
        strings.update({"model": "rope", "rope_links": rng.choice([1, 1000, 5000]),
                        "rope_slack": rng.choice([1e-6, 1.0, 100.0])})
        doc.setdefault("world", {})["substeps"] = rng.choice([1, 4, 100, 1000])
    elif choice == 7 and attackers:  # split plan ids out of range / repeated
        attackers["split_plan"] = [{"trigger": {"time": 0.0}, "swarm": [0, 0, 99],
                                    "into": [[0], [99]]}]


MUTATIONS = [mutate_delete, mutate_type, mutate_extreme, mutate_scale, mutate_huge_array,
             mutate_contradict]


def make_case(rng, sources):
    """The text of one mutated scenario."""
    doc = copy.deepcopy(rng.choice(sources))
    for _ in range(rng.randint(1, 3)):
        try:
            rng.choice(MUTATIONS)(rng, doc)
        except (IndexError, KeyError, TypeError, AttributeError):
            pass  # the document lost the part this mutation edits: keep the others
    text = json.dumps(doc)
    if rng.random() < 0.1:  # a non-finite number written into the text
        nums = [i for i, c in enumerate(text) if c.isdigit() and text[i - 1] in ": ["]
        if nums:
            i = rng.choice(nums)
            j = i
            while j < len(text) and (text[j].isdigit() or text[j] in ".eE+-"):
                j += 1
            text = text[:i] + rng.choice(NON_FINITE) + text[j:]
    return text


def run(cmd, timeout):
    """(status, output): status is the exit status, -signal, or 'timeout'."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout)
        return p.returncode, p.stdout.decode(errors="replace")[-2000:]
    except subprocess.TimeoutExpired:
        return "timeout", ""


def check_case(args, index, text):
    """None when the case passes, else a description of the failure."""
    path = os.path.join(args.out, "cases", "case_%04d.json" % index)
    with open(path, "w") as f:
        f.write(text)
    status, output = run([args.stringnet, "validate", path], args.timeout)
    failure = None
    if status not in (0, 2):
        failure = "validate: %s\n%s" % (status, output)
    elif status == 0:
        out_dir = os.path.join(args.out, "runs", "case_%04d" % index)
        status, output = run([args.stringnet, "run", path, "--t-max", str(args.t_max), "--quiet",
                              "--no-render", "--out", out_dir], args.timeout)
        shutil.rmtree(out_dir, ignore_errors=True)
        if status not in (0, 2):
            failure = "run: %s\n%s" % (status, output)
    if failure:
        os.makedirs(os.path.join(args.out, "failures"), exist_ok=True)
        shutil.copy(path, os.path.join(args.out, "failures"))
    os.remove(path)
    return failure


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stringnet", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1, help="mutation seed (deterministic cases)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds per command")
    ap.add_argument("--t-max", type=float, default=2.0, help="simulated seconds of each run")
    ap.add_argument("scenarios", nargs="+")
    args = ap.parse_args()

    sources = []
    for s in args.scenarios:
        with open(s) as f:
            sources.append(json.load(f))
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(os.path.join(args.out, "cases"))
    rng = random.Random(args.seed)
    cases = [make_case(rng, sources) for _ in range(args.cases)]

    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(check_case, args, i, t): i for i, t in enumerate(cases)}
        for fut in concurrent.futures.as_completed(futures):
            failure = fut.result()
            if failure:
                failures.append((futures[fut], failure))
    for i, failure in sorted(failures):
        print("case_%04d.json: %s" % (i, failure))
    print("mutation test: %d cases, %d failed (seed %d; failing files in %s/failures)"
          % (len(cases), len(failures), args.seed, args.out))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
