"""plan(): exactly `apfstar plan`'s result (the report compared field by field), the path
re-checked with check_path, the trajectory, the exports against `apfstar export`, the viewer page,
pickling, and the settings' messages."""
import json
import pickle

import numpy as np
import pytest

import apfstar
from conftest import EXPERIMENT_2, cli, cli_error


@pytest.fixture(scope="module")
def cli_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("exp2")
    cli("plan", EXPERIMENT_2, "--no-view", "--out", out, expect=0)
    return out / "report.json", json.loads((out / "report.json").read_text())


def test_planners():
    names = apfstar.planners()
    assert names[:4] == ["apf-astar", "apf", "apf-joint", "astar"] or "apf-astar" in names
    assert {"apf-astar", "apf", "rrt-connect"} <= set(names)


def test_experiment_2_is_what_the_command_line_plans(experiment_2_result, cli_report):
    r, (_, ref) = experiment_2_result, cli_report
    assert r.success and r.status == "reached" and r.planner == "apf-astar"
    np.testing.assert_array_equal(r.path, np.array(ref["path"]))
    np.testing.assert_array_equal(r.raw_path, np.array(ref["raw"]["path"]))
    assert r.path_length_m == ref["path_length_m"]
    assert r.raw_path_length_m == ref["raw_path_length_m"]
    assert r.target_error_m == ref["target_error_m"]
    assert r.min_clearance_m == ref["min_clearance_m"]
    assert r.iterations == ref["iterations"] and r.local_minima == ref["local_minima"]
    assert r.message == ref["message"]
    assert r.trajectory.duration_s == ref["trajectory_duration_s"]
    mine = json.loads(r.report())
    assert timing_free(mine) == timing_free(ref)


def timing_free(d):
    """A report without its wall times (every key naming a time, at any depth)."""
    if isinstance(d, dict):
        return {k: timing_free(v) for k, v in d.items() if not k.endswith("time_s") and k != "stage_times_s"}
    return d


def test_the_planned_path_rechecked(experiment_2, experiment_2_result):
    r = experiment_2_result
    c = experiment_2.check_path(r.path)
    assert c.collision_free and c.starts_at_start and c.reaches_goal
    assert c.min_clearance_m == pytest.approx(r.min_clearance_m, abs=1e-12)
    assert experiment_2.check_path(r.raw_path).collision_free
    np.testing.assert_array_equal(r.path[0], experiment_2.start)
    flange = experiment_2.robot.fk(r.path[-1])[:3, 3]
    assert np.linalg.norm(flange - experiment_2.goal_position) == pytest.approx(r.target_error_m, abs=1e-15)
    # Every configuration of the path is free, independently of the segment check.
    assert np.all(experiment_2.clearance(r.path) > 0)


def test_trajectory(experiment_2, experiment_2_result):
    t = experiment_2_result.trajectory
    n = len(t.t)
    assert t.q.shape == (n, 6) and t.qd.shape == (n, 6) and t.qdd.shape == (n, 6)
    assert t.t[0] == 0.0 and t.t[-1] == pytest.approx(t.duration_s)
    assert np.all(np.diff(t.t) <= 1.0 / t.sample_rate_hz + 1e-12)
    np.testing.assert_allclose(t.q[0], experiment_2.start, atol=1e-12)
    np.testing.assert_allclose(t.q[-1], experiment_2_result.path[-1], atol=1e-12)
    # Within the limits at the speed scale (velocity times k, acceleration times k^2).
    robot, k = experiment_2.robot, t.speed_scale
    assert np.all(np.abs(t.qd) <= robot.max_velocity * k * (1 + 1e-6))
    assert np.all(np.abs(t.qdd) <= robot.max_acceleration * k * k * (1 + 1e-6))
    # The velocity is the derivative of the position (central differences inside).
    dt = 1.0 / t.sample_rate_hz
    q_mid, _, _ = t.at(0.5 * t.duration_s)
    q_plus, _, _ = t.at(0.5 * t.duration_s + dt / 100)
    q_minus, _, _ = t.at(0.5 * t.duration_s - dt / 100)
    _, qd_mid, _ = t.at(0.5 * t.duration_s)
    np.testing.assert_allclose((q_plus - q_minus) / (dt / 50), qd_mid, atol=1e-4)
    # Every sample is collision-free.
    assert np.all(experiment_2.clearance(t.q) > 0)


@pytest.mark.parametrize("fmt", ["trajectory-csv", "trajectory-json"])
def test_exports_match_apfstar_export(experiment_2_result, cli_report, fmt):
    report_file, _ = cli_report
    ref = cli("export", report_file, "--format", fmt, "--out", "-", expect=0).stdout
    assert apfstar.export(experiment_2_result, fmt) == ref


