"""Shared helpers of the Python suite (tests/python; ctest label `python`, docs/python.md).

ctest runs each file with Debian's python3, PYTHONPATH at the built module and APFSTAR_BINARY at
the command-line tool, the independent reference the messages and results are compared with.
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("APFSTAR_BINARY", str(SOURCE_DIR / "build" / "release" / "apfstar"))
EXPERIMENT_2 = str(SOURCE_DIR / "scenarios" / "paper-experiment-2.yaml")


def cli(*args, expect=None, cwd=None):
    """Runs the apfstar tool; returns the CompletedProcess (text). `expect`: the exit status required."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if expect is not None:
        assert p.returncode == expect, f"apfstar {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}"
    return p


def cli_json(*args, expect=0):
    return json.loads(cli(*args, expect=expect).stdout)


def cli_error(*args, cwd=None):
    """The message of a bad-input run (exit 2): stderr without its 'apfstar: error: ' prefix."""
    p = cli(*args, expect=2, cwd=cwd)
    line = p.stderr.strip()
    prefix = "apfstar: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


@pytest.fixture(scope="session")
def experiment_2():
    import apfstar

    return apfstar.Scenario.load(EXPERIMENT_2)


@pytest.fixture(scope="session")
def experiment_2_result(experiment_2):
    import apfstar

    return apfstar.plan(experiment_2)
