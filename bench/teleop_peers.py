"""Teleoperation through LeRobot's own RobotKinematics (placo) and armkin.lerobot's, side by side:
the same ticks from the same start on the makers' SO-101 URDF (meshes stripped for placo), as
LeRobot drives it: each tick one inverse_kinematics call from the previous answer, the tool's
orientation held at the start's, LeRobot's default weights (position 1, orientation 0.01).

Paths of 500 ticks (examples/python/lerobot_teleop.py's start): a 20 cm line along world y, a
circle 20 cm around, and a 20 cm radial line that ends 5 mm inside the reach along its ray
(near the workspace boundary). Per path and solver: the worst and median tool position error,
the worst orientation error, the largest joint step between ticks, and the median time per tick.

    PYTHONPATH=build/python .venv/bin/python bench/teleop_peers.py [--ticks 500] [--json]
"""
import argparse
import json
import os
import statistics
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "python"))
sys.path.insert(0, HERE)

import armkin  # noqa: E402
import lerobot_teleop as lt  # noqa: E402
import python_peers  # noqa: E402
from armkin.lerobot import RobotKinematics  # noqa: E402

URDF = os.path.join(HERE, "..", "..", "shared", "models", "so-arm100", "so101_new_calib.urdf")
FRAME = "gripper_frame_link"


def boundary_targets(T0, arm, ticks):
    """A 20 cm radial line (horizontal, through the start) ending 5 mm inside the reach."""
    u = np.array([lt.START[0], lt.START[1], 0.0])
    u /= np.linalg.norm(u)
    lo, hi = 0.0, 1.0  # the farthest reachable distance along the ray from START, bisected
    for _ in range(30):
        mid = (lo + hi) / 2
        ok = arm.ik(lt.START + mid * u, tol=1e-6).ok
        lo, hi = (mid, hi) if ok else (lo, mid)
    end = lo - 0.005
    s = np.arange(1, ticks + 1) / ticks
    points = lt.START + (end - lt.LENGTH + lt.LENGTH * s)[:, None] * u
    targets = np.repeat(T0[None], ticks, axis=0)
    targets[:, :3, 3] = points
    return targets, float(np.linalg.norm(lt.START + lo * u - lt.START))


def run(kin, start_deg, targets, arm):
    deg = start_deg.copy()
    pos, rot, steps, times = [], [], [], []
    n = arm.n
    for T in targets:
        t0 = time.perf_counter()
        new = kin.inverse_kinematics(deg, T)
        times.append(time.perf_counter() - t0)
        p, R = arm.fk(np.deg2rad(new[:n]))
        pos.append(float(np.linalg.norm(p - T[:3, 3])))
        rot.append(lt.rotation_angle(T[:3, :3] @ R.T))
        steps.append(float(np.max(np.abs(np.deg2rad(new[:n] - deg[:n])))))
        deg = new
    return {"worst_position_error_m": max(pos), "median_position_error_m": statistics.median(pos),
            "final_position_error_m": pos[-1], "worst_orientation_error_rad": max(rot),
            "largest_joint_step_rad": max(steps), "median_tick_us": statistics.median(times) * 1e6,
            "gripper_passed_through": bool(deg[n] == start_deg[n])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ticks", type=int, default=500)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    from lerobot.model.kinematics import RobotKinematics as LeRobotKinematics
    urdf = python_peers.meshless(URDF)
    arm = armkin.load(URDF, body=FRAME)
    ours = RobotKinematics(URDF, FRAME, joint_names=lt.ARM_JOINTS)
    theirs = LeRobotKinematics(urdf, FRAME, joint_names=lt.ARM_JOINTS)
    start = lt.start_pose(ours)
    T0 = ours.forward_kinematics(start)
    paths = {"line": lt.path_targets(T0, "line", args.ticks), "circle": lt.path_targets(T0, "circle", args.ticks)}
    paths["boundary"], reach = boundary_targets(T0, arm, args.ticks)
    out = {"urdf": "../shared/models/so-arm100/so101_new_calib.urdf", "frame": FRAME, "ticks": args.ticks,
           "start_m": lt.START.tolist(), "boundary_reach_from_start_m": reach, "runs": {}}
    for name, targets in paths.items():
        out["runs"][name] = {"armkin": run(ours, start, targets, arm), "lerobot": run(theirs, start, targets, arm)}
    if args.json:
        print(json.dumps(out, indent=2))
        return
    print(f"teleoperation, {args.ticks} ticks a path, LeRobot's class (placo) beside armkin.lerobot")
    print(f"  {'path':<9} {'solver':<8} {'worst pos':>10} {'median pos':>11} {'worst rot':>10} "
          f"{'largest step':>13} {'us/tick':>8}")
    for name, runs in out["runs"].items():
        for solver, r in runs.items():
            print(f"  {name:<9} {solver:<8} {r['worst_position_error_m']:10.2e} {r['median_position_error_m']:11.2e} "
                  f"{r['worst_orientation_error_rad']:10.2e} {r['largest_joint_step_rad']:13.2e} {r['median_tick_us']:8.1f}")


if __name__ == "__main__":
    main()
