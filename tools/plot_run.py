#!/usr/bin/python3
"""PNG plots of one stringnet run, from its logs alone (what `stringnet plot` runs).

usage: plot_run.py RUN_DIR OUT_DIR

Reads RUN_DIR/scenario.json, trajectory.csv, strings.csv, summary.json (formats: docs/outputs.md)
and writes into OUT_DIR:
  distance_to_p.png   each identified swarm's distance (centroid) to P against time, the run's
                      phase as bands
  string_lengths.png  the shortest, median and longest attached string against time, with R̄_s
  min_distances.png   the smallest defender-defender, defender-attacker and attacker-attacker
                      distances against time, with their contact limits (sum of the radii)
  phases.png          a Gantt chart of each defender group's phases
  trajectories.png    every agent's path on the map, with P and the safe areas
Exit status 0 done, 1 when matplotlib (Debian python3-matplotlib) is missing, 2 for bad input
(a missing or malformed file, named with the line).
"""
import csv
import json
import os
import sys

PHASES = ["gathering", "seeking", "enclosing", "herding", "done"]
# Phase colours of the frames (T-RO 2021 Fig. 7): cyan, black, magenta, green; done grey.
PHASE_COLOUR = {"gathering": "#00b7c7", "seeking": "#222222", "enclosing": "#d62fc9",
                "herding": "#2ca02c", "done": "#9a9a9a"}
ATTACKER, DEFENDER = "#d62728", "#1f5fbf"


class BadInput(Exception):
    pass


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise BadInput(f"{path}: cannot be read ({e.strerror})")
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}: line {e.lineno}: is not valid JSON ({e.msg})")


def load_csv(path, columns, convert):
    """Rows of a CSV whose header starts with `columns`, each converted by convert(row)."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise BadInput(f"{path}: cannot be read ({e.strerror})")
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None or header[:len(columns)] != columns:
            raise BadInput(f"{path}: line 1: header is {header}, expected {','.join(columns)}")
        rows = []
        for line, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) < len(columns):
                raise BadInput(f"{path}: line {line}: has {len(row)} fields, expected {len(header)}")
            try:
                rows.append(convert(dict(zip(header, row))))
            except ValueError as e:
                raise BadInput(f"{path}: line {line}: {e}")
    return rows


def trajectory_row(r):
    if r["team"] not in ("attacker", "defender"):
        raise ValueError(f"team is {r['team']!r}, expected attacker or defender")
    return (float(r["t"]), int(r["id"]), r["team"], float(r["x"]), float(r["y"]), int(r["group"]))


def string_row(r):
    return (float(r["t"]), int(r["a"]), int(r["b"]))


def read_run(run_dir):
    scenario = load_json(os.path.join(run_dir, "scenario.json"))
    summary = load_json(os.path.join(run_dir, "summary.json"))
    traj = load_csv(os.path.join(run_dir, "trajectory.csv"),
                    ["t", "id", "team", "x", "y", "vx", "vy", "ux", "uy", "group", "phase"],
                    trajectory_row)
    strings = load_csv(os.path.join(run_dir, "strings.csv"), ["t", "a", "b"], string_row)
    if not traj:
        raise BadInput(f"{os.path.join(run_dir, 'trajectory.csv')}: has no rows")
    return scenario, summary, traj, strings


def by_time(traj):
    """t -> {"attacker": {id: (x, y, group)}, "defender": {...}}, in time order."""
    out = {}
    for t, i, team, x, y, g in traj:
        out.setdefault(t, {"attacker": {}, "defender": {}})[team][i] = (x, y, g)
    return dict(sorted(out.items()))


def phase_of_run(timeline, t):
    """The earliest phase still running among the groups at t (the frames' phase folder rule,
    docs/rendering.md); herding when every group is done, gathering before any group."""
    running = []
    for marks in timeline.values():
        current = None
        for m in marks:
            if m["t"] <= t:
                current = m["phase"]
        if current is not None and current != "done":
            running.append(PHASES.index(current))
    if running:
        return PHASES[min(running)]
    return "herding" if any(m["t"] <= t for ms in timeline.values() for m in ms) else "gathering"


def phase_bands(ax, summary, t_end):
    """Shades the run's phase as vertical bands; returns the legend handles."""
    timeline = summary.get("phase_timeline", {})
    if not timeline:  # no defender groups (plain controllers): no phases to shade
        return [], []
    cuts = sorted({0.0, t_end} | {m["t"] for ms in timeline.values() for m in ms if m["t"] < t_end})
    shown = {}
    for a, b in zip(cuts, cuts[1:]):
        p = phase_of_run(timeline, a)
        h = ax.axvspan(a, b, color=PHASE_COLOUR[p], alpha=0.12, lw=0)
        shown.setdefault(p, h)
    return [shown[p] for p in PHASES if p in shown], [p for p in PHASES if p in shown]


