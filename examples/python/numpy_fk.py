"""Forward kinematics in pure NumPy, written the lesson's way: the baseline a Python user starts from.

The chain's fixed offsets come from the compiled model (arm.geometry(): body_pos, body_quat, the
joints' axes and anchors, the site's offset), exactly as the lesson reads model.body_pos and
model.body_quat. The arithmetic is ours: quaternion to rotation matrix, compose parent to child,
turn each hinge about its own axis through its anchor by q - qpos0, finish with the site.

    fk(geometry, q)        one pose: (3,) position in m, (3, 3) rotation; Python loops over bodies
    fk_batch(geometry, Q)  N poses at once, vectorised over N with NumPy: (N, 3), (N, 3, 3)

Run it to compare it with armkin and with MuJoCo's own answer:
    /usr/bin/python3 examples/python/numpy_fk.py --poses 200
"""
import argparse

import numpy as np


def quat_to_R(q):
    """Rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ])


def axis_angle_quat(axis, angle):
    """Quaternion (w, x, y, z) of a turn by angle (rad) about a unit axis."""
    s = np.sin(angle / 2)
    return np.array([np.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s])


def fk(geometry, q):
    """End-frame pose for one pose q (n,): world position (3,) m and rotation (3, 3)."""
    p = np.zeros(3)
    R = np.eye(3)
    for body in geometry["bodies"]:
        # the fixed offset, machined into the robot: position and orientation in the parent
        p = p + R @ body["pos"]
        R = R @ quat_to_R(body["quat"])
        for joint in body["joints"]:
            value = (q[joint["coord"]] if joint["coord"] >= 0 else joint["qpos0"]) - joint["qpos0"]
            if joint["type"] == "hinge":
                # turn about the joint's axis through its anchor: the anchor stays where it is
                anchor_W = p + R @ joint["pos"]
                R = R @ quat_to_R(axis_angle_quat(joint["axis"], value))
                p = anchor_W - R @ joint["pos"]
            else:
                p = p + R @ (joint["axis"] * value)
    end = geometry["end"]
    return p + R @ end["pos"], R @ quat_to_R(end["quat"])


def _quat_to_R_batch(w, x, y, z):
    R = np.empty(w.shape + (3, 3))
    R[..., 0, 0] = w * w + x * x - y * y - z * z
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = w * w - x * x + y * y - z * z
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = w * w - x * x - y * y + z * z
    return R


def fk_batch(geometry, Q):
    """The same chain for N poses Q (N, n) at once: (N, 3) m and (N, 3, 3)."""
    Q = np.asarray(Q, dtype=np.float64)
    N = Q.shape[0]
    p = np.zeros((N, 3))
    R = np.broadcast_to(np.eye(3), (N, 3, 3)).copy()
    for body in geometry["bodies"]:
        p = p + R @ body["pos"]
        R = R @ quat_to_R(body["quat"])
        for joint in body["joints"]:
            if joint["coord"] < 0:
                continue  # held at qpos0: no turn
            value = Q[:, joint["coord"]] - joint["qpos0"]
            if joint["type"] == "hinge":
                anchor_W = p + R @ joint["pos"]
                s = np.sin(value / 2)
                a = joint["axis"]
                R = R @ _quat_to_R_batch(np.cos(value / 2), a[0] * s, a[1] * s, a[2] * s)
                p = anchor_W - R @ joint["pos"]
            else:
                p = p + (R @ joint["axis"]) * value[:, None]
    end = geometry["end"]
    return p + R @ end["pos"], R @ quat_to_R(end["quat"])


def main():
    import armkin

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--poses", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    arm = armkin.load()
    geometry = arm.geometry()
    Q = arm.random_poses(args.poses, args.seed)
    gap_armkin = gap_mujoco = 0.0
    for q in Q:
        p, R = fk(geometry, q)
        gap_armkin = max(gap_armkin, np.linalg.norm(p - arm.fk(q)[0]))
        gap_mujoco = max(gap_mujoco, np.linalg.norm(p - arm.mujoco_fk(q)[0]))
    P, _ = fk_batch(geometry, Q)
    gap_batch = np.max(np.linalg.norm(P - arm.fk(Q)[0], axis=1)) if len(Q) else 0.0
    print(f"pure-NumPy FK over {args.poses} poses (seed {args.seed})")
    print(f"  worst gap to MuJoCo (mj_kinematics)   {gap_mujoco:.2e} m")
    print(f"  worst gap to armkin                   {gap_armkin:.2e} m")
    print(f"  worst gap, vectorised to armkin       {gap_batch:.2e} m")


if __name__ == "__main__":
    main()
