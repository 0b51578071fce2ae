#!/usr/bin/env python3
"""Plans the paper's Experiment II from Python through the pipeline `apfstar plan` runs (plan,
certify, shorten and smooth, time), re-checks the path, and prints the certified path.

    ./scripts/python.sh examples/python/plan_experiment_2.py [SCENARIO.yaml]

(scripts/python.sh builds the module and runs Debian's python3 with it; docs/python.md.)
"""
import sys

import numpy as np

import apfstar


def main() -> int:
    file = sys.argv[1] if len(sys.argv) > 1 else apfstar.data_path("scenarios/paper-experiment-2.yaml")
    try:
        scenario = apfstar.Scenario.load(file)
        result = apfstar.plan(scenario)  # the scenario's planner: apf-astar
    except ValueError as e:  # bad input: the command line's message
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"planner {result.planner}: {result.message}")
    print(
        f"path length {result.path_length_m:.4f} m (planner's {result.raw_path_length_m:.4f} m), "
        f"{len(result.path)} waypoints, target error {result.target_error_m:.3g} m"
    )
    check = scenario.check_path(result.path)  # certified again, segment by segment
    print(f"certified collision-free: {'yes' if check.collision_free else 'no'} (min clearance {check.min_clearance_m:.4f} m)")
    if result.trajectory is not None:
        t = result.trajectory
        print(f"trajectory {t.duration_s:.3f} s, {len(t.t)} samples at {t.sample_rate_hz:g} Hz, "
              f"peak joint speed {np.abs(t.qd).max():.3f} rad/s")
    print("path (deg):")
    with np.printoptions(precision=2, suppress=True, linewidth=120):
        for k, q in enumerate(np.degrees(result.path)):
            print(f"  {k:3d} {q}")
    return 0 if result.success and check.collision_free else 1


if __name__ == "__main__":
    sys.exit(main())
