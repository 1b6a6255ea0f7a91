#!/usr/bin/env python3
"""Random herding scenarios inside the project's scope (docs/method.md, "Random scenarios").

usage: random_scenarios.py SEED OUT.json
One scenario per seed (Python's random.Random(SEED), so a seed always gives the same file):
- N_a = N_d uniform in 8..40 (C20's N_d = N_a); strings R_s uniform in 25..100 m;
- P at the origin (radius 45 m); the attackers a hexagonal patch (spacing 8 m, +-0.5 m jitter)
  800..1200 m away at a uniform bearing; the defenders uniform in a disc of 250..500 m around P,
  at least 30 m apart;
- 1..3 safe areas (radius 150 m) 1400..2200 m from P, more than 600 m apart;
- 0..3 split-plan entries, each splitting a current part of >= 6 attackers into 2 (or, for >= 9,
  with probability 0.3, 3) contiguous parts across the approach axis, every part >= 3; the
  trigger is a time (10..180 s) or nearest_defender_within (60..500 m) with equal odds, so some
  fire while the defenders gather.
Develop on seeds 1..200; seeds 1001..1200 are kept for reporting. A throwaway until the
evaluation families (stringnet generate) replace it."""
import json, math, random, sys

def hexlat(n, s):
    pts = []
    R = 0
    while len(pts) < n * 3 + 20:
        R += 1
        pts = [(a, b) for a in range(-R, R + 1) for b in range(-R, R + 1)]
    pts.sort(key=lambda ab: (ab[0] ** 2 + ab[0] * ab[1] + ab[1] ** 2, math.atan2(ab[1] * math.sqrt(3) / 2, ab[0] + ab[1] / 2) % (2 * math.pi)))
    return [(s * (a + b / 2), s * b * math.sqrt(3) / 2) for a, b in pts[:n]]

def gen(seed):
    rng = random.Random(seed)
    n = rng.randint(8, 40)
    Rs = rng.uniform(25, 100)
    bearing = rng.uniform(0, 2 * math.pi)
    dist = rng.uniform(800, 1200)
    c = (dist * math.cos(bearing), dist * math.sin(bearing))
    att = [(c[0] + x + rng.uniform(-0.5, 0.5), c[1] + y + rng.uniform(-0.5, 0.5)) for x, y in hexlat(n, 8.0)]
    # defenders scattered around P
    spread = rng.uniform(250, 500)
    dfd = []
    while len(dfd) < n:
        r = spread * math.sqrt(rng.random()); a = rng.uniform(0, 2 * math.pi)
        p = (r * math.cos(a), r * math.sin(a))
        if all(math.hypot(p[0] - q[0], p[1] - q[1]) >= 30 for q in dfd):
            dfd.append(p)
    # safe areas
    safes = []
    for _ in range(rng.randint(1, 3)):
        while True:
            a = rng.uniform(0, 2 * math.pi); d = rng.uniform(1400, 2200)
            p = (d * math.cos(a), d * math.sin(a))
            if all(math.hypot(p[0] - q[0], p[1] - q[1]) > 600 for q in safes):
                break
        safes.append(p)
    # splits: lateral ordering wrt approach axis
    ax = (-math.cos(bearing), -math.sin(bearing)); nl = (-ax[1], ax[0])
    def lat(i):
        return (att[i][0] - c[0]) * nl[0] + (att[i][1] - c[1]) * nl[1]
    leaves = [list(range(n))]
    plan = []
    nsplit = rng.randint(0, 3)
    for _ in range(nsplit):
        cand = [l for l in leaves if len(l) >= 6]
        if not cand:
            break
        sw = rng.choice(cand)
        m = 3 if len(sw) >= 9 and rng.random() < 0.3 else 2
        order = sorted(sw, key=lat)
        # cut points, parts >= 3
        while True:
            cuts = sorted(rng.sample(range(3, len(sw) - 2), m - 1))
            bounds = [0] + cuts + [len(sw)]
            if all(bounds[k + 1] - bounds[k] >= 3 for k in range(m)):
                break
        parts = [sorted(order[bounds[k]:bounds[k + 1]]) for k in range(m)]
        if rng.random() < 0.5:
            trig = {"time": round(rng.uniform(10, 180), 1)}
        else:
            trig = {"nearest_defender_within": round(rng.uniform(60, 500), 1)}
        plan.append({"trigger": trig, "swarm": sorted(sw), "into": parts})
        leaves.remove(sw); leaves += parts
    doc = {
        "name": "rand_%d" % seed, "seed": seed,
        "time": {"dt": 0.02, "t_max": 1000.0, "log_every": 25},
        "world": {"drag": 0.2},
        "protected_area": {"center": [0.0, 0.0], "radius": 45.0},
        "safe_areas": [{"center": [round(p[0], 1), round(p[1], 1)], "radius": 150.0} for p in safes],
        "attackers": {"radius": 0.5, "u_max": 7.2, "sensing_radius": 150.0,
                      "positions": [[round(x, 3), round(y, 3)] for x, y in att]},
        "defenders": {"radius": 0.5, "u_max": 22.14, "positions": [[round(x, 1), round(y, 1)] for x, y in dfd]},
        "strings": {"max_length": round(Rs, 2), "model": "ideal"},
        "herding": {"assignment": "exact", "dbscan_phi": 0.1},
    }
    if plan:
        doc["attackers"]["split_plan"] = plan
    return doc

if __name__ == "__main__":
    json.dump(gen(int(sys.argv[1])), open(sys.argv[2], "w"), indent=1)
