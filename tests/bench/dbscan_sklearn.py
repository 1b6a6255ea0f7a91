#!/usr/bin/python3
"""DBSCAN: stringnet's grid DBSCAN against scikit-learn on the same points.

For each n, runs `dbscan_bench --n N --out DIR` (which generates the points, times stringnet's
DBSCAN in-process and writes points and labels), then times scikit-learn's
DBSCAN(eps, min_samples=5, algorithm="kd_tree", n_jobs=1).fit on the same points, in-process, and
(both in thread CPU time, the fastest of the repeats; the machine may be shared)
compares: cluster and noise counts, core points, and the partition of the core points (border
points may legitimately differ between implementations).

    /usr/bin/python3 tests/bench/dbscan_sklearn.py --bench BUILD/tests/bench/dbscan_bench \
        [--sizes 1e4,1e5,1e6] [--repeats 3] [--out DIR] [--plot docs/img/dbscan_vs_sklearn.png]

Writes DIR/dbscan_sklearn.csv and prints a Markdown table. Exit status 1 when counts differ.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from sklearn.cluster import DBSCAN  # noqa: E402


def same_core_partition(a, b, core):
    """True when labels a and b induce the same partition of the core points."""
    fwd, back = {}, {}
    for la, lb in zip(a[core], b[core]):
        if fwd.setdefault(la, lb) != lb or back.setdefault(lb, la) != la:
            return False
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True, help="path to the dbscan_bench executable")
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--repeats", type=int, default=3, help="sklearn repeats below 1e6 (the fastest counts)")
    ap.add_argument("--out", default=".", help="folder for dbscan_sklearn.csv")
    ap.add_argument("--plot", default="", help="PNG to write (needs python3-matplotlib)")
    args = ap.parse_args()

    rows, ok = [], True
    with tempfile.TemporaryDirectory() as tmp:
        for n in [int(float(s)) for s in args.sizes.split(",")]:
            res = subprocess.run([args.bench, "--n", str(n), "--repeats", "5", "--out", tmp],
                                 check=True, capture_output=True, text=True)
            ours = json.loads(res.stdout.strip().splitlines()[-1])
            pts = np.fromfile(os.path.join(tmp, f"points_{n}.f64"), dtype="<f8").reshape(-1, 2)
            our_labels = np.fromfile(os.path.join(tmp, f"labels_{n}.i32"), dtype="<i4")
            our_core = np.fromfile(os.path.join(tmp, f"core_{n}.u8"), dtype=np.uint8).astype(bool)
            reps = args.repeats if n < 1_000_000 else 1
            times = []
            for _ in range(reps):
                model = DBSCAN(eps=ours["eps"], min_samples=ours["min_pts"], algorithm="kd_tree", n_jobs=1)
                t0 = time.thread_time()  # CPU time: the machine is shared
                model.fit(pts)
                times.append(1000.0 * (time.thread_time() - t0))
            sk_ms = float(min(times))
            sk_labels = model.labels_
            sk_core = np.zeros(n, dtype=bool)
            sk_core[model.core_sample_indices_] = True
            sk_clusters = int(sk_labels.max()) + 1
            sk_noise = int((sk_labels == -1).sum())
            same_counts = sk_clusters == ours["clusters"] and sk_noise == ours["noise"]
            same_core = bool((sk_core == our_core).all())
            same_partition = same_core and same_core_partition(our_labels, sk_labels, our_core)
            border_diff = int(((our_labels == -1) != (sk_labels == -1)).sum())
            ok = ok and same_counts and same_core and same_partition
            rows.append({
                "n": n, "eps": ours["eps"], "min_pts": ours["min_pts"],
                "clusters": ours["clusters"], "noise": ours["noise"],
                "sklearn_clusters": sk_clusters, "sklearn_noise": sk_noise,
                "same_core": same_core, "same_core_partition": same_partition,
                "noise_mismatch": border_diff,
                "stringnet_ms": ours["ms"], "stringnet_4d_ms": ours["ms_4d"],
                "sklearn_ms": round(sk_ms, 3), "speedup": round(sk_ms / ours["ms"], 1),
            })
            print(f"n={n}: stringnet {ours['ms']:.2f} ms, sklearn {sk_ms:.1f} ms "
                  f"({sk_ms / ours['ms']:.0f}x); clusters {ours['clusters']}/{sk_clusters}, "
                  f"noise {ours['noise']}/{sk_noise}, core equal {same_core}, "
                  f"partition equal {same_partition}", file=sys.stderr, flush=True)

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "dbscan_sklearn.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    print("| n | clusters (ours / sklearn) | noise (ours / sklearn) | core points and their partition | "
          "stringnet [ms] | 4-D, φ = 0.1 [ms] | sklearn kd_tree [ms] | speed-up |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['n']:,} | {r['clusters']} / {r['sklearn_clusters']} | {r['noise']} / {r['sklearn_noise']} | "
              f"{'identical' if r['same_core_partition'] else 'DIFFERENT'} | {r['stringnet_ms']:.2f} | "
              f"{r['stringnet_4d_ms']:.2f} | {r['sklearn_ms']:.1f} | {r['speedup']:.0f}× |")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ns = [r["n"] for r in rows]
        fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
        ax.loglog(ns, [r["sklearn_ms"] for r in rows], "o-", label="scikit-learn 1.2 kd_tree, n_jobs=1")
        ax.loglog(ns, [r["stringnet_ms"] for r in rows], "s-", label="stringnet grid DBSCAN (2-D)")
        ax.loglog(ns, [r["stringnet_4d_ms"] for r in rows], "^--", label="stringnet, 4-D metric (φ = 0.1)")
        ax.set_xlabel("points n")
        ax.set_ylabel("run time [ms] (thread CPU, fastest run)")
        ax.set_title("DBSCAN, m_pts = 5, ε = 0.5·√(20/(πn))")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
