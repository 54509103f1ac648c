"""The lesson's fk_so101.py, done with armkin: tasks 1 (the diff) and 2 (the break).

1. Make the diff pass: armkin's FK against MuJoCo's mj_kinematics over random poses, through
   armkin.experiments.fk_diff (the CLI's `armkin fk-diff`), and the pure-NumPy lesson-style FK
   (numpy_fk.py) against MuJoCo's answer on the same poses (arm.mujoco_fk).
2. Break it on purpose: exchange two fixed offsets (upper_arm and lower_arm by default) and
   measure how far the tool point moves, through armkin.experiments.break_ and in NumPy by
   swapping the same two offsets in the chain geometry.

    /usr/bin/python3 examples/python/fk_so101.py [--poses 2000] [--seed 1] [--swap I,J]
"""
import argparse
import copy
import os
import sys

import numpy as np

import armkin
import armkin.experiments as ex

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_fk  # noqa: E402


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


def main():
    parser = argparse.ArgumentParser(description="the lesson's FK tasks with armkin")
    parser.add_argument("--poses", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--swap", default=None, help="two offset indices I,J (default: upper_arm,lower_arm)")
    args = parser.parse_args()

    arm = armkin.load()
    print(f"arm: {arm.model_path}, end frame {arm.end_frame}, joints {', '.join(arm.joint_names)}")

    # --- 1. the diff ---------------------------------------------------------------------
    d = ex.fk_diff(poses=args.poses, seed=args.seed)
    geometry = arm.geometry()
    Q = arm.random_poses(args.poses, args.seed)  # the poses fk_diff drew
    worst_numpy = 0.0
    for q in Q:
        p_mine, _ = numpy_fk.fk(geometry, q)
        worst_numpy = max(worst_numpy, float(np.linalg.norm(p_mine - arm.mujoco_fk(q)[0])))
    print(f"\n1. the diff against MuJoCo {d['mujoco_version']}, {d['poses']} poses (seed {d['seed']})")
    print(f"  armkin FK, worst position gap          {d['worst_position_m']:.3e} m  (pose {d['worst_position_pose']})")
    print(f"  armkin FK, worst rotation gap          {d['worst_rotation']:.3e}")
    print(f"  MuJoCo-order kernel, worst position    {d['mujoco_kernel']['worst_position_m']:.3e} m")
    print(f"  pure-NumPy lesson FK, worst position   {worst_numpy:.3e} m")
    print(f"  the lesson: worst gap 3.5e-16 m; passes below 1e-12 m: "
          f"{'yes' if max(d['worst_position_m'], worst_numpy) < 1e-12 else 'NO'}")

    # --- 2. the break --------------------------------------------------------------------
    swap = tuple(int(v) for v in args.swap.split(",")) if args.swap else None
    b = ex.break_(poses=args.poses, seed=args.seed, swap=swap)
    i, j = b["swap"]
    broken = swapped_geometry(geometry, b["offsets"], i, j)
    P, _ = numpy_fk.fk_batch(geometry, Q)
    P_broken, _ = numpy_fk.fk_batch(broken, Q)
    gaps = np.linalg.norm(P_broken - P, axis=1)
    print(f"\n2. the break: offsets {i} and {j} exchanged ({b['swap_names'][0]} <-> {b['swap_names'][1]})")
    print(f"  armkin, tip displacement     median {b['median_m']:.4f} m, worst {b['worst_m']:.4f} m")
    print(f"  NumPy, tip displacement      median {np.median(gaps):.4f} m, worst {np.max(gaps):.4f} m")
    print("  the lesson: median about 0.25 m, worst about 0.59 m")


if __name__ == "__main__":
    main()