def plot_distance_to_p(plt, scenario, summary, frames, out):
    pc = scenario["protected_area"]["center"]
    pr = scenario["protected_area"]["radius"]
    series = {}
    for t, agents in frames.items():
        swarms = {}
        for x, y, g in agents["attacker"].values():
            swarms.setdefault(g, []).append((x, y))
        for g, pts in swarms.items():
            cx = sum(p[0] for p in pts) / len(pts)
            cy = sum(p[1] for p in pts) / len(pts)
            series.setdefault(g, ([], [], []))
            series[g][0].append(t)
            series[g][1].append(((cx - pc[0]) ** 2 + (cy - pc[1]) ** 2) ** 0.5)
            series[g][2].append(len(pts))
    fig, ax = plt.subplots(figsize=(10, 5.2))
    t_end = max(frames)
    handles, labels = phase_bands(ax, summary, t_end)
    colours = plt.get_cmap("tab10")
    for k, g in enumerate(sorted(series)):
        ts, ds, ns = series[g]
        name = "not identified" if g < 0 else f"swarm A{g + 1}"
        line, = ax.plot(ts, ds, color="#777777" if g < 0 else colours(k % 10), lw=1.8,
                        label=f"{name} (up to {max(ns)} attackers)")
        handles.append(line)
        labels.append(line.get_label())
    handles.append(ax.axhline(pr, color="#5b5bd6", ls="--", lw=1.2))
    labels.append(f"radius of P ({pr:g} m)")
    ax.set_xlim(0, t_end)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("distance of the swarm's centroid to P [m]")
    ax.set_title("Each swarm's distance to the protected area; bands: the run's phase")
    ax.legend(handles, labels, loc="upper left", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    save(fig, out, "distance_to_p.png")


def plot_string_lengths(plt, scenario, summary, frames, strings, out):
    rbar = scenario["strings"]["max_length"]
    lengths = {}
    for t, a, b in strings:
        d = frames.get(t, {}).get("defender", {})
        if a in d and b in d:
            lengths.setdefault(t, []).append(
                ((d[a][0] - d[b][0]) ** 2 + (d[a][1] - d[b][1]) ** 2) ** 0.5)
    fig, ax = plt.subplots(figsize=(10, 5.2))
    t_end = max(frames)
    handles, labels = phase_bands(ax, summary, t_end)
    if lengths:
        ts = sorted(lengths)
        lo = [min(lengths[t]) for t in ts]
        hi = [max(lengths[t]) for t in ts]
        med = [sorted(lengths[t])[len(lengths[t]) // 2] for t in ts]
        ax.fill_between(ts, lo, hi, color=DEFENDER, alpha=0.2, lw=0)
        for ys, style, name in ((hi, "-", "longest"), (med, ":", "median"), (lo, "--", "shortest")):
            line, = ax.plot(ts, ys, color=DEFENDER, ls=style, lw=1.4, label=f"{name} string")
            handles.append(line)
            labels.append(line.get_label())
    handles.append(ax.axhline(rbar, color="#c00000", lw=1.4))
    labels.append(rf"$\bar{{R}}_s$ = {rbar:g} m (the limit)")
    ax.set_xlim(0, t_end)
    ax.set_ylim(0, rbar * 1.15)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("string length [m]")
    ax.set_title(r"Attached strings against their maximum length $\bar{R}_s$ "
                 f"(longest seen: {summary.get('max_string_length', float('nan')):.2f} m)")
    ax.legend(handles, labels, loc="lower right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    save(fig, out, "string_lengths.png")


def plot_min_distances(plt, scenario, summary, frames, out):
    ra = scenario["attackers"]["radius"]
    rd = scenario["defenders"]["radius"]
    pairs = {("defender", "defender"): ("defender-defender", rd + rd, DEFENDER),
             ("defender", "attacker"): ("defender-attacker", rd + ra, "#8c4fb3"),
             ("attacker", "attacker"): ("attacker-attacker", ra + ra, ATTACKER)}
    series = {k: ([], []) for k in pairs}
    for t, agents in frames.items():
        for (p, q) in pairs:
            P = list(agents[p].values())
            Q = list(agents[q].values())
            best = None
            for i, u in enumerate(P):
                for j, v in enumerate(Q):
                    if p == q and j <= i:
                        continue
                    d = ((u[0] - v[0]) ** 2 + (u[1] - v[1]) ** 2) ** 0.5
                    best = d if best is None else min(best, d)
            if best is not None:
                series[(p, q)][0].append(t)
                series[(p, q)][1].append(best)
    fig, ax = plt.subplots(figsize=(10, 5.2))
    t_end = max(frames)
    handles, labels = phase_bands(ax, summary, t_end)
    for k, (name, limit, colour) in pairs.items():
        ts, ds = series[k]
        if ts:
            line, = ax.plot(ts, ds, color=colour, lw=1.4, label=f"closest {name}")
            handles.append(line)
            labels.append(line.get_label())
    limits = {}
    for name, limit, colour in pairs.values():
        limits.setdefault(limit, []).append(name)
    for limit, names in sorted(limits.items()):
        handles.append(ax.axhline(limit, color="#444444", ls="--", lw=1.0))
        labels.append(f"contact {limit:g} m ({', '.join(names)})")
    ax.set_yscale("log")
    ax.set_xlim(0, t_end)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("smallest distance between agent centres [m] (log)")
    ax.set_title("Closest approaches against the contact distances (logged times)")
    ax.legend(handles, labels, loc="upper right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3, which="both")
    save(fig, out, "min_distances.png")


def plot_phases(plt, summary, t_end, out):
    timeline = summary.get("phase_timeline", {})
    groups = sorted(timeline, key=int)
    fig, ax = plt.subplots(figsize=(10, 1.2 + 0.6 * max(1, len(groups))))
    for row, g in enumerate(groups):
        marks = timeline[g]
        for k, m in enumerate(marks):
            end = marks[k + 1]["t"] if k + 1 < len(marks) else t_end
            if end > m["t"] or m["phase"] != "done":
                ax.barh(row, max(end - m["t"], 0.0), left=m["t"], height=0.6,
                        color=PHASE_COLOUR[m["phase"]], edgecolor="white", lw=0.5)
            if end - m["t"] > 0.06 * t_end:
                ax.text((m["t"] + end) / 2, row, m["phase"], ha="center", va="center",
                        color="white", fontsize=8)
    if not groups:
        ax.text(0.5, 0.5, "no defender groups in this run (no phase timeline)",
                transform=ax.transAxes, ha="center", va="center", color="#555555")
    ax.set_yticks(range(len(groups)))
    ax.set_yticklabels([f"D{int(g) + 1}" for g in groups])
    ax.invert_yaxis()
    ax.set_xlim(0, t_end)
    ax.set_xlabel("t [s]")
    ax.set_title("Phases of each defender group", loc="left")
    from matplotlib.patches import Patch
    ax.legend([Patch(color=PHASE_COLOUR[p]) for p in PHASES], PHASES, loc="lower right",
              bbox_to_anchor=(1.0, 1.0), ncol=5, fontsize=8, frameon=False)
    ax.grid(alpha=0.3, axis="x")
    save(fig, out, "phases.png")


def plot_trajectories(plt, scenario, frames, out):
    xs = [a[0] for f in frames.values() for team in f.values() for a in team.values()]
    ys = [a[1] for f in frames.values() for team in f.values() for a in team.values()]
    for area in [scenario["protected_area"]] + scenario.get("safe_areas", []):
        (cx, cy), r = area["center"], area["radius"]
        xs += [cx - r, cx + r]
        ys += [cy - r, cy + r]
    aspect = (max(ys) - min(ys) + 1.0) / (max(xs) - min(xs) + 1.0)
    fig, ax = plt.subplots(figsize=(10, min(12.0, max(4.0, 10 * aspect + 1.0))))
    areas = [(scenario["protected_area"], "#aab4f5", "P")]
    areas += [(s, "#bfe8bf", f"S{k + 1}") for k, s in enumerate(scenario.get("safe_areas", []))]
    for area, colour, name in areas:
        (cx, cy), r = area["center"], area["radius"]
        ax.add_patch(plt.Circle((cx, cy), r, color=colour, ec="#333333", lw=1.0, zorder=1))
        ax.text(cx, cy, name, ha="center", va="center", fontsize=10, zorder=2)
    paths = {}
    for agents in frames.values():
        for team in ("attacker", "defender"):
            for i, (x, y, _) in agents[team].items():
                paths.setdefault((team, i), ([], []))
                paths[(team, i)][0].append(x)
                paths[(team, i)][1].append(y)
    for (team, _), (xs, ys) in sorted(paths.items()):
        colour = ATTACKER if team == "attacker" else DEFENDER
        ax.plot(xs, ys, color=colour, lw=0.7, alpha=0.55, zorder=3)
        ax.plot(xs[0], ys[0], "o", ms=3, mfc="white", mec=colour, mew=0.8, zorder=4)
        ax.plot(xs[-1], ys[-1], "o", ms=3.5, color=colour, zorder=4)
    ax.plot([], [], color=ATTACKER, label="attacker path")
    ax.plot([], [], color=DEFENDER, label="defender path")
    ax.plot([], [], "o", mfc="white", mec="#444444", ls="", label="start")
    ax.plot([], [], "o", color="#444444", ls="", label="end")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Trajectories")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "trajectories.png")


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    print(os.path.join(out, name))


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    run_dir, out = argv[1], argv[2]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"plot_run.py: matplotlib is missing for {sys.executable} "
              "(Debian: apt-get install python3-matplotlib)", file=sys.stderr)
        return 1
    try:
        if not os.path.isdir(run_dir):
            raise BadInput(f"{run_dir}: is not a folder")
        scenario, summary, traj, strings = read_run(run_dir)
        frames = by_time(traj)
        os.makedirs(out, exist_ok=True)
        plot_distance_to_p(plt, scenario, summary, frames, out)
        plot_string_lengths(plt, scenario, summary, frames, strings, out)
        plot_min_distances(plt, scenario, summary, frames, out)
        plot_phases(plt, summary, max(frames), out)
        plot_trajectories(plt, scenario, frames, out)
    except BadInput as e:
        print(f"stringnet plot: {e}", file=sys.stderr)
        return 2
    except (KeyError, TypeError) as e:
        print(f"stringnet plot: {run_dir}: scenario.json or summary.json lacks {e}",
              file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
