"""The Python step overhead at the paper scenario (docs/benchmarks.md "Python bindings").

Two simulations of the paper scenario run the same ticks in lockstep: one advanced by
step(K) (one Python call per K ticks: the C++ tick cost), the other by K calls of step()
(one Python call per tick), and a third with one step() plus one state() per tick (what an env
loop does). CPU time of this thread (the machine is shared), minimum over the rounds.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_step_bench.py \
        [TICKS] [ROUNDS] [START_TICK]
"""
import os
import sys
import time

import stringnet

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "..", "..", "assets", "scenarios", "paper_18v18.json")


def timed(fn):
    t0 = time.thread_time()
    fn()
    return time.thread_time() - t0


def main(ticks=3000, rounds=5, start=0, chunk=500):
    sc = stringnet.load_scenario(PAPER)
    best = {"cpp": [], "py": [], "py+state": []}
    for _ in range(rounds):
        sims = {k: stringnet.Simulation(sc) for k in best}
        for sim in sims.values():
            sim.step(start)
        spent = {k: 0.0 for k in best}
        for _ in range(ticks // chunk):  # interleaved, so load changes hit all three alike
            spent["cpp"] += timed(lambda: sims["cpp"].step(chunk))
            spent["py"] += timed(lambda: [sims["py"].step() for _ in range(chunk)])
            spent["py+state"] += timed(
                lambda: [(sims["py+state"].step(), sims["py+state"].state())
                         for _ in range(chunk)])
        assert sims["cpp"].time == sims["py"].time == sims["py+state"].time
        for k in best:
            best[k].append(spent[k] / ticks)
    cpp = min(best["cpp"])
    print(f"paper scenario, {ticks} ticks from t = {start * sc.dt:g} s, min of {rounds} rounds (thread CPU time)")
    print(f"  C++ tick (step({chunk})):       {cpp * 1e6:8.1f} us")
    for k, label in (("py", "step() per tick"), ("py+state", "step() + state() per tick")):
        t = min(best[k])
        print(f"  {label:28s} {t * 1e6:8.1f} us  overhead {(t - cpp) * 1e6:6.2f} us "
              f"= {100 * (t - cpp) / cpp:5.2f}% of a C++ tick")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(*[int(a) for a in args[:3]])
