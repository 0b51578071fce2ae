#!/usr/bin/env python3
"""The Python binding's costs (docs/python.md, "Benchmark"):

1. overhead: apfstar.plan() of the paper's Experiment II from Python against the same plan done
   entirely in C++ in the same process (apfstar._core._time_pipeline: the same settings, resolving
   and run_pipeline, timed in C++), as the ratio of their medians;
2. scaling: plan_many() over 1,000 generated scenes (200 of each kind, seed 1) on two C++ threads
   against one, as a speedup.

    ./scripts/python.sh bench/python_bench.py [--repeats 100] [--scenes 1000] [--planner apf-astar]
                                              [--set KEY=VALUE ...]

Timings on a shared machine vary; the figures are printed, never asserted. Beside each wall time
the process's CPU time is printed: CPU / wall near the thread count means the threads ran in
parallel, far below it that other processes had the cores (then the speedup says little).
"""
import argparse
import os
import statistics
import time

import apfstar
from apfstar import _core


def main() -> None:
    ap = argparse.ArgumentParser(description="apfstar's Python binding: overhead and plan_many scaling")
    ap.add_argument("--repeats", type=int, default=100, help="plans of Experiment II on each side (default 100)")
    ap.add_argument("--scenes", type=int, default=1000, help="generated scenes for plan_many (default 1000; 0: the overhead only)")
    ap.add_argument("--planner", default="apf-astar")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="planner setting of plan_many")
    a = ap.parse_args()
    settings = dict(kv.split("=", 1) for kv in a.set)

    exp2 = apfstar.Scenario.load(apfstar.data_path("scenarios/paper-experiment-2.yaml"))
    apfstar.plan(exp2, a.planner)  # warm-up (resolves the scenario once, as both sides reuse it)
    py_s, full_s, cpp_s = [], [], []
    for _ in range(a.repeats):  # interleaved, so that machine load affects all alike
        t0 = time.perf_counter()
        apfstar.plan(exp2, a.planner)
        py_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        r = apfstar.plan(exp2, a.planner)
        _ = r.path, r.raw_path, r.trajectory.q  # and the NumPy results a caller reads (the
        full_s.append(time.perf_counter() - t0)  # trajectory is sampled at 250 Hz on first use)
        cpp_s.append(_core._time_pipeline(exp2, 1, a.planner)[0])
    cpp_med = statistics.median(cpp_s)
    print(f"Experiment II, {a.planner}, {a.repeats} plans each (median; ratio to C++, and of the fastest runs):")
    print(f"  in C++ (run_pipeline)                        : {cpp_med * 1e3:8.3f} ms")
    for label, xs in (("from Python: plan()", py_s), ("from Python: plan() + path, trajectory arrays", full_s)):
        med = statistics.median(xs)
        print(f"  {label:45s}: {med * 1e3:8.3f} ms  ratio {med / cpp_med:.3f} ({(med / cpp_med - 1) * 100:+.1f}%), "
              f"fastest {min(xs) / min(cpp_s):.3f}")
    if a.scenes <= 0:
        return

    per_kind = max(1, a.scenes // len(apfstar.scene_kinds()))
    scenes = apfstar.generate_scenes(per_kind, seed=1)
    times = {}
    for threads in (1, 2):
        c0, t0 = os.times(), time.perf_counter()
        results = apfstar.plan_many(scenes, threads=threads, planner=a.planner, **settings)
        times[threads] = time.perf_counter() - t0
        c1 = os.times()
        cpu = (c1.user - c0.user) + (c1.system - c0.system)
        solved = sum(r.success for r in results)
        print(f"plan_many, {len(scenes)} scenes, {threads} thread(s): {times[threads]:7.2f} s wall, {cpu:7.2f} s CPU "
              f"(CPU / wall {cpu / times[threads]:.2f}; {solved} solved)")
    print(f"  speedup 2 threads / 1 thread: {times[1] / times[2]:.2f}x")


if __name__ == "__main__":
    main()
