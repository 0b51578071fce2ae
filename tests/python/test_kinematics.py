"""Robot: FK against the command line's FK and an independent DH formula written here with NumPy,
the Jacobian against finite differences, IK round trips on every branch."""
import itertools

import numpy as np
import pytest

import apfstar
from conftest import cli_json

# The paper's Table 1 (standard DH, theta_i = q_i + offset_i), written here independently of the
# library: d, a (m), alpha, offset (deg).
DH = np.array(
    [
        [0.290, 0.00, -90.0, 0.0],
        [0.000, 0.27, 0.0, -90.0],
        [0.000, 0.07, -90.0, 0.0],
        [0.302, 0.00, 90.0, 0.0],
        [0.000, 0.00, -90.0, 0.0],
        [0.072, 0.00, 0.0, -180.0],
    ]
)


def dh_frames(q):
    """Frames 0..6 by T(i-1, i) = Rotz(theta) Transz(d) Transx(a) Rotx(alpha) (the paper's Eq. 1)."""
    t = np.eye(4)
    frames = [t.copy()]
    for (d, a, alpha_deg, offset_deg), qi in zip(DH, q):
        th, al = qi + np.radians(offset_deg), np.radians(alpha_deg)
        ct, st, ca, sa = np.cos(th), np.sin(th), np.cos(al), np.sin(al)
        step = np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
        t = t @ step
        frames.append(t.copy())
    return np.array(frames)


@pytest.fixture(scope="module")
def robot():
    return apfstar.Robot.irb120()


def random_configurations(robot, n, seed):
    rng = np.random.default_rng(seed)
    lim = robot.limits
    return rng.uniform(lim[:, 0], lim[:, 1], size=(n, 6))


def test_limits_are_table_1(robot):
    deg = np.degrees(robot.limits)
    np.testing.assert_allclose(deg[:, 0], [-165, -110, -110, -160, -120, -400])
    np.testing.assert_allclose(deg[:, 1], [165, 110, 70, 160, 120, 400])
    assert robot.joint_names == [f"joint_{i}" for i in range(1, 7)]


def test_fk_matches_the_independent_dh_formula(robot):
    qs = random_configurations(robot, 200, seed=1)
    batch = robot.fk(qs)
    assert batch.shape == (200, 4, 4)
    for q, pose in zip(qs, batch):
        ref = dh_frames(q)
        np.testing.assert_allclose(pose, ref[6], atol=1e-12)
        np.testing.assert_allclose(robot.fk(q), ref[6], atol=1e-12)
        np.testing.assert_allclose(robot.frames(q), ref, atol=1e-12)


def test_fk_matches_the_command_line(robot):
    for q_deg in ([0, 0, 0, 0, 0, 0], [30, -20, 40, 50, -60, 70], [-150, 100, -100, 150, 110, -390]):
        out = cli_json("fk", "--joints-deg", ",".join(map(str, q_deg)), "--json")
        pose = robot.fk(np.radians(q_deg))
        np.testing.assert_allclose(pose[:3, 3], out["position"], atol=1e-12)
        np.testing.assert_allclose(pose[:3, :3], out["rotation"], atol=1e-12)
        np.testing.assert_allclose(robot.frames(np.radians(q_deg))[:, :3, 3], out["frames"], atol=1e-12)


def test_home_pose_by_hand(robot):
    # q = 0: the arm up (offset -90 deg on joint 2), forearm forward: flange at x = 0.302 + 0.072,
    # z = 0.29 + 0.27 + 0.07, pointing along +x (ABB's published home position).
    np.testing.assert_allclose(robot.fk(np.zeros(6))[:3, 3], [0.374, 0.0, 0.63], atol=1e-12)


def test_jacobian_against_finite_differences(robot):
    h = 1e-6
    for q in random_configurations(robot, 20, seed=2):
        jac = robot.jacobian(q)
        for j in range(6):
            dq = np.zeros(6)
            dq[j] = h
            plus, minus = robot.fk(q + dq), robot.fk(q - dq)
            np.testing.assert_allclose(jac[:3, j], (plus[:3, 3] - minus[:3, 3]) / (2 * h), atol=1e-8)
            # Angular velocity: the skew part of dR R^T.
            w = ((plus[:3, :3] - minus[:3, :3]) / (2 * h)) @ robot.fk(q)[:3, :3].T
            np.testing.assert_allclose(jac[3:, j], [w[2, 1], w[0, 2], w[1, 0]], atol=1e-8)


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def elbow_singular_q3(robot):
    """q3 at which the shoulder-wrist distance is largest (the stretched arm), by scanning FK."""
    grid = np.radians(np.arange(-180.0, 180.0, 0.01))
    qs = np.zeros((len(grid), 6))
    qs[:, 2] = grid
    f = robot.frames(qs)
    dist = np.linalg.norm(f[:, 4, :3, 3] - f[:, 1, :3, 3], axis=1)
    return grid[np.argmax(dist)]


