"""The Python peers of bench/python_bench.py on the SO-101 (issue 28): the same arm (the makers'
URDF, meshes stripped, or the embedded MJCF for MuJoCo and mink: two different arms, so each
peer is compared with armkin on the arm it reads), the same pose and the same IK targets (tool
position only, within the joint limits, tolerance 1 um), each peer from the arm's zero pose. A peer that is not installed is reported with a note and null figures.

FK per peer: the tool frame's position and rotation as NumPy arrays, what arm.fk returns (pin:
the translation and rotation of the SE3 that updateFramePlacement returns; placo, LeRobot's
class and ikpy: their 4x4 arrays; MuJoCo: views of site_xpos and site_xmat).

IK per peer: mink (a QP velocity step on the MuJoCo model, integrated, iterated to convergence
as its examples do, daqp), placo once as LeRobot's class calls it (one soft QP step) and placo
iterated to convergence, Pinocchio's CLIK (damped least squares on its frame Jacobian,
integrate, joints clipped), ikpy (scipy's optimizer over the URDF chain).
"""
import importlib.metadata
import os
import re
import statistics
import tempfile
import time
import timeit

import numpy as np

FRAME_URDF, FRAME_MJCF = "gripper_frame_link", "gripperframe"
TOL = 1e-6
MAX_ITERATIONS = 500


def _version(dist):
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        return None


def meshless(urdf):
    with open(urdf) as f:
        text = re.sub(r"<visual>.*?</visual>|<collision>.*?</collision>", "", f.read(), flags=re.S)
    path = tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False)
    path.write(text)
    path.close()
    return path.name


def _per_call(f, number, repeat):
    f()
    return statistics.median(t / number for t in timeit.repeat(f, number=number, repeat=repeat)) * 1e6


def _ik_figures(solve, fk, targets, lower, upper, reps):
    """solve(target) -> q; figures over the targets (median time, solved fractions, residual)."""
    times, residuals, violations = [], [], 0
    for t in targets:
        q = solve(t)
        t0 = time.perf_counter()
        for _ in range(reps):
            solve(t)
        times.append((time.perf_counter() - t0) / reps)
        residuals.append(float(np.linalg.norm(fk(q) - t)))
        violations += bool(np.any(q < lower - 1e-9) or np.any(q > upper + 1e-9))
    res = np.array(residuals)
    return {"ik_us": statistics.median(times) * 1e6, "ik_solved_fraction": float(np.mean(res <= TOL)),
            "ik_solved_fraction_0p1mm": float(np.mean(res <= 1e-4)), "ik_median_residual_m": float(np.median(res)),
            "ik_limit_violations": violations}


def _empty(version, note):
    return {"version": version, "arm": None, "fk_us": None, "jacobian_us": None, "ik_us": None, "ik_solved_fraction": None,
            "ik_solved_fraction_0p1mm": None, "ik_median_residual_m": None, "ik_limit_violations": None, "note": note}


