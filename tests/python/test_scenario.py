"""Scenario: reading (files, dicts), clearance and the certified path check against the command
line, and the messages of bad input: the same text the command line prints."""
import json
import pickle

import numpy as np
import pytest

import apfstar
from conftest import EXPERIMENT_2, SOURCE_DIR, cli_error, cli_json

EXP2_DICT = {
    "description": "Experiment II as a dict",
    "robot": "irb120",
    "start": {"position": [0.0, 0.346, 0.46]},
    "goal": {"position": [0.09, -0.335, 0.297]},
    "obstacles": [{"center": [0.38, 0.2, 0.4], "radius": 0.10}, {"center": [0.4, -0.2, 0.4], "radius": 0.13}],
    "planner": {"clearance_margin_m": 0},
}


def test_from_dict_is_the_file(experiment_2):
    s = apfstar.Scenario.from_dict(EXP2_DICT)
    np.testing.assert_array_equal(s.obstacles, experiment_2.obstacles)
    np.testing.assert_array_equal(s.start, experiment_2.start)
    np.testing.assert_array_equal(s.goal, experiment_2.goal)
    assert s.settings == experiment_2.settings
    assert s.settings["clearance_margin_m"] == 0.0 and s.settings["name"] == "apf-astar"
    np.testing.assert_allclose(s.goal_position, [0.09, -0.335, 0.297])
    assert s.robot.name == "irb120"


def test_clearance_matches_the_command_line(experiment_2):
    rng = np.random.default_rng(5)
    lim = experiment_2.robot.limits
    qs = rng.uniform(lim[:, 0], lim[:, 1], size=(5, 6))
    batch = experiment_2.clearance(qs)
    for q, c in zip(qs, batch):
        deg = ",".join(repr(v) for v in np.degrees(q))
        p = cli_json("check", EXPERIMENT_2, "--joints-deg", deg, "--json", expect=None)
        assert c == pytest.approx(p["clearance_m"], abs=1e-12)
        assert experiment_2.clearance(q) == c
        closest = experiment_2.closest(q)
        assert closest["description"] == p["closest_pair"]["description"]
        assert closest["kind"] == p["closest_pair"]["kind"]


def test_clearance_of_a_hand_made_scene():
    # One sphere in front of the robot at home: the clearance is the sphere's distance from the
    # wrist capsule (radius 0.045 m, from the wrist centre to the flange at x = 0.374 m, z = 0.63 m),
    # nearer than the arm is to itself.
    s = apfstar.Scenario.from_dict(
        {"start": {"joints": [0] * 6}, "goal": {"joints_deg": [10, 0, 0, 0, 0, 0]},
         "obstacles": [{"center": [0.6, 0.0, 0.63], "radius": 0.1}]}
    )
    assert s.clearance(np.zeros(6)) == pytest.approx(0.6 - 0.374 - 0.1 - 0.045, abs=1e-12)
    assert s.closest(np.zeros(6))["kind"] == "obstacle" and s.closest(np.zeros(6))["link"] == "wrist"


def test_check_path_certifies_and_finds_the_colliding_segment(experiment_2, tmp_path):
    # The straight joint motion from start to goal hits the obstacles (the trap of Experiment II).
    straight = np.linspace(experiment_2.start, experiment_2.goal, 2)
    c = experiment_2.check_path(straight)
    assert not c.collision_free and c.first_colliding_segment == 0 and "obstacle" in c.pair
    csv = tmp_path / "straight.csv"
    csv.write_text("q1,q2,q3,q4,q5,q6\n" + "\n".join(",".join(repr(v) for v in q) for q in straight) + "\n")
    ref = cli_json("check", EXPERIMENT_2, "--path", csv, "--json", expect=1)
    assert ref["first_colliding_segment"]["index"] == 0
    assert c.at_fraction == pytest.approx(ref["first_colliding_segment"]["at_fraction"], abs=1e-12)
    assert c.pair == ref["first_colliding_segment"]["pair"]["description"]
    # A path around: up first (joint 2 back), then across, then down.
    up = experiment_2.start.copy()
    up[1] -= 0.8
    across = experiment_2.goal.copy()
    across[1] -= 0.8
    around = np.array([experiment_2.start, up, across, experiment_2.goal])
    ok = experiment_2.check_path(around)
    csv.write_text("q1,q2,q3,q4,q5,q6\n" + "\n".join(",".join(repr(v) for v in q) for q in around) + "\n")
    ref = cli_json("check", EXPERIMENT_2, "--path", csv, "--json", expect=None)
    assert ok.collision_free == ref["collision_free"]
    assert ok.min_clearance_m == pytest.approx(ref["min_clearance_m"], abs=1e-12)
    assert ok.starts_at_start and ok.reaches_goal