def test_rapid_export(experiment_2_result, cli_report):
    report_file, _ = cli_report
    ref = cli("export", report_file, "--format", "rapid", "--out", "-", expect=0).stdout
    mine = apfstar.export(experiment_2_result, "rapid")
    # The same module but for the comment naming the report it came from.
    strip = lambda text: [l for l in text.splitlines() if "Written by apfstar" not in l]
    assert strip(mine) == strip(ref)
    assert "MoveAbsJ" in mine and mine.rstrip().endswith("ENDMODULE")


def test_export_errors(experiment_2, experiment_2_result):
    ref = cli_error("export", EXPERIMENT_2, "--format", "mp4")
    with pytest.raises(ValueError) as e:
        apfstar.export(experiment_2_result, "mp4")
    assert str(e.value) == ref
    failed = apfstar.plan(experiment_2, "apf")  # classical APF is trapped (Fig. 8)
    assert not failed.success and failed.trajectory is None
    with pytest.raises(ValueError, match="nothing to export"):
        apfstar.export(failed, "rapid")


def test_view(experiment_2, experiment_2_result, tmp_path):
    page = tmp_path / "view.html"
    assert apfstar.view(experiment_2, [experiment_2_result, experiment_2_result.raw_path], str(page)) == str(page)
    html = page.read_text()
    assert html.startswith("<!") and len(html) > 100_000
    other = apfstar.Scenario.load(EXPERIMENT_2.replace("experiment-2", "experiment-1"))
    with pytest.raises(ValueError, match="planned in another scenario"):
        apfstar.view(other, experiment_2_result, str(page))


def test_pickle_round_trip(experiment_2_result):
    back = pickle.loads(pickle.dumps(experiment_2_result))
    for name in ("success", "status", "message", "path_length_m", "target_error_m", "iterations", "local_minima",
                 "planning_time_s", "min_clearance_m"):
        assert getattr(back, name) == getattr(experiment_2_result, name), name
    np.testing.assert_array_equal(back.path, experiment_2_result.path)
    np.testing.assert_array_equal(back.raw_path, experiment_2_result.raw_path)
    np.testing.assert_array_equal(back.trajectory.q, experiment_2_result.trajectory.q)
    np.testing.assert_array_equal(back.trajectory.t, experiment_2_result.trajectory.t)
    assert back.report() == experiment_2_result.report()


def test_settings_and_their_messages(experiment_2, tmp_path):
    out = tmp_path / "out"
    for kwargs, args in [
        ({"max_iterations": -1}, ["--set", "max_iterations=-1"]),
        ({"no_such_key": 1}, ["--set", "no_such_key=1"]),
        ({"step_deg": "fast"}, ["--set", "step_deg=fast"]),
        ({"repel_self": 0.5}, ["--set", "repel_self=0.5"]),
    ]:
        ref = cli_error("plan", EXPERIMENT_2, *args, "--no-view", "--out", out)
        with pytest.raises(ValueError) as e:
            apfstar.plan(experiment_2, **kwargs)
        assert str(e.value) == ref, kwargs
    ref = cli_error("plan", EXPERIMENT_2, "--planner", "nope", "--no-view", "--out", out)
    with pytest.raises(ValueError) as e:
        apfstar.plan(experiment_2, "nope")
    assert str(e.value) == ref
    with pytest.raises(TypeError):
        apfstar.plan(experiment_2, step_deg=[1, 2])


def test_settings_reach_the_planner(experiment_2):
    raw = apfstar.plan(experiment_2, raw=True, seed=3)
    assert not raw.shortening["applied"]
    np.testing.assert_array_equal(raw.path, raw.raw_path)
    short = apfstar.plan(experiment_2, max_iterations=5)
    assert short.status == "iteration_budget" and short.iterations <= 5 + 1 and not short.success
    slow = apfstar.plan(experiment_2, speed_scale=0.125)
    fast = apfstar.plan(experiment_2, speed_scale=0.25)
    # Half the speed scale: the same path played twice as slowly.
    assert slow.trajectory.duration_s == pytest.approx(2 * fast.trajectory.duration_s, rel=1e-9)


def test_the_report_is_one_the_command_line_reads(experiment_2_result, tmp_path):
    report = tmp_path / "report.json"
    report.write_text(experiment_2_result.report())
    # apfstar export recomputes the trajectory from the report's path and timing settings.
    ref = cli("export", report, "--format", "trajectory-csv", "--out", "-", expect=0).stdout
    assert ref == apfstar.export(experiment_2_result, "trajectory-csv")
    checked = json.loads(cli("check", report, "--path", report, "--json", expect=0).stdout)
    assert checked["collision_free"] and checked["reaches_goal"]
    # A report stands for its scenario (embedded), in Python as on the command line.
    again = apfstar.plan(apfstar.Scenario.load(str(report)))
    np.testing.assert_array_equal(again.path, experiment_2_result.path)