def measure(arm_urdf, arm_mjcf, urdf, mjcf_robot, q_urdf, q_mjcf, targets_urdf, targets_mjcf, number, repeat, reps):
    """{name: figures} of every peer. The makers' URDF and the embedded MJCF are two arms (their
    tool frames differ by up to 2 cm, their limits too): each peer gets the pose (rad) and IK
    targets (N, 3) of the arm it reads, and its "arm" says which."""
    if os.environ.get("ARMKIN_SANITIZED") == "1":  # the sanitized pass runs no peers
        return {name: _empty(_version(dist), "not run in the sanitized pass") for name, dist in
                (("mujoco", "mujoco"), ("pin", "pin"), ("placo", "placo"), ("lerobot_placo_one_step", "lerobot"),
                 ("mink", "mink"), ("ikpy", "ikpy"))}
    lower, upper = arm_urdf.lower, arm_urdf.upper
    names = list(arm_urdf.joint_names)
    urdf = meshless(urdf)
    out = {}

    def guarded(name, dist, f):
        try:
            out[name] = {"version": _version(dist), **f()}
        except ImportError as e:
            out[name] = _empty(_version(dist), f"missing: {e}")

    def mujoco_peer():
        import mujoco
        m = mujoco.MjModel.from_xml_path(mjcf_robot)
        d = mujoco.MjData(m)
        adr = np.array([m.jnt_qposadr[m.joint(n).id] for n in arm_mjcf.joint_names])
        sid = m.site(FRAME_MJCF).id
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))

        def fk():
            d.qpos[adr] = q_mjcf
            mujoco.mj_kinematics(m, d)
            return d.site_xpos[sid], d.site_xmat[sid]

        def jac():
            fk()
            mujoco.mj_comPos(m, d)
            mujoco.mj_jacSite(m, d, jacp, jacr, sid)
            return jacp, jacr
        return {"arm": "mjcf", "fk_us": _per_call(fk, number, repeat), "jacobian_us": _per_call(jac, number, repeat),
                "ik_us": None, "ik_solved_fraction": None, "ik_solved_fraction_0p1mm": None,
                "ik_median_residual_m": None, "ik_limit_violations": None,
                "note": "no IK of its own (mink is the IK on MuJoCo); jacobian: mj_kinematics, mj_comPos, mj_jacSite"}

    def pin_peer():
        import pinocchio as pin
        model = pin.buildModelFromUrdf(urdf)
        data = model.createData()
        fid = model.getFrameId(FRAME_URDF)
        idx = np.array([model.joints[model.getJointId(n)].idx_q for n in names])
        qp = pin.neutral(model)
        qp[idx] = q_urdf
        lo, hi = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()

        # The same work as arm.fk and the other peers' FK: the tool frame's position and rotation,
        # as NumPy arrays (eigenpy's views of the SE3 that updateFramePlacement returns).
        def fk():
            pin.forwardKinematics(model, data, qp)
            M = pin.updateFramePlacement(model, data, fid)
            return M.translation, M.rotation

        def fk_pose():
            pin.forwardKinematics(model, data, qp)
            return pin.updateFramePlacement(model, data, fid)

        def jac():
            return pin.computeFrameJacobian(model, data, qp, fid, pin.LOCAL_WORLD_ALIGNED)

        def solve(t, damp=1e-6):
            qi = pin.neutral(model)
            for _ in range(MAX_ITERATIONS):
                pin.forwardKinematics(model, data, qi)
                err = pin.updateFramePlacement(model, data, fid).translation - t
                if np.linalg.norm(err) <= TOL:
                    break
                J = pin.computeFrameJacobian(model, data, qi, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
                v = -J.T @ np.linalg.solve(J @ J.T + damp * np.eye(3), err)
                qi = np.clip(pin.integrate(model, qi, v), lo, hi)
            return qi[idx]

        def pfk(qa):
            qq = pin.neutral(model)
            qq[idx] = qa
            pin.forwardKinematics(model, data, qq)
            return pin.updateFramePlacement(model, data, fid).translation.copy()
        fk_us = _per_call(fk, number, repeat)
        pose_us = _per_call(fk_pose, number, repeat)
        return {"arm": "urdf", "fk_us": fk_us, "fk_pose_only_us": pose_us, "jacobian_us": _per_call(jac, number, repeat),
                **_ik_figures(solve, pfk, targets_urdf, lower, upper, reps),
                "note": "fk: forwardKinematics + updateFramePlacement, then the SE3's translation and rotation read "
                        "as NumPy arrays (eigenpy views), what arm.fk and the other peers' FK return; the SE3 "
                        f"reference alone, no arrays read: {pose_us:.2f} us in this run. IK: CLIK, damped least "
                        "squares (1e-6) on computeFrameJacobian, integrate, clipped"}

    def placo_robot():
        import placo
        robot = placo.RobotWrapper(urdf)

        def set_q(qa):
            for n, v in zip(names, qa):
                robot.set_joint(n, v)

        def pfk(qa):
            set_q(qa)
            robot.update_kinematics()
            return robot.get_T_world_frame(FRAME_URDF)[:3, 3].copy()
        return placo, robot, set_q, pfk

    def placo_peer():
        placo, robot, set_q, pfk = placo_robot()
        set_q(q_urdf)

        def fk():
            robot.update_kinematics()
            return robot.get_T_world_frame(FRAME_URDF)

        def jac():
            robot.update_kinematics()
            return robot.frame_jacobian(FRAME_URDF, "local_world_aligned")
        solver = placo.KinematicsSolver(robot)
        solver.mask_fbase(True)
        task = solver.add_position_task(FRAME_URDF, np.zeros(3))

        def solve(t):
            set_q(np.zeros(len(names)))
            robot.update_kinematics()
            task.target_world = t
            for _ in range(MAX_ITERATIONS):
                solver.solve(True)
                robot.update_kinematics()
                if np.linalg.norm(robot.get_T_world_frame(FRAME_URDF)[:3, 3] - t) <= TOL:
                    break
            return np.array([robot.get_joint(n) for n in names])
        return {"arm": "urdf", "fk_us": _per_call(fk, number, repeat), "jacobian_us": _per_call(jac, number, repeat),
                **_ik_figures(solve, pfk, targets_urdf, lower, upper, reps),
                "note": "fk: update_kinematics + get_T_world_frame; IK: position task, solve(True) iterated to 1 um"}

    def lerobot_peer():
        from lerobot.model.kinematics import RobotKinematics
        import placo  # noqa: F401  (LeRobot's class imports it)
        kin = RobotKinematics(urdf, FRAME_URDF, joint_names=names)
        _, _, _, pfk = placo_robot()
        deg = np.rad2deg(q_urdf)
        zero = np.zeros(len(names))

        def solve(t):
            T = np.eye(4)
            T[:3, 3] = t
            return np.deg2rad(kin.inverse_kinematics(zero, T, orientation_weight=0.0))
        return {"arm": "urdf", "fk_us": _per_call(lambda: kin.forward_kinematics(deg), number, repeat),
                "jacobian_us": None, **_ik_figures(solve, pfk, targets_urdf, lower, upper, reps),
                "note": "lerobot.model.kinematics.RobotKinematics (placo): one inverse_kinematics call is one soft "
                        "QP step, from the zero pose; the PyPI release has no compute_frame_jacobian"}

    def mink_peer():
        import mink
        import mujoco
        model = mujoco.MjModel.from_xml_path(mjcf_robot)
        adr = np.array([model.jnt_qposadr[model.joint(n).id] for n in arm_mjcf.joint_names])
        config = mink.Configuration(model)
        task = mink.FrameTask(FRAME_MJCF, "site", position_cost=1.0, orientation_cost=0.0)
        limits = [mink.ConfigurationLimit(model)]
        dt = 1.0

        def solve(t):
            config.update(np.zeros(model.nq))
            task.set_target(mink.SE3.from_translation(t))
            for _ in range(MAX_ITERATIONS):
                v = mink.solve_ik(config, [task], dt, "daqp", damping=1e-9, limits=limits)
                config.integrate_inplace(v, dt)
                if np.linalg.norm(config.get_transform_frame_to_world(FRAME_MJCF, "site").translation() - t) <= TOL:
                    break
            return config.q[adr].copy()

        def mfk(qa):
            qq = np.zeros(model.nq)
            qq[adr] = qa
            config.update(qq)
            return config.get_transform_frame_to_world(FRAME_MJCF, "site").translation()
        return {"arm": "mjcf", "fk_us": None, "jacobian_us": None,
                **_ik_figures(solve, mfk, targets_mjcf, arm_mjcf.lower, arm_mjcf.upper, reps),
                "note": "IK only (its FK is MuJoCo's): FrameTask position, solve_ik (daqp) + integrate_inplace "
                        "iterated to 1 um on the embedded MJCF, ConfigurationLimit"}

    def ikpy_peer():
        import warnings
        import ikpy.chain
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            chain = ikpy.chain.Chain.from_urdf_file(urdf, base_elements=["base_link"], last_link_vector=None)
        active = [link.name in names for link in chain.links]
        chain.active_links_mask = np.array(active)
        pos = [i for i, a in enumerate(active) if a]
        full = np.zeros(len(chain.links))
        full[pos] = q_urdf

        def fk():
            return chain.forward_kinematics(full)

        def solve(t):
            return chain.inverse_kinematics(t, initial_position=np.zeros(len(chain.links)))[pos]

        def ifk(qa):
            qq = np.zeros(len(chain.links))
            qq[pos] = qa
            return chain.forward_kinematics(qq)[:3, 3]
        return {"arm": "urdf", "fk_us": _per_call(fk, max(number // 20, 10), repeat), "jacobian_us": None,
                **_ik_figures(solve, ifk, targets_urdf, lower, upper, 1),
                "note": "fk: Chain.forward_kinematics of the URDF chain; IK: Chain.inverse_kinematics (scipy); "
                        "no Jacobian API"}

    guarded("mujoco", "mujoco", mujoco_peer)
    guarded("pin", "pin", pin_peer)
    guarded("placo", "placo", placo_peer)
    guarded("lerobot_placo_one_step", "lerobot", lerobot_peer)
    guarded("mink", "mink", mink_peer)
    guarded("ikpy", "ikpy", ikpy_peer)
    return out