def test_pickle(experiment_2):
    back = pickle.loads(pickle.dumps(experiment_2))
    assert back.file == experiment_2.file and back.text == experiment_2.text
    np.testing.assert_array_equal(back.goal, experiment_2.goal)


# ---- Bad input: ValueError with the command line's message.


def test_unknown_key_same_message_as_the_file(tmp_path):
    bad = dict(EXP2_DICT, obstacels=[])
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(bad, indent=2))
    ref = cli_error("plan", f, "--no-view", "--out", tmp_path / "out")
    assert "unknown key 'obstacels'" in ref
    with pytest.raises(ValueError) as e:
        apfstar.Scenario.load(str(f))
    assert str(e.value) == ref
    with pytest.raises(ValueError) as e:
        apfstar.Scenario.from_dict(bad, name=str(f))
    assert str(e.value) == ref


@pytest.mark.parametrize(
    "change",
    [
        {"start": {"joints": [0, 0, 0]}},  # 3 numbers
        {"goal": {"position": [3.0, 0.0, 0.3]}},  # out of reach (resolving)
        {"obstacles": [{"center": [0.0, 0.0, 0.2], "radius": 0.1}]},  # through the base column
        {"planner": {"k_repulsive": -1}},
        {"planner": {"name": "nope"}},
    ],
)
def test_bad_scenarios_same_message_as_plan(tmp_path, change):
    d = dict(EXP2_DICT, **change)
    f = tmp_path / "bad.yaml"
    f.write_text(json.dumps(d, indent=2))
    ref = cli_error("plan", f, "--no-view", "--out", tmp_path / "out")
    with pytest.raises(ValueError) as e:
        apfstar.plan(apfstar.Scenario.from_dict(d, name=str(f)))
    assert str(e.value) == ref


def test_missing_file_same_message(tmp_path):
    missing = str(tmp_path / "nope.yaml")
    ref = cli_error("plan", missing, "--no-view", "--out", tmp_path / "out")
    with pytest.raises(ValueError) as e:
        apfstar.Scenario.load(missing)
    assert str(e.value) == ref
    bad_robot = tmp_path / "robot.yaml"
    bad_robot.write_text("name: r\njoints: 3\n")
    ref = cli_error("fk", "--robot", bad_robot, "--joints-deg", "0,0,0,0,0,0")
    with pytest.raises(ValueError) as e:
        apfstar.Robot.load(str(bad_robot))
    assert str(e.value) == ref


def test_bad_path_to_check(experiment_2, tmp_path):
    path = np.array([experiment_2.start, experiment_2.start])
    path[1, 0] = np.radians(170)  # joint 1 beyond 165 deg
    csv = tmp_path / "p.csv"
    csv.write_text("q1,q2,q3,q4,q5,q6\n" + "\n".join(",".join(repr(v) for v in q) for q in path) + "\n")
    ref = cli_error("check", EXPERIMENT_2, "--path", csv)
    with pytest.raises(ValueError) as e:
        experiment_2.check_path(path)
    # The command line names its file where Python says "path".
    assert str(e.value) == ref.replace(str(csv), "path", 1)
    with pytest.raises(ValueError, match=r"path: expected a path of N >= 1 configurations"):
        experiment_2.check_path(np.zeros((3, 5)))


def test_generated_scenes_are_the_files_of_apfstar_scenes(tmp_path):
    scenes = apfstar.generate_scenes(2, seed=11, kinds=["trap", "narrow"])
    assert [s.name for s in scenes] == ["trap-000", "trap-001", "narrow-000", "narrow-001"]
    out = tmp_path / "scenes"
    from conftest import cli

    cli("scenes", "--count", 2, "--seed", 11, "--kind", "trap", "--out", out, expect=0)
    files = sorted(out.glob("*.yaml"))
    assert [f.stem for f in files] == ["trap-000", "trap-001"]
    for f, s in zip(files, scenes):
        assert f.read_text() == s.text
    with pytest.raises(ValueError, match="--kind: unknown kind 'spiral'"):
        apfstar.generate_scenes(1, kinds="spiral")
    assert apfstar.scene_kinds() == ["open", "trap", "near-goal", "narrow", "clutter", "cell"]


