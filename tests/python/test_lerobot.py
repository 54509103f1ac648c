"""armkin.lerobot.RobotKinematics (python/armkin/lerobot.py): LeRobot's signatures and units, FK
and Jacobian against the plain API, IK to convergence on the seed's branch, and the
teleoperation run of examples/python/lerobot_teleop.py."""
import inspect
import os
import sys

import numpy as np
import pytest

import armkin
from armkin.lerobot import RobotKinematics
from conftest import ROOT, missing

sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
import lerobot_teleop  # noqa: E402

URDF = os.path.join(ROOT, "..", "shared", "models", "so-arm100", "so101_new_calib.urdf")
MJCF = os.path.join(ROOT, "models", "so101", "scene.xml")


MODELS = [pytest.param((MJCF, "gripperframe"), id="mjcf-site"),
          pytest.param((URDF, "gripper_frame_link"), id="makers-urdf")]


@pytest.fixture(scope="module", params=MODELS)
def model(request):
    path, frame = request.param
    if not os.path.isfile(path):
        missing(f"{path} is not present (../shared/models/so-arm100)")
    # The five arm joints given, as LeRobot's SO-101 code does (None: the URDF's gripper too,
    # tests/python/test_lerobot_peer.py).
    arm = armkin.load(path, **_frame_kw(path, frame))
    return RobotKinematics(path, target_frame_name=frame, joint_names=arm.joint_names), arm


def _frame_kw(path, frame):
    return {"site": frame} if path.endswith(".xml") else {"body": frame}


def test_signatures_are_lerobots():
    sig = lambda f: [(p.name, p.default) for p in inspect.signature(f).parameters.values()]  # noqa: E731
    E = inspect.Parameter.empty
    assert sig(RobotKinematics.__init__) == [("self", E), ("urdf_path", E), ("target_frame_name", "gripper_frame_link"),
                                             ("joint_names", None)]
    assert sig(RobotKinematics.forward_kinematics) == [("self", E), ("joint_pos_deg", E)]
    assert sig(RobotKinematics.inverse_kinematics) == [("self", E), ("current_joint_pos", E), ("desired_ee_pose", E),
                                                       ("position_weight", 1.0), ("orientation_weight", 0.01)]
    assert sig(RobotKinematics.compute_frame_jacobian) == [("self", E), ("joint_pos_deg", E), ("frame_name", None),
                                                           ("joint_names", None)]


def test_fk_and_jacobian_equal_the_plain_api(model):
    kin, arm = model
    assert kin.joint_names == arm.joint_names == ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex",
                                                  "wrist_roll"]
    for q in arm.random_poses(50, seed=4):
        deg = np.rad2deg(q)
        T = kin.forward_kinematics(np.append(deg, 12.0))  # a trailing gripper value is ignored
        p, R = arm.fk(np.deg2rad(deg))
        assert T.shape == (4, 4) and np.array_equal(T[3], [0, 0, 0, 1])
        assert np.max(np.abs(T[:3, 3] - p)) <= 1e-15 and np.max(np.abs(T[:3, :3] - R)) <= 1e-15
        J = kin.compute_frame_jacobian(deg)
        assert J.shape == (6, 5) and np.array_equal(J, arm.jacobian(np.deg2rad(deg)))
    sub = kin.compute_frame_jacobian(deg, joint_names=["elbow_flex", "shoulder_pan"])
    assert np.array_equal(sub, J[:, [2, 0]])
    with pytest.raises(ValueError, match="unknown joint 'gripper_x'"):
        kin.compute_frame_jacobian(deg, joint_names=["gripper_x"])


def test_jacobian_of_another_frame(model):
    kin, arm = model
    frame = "lower_arm" if kin.target_frame_name == "gripperframe" else "lower_arm_link"
    deg = np.rad2deg(arm.random_poses(1, seed=6)[0])
    J = kin.compute_frame_jacobian(deg, frame_name=frame)
    other = armkin.load(kin.urdf_path, body=frame)
    assert other.joint_names == ["shoulder_pan", "shoulder_lift", "elbow_flex"]
    assert np.array_equal(J[:, :3], other.jacobian(np.deg2rad(deg[:3])))
    assert np.array_equal(J[:, 3:], np.zeros((6, 2)))


