"""Teleoperation through armkin.lerobot.RobotKinematics, the way LeRobot drives it: at every tick
the tool target moves a little, and inverse_kinematics is solved from the previous answer.

Two paths of 500 targets each, the tool's orientation held at the start's: a straight line of
20 cm (sideways, along world y, 15 cm above the base, 25 cm in front of it) and a horizontal
circle 20 cm around, through the same start: both move the tool 0.4 mm a tick. For each it reports the tool error (position, and
orientation for orientation_weight > 0) and the largest joint step between ticks, beside the
step the straight-line motion needs: the joint step of the minimum-norm solution of the same
Cartesian step, J^+ dx, from the position Jacobian at the previous answer. A jump to another
branch of solutions would show as a step many times that.

    /usr/bin/python3 examples/python/lerobot_teleop.py [--urdf PATH] [--ticks 500] [--json]
"""
import argparse
import json
import os

import numpy as np

from armkin.lerobot import RobotKinematics

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAKERS_URDF = os.path.join(ROOT, "..", "shared", "models", "so-arm100", "so101_new_calib.urdf")
START = np.array([0.25, -0.10, 0.15])  # m: where both paths start, in front of the arm
LENGTH = 0.20  # m: the line runs LENGTH along world y; the circle (horizontal, through START,
               # its centre towards +y) is LENGTH around, so both move the tool 0.4 mm a tick
ARM_JOINTS = ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"]
GRIPPER_DEG = 10.0  # a trailing gripper value, which must pass through unchanged


def rotation_angle(R):
    return float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)))


def rotation_vector(R):
    """Axis times angle (rad) of a rotation matrix."""
    angle = rotation_angle(R)
    if angle < 1e-12:
        return np.zeros(3)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return w * (angle / (2 * np.sin(angle)))


def path_targets(T0, kind, ticks):
    """ticks (4, 4) targets: the start pose's orientation, positions along the path."""
    s = np.arange(1, ticks + 1) / ticks
    if kind == "line":
        points = START + np.stack([0 * s, LENGTH * s, 0 * s], axis=1)
    else:
        a, r = 2 * np.pi * s, LENGTH / (2 * np.pi)
        points = START + r * np.stack([np.sin(a), 1 - np.cos(a), 0 * s], axis=1)
    targets = np.repeat(T0[None], ticks, axis=0)
    targets[:, :3, 3] = points
    return targets


def start_pose(kin):
    """Joint positions (degrees, the gripper last) with the tool at the paths' start."""
    T = np.eye(4)
    T[:3, 3] = START
    seed = np.append(np.rad2deg((kin._lower + kin._upper) / 2), GRIPPER_DEG)  # mid-range
    return kin.inverse_kinematics(seed, T, orientation_weight=0.0)


def run(kin, kind, ticks=500, orientation_weight=0.01):
    deg = start_pose(kin)
    T0 = kin.forward_kinematics(deg)
    n = len(kin.joint_names)
    worst_pos = worst_rot = worst_step = worst_needed = worst_ratio = 0.0
    gripper_kept = True
    for T in path_targets(T0, kind, ticks):
        # The Gauss-Newton step of the same weighted task from the previous answer.
        J = kin.compute_frame_jacobian(deg)  # (6, n), m/rad and rad/rad
        current = kin.forward_kinematics(deg)
        A, b = J[:3], T[:3, 3] - current[:3, 3]
        if orientation_weight > 0:
            A = np.vstack([A, orientation_weight * J[3:]])
            b = np.concatenate([b, orientation_weight * rotation_vector(T[:3, :3] @ current[:3, :3].T)])
        needed = float(np.max(np.abs(np.linalg.pinv(A) @ b)))  # rad
        new = kin.inverse_kinematics(deg, T, orientation_weight=orientation_weight)
        gripper_kept &= bool(np.array_equal(new[n:], deg[n:]))
        step = float(np.max(np.abs(np.deg2rad(new[:n] - deg[:n]))))
        worst_step = max(worst_step, step)
        worst_needed = max(worst_needed, needed)
        worst_ratio = max(worst_ratio, step / needed if needed > 0 else 0.0)
        reached = kin.forward_kinematics(new)
        worst_pos = max(worst_pos, float(np.linalg.norm(reached[:3, 3] - T[:3, 3])))
        worst_rot = max(worst_rot, rotation_angle(T[:3, :3] @ reached[:3, :3].T))
        deg = new
    return {"path": kind, "ticks": ticks, "orientation_weight": orientation_weight,
            "worst_position_error_m": worst_pos, "worst_orientation_error_rad": worst_rot,
            "largest_joint_step_rad": worst_step, "largest_needed_step_rad": worst_needed,
            "largest_step_over_needed": worst_step / worst_needed, "worst_tick_step_over_needed": worst_ratio,
            "gripper_passed_through": gripper_kept}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--urdf", default=MAKERS_URDF)
    parser.add_argument("--frame", default="gripper_frame_link")
    parser.add_argument("--ticks", type=int, default=500)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    # The five arm joints, as LeRobot's SO-101 code gives them (None would add the gripper joint).
    kin = RobotKinematics(args.urdf, target_frame_name=args.frame, joint_names=ARM_JOINTS)
    results = [run(kin, kind, args.ticks, w) for kind in ("line", "circle") for w in (0.01, 0.0)]
    if args.json:
        print(json.dumps({"urdf": os.path.normpath(args.urdf), "frame": args.frame, "start_m": START.tolist(), "length_m": LENGTH,
                          "runs": results}, indent=2))
        return
    print(f"teleoperation through armkin.lerobot.RobotKinematics ({os.path.basename(args.urdf)}, {args.frame})")
    print(f"  {'path':<7} {'w_rot':>5} {'position err':>13} {'orient. err':>12} {'largest step':>13} "
          f"{'needed':>10} {'ratio':>6}")
    for r in results:
        print(f"  {r['path']:<7} {r['orientation_weight']:5g} {r['worst_position_error_m']:11.2e} m "
              f"{r['worst_orientation_error_rad']:8.2e} rad {r['largest_joint_step_rad']:9.2e} rad "
              f"{r['largest_needed_step_rad']:6.2e} rad {r['largest_step_over_needed']:5.2f}")


if __name__ == "__main__":
    main()
