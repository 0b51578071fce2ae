"""apfstar: collision-free path planning for 6-axis industrial robots from Python.

The modified artificial potential field with A* escape of the paper (ABB IRB120) and OMPL's
baselines, at C++ speed: NumPy arrays in and out (joints (6,), paths (N, 6), poses (4, 4)),
metres, radians and seconds. `plan` is `apfstar plan`; bad input raises ValueError with the
message the command line prints. See docs/python.md.
"""

from pathlib import Path as _Path

from ._core import (
    BenchReport,
    PathCheck,
    Result,
    Robot,
    Scenario,
    Trajectory,
    __version__,
    bench_report,
    export,
    generate_scenes,
    plan,
    plan_many,
    planners,
    scene_kinds,
    view,
)
from . import _core

__all__ = [
    "BenchReport",
    "PathCheck",
    "Result",
    "Robot",
    "Scenario",
    "Trajectory",
    "__version__",
    "bench_report",
    "data_path",
    "export",
    "generate_scenes",
    "plan",
    "plan_many",
    "planners",
    "scene_kinds",
    "view",
]


def data_path(relative: str) -> str:
    """The path of one of apfstar's data files, e.g. "scenarios/paper-experiment-2.yaml" or
    "robots/irb120.yaml": in the installed package's PREFIX/share/apfstar when it is there, else
    in the source tree the module was built from (as the command line finds them)."""
    here = _Path(__file__).resolve()
    candidates = []
    if len(here.parents) > 4:  # PREFIX/lib/pythonX.Y/dist-packages/apfstar/__init__.py
        candidates.append(here.parents[4] / "share" / "apfstar" / relative)
    candidates.append(_Path(_core._source_dir) / relative)
    for c in candidates:
        if c.exists():
            return str(c)
    raise ValueError(f"{relative}: not found in {' or '.join(str(c.parent) for c in candidates)}")