def test_ik_degrees_in_and_out_gripper_passed_through(model):
    kin, arm = model
    q_true = arm.random_poses(1, seed=12)[0]
    T = kin.forward_kinematics(np.rad2deg(q_true))
    start = np.append(np.rad2deg(q_true) + 3.0, 25.0)  # 3 degrees off, and a gripper value
    out = kin.inverse_kinematics(start, T, orientation_weight=0.0)
    assert out.shape == (6,) and out[5] == 25.0
    reached = kin.forward_kinematics(out)
    assert np.linalg.norm(reached[:3, 3] - T[:3, 3]) < 1e-9
    # The target pose is reachable: with the orientation weighted, both are reached.
    out = kin.inverse_kinematics(start[:5], T)
    assert out.shape == (5,)
    reached = kin.forward_kinematics(out)
    assert np.linalg.norm(reached[:3, 3] - T[:3, 3]) < 1e-8
    assert np.max(np.abs(reached[:3, :3] - T[:3, :3])) < 1e-8
    # From the seed's neighbourhood, not another branch: within a few degrees of it.
    assert np.max(np.abs(out - np.rad2deg(q_true))) < 3.5
    assert np.all(np.deg2rad(out) >= arm.lower - 1e-12) and np.all(np.deg2rad(out) <= arm.upper + 1e-12)
    with pytest.raises(ValueError, match=r"desired_ee_pose must have shape \(4, 4\)"):
        kin.inverse_kinematics(start, np.eye(3))
    with pytest.raises(ValueError, match="joint_pos_deg must have at least 5 values"):
        kin.forward_kinematics([0, 0, 0])


def test_orientation_weight_trades_position_for_orientation(model):
    kin, arm = model
    deg = np.rad2deg(arm.random_poses(1, seed=30)[0])
    T = kin.forward_kinematics(deg)
    # An orientation the 5-joint arm cannot hold at this point: turn the target about world z.
    c, s = np.cos(0.4), np.sin(0.4)
    T_bad = T.copy()
    T_bad[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ T[:3, :3]
    errors = []
    for w in (0.0, 0.01, 0.1):
        out = kin.inverse_kinematics(deg, T_bad, orientation_weight=w)
        reached = kin.forward_kinematics(out)
        errors.append((np.linalg.norm(reached[:3, 3] - T_bad[:3, 3]),
                       lerobot_teleop.rotation_angle(T_bad[:3, :3] @ reached[:3, :3].T)))
    assert errors[0][0] < 1e-9  # position only: reached
    # More orientation weight: a larger position error, a smaller orientation error.
    assert errors[0][0] < errors[1][0] < errors[2][0]
    assert errors[0][1] > errors[1][1] > errors[2][1]


def test_teleoperation_line_and_circle(model):
    kin, _ = model
    runs = {(r["path"], r["orientation_weight"]): r
            for r in (lerobot_teleop.run(kin, path, 500, w) for path in ("line", "circle") for w in (0.01, 0.0))}
    for w in (0.01, 0.0):
        line, circle = runs[("line", w)], runs[("circle", w)]
        for r in (line, circle):
            assert r["gripper_passed_through"]
            # No tick's step exceeds twice the Gauss-Newton step of the same task.
            assert r["worst_tick_step_over_needed"] <= 2.0, r
            # No step of either path exceeds twice the straight line's largest step.
            assert r["largest_joint_step_rad"] <= 2.0 * line["largest_joint_step_rad"], r
        if w == 0.0:
            assert line["worst_position_error_m"] < 1e-9 and circle["worst_position_error_m"] < 1e-9
        else:
            assert line["worst_position_error_m"] < 1e-3 and circle["worst_position_error_m"] < 1e-3


def test_compensate_sag_is_q_plus_gravity_over_kp(model):
    """compensate_sag(deg, kp): u = q + tau_g(q) / kp in degrees, the gripper passed through."""
    kin, arm = model
    q = arm.random_poses(5, seed=8)
    for row in q:
        deg = np.append(np.rad2deg(row), 12.5)  # a gripper value after the arm's joints
        u = kin.compensate_sag(deg, 998.22)
        np.testing.assert_allclose(np.deg2rad(u[:5]), row + arm.gravity(row) / 998.22, rtol=0, atol=1e-15)
        assert u[5] == 12.5
        per_joint = kin.compensate_sag(deg, [998.22, 500, 998.22, 998.22, 998.22])
        assert per_joint[1] - deg[1] == pytest.approx(998.22 / 500 * (u[1] - deg[1]), rel=1e-9)
    # The correction holds the arm up: against the sag, not zero.
    assert np.max(np.abs(kin.compensate_sag(np.zeros(5), 998.22))) > 1e-3
    for bad in (0, -1, np.nan, [1, 2]):
        with pytest.raises(ValueError, match="kp must be one finite number > 0"):
            kin.compensate_sag(np.zeros(5), bad)
    for bad in ("x", "1", 1j):  # not real numbers: named as such, as Arm.fk names q
        with pytest.raises((TypeError, ValueError), match=r"^kp "):
            kin.compensate_sag(np.zeros(5), bad)
