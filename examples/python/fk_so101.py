"""The lesson's fk_so101.py, done with armkin: tasks 1 (the diff) and 2 (the break).

1. Make the diff pass, the lesson's way: MuJoCo compiles the model (mujoco.MjModel.from_xml_path),
   mj_forward places the frames, data.site_xpos and data.site_xmat are the answer; the
   implementation diffed against it is armkin, built from that same MjModel object
   (armkin.from_mujoco), and the pure-NumPy lesson-style FK (numpy_fk.py).
2. Break it on purpose: exchange two fixed offsets (upper_arm and lower_arm by default) and
   measure how far the tool point moves, through armkin.experiments.break_, in NumPy by swapping
   the same two offsets in the chain geometry, and in the MjModel itself, read again by
   armkin.from_mujoco.

    python examples/python/fk_so101.py [--poses 2000] [--seed 1] [--swap I,J]
"""
import argparse
import copy
import os
import sys

import mujoco
import numpy as np

import armkin
import armkin.experiments as ex

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_fk  # noqa: E402

SCENE = armkin.default_model_path() or os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "models", "so101", "scene.xml"))


def swapped_geometry(geometry, offsets, i, j):
    """The geometry with numbered offsets i and j exchanged (the break experiment's numbering:
    bodies from the first one with a joint, then the end frame)."""
    g = copy.deepcopy(geometry)
    first = next(k for k, b in enumerate(g["bodies"]) if b["joints"])
    slots = g["bodies"][first:] + [g["end"]]
    assert [s["name"] for s in slots] == offsets
    a, b = slots[i], slots[j]
    a["pos"], b["pos"] = b["pos"].copy(), a["pos"].copy()
    a["quat"], b["quat"] = b["quat"].copy(), a["quat"].copy()
    return g


def swap_in_model(m, name_a, name_b, end_site):
    """The same exchange in the MjModel's own arrays (a body's, or the end site's, pos and quat)."""
    def arrays(name):
        if name == end_site:
            return m.site_pos[m.site(name).id], m.site_quat[m.site(name).id]
        return m.body_pos[m.body(name).id], m.body_quat[m.body(name).id]
    (pa, qa), (pb, qb) = arrays(name_a), arrays(name_b)
    pa[:], pb[:] = pb.copy(), pa.copy()
    qa[:], qb[:] = qb.copy(), qa.copy()


def main():
    parser = argparse.ArgumentParser(description="the lesson's FK tasks with armkin")
    parser.add_argument("--poses", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--swap", default=None, help="two offset indices I,J (default: upper_arm,lower_arm)")
    args = parser.parse_args()

    m = mujoco.MjModel.from_xml_path(SCENE)
    d = mujoco.MjData(m)
    arm = armkin.from_mujoco(m, site="gripperframe")
    print(f"arm: {SCENE}, end frame {arm.end_frame}, joints {', '.join(arm.joint_names)}")

    # --- 1. the diff ---------------------------------------------------------------------
    Q = arm.random_poses(args.poses, args.seed)  # the poses the CLI's fk-diff draws for the seed
    adr = [m.jnt_qposadr[m.joint(name).id] for name in arm.joint_names]
    sid = m.site("gripperframe").id
    geometry = arm.geometry()
    worst_p, worst_pose, worst_R, worst_numpy = 0.0, 0, 0.0, 0.0
    for k, q in enumerate(Q):
        d.qpos[:] = m.qpos0
        d.qpos[adr] = q
        mujoco.mj_forward(m, d)
        p_mj, R_mj = d.site_xpos[sid], d.site_xmat[sid].reshape(3, 3)
        p, R = arm.fk(q)
        gap = float(np.sqrt(np.sum((p - p_mj) ** 2)))
        if gap > worst_p:
            worst_p, worst_pose = gap, k
        worst_R = max(worst_R, float(np.max(np.abs(R - R_mj))))
        worst_numpy = max(worst_numpy, float(np.linalg.norm(numpy_fk.fk(geometry, q)[0] - p_mj)))
    kernel = ex.fk_diff(model=SCENE, poses=args.poses, seed=args.seed)["mujoco_kernel"]
    print(f"\n1. the diff against MuJoCo {mujoco.__version__} (mj_forward, data.site_xpos), {args.poses} poses "
          f"(seed {args.seed})")
    print(f"  armkin FK, worst position gap          {worst_p:.3e} m  (pose {worst_pose})")
    print(f"  armkin FK, worst rotation gap          {worst_R:.3e}")
    print(f"  MuJoCo-order kernel, worst position    {kernel['worst_position_m']:.3e} m")
    print(f"  pure-NumPy lesson FK, worst position   {worst_numpy:.3e} m")
    print(f"  the lesson: worst gap 3.5e-16 m; passes below 1e-12 m: "
          f"{'yes' if max(worst_p, worst_numpy) < 1e-12 else 'NO'}")

    # --- 2. the break --------------------------------------------------------------------
    swap = tuple(int(v) for v in args.swap.split(",")) if args.swap else None
    b = ex.break_(model=SCENE, poses=args.poses, seed=args.seed, swap=swap)
    i, j = b["swap"]
    broken = swapped_geometry(geometry, b["offsets"], i, j)
    P, _ = numpy_fk.fk_batch(geometry, Q)
    P_broken, _ = numpy_fk.fk_batch(broken, Q)
    gaps = np.linalg.norm(P_broken - P, axis=1)
    m_broken = mujoco.MjModel.from_xml_path(SCENE)
    swap_in_model(m_broken, b["swap_names"][0], b["swap_names"][1], arm.end_frame)
    model_gaps = np.linalg.norm(armkin.from_mujoco(m_broken).fk(Q)[0] - arm.fk(Q)[0], axis=1)
    print(f"\n2. the break: offsets {i} and {j} exchanged ({b['swap_names'][0]} <-> {b['swap_names'][1]})")
    print(f"  armkin, tip displacement     median {b['median_m']:.4f} m, worst {b['worst_m']:.4f} m")
    print(f"  NumPy, tip displacement      median {np.median(gaps):.4f} m, worst {np.max(gaps):.4f} m")
    print(f"  MjModel edited, from_mujoco  median {np.median(model_gaps):.4f} m, worst {np.max(model_gaps):.4f} m")
    print("  the lesson: median about 0.25 m, worst about 0.59 m")


if __name__ == "__main__":
    main()