def test_numpy_values_in_dicts_and_settings(experiment_2):
    d = dict(EXP2_DICT, obstacles=[{"center": np.array([0.38, 0.2, 0.4]), "radius": np.float64(0.10)},
                                   {"center": [0.4, -0.2, 0.4], "radius": 0.13}])
    s = apfstar.Scenario.from_dict(d)
    np.testing.assert_array_equal(s.obstacles, experiment_2.obstacles)
    r = apfstar.plan(s, max_iterations=np.int64(3000), step_deg=np.float32(2.0))
    assert r.success
    with pytest.raises(TypeError, match="a value of type object"):
        apfstar.Scenario.from_dict(dict(EXP2_DICT, description=object()))


@pytest.mark.parametrize(
    "call",
    [
        lambda s: s.clearance(np.zeros((2, 3))),
        lambda s: s.clearance(np.zeros((2, 6, 1))),
        lambda s: s.clearance([[np.inf] * 6]),
        lambda s: s.clearance(None),  # NumPy reads None as a 0-d array
        lambda s: s.check_path(np.zeros((0, 6))),
        lambda s: s.check_path([1, 2, 3, 4, 5, 6]),
        lambda s: s.robot.ik(np.full((4, 4), np.nan)),
        lambda s: s.robot.ik_position([1.0, 2.0]),
        lambda s: s.robot.ik(np.eye(4), reference=np.zeros(7)),
        lambda s: apfstar.plan(s, time_limit_s=-1.0),
        lambda s: apfstar.plan(s, speed_scale=2),
        lambda s: apfstar.view(s, [np.zeros((2, 6))], "v.html"),  # does not start at the start
        lambda s: apfstar.view(s, None, ""),
        lambda s: apfstar.view(s, [3], "v.html"),
        lambda s: apfstar.bench_report([s], []),
        lambda s: apfstar.generate_scenes(0),
        lambda s: apfstar.Scenario.from_text("start: [", "broken.yaml"),
        lambda s: apfstar.Robot.load(""),
    ],
)
def test_bad_calls_raise_value_errors(experiment_2, call, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError):
        call(experiment_2)


@pytest.mark.parametrize(
    "call",
    [
        lambda s: s.clearance("q"),
        lambda s: apfstar.plan(None),
        lambda s: apfstar.export(None, "rapid"),
        lambda s: apfstar.view(None),
        lambda s: apfstar.bench_report([None], [[]]),
        lambda s: apfstar.bench_report([s], [[None]]),
        lambda s: apfstar.plan("scenario.yaml"),
        lambda s: apfstar.plan_many([s, None]),
        lambda s: apfstar.plan(s, planner=3),
        lambda s: apfstar.export(s, "rapid"),
        lambda s: apfstar.Scenario.from_dict([1, 2]),
    ],
)
def test_wrong_types_raise_type_errors(experiment_2, call, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(TypeError):
        call(experiment_2)


def test_shapes_list_every_cell_obstacle_and_read_back_as_the_same_cell():
    cell = apfstar.Scenario.load(str(SOURCE_DIR / "scenarios" / "cell-example.yaml"))
    shapes = cell.shapes
    assert len(shapes) == 9  # eight obstacles and the floor, in the file's order
    assert shapes[0]["name"] == "table top" and "cuboid" in shapes[0]
    np.testing.assert_allclose(shapes[0]["cuboid"]["size"], [0.30, 0.90, 0.02])
    assert [s.get("name") for s in shapes][-1] == "floor" and "plane" in shapes[-1]
    mesh = next(s for s in shapes if "mesh" in s)
    assert mesh["name"] == "clamp block" and len(mesh["mesh"]["triangles"]) > 0
    assert cell.obstacles.shape == (0, 4)  # no spheres in this cell
    # From the dicts back: the same cell, judged by the clearance of seeded configurations.
    back = apfstar.Scenario.from_dict({"start": {"joints": cell.start.tolist()}, "goal": {"joints": cell.goal.tolist()},
                                       "obstacles": shapes})
    rng = np.random.default_rng(3)
    lim = cell.robot.limits
    qs = rng.uniform(lim[:, 0], lim[:, 1], size=(500, 6))
    np.testing.assert_allclose(back.clearance(qs), cell.clearance(qs), rtol=0, atol=1e-12)
