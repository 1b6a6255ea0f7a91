"""Reading a run folder (docs/outputs.md) into numpy arrays, or pandas DataFrames."""
import csv
import json
import os

import numpy as np

# The columns of the logs (docs/outputs.md) and their numpy types.
_COLUMNS = {
    "trajectory.csv": [("t", "f8"), ("id", "i4"), ("team", "U8"), ("x", "f8"), ("y", "f8"),
                       ("vx", "f8"), ("vy", "f8"), ("ux", "f8"), ("uy", "f8"), ("group", "i4"),
                       ("phase", "U10")],
    "strings.csv": [("t", "f8"), ("a", "i4"), ("b", "i4"), ("length", "f8"), ("tension", "f8")],
    "contacts.csv": [("t", "f8"), ("attacker", "i4"), ("a", "i4"), ("b", "i4"), ("x", "f8"),
                     ("y", "f8"), ("normal_impulse", "f8")],
}


def _read_csv(path, columns):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        names = [c for c, _ in columns]
        if header != names:
            raise ValueError(f"{path}: expected the header {','.join(names)}, got {header}")
        rows = [tuple(r) for r in reader]
    return np.array(rows, dtype=columns) if rows else np.zeros(0, dtype=columns)


def _pandas():
    try:
        import pandas
    except ImportError:
        return None
    return pandas


def load_run(run_dir):
    """The logs of a run folder: a dict with "trajectory", "strings" and "contacts" (numpy
    structured arrays with the CSV columns, or pandas DataFrames when pandas is importable),
    "events" (a list of dicts, events.jsonl), "summary", "manifest" and "scenario" (dicts, None
    when absent)."""
    pandas = _pandas()
    out = {}
    for name, columns in _COLUMNS.items():
        table = _read_csv(os.path.join(run_dir, name), columns)
        out[name[:-4]] = pandas.DataFrame(table) if pandas else table
    with open(os.path.join(run_dir, "events.jsonl")) as f:
        out["events"] = [json.loads(line) for line in f if line.strip()]
    for name in ("summary", "manifest", "scenario"):
        path = os.path.join(run_dir, name + ".json")
        out[name] = None
        if os.path.exists(path):
            with open(path) as f:
                out[name] = json.load(f)
    return out