def branch(robot, q, q3_singular):
    """(shoulder, elbow, wrist): wrist centre ahead of joint 1's axis, q3 beyond the stretched arm,
    sin(q5) >= 0; computed from FK, not from the IK's own bookkeeping."""
    f = robot.frames(q)
    wc = f[4, :3, 3]
    front = wc[0] * np.cos(q[0]) + wc[1] * np.sin(q[0]) >= 0
    return (bool(front), bool(wrap(q[2] - q3_singular) >= 0), bool(np.sin(q[4]) >= 0))


def test_ik_round_trips_on_every_branch(robot):
    q3s = elbow_singular_q3(robot)
    seen = set()
    for q in random_configurations(robot, 300, seed=3):
        wc = robot.frames(q)[4, :3, 3]
        # Keep away from the singularities, where branches merge.
        if abs(np.sin(q[4])) < 0.05 or abs(wrap(q[2] - q3s)) < 0.05 or np.hypot(wc[0], wc[1]) < 0.05:
            continue
        pose = robot.fk(q)
        sols = robot.ik(pose, reference=q)
        assert sols.ndim == 2 and sols.shape[1] == 6 and len(sols) >= 1
        # The configuration the pose came from is among the solutions (up to 2 pi copies), first.
        assert np.max(np.abs(wrap(sols[0] - q))) < 1e-7
        for s in sols:
            assert robot.within_limits(s)
            np.testing.assert_allclose(robot.fk(s), pose, atol=1e-9)
            seen.add(branch(robot, s, q3s))
        # No solution twice.
        for a, b in itertools.combinations(sols, 2):
            assert np.max(np.abs(a - b)) > 1e-9
    assert seen == set(itertools.product([False, True], repeat=3)), seen


def test_ik_position_reaches_the_position(robot):
    for q in random_configurations(robot, 50, seed=4):
        p = robot.fk(q)[:3, 3]
        sols = robot.ik_position(p)
        assert len(sols) >= 1
        for s in sols:
            assert robot.within_limits(s)
            np.testing.assert_allclose(robot.fk(s)[:3, 3], p, atol=1e-9)


def test_unreachable(robot):
    assert robot.ik_position([2.0, 0.0, 0.5]).shape == (0, 6)
    assert "reach" in robot.unreachable_reason([2.0, 0.0, 0.5])
    far = np.eye(4)
    far[:3, 3] = [2.0, 0.0, 0.5]
    assert robot.ik(far).shape == (0, 6)


def test_bad_arrays_raise_value_errors(robot):
    with pytest.raises(ValueError, match=r"q: expected 6 joint values \(radians, shape \(6,\)\), got shape \(5,\)"):
        robot.fk(np.zeros(5))
    with pytest.raises(ValueError, match="not finite"):
        robot.fk([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match="not a rotation"):
        robot.ik(np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="4x4"):
        robot.ik(np.eye(3))
    with pytest.raises(TypeError):
        robot.fk("joints")


def test_robot_files_and_pickle(tmp_path):
    import pickle

    from conftest import SOURCE_DIR

    yaml_robot = apfstar.Robot.load(str(SOURCE_DIR / "robots" / "irb120.yaml"))
    urdf_robot = apfstar.Robot.load(str(SOURCE_DIR / "robots" / "irb120.urdf"))
    assert urdf_robot.is_chain and not yaml_robot.is_chain
    q = np.radians([10, 20, -30, 40, 50, 60])
    for r in (yaml_robot, urdf_robot):
        np.testing.assert_allclose(r.fk(q), dh_frames(q)[6], atol=1e-9)
        back = pickle.loads(pickle.dumps(r))
        np.testing.assert_array_equal(back.fk(q), r.fk(q))
