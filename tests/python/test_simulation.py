"""Python simulation state against the C++ run's trajectory.csv (same scenario and seed)."""
import os

import numpy as np

import stringnet
from conftest import SOURCE, cli_run

T_MAX = 20.0  # [s] 1000 ticks of the paper scenario


def row(t, agent, team, i, state):
    """One trajectory.csv line of agent row i of state(), formatted as the recorder does."""
    p, v, u = state["positions"][i], state["velocities"][i], state["controls"][i]
    return "%.3f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%s" % (
        t, agent, team, p[0], p[1], v[0], v[1], u[0], u[1], state["group"][i],
        stringnet.PHASES[state["phase"][i]] if state["phase"][i] >= 0 else "")


def test_state_equals_cpp_trajectory(paper, tmp_path):
    run = cli_run(tmp_path / "run", "--seed", "3", "--set", f"time.t_max={T_MAX}")
    lines = (run / "trajectory.csv").read_text().splitlines()[1:]
    by_time = {}
    for line in lines:
        by_time.setdefault(line.split(",")[0], []).append(line)

    sc = stringnet.load_scenario(paper, overrides={"time.t_max": T_MAX})
    sim = stringnet.Simulation(sc, seed=3)
    log_every = sc.document["time"]["log_every"]
    na = sc.n_attackers
    compared = 0
    while True:
        s = sim.state()
        t = "%.3f" % s["t"]
        if t in by_time:
            ours = [row(s["t"], i if i < na else i - na, "attacker" if i < na else "defender", i, s)
                    for i in range(len(s["positions"]))]
            assert ours == by_time[t], f"state differs from trajectory.csv at t = {t}"
            compared += 1
        if sim.finished:
            break
        sim.step(log_every)
    assert compared == len(by_time)  # every logged time, the final one included
    assert compared >= int(T_MAX / (log_every * sc.dt))
    assert sim.outcome == "timeout"


def test_strings_are_rows_of_defenders(paper):
    sim = stringnet.Simulation(stringnet.load_scenario(paper))
    sim.step(1500)  # 30 s: the paper's defenders have attached strings by then
    s = sim.state()
    assert s["strings"].shape[1] == 2 and len(s["strings"]) > 0
    assert np.all(s["team"][s["strings"]] == 1)


def test_string_tensions_equal_strings_csv(tmp_path):
    """state()'s string lengths and tensions are those strings.csv logs: the held line charged
    by pushing attackers (assets/scenarios/barrier_ideal.json), whose strings carry a load."""
    lab = os.path.join(SOURCE, "assets", "scenarios", "barrier_ideal.json")
    out = cli_run(tmp_path / "lab", "--t-max", "8", scenario=lab)
    logged = {}
    for line in (out / "strings.csv").read_text().splitlines()[1:]:
        t, a, b, length, tension = line.split(",")
        logged.setdefault(t, []).append((int(a), int(b), float(length), float(tension)))
    sc = stringnet.load_scenario(lab)
    sim = stringnet.Simulation(sc)
    na = sc.n_attackers
    loaded = 0
    while sim.time < 8 - 1e-9:
        sim.step(10)  # log_every
        s = sim.state()
        ours = [(int(a) - na, int(b) - na, length, tension) for (a, b), length, tension
                in zip(s["strings"], s["string_lengths"], s["string_tensions"])]
        rows = logged["%.3f" % s["t"]]
        assert [r[:2] for r in ours] == [r[:2] for r in rows]
        for (_, _, length, tension), (_, _, l_csv, t_csv) in zip(ours, rows):
            assert abs(length - l_csv) <= 0.5e-4 + 1e-9 and abs(tension - t_csv) <= 0.5e-3 + 1e-9
        loaded += np.count_nonzero(s["string_tensions"] > 1.0)
    assert loaded > 0  # the pushing attackers load the strings


def test_events_are_those_of_events_jsonl(paper, tmp_path):
    import json
    run = cli_run(tmp_path / "run", "--set", "time.t_max=40")
    expected = [json.loads(line) for line in (run / "events.jsonl").read_text().splitlines()]
    sim = stringnet.Simulation(stringnet.load_scenario(paper, overrides={"time.t_max": 40}))
    got = []
    while not sim.finished:
        sim.step(100)
        got += sim.events()
    assert got == expected and len(got) > 0
    assert sim.events() == []  # drained


def test_run_and_load_run(paper, tmp_path):
    r = stringnet.run(paper, out=str(tmp_path / "r"), overrides={"time.t_max": 5})
    assert r["outcome"] == "timeout" and abs(r["t_end"] - 5) < 1e-9
    logs = stringnet.load_run(r["out"])
    traj = logs["trajectory"]
    n = 36  # 18 attackers + 18 defenders, at t = 0, 0.5, ..., 5
    assert len(traj) == n * 11
    assert logs["manifest"]["seed"] == 1 and logs["scenario"]["name"] == "paper_18v18"
    assert len(logs["events"]) > 0 and np.all(traj["t"][:36] == 0)


def test_threads(paper):
    """step() releases the GIL: simulations in threads give the sequential result; calls on one
    simulation from two threads are serialised (every tick counted once)."""
    import threading
    sc = stringnet.load_scenario(paper)
    ref = stringnet.Simulation(sc)
    ref.step(400)
    sims = [stringnet.Simulation(sc) for _ in range(2)]
    threads = [threading.Thread(target=s.step, args=(400,)) for s in sims]
    shared = stringnet.Simulation(sc)
    threads += [threading.Thread(target=lambda: [shared.step(10) for _ in range(20)])
                for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in sims + [shared]:
        assert np.array_equal(s.state()["positions"], ref.state()["positions"])
    assert shared.time == ref.time
