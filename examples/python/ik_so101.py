"""The lesson's ik_so101.py, done with armkin: task 3 (the eps sweep), the IK experiment, and
task 4 (settle at kp 998.22 and kp 4000).

3. Sweep the finite-difference step: a forward-difference Jacobian computed here, in Python,
   from arm.fk, against the analytic Jacobian arm.jacobian (which equals MuJoCo's mj_jacSite to
   about 1e-16, see `armkin jacobian-diff`), worst over random poses; beside it the CLI's
   eps-sweep against mj_jacSite itself, and the lesson's column.
   The IK experiment: the lesson's damped-least-squares solver on random reachable targets.
4. Watch the physics disagree: IK solutions commanded to MuJoCo's position servos for 2 s, at
   the model's kp (998.22) and at kp 4000. The free-space gap shrinks; the contact gap does not.

    /usr/bin/python3 examples/python/ik_so101.py [--poses 200] [--targets 200] [--seed 1]
"""
import argparse

import numpy as np

import armkin
import armkin.experiments as ex

LESSON_EPS = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12]
LESSON_FORWARD = [2.2e-3, 2.2e-5, 2.2e-7, 1.8e-8, 1.6e-6, 1.7e-4]  # worst disagreement, m/rad


def jacobian_fd(arm, q, eps):
    """Forward-difference position Jacobian (3, n) of arm.fk at q with step eps."""
    p0, _ = arm.fk(q)
    J = np.empty((3, arm.n))
    for k in range(arm.n):
        dq = q.copy()
        dq[k] += eps
        J[:, k] = (arm.fk(dq)[0] - p0) / eps
    return J


def main():
    parser = argparse.ArgumentParser(description="the lesson's Jacobian, IK and settle tasks with armkin")
    parser.add_argument("--poses", type=int, default=200, help="random poses for the eps sweep")
    parser.add_argument("--targets", type=int, default=200, help="IK and settle targets")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    arm = armkin.load()

    # --- 3. the eps sweep ----------------------------------------------------------------
    Q = arm.random_poses(args.poses, args.seed)  # the poses eps_sweep draws for this seed
    J = arm.jacobian(Q)[:, :3, :]                # analytic position rows, (N, 3, n)
    ref = ex.eps_sweep(poses=args.poses, seed=args.seed)
    print(f"3. the eps sweep: forward differences of arm.fk, {args.poses} poses (seed {args.seed})")
    print(f"  {'eps':>8} {'Python vs analytic':>20} {'CLI vs mj_jacSite':>19} {'lesson':>9}")
    worst = []
    for eps, row, lesson in zip(LESSON_EPS, ref["rows"], LESSON_FORWARD):
        w = max(float(np.max(np.abs(jacobian_fd(arm, q, eps) - J[k]))) for k, q in enumerate(Q))
        worst.append(w)
        print(f"  {eps:8.0e} {w:20.2e} {row['forward']:19.2e} {lesson:9.1e}")
    bottom = LESSON_EPS[int(np.argmin(worst))]
    print(f"  valley bottom at eps = {bottom:.0e} (sqrt of machine epsilon: {np.sqrt(np.finfo(float).eps):.1e})")

    # --- the IK experiment (the lesson's DLS solver) -----------------------------------------
    r = ex.ik(method="dls", targets=args.targets, seed=args.seed)
    print(f"\nIK: the lesson's DLS solver, {r['targets']} targets (seed {r['seed']})")
    print(f"  targets solved            {r['solved']}")
    print(f"  median iterations         {r['median_iterations']:g}")
    print(f"  median residual           {r['median_residual_m'] * 1e3:.3f} mm")
    print(f"  targets below the floor   {r['below_floor']}")

    # --- 4. settle at two gains ------------------------------------------------------------
    print(f"\n4. settle: IK solutions commanded to the servos, 2 s of physics, {args.targets} targets")
    print(f"  {'kp N m/rad':>10} | {'free':>5} {'median':>10} {'worst':>10} | {'floor':>5} {'median':>10} {'worst':>10}")
    medians = {}
    for kp in (998.22, 4000.0):
        s = ex.settle(targets=args.targets, seed=args.seed, kp=kp)
        f, c = s["free"], s["contact"]
        medians[kp] = (f["median_gap_m"], c["median_gap_m"])
        print(f"  {kp:>10g} | {f['poses']:5d} {mm(f['median_gap_m'])} {mm(f['worst_gap_m'])} | "
              f"{c['poses']:5d} {mm(c['median_gap_m'])} {mm(c['worst_gap_m'])}")
    (f0, c0), (f1, c1) = medians[998.22], medians[4000.0]
    print(f"  free-space median {change(f0, f1)}; floor-contact median {change(c0, c1)}")
    print("  the lesson: 0.22 mm free space (145 poses), 86.3 mm against the floor (53 poses); "
          "the free gap shrinks with kp, the contact gap does not")


def mm(v):
    return f"{'-':>10}" if v is None else f"{v * 1e3:7.3f} mm"


def change(a, b):
    if a is None or b is None:
        return "n/a"
    return f"{a * 1e3:.3f} mm -> {b * 1e3:.3f} mm ({(b - a) / a * 100:+.0f} %)"


if __name__ == "__main__":
    main()
