#!/usr/bin/env python3
"""Plans a generated set of scenes on a Dask cluster and writes the statistics `apfstar bench`
writes (bench.md, bench.csv, bench-runs.csv, bench.json), computed by the same C++ code.

    ./scripts/python.sh examples/python/sweep_dask.py --count 20 --seed 1 --out out/sweep
    ./scripts/python.sh examples/python/sweep_dask.py --scheduler tcp://host:8786 --count 1000 ...

Without --scheduler, a LocalCluster of --workers processes on this machine (one thread each: the
planning runs in C++ threads, plan_many, inside each task). The scenes are made here
(apfstar.generate_scenes, the scenes of `apfstar bench --count N --seed S`), sent to the workers
in chunks and planned there; Scenario and Result objects pickle, so any task engine can carry
them. The workers need the same apfstar module (PYTHONPATH) as this process.
"""
import argparse
import sys
import time

import apfstar


def plan_chunk(scenarios, planners, threads, settings):
    """One task: every planner on every scenario of the chunk, scene by scene as the bench runs them.
    Returns one list of Results per scenario, in the planners' order."""
    per_planner = [apfstar.plan_many(scenarios, threads=threads, planner=p, **settings) for p in planners]
    return [[runs[i] for runs in per_planner] for i in range(len(scenarios))]


def parse_settings(pairs):
    out = {}
    for kv in pairs:
        key, eq, value = kv.partition("=")
        if not eq or not key:
            raise SystemExit(f"--set: expected KEY=VALUE, got '{kv}'")
        out[key] = value
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=10, help="generated scenes per kind (default 10)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the generated scenes (default 1)")
    ap.add_argument("--kind", default="all", help="a scene kind, or all (default)")
    ap.add_argument("--planners", default="apf,apf-joint,apf-astar,astar,rrt-connect",
                    help="comma-separated planners (default: the bench's)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="planner setting for every run")
    ap.add_argument("--out", default=".", help="output folder (default .)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    ap.add_argument("--threads", type=int, default=1, help="plan_many threads per task (default 1)")
    ap.add_argument("--chunk", type=int, default=0, help="scenes per task (default: about 4 tasks per worker)")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    planners = a.planners.split(",")
    settings = parse_settings(a.set)
    try:
        scenes = apfstar.generate_scenes(a.count, a.seed, a.kind)
        # Bad settings and planners are refused here, before anything is sent (as the bench does).
        apfstar.plan_many([], planner=planners[0], **settings)
        for p in planners:
            if p not in apfstar.planners():
                raise ValueError(f"--planners: unknown planner '{p}' (known: {', '.join(apfstar.planners())})")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    source = (f"generated, {a.count} per kind ({a.kind}), seed {a.seed} (the files: apfstar scenes --count {a.count} "
              f"--seed {a.seed}{'' if a.kind == 'all' else ' --kind ' + a.kind})")

    cluster = None
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        workers = len(client.scheduler_info()["workers"])
        chunk = a.chunk or max(1, len(scenes) // (4 * max(1, workers)))
        chunks = [scenes[i:i + chunk] for i in range(0, len(scenes), chunk)]
        t0 = time.perf_counter()
        futures = client.map(plan_chunk, chunks, planners=planners, threads=a.threads, settings=settings, pure=False)
        results = [runs for part in client.gather(futures) for runs in part]
        wall_s = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    where = a.scheduler or "a LocalCluster"
    machine = None if not a.scheduler else f"Dask cluster at {a.scheduler}"
    report = apfstar.bench_report(scenes, results, source=source, machine=machine, wall_time_s=wall_s)
    files = report.write(a.out)
    print(report.markdown())
    print(f"{len(scenes)} scenes x {len(planners)} planners on {where} ({workers} workers, {len(chunks)} tasks) "
          f"in {wall_s:.1f} s; wrote {', '.join(files)}")
    if report.certification_failures:
        print(f"sweep: {report.certification_failures} planner successes FAILED re-certification", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
