"""examples/python/sweep_dask.py on a LocalCluster of two worker processes (scenarios and results
pickle across them) writes the statistics `apfstar bench` writes for the same scenes."""
import json
import os
import subprocess
import sys

from conftest import SOURCE_DIR, cli

TIMING = ("time", "ratio")


def timing_free(rows):
    return [{k: v for k, v in r.items() if not any(t in k for t in TIMING)} for r in rows]


def test_dask_sweep_matches_apfstar_bench(tmp_path):
    args = ["--count", "2", "--seed", "3", "--planners", "apf-astar,apf"]
    sweep = subprocess.run(
        [sys.executable, str(SOURCE_DIR / "examples" / "python" / "sweep_dask.py"), *args, "--workers", "2",
         "--out", str(tmp_path / "dask")],
        capture_output=True, text=True, env=os.environ.copy(), timeout=300,
    )
    assert sweep.returncode == 0, sweep.stderr
    assert "2 workers" in sweep.stdout
    cli("bench", *args, "--quiet", "--out", tmp_path / "cli", expect=0)
    mine = json.loads((tmp_path / "dask" / "bench.json").read_text())
    ref = json.loads((tmp_path / "cli" / "bench.json").read_text())
    assert mine["source"] == ref["source"]
    assert timing_free(mine["rows"]) == timing_free(ref["rows"])
    assert timing_free(mine["overall"]) == timing_free(ref["overall"])
    for f in ("bench.md", "bench.csv", "bench-runs.csv"):
        assert (tmp_path / "dask" / f).stat().st_size > 0
    # Per run: the same outcomes, iterations, waypoints, lengths, clearance and target error.
    def runs(d):
        lines = [l.split(",") for l in (d / "bench-runs.csv").read_text().splitlines()]
        keep = [i for i, name in enumerate(lines[0]) if "time" not in name]
        return [[l[i] for i in keep] for l in lines]

    assert runs(tmp_path / "dask") == runs(tmp_path / "cli")
    assert len(runs(tmp_path / "cli")) == 1 + 12 * 2  # 2 scenes of each of the 6 kinds, 2 planners
