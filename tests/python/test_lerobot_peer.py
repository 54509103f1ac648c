"""armkin.lerobot.RobotKinematics beside LeRobot's own lerobot.model.kinematics.RobotKinematics
(placo), on the makers' SO-101 URDF and its gripper_frame_link: signatures, joint list, placo's
velocity offsets, FK, Jacobian and the gripper's pass-through (issue 28)."""
import inspect

import numpy as np
import pytest

import armkin
from armkin.lerobot import RobotKinematics
from conftest import SHARED_URDF, peer

FRAME = "gripper_frame_link"
ARM_JOINTS = ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"]


@pytest.fixture(scope="module")
def lerobot_class():
    peer("placo")
    return peer("lerobot.model.kinematics").RobotKinematics


@pytest.fixture(scope="module")
def pair(lerobot_class, meshless_urdf):
    return (RobotKinematics(meshless_urdf, FRAME, joint_names=ARM_JOINTS),
            lerobot_class(meshless_urdf, FRAME, joint_names=ARM_JOINTS))


def _params(f):
    return [(p.name, p.kind, p.default) for p in inspect.signature(f).parameters.values()]


def _public(cls):
    return {n: f for n, f in inspect.getmembers(cls, inspect.isfunction) if not n.startswith("_") or n == "__init__"}


def test_signatures_equal_lerobots(lerobot_class):
    theirs, ours = _public(lerobot_class), _public(RobotKinematics)
    missing = sorted(set(theirs) - set(ours))
    assert not missing, f"armkin.lerobot lacks {missing}"
    for name, f in theirs.items():
        assert _params(ours[name]) == _params(f), name
    # LeRobot's main branch adds these two (placo's frame_jacobian by get_joint_v_offset); the
    # PyPI release pinned lacks them, so their signatures are written here as main has them.
    P, E = inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.empty
    main = {"get_joint_v_offsets": [("self", P, E), ("joint_names", P, None)],
            "compute_frame_jacobian": [("self", P, E), ("joint_pos_deg", P, E), ("frame_name", P, None),
                                       ("joint_names", P, None)]}
    for name, params in main.items():
        assert _params(ours[name]) == (_params(theirs[name]) if name in theirs else params), name


def test_joint_list_and_v_offsets_equal_placos(lerobot_class, meshless_urdf):
    ours, theirs = RobotKinematics(meshless_urdf, FRAME), lerobot_class(meshless_urdf, FRAME)
    assert ours.joint_names == theirs.joint_names == ARM_JOINTS + ["gripper"]
    placo_offsets = lambda names: [theirs.robot.get_joint_v_offset(n) for n in names]  # noqa: E731
    assert ours.get_joint_v_offsets() == placo_offsets(theirs.joint_names) == [6, 7, 8, 9, 10, 11]
    assert ours.get_joint_v_offsets(["gripper", "elbow_flex"]) == placo_offsets(["gripper", "elbow_flex"])
    with pytest.raises(ValueError, match="unknown joint 'nope'"):
        ours.get_joint_v_offsets(["nope"])


def _poses_deg(count, seed):
    return np.rad2deg(armkin.load(SHARED_URDF, body=FRAME).random_poses(count, seed=seed))


def test_fk_equals_lerobots_over_1000_poses(pair, lerobot_class, meshless_urdf):
    ours, theirs = pair
    worst_p = worst_R = 0.0
    for deg in _poses_deg(1000, seed=28):
        A, B = ours.forward_kinematics(deg), theirs.forward_kinematics(deg)
        worst_p = max(worst_p, np.max(np.abs(A[:3, 3] - B[:3, 3])))
        worst_R = max(worst_R, np.max(np.abs(A[:3, :3] - B[:3, :3])))
        assert np.array_equal(A[3], B[3])
    assert worst_p <= 1e-12 and worst_R <= 1e-12, (worst_p, worst_R)
    # joint_names=None: the gripper is the sixth value; it moves no tool frame.
    all_ours, all_theirs = RobotKinematics(meshless_urdf, FRAME), lerobot_class(meshless_urdf, FRAME)
    for deg in _poses_deg(20, seed=29):
        deg6 = np.append(deg, 17.0)
        assert np.max(np.abs(all_ours.forward_kinematics(deg6) - all_theirs.forward_kinematics(deg6))) <= 1e-12


def test_frame_jacobian_equals_placos(pair, meshless_urdf):
    # LeRobot main's compute_frame_jacobian: placo's frame_jacobian (local_world_aligned) at the
    # columns get_joint_v_offsets gives, after forward_kinematics.
    ours, theirs = pair
    worst = 0.0
    for deg in _poses_deg(200, seed=30):
        theirs.forward_kinematics(deg)
        J = theirs.robot.frame_jacobian(FRAME, "local_world_aligned")[:, ours.get_joint_v_offsets()]
        worst = max(worst, np.max(np.abs(ours.compute_frame_jacobian(deg) - J)))
    assert worst <= 1e-12, worst


def test_gripper_passes_through_like_lerobots(pair):
    ours, theirs = pair
    deg = _poses_deg(3, seed=31)
    target = theirs.forward_kinematics(deg[1])
    start = np.append(deg[0], [33.25, -4.5])
    a, b = ours.inverse_kinematics(start, target), theirs.inverse_kinematics(start, target)
    assert a.shape == b.shape == (7,)
    assert np.array_equal(a[5:], start[5:]) and np.array_equal(b[5:], start[5:])


def test_teleoperation_side_by_side_runs():
    """bench/teleop_peers.py (the figures of docs/python.md), 50 ticks a path: both classes
    answer every tick, pass the gripper through, and armkin's tracks the line and the circle to
    1 mm (LeRobot's one QP step a tick is reported, not bounded)."""
    peer("lerobot.model.kinematics")
    import json
    import subprocess
    import sys
    from conftest import ROOT
    p = subprocess.run([sys.executable, f"{ROOT}/bench/teleop_peers.py", "--ticks", "50", "--json"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    runs = json.loads(p.stdout)["runs"]
    assert set(runs) == {"line", "circle", "boundary"}
    for path, solvers in runs.items():
        for solver, r in solvers.items():
            assert r["gripper_passed_through"], (path, solver)
            assert np.isfinite(r["worst_position_error_m"]) and r["median_tick_us"] > 0, (path, solver)
    for path in ("line", "circle"):
        assert runs[path]["armkin"]["worst_position_error_m"] < 1e-3, path
