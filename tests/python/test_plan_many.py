"""plan_many(): on two C++ threads, the same results as plan() one by one, in order."""
import threading

import numpy as np
import pytest

import apfstar


@pytest.fixture(scope="module")
def scenes():
    return apfstar.generate_scenes(2, seed=5)  # 2 of each kind: 10 scenes


def same(a, b):
    assert a.status == b.status and a.message == b.message and a.iterations == b.iterations
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.raw_path, b.raw_path)
    assert a.path_length_m == b.path_length_m and a.target_error_m == b.target_error_m
    assert (a.trajectory is None) == (b.trajectory is None)
    if a.trajectory is not None:
        assert a.trajectory.duration_s == b.trajectory.duration_s


def test_plan_many_equals_one_by_one(scenes):
    many = apfstar.plan_many(scenes, threads=2, seed=4)
    assert len(many) == len(scenes)
    for s, r in zip(scenes, many):
        assert r.scenario is s
        same(r, apfstar.plan(s, seed=4))
    one_thread = apfstar.plan_many(scenes, threads=1, seed=4)
    for a, b in zip(many, one_thread):
        same(a, b)
    assert sum(r.success for r in many) >= 8  # apf-astar solves these scenes


def test_plan_many_other_planner_and_errors(scenes):
    rrt = apfstar.plan_many(scenes[:3], threads=2, planner="apf")
    assert all(r.planner == "apf" for r in rrt)
    with pytest.raises(ValueError, match="--planner: unknown planner 'nope'"):
        apfstar.plan_many(scenes, planner="nope")
    with pytest.raises(ValueError, match="threads"):
        apfstar.plan_many(scenes, threads=-1)
    assert apfstar.plan_many([], threads=2) == []


def test_the_gil_is_released_while_planning(scenes):
    # Two Python threads each planning: both finish with the same results as alone.
    out = {}

    def work(i):
        out[i] = apfstar.plan_many(scenes[i * 5:(i + 1) * 5], threads=1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(out[0] + out[1], apfstar.plan_many(scenes, threads=2)):
        same(a, b)
