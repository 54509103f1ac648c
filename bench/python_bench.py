"""Speed of armkin from Python on the SO-101, beside the bare call of the binding libraries,
MuJoCo's own FK from Python, the pure-NumPy lesson-style FK, and the Python peers (`peers`:
mujoco, pin, placo, LeRobot's class, mink, ikpy; bench/python_peers.py says how each is timed).

    PYTHONPATH=build/python .venv/bin/python bench/python_bench.py [--quick] [--json]

The bare calls are the probe modules of bench/ (armkin_probe_pybind11, armkin_probe_nanobind:
a float64 array in, a (3,) and a (3, 3) array out, no kinematics), built into build/bench/probes
(or ARMKIN_PROBE_DIR); without them their figures are null. mujoco_fk_us is one pose through the
mujoco package on the same model: data.qpos set, mujoco.mj_kinematics, data.site_xpos and
data.site_xmat of the end site read (views, not copies).

Per-call figures are the median over repetitions of the mean time of a block of calls
(time.perf_counter around timeit's loop), after a warm-up; batch figures are the median wall
time of whole calls, output arrays included. IK is timed target by target (the mean of a few
solves of each) and reported as the median over targets, as `armkin bench` does. The machine's
load average is recorded at the start and at the end: other processes on the cores slow every
figure, the batch ones most.
"""
import argparse
import json
import os
import platform
import statistics
import sys
import time
import timeit

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "python"))

import armkin  # noqa: E402
import numpy_fk  # noqa: E402
import python_peers  # noqa: E402

MAKERS_URDF = os.path.join(HERE, "..", "..", "shared", "models", "so-arm100", "so101_new_calib.urdf")
MJCF_ROBOT = os.path.join(HERE, "..", "models", "so101", "so101.xml")

PROBE_DIR = os.environ.get("ARMKIN_PROBE_DIR", os.path.join(HERE, "..", "build", "bench", "probes"))
CHOSEN = "pybind11"  # the binding library of armkin._armkin

TARGETS = {  # the issues' targets
    "fk_us": ("<=", 0.8),
    "fk_batch_poses_per_s_2": (">=", 40e6),
    "ik_us": ("<=", 2.5),
    "numpy_single_ratio": (">=", 50.0),
    "fk_over_bare_call": ("<=", 1.3),  # arm.fk against the chosen library's bare call
    "mujoco_fk_ratio": (">=", 3.0),  # mujoco_fk_us / fk_us
    "peer_fk_ratio": (">=", 3.0),  # the fastest Python peer's FK / arm.fk
    "peer_ik_ratio": (">=", 10.0),  # the fastest converged peer IK / arm.ik, at a solved fraction <= armkin's
    "python_batch_vs_cpp": (">=", 0.9),  # arm.fk(Q) over the C++ batch, N poses, 2 threads (#29)
}


def probe(library):
    """The bare_call of bench/probe_<library>.cpp, or None when it was not built."""
    if not os.path.isdir(PROBE_DIR):
        return None
    sys.path.insert(0, PROBE_DIR)
    try:
        return __import__(f"armkin_probe_{library}").bare_call
    except ImportError:
        return None
    finally:
        sys.path.remove(PROBE_DIR)


def mujoco_fk(arm, q):
    """One pose of MuJoCo's FK from Python: set qpos, mj_kinematics, read the site's arrays."""
    import mujoco
    m = mujoco.MjModel.from_xml_path(arm.model_path)
    d = mujoco.MjData(m)
    adr = np.array([m.jnt_qposadr[m.joint(name).id] for name in arm.joint_names])
    sid = m.site(arm.end_frame).id

    def call():
        d.qpos[adr] = q
        mujoco.mj_kinematics(m, d)
        return d.site_xpos[sid], d.site_xmat[sid]
    return call


def per_call(f, number, repeat):
    """Median over `repeat` blocks of the mean seconds per call of f."""
    f()
    return statistics.median(t / number for t in timeit.repeat(f, number=number, repeat=repeat))


def wall(f, repeat):
    f()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


ARMKIN_CLI = os.environ.get("ARMKIN_CLI", os.path.join(HERE, "..", "build", "bin", "armkin"))


def ik_us_and_solved(arm, targets, reps):
    """One IK's median time in us over the targets (each timed over reps calls), and the fraction solved."""
    times, solved = [], 0
    for t in targets:
        solved += arm.ik(t, tol=1e-6).ok
        t0 = time.perf_counter()
        for _ in range(reps):
            arm.ik(t, tol=1e-6)
        times.append((time.perf_counter() - t0) / reps)
    return statistics.median(times) * 1e6, solved / len(targets)


def cpp_batch_poses_per_s(n, seed):
    """The C++ batch FK's poses/s for n poses with the rotations, 2 threads (`armkin bench`'s
    batch_fk_rotations_poses_per_s_2; its per-call figures on the quick budget are not used), or
    None without the CLI (ARMKIN_CLI, default build/bin/armkin)."""
    import subprocess
    if not os.path.exists(ARMKIN_CLI):
        return None
    out = subprocess.run([ARMKIN_CLI, "bench", "--quick", "--json", "--seed", str(seed), "--batch-poses", str(n)],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["batch_fk_rotations_poses_per_s_2"]


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="tiny counts (for tests; figures are rough)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--batch", type=int, default=None, help="poses per batch (default 10^6)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    N = args.batch or (2000 if args.quick else 1_000_000)
    number, repeat = (200, 3) if args.quick else (20000, 15)
    n_targets, ik_reps = (10, 2) if args.quick else (200, 5)

    load_start = os.getloadavg()
    arm = armkin.load()
    geometry = arm.geometry()
    q = arm.random_poses(1, args.seed)[0]
    Q = arm.random_poses(N, args.seed)
    r = {"machine": {"cpu": cpu_model(), "cores": os.cpu_count(), "python": platform.python_version(),
                     "numpy": np.__version__, "executable": sys.executable},
         "model": arm.model_path, "seed": args.seed, "batch_poses": N, "quick": args.quick}

    for library in ("pybind11", "nanobind"):
        bare = probe(library)
        r[f"bare_call_{library}_us"] = per_call(lambda: bare(q), number, repeat) * 1e6 if bare else None
    r["binding"] = CHOSEN
    r["bare_call_us"] = r[f"bare_call_{CHOSEN}_us"]
    r["fk_us"] = per_call(lambda: arm.fk(q), number, repeat) * 1e6
    r["mujoco_fk_us"] = per_call(mujoco_fk(arm, q), number, repeat) * 1e6
    r["fk_over_bare_call"] = r["fk_us"] / r["bare_call_us"] if r["bare_call_us"] else None
    r["mujoco_fk_ratio"] = r["mujoco_fk_us"] / r["fk_us"]
    r["jacobian_us"] = per_call(lambda: arm.jacobian(q), number, repeat) * 1e6

    targets = arm.fk(arm.random_poses(n_targets, args.seed + 1))[0]
    r["ik_us"], r["ik_solved_fraction"] = ik_us_and_solved(arm, targets, ik_reps)

    batch_repeat = 3 if args.quick else 7
    for threads in (1, 2):
        r[f"fk_batch_poses_per_s_{threads}"] = N / wall(lambda: arm.fk(Q, threads=threads), batch_repeat)
    # arm.fk(Q) against the C++ batch on the same N and threads (#29), timed in this invocation,
    # in turns: this VM changes speed within seconds, so each round times the two within half a
    # second of each other, and the ratio is the median of the rounds' ratios.
    rounds = 1 if args.quick else 7
    python_rate, cpp_rate = [], []
    for _ in range(rounds):
        python_rate.append(N / wall(lambda: arm.fk(Q, threads=2), 3))
        cpp_rate.append(cpp_batch_poses_per_s(N, args.seed))
    if None in cpp_rate:
        r["cpp_fk_batch_poses_per_s_2"] = r["python_batch_vs_cpp"] = r["python_batch_vs_cpp_rounds"] = None
    else:
        r["cpp_fk_batch_poses_per_s_2"] = statistics.median(cpp_rate)
        r["python_batch_vs_cpp_rounds"] = [p / c for p, c in zip(python_rate, cpp_rate)]
        r["python_batch_vs_cpp"] = statistics.median(r["python_batch_vs_cpp_rounds"])
    r["jacobian_batch_poses_per_s_2"] = N / wall(lambda: arm.jacobian(Q, threads=2), batch_repeat)
    r["ik_batch_targets_per_s_2"] = n_targets * 10 / wall(
        lambda: arm.ik(np.tile(targets, (10, 1)), tol=1e-6, threads=2), 3)

    # The baseline: the lesson's FK in NumPy, one pose at a time and vectorised over the batch.
    r["numpy_fk_us"] = per_call(lambda: numpy_fk.fk(geometry, q), max(number // 50, 20), repeat) * 1e6
    r["numpy_batch_poses_per_s"] = N / wall(lambda: numpy_fk.fk_batch(geometry, Q), 3)
    r["numpy_single_ratio"] = r["numpy_fk_us"] / r["fk_us"]
    r["numpy_batch_ratio_2"] = r["fk_batch_poses_per_s_2"] / r["numpy_batch_poses_per_s"]

    try:
        from armkin import lerobot
        kin = lerobot.RobotKinematics(MAKERS_URDF)
        deg = np.zeros(len(kin.joint_names))
        pose = kin.forward_kinematics(deg)
        r["lerobot_fk_us"] = per_call(lambda: kin.forward_kinematics(deg), number // 4, repeat) * 1e6
        r["lerobot_ik_us"] = per_call(lambda: kin.inverse_kinematics(deg, pose), number // 20, repeat) * 1e6
    except (ImportError, ValueError, AttributeError) as e:
        r["lerobot_note"] = f"not measured: {e}"

    # The peers (bench/python_peers.py). The makers' URDF is another arm than the embedded MJCF
    # (tool frames up to 2 cm apart, other limits): armkin is measured on it too, with its own
    # pose and targets, and each peer is compared with armkin on the arm it reads.
    arm_urdf = armkin.load(MAKERS_URDF, body=python_peers.FRAME_URDF)
    q_urdf = arm_urdf.random_poses(1, args.seed)[0]
    targets_urdf = arm_urdf.fk(arm_urdf.random_poses(n_targets, args.seed + 1))[0]
    r["urdf_fk_us"] = per_call(lambda: arm_urdf.fk(q_urdf), number, repeat) * 1e6
    r["urdf_jacobian_us"] = per_call(lambda: arm_urdf.jacobian(q_urdf), number, repeat) * 1e6
    r["urdf_ik_us"], r["urdf_ik_solved_fraction"] = ik_us_and_solved(arm_urdf, targets_urdf, ik_reps)
    r["peers"] = python_peers.measure(arm_urdf, armkin.load(MJCF_ROBOT), MAKERS_URDF, MJCF_ROBOT, q_urdf, q, targets_urdf,
                                      targets, max(number // 4, 50), repeat, 1 if args.quick else 2)
    ours = {"urdf": (r["urdf_fk_us"], r["urdf_ik_us"], r["urdf_ik_solved_fraction"]),
            "mjcf": (r["fk_us"], r["ik_us"], r["ik_solved_fraction"])}
    # Per peer: its time over armkin's on the same arm. Converged IK only: LeRobot's one QP step
    # is a different task (docs/python.md).
    fk_ratios = {k: v["fk_us"] / ours[v["arm"]][0] for k, v in r["peers"].items() if v["fk_us"] is not None}
    ik_ratios = {k: v["ik_us"] / ours[v["arm"]][1] for k, v in r["peers"].items()
                 if v["ik_us"] is not None and k != "lerobot_placo_one_step"}
    r["peer_fk_fastest"] = min(fk_ratios, key=fk_ratios.get) if fk_ratios else None
    r["peer_fk_ratio"] = fk_ratios[r["peer_fk_fastest"]] if fk_ratios else None
    # pin's FK without reading its SE3's arrays (less work than arm.fk returns): the ratio beside.
    pin_pose = r["peers"].get("pin", {}).get("fk_pose_only_us")
    r["peer_fk_ratio_pin_pose_only"] = pin_pose / r["urdf_fk_us"] if pin_pose else None
    r["peer_ik_fastest"] = min(ik_ratios, key=ik_ratios.get) if ik_ratios else None
    fastest = r["peers"].get(r["peer_ik_fastest"])
    r["peer_ik_ratio"] = (ik_ratios[r["peer_ik_fastest"]]
                          if fastest and ours[fastest["arm"]][2] >= fastest["ik_solved_fraction"] else None)
    r["peers_missing"] = sorted(k for k, v in r["peers"].items() if v.get("note", "").startswith("missing"))

    load_end = os.getloadavg()
    r["machine"]["load_average_start"] = list(load_start)
    r["machine"]["load_average_end"] = list(load_end)
    r["targets"] = {}
    for key, (op, bound) in TARGETS.items():
        v = r[key]
        met = None if v is None else v <= bound if op == "<=" else v >= bound
        r["targets"][key] = {"target": f"{op} {bound:g}", "met": met}

    if args.json:
        print(json.dumps(r, indent=2))
        return
    m = r["machine"]
    print(f"python_bench: armkin from Python, SO-101 ({m['cpu']}, {m['cores']} cores, Python {m['python']}, "
          f"NumPy {m['numpy']})")
    print(f"  load average {load_start[0]:.2f} at the start, {load_end[0]:.2f} at the end; batch {N} poses")
    def us(v):
        return "not built" if v is None else f"{v:.3f} us"
    rows = [
        ("bare pybind11 call (float64 in, (3,) and (3,3) out)", us(r["bare_call_pybind11_us"]), ""),
        ("bare nanobind call (the same)", us(r["bare_call_nanobind_us"]), ""),
        ("arm.fk(q), one pose", f"{r['fk_us']:.3f} us", "fk_us"),
        (f"arm.fk(q) / bare {CHOSEN} call", "-" if r["fk_over_bare_call"] is None else f"{r['fk_over_bare_call']:.2f}x",
         "fk_over_bare_call"),
        ("MuJoCo from Python (qpos, mj_kinematics, site arrays)", f"{r['mujoco_fk_us']:.3f} us", ""),
        ("MuJoCo from Python / arm.fk(q)", f"{r['mujoco_fk_ratio']:.1f}x", "mujoco_fk_ratio"),
        ("arm.jacobian(q), one pose", f"{r['jacobian_us']:.3f} us", ""),
        (f"arm.ik(target, tol=1e-6), median of {n_targets}", f"{r['ik_us']:.3f} us", "ik_us"),
        ("arm.fk(Q), 1 thread", f"{r['fk_batch_poses_per_s_1'] / 1e6:.1f} M poses/s", ""),
        ("arm.fk(Q), 2 threads", f"{r['fk_batch_poses_per_s_2'] / 1e6:.1f} M poses/s", "fk_batch_poses_per_s_2"),
        ("arm.fk(Q), 2 threads / C++ batch (same N, threads)",
         "-" if r["python_batch_vs_cpp"] is None else f"{r['python_batch_vs_cpp']:.2f}x", "python_batch_vs_cpp"),
        ("arm.jacobian(Q), 2 threads", f"{r['jacobian_batch_poses_per_s_2'] / 1e6:.1f} M poses/s", ""),
        ("arm.ik(targets), 2 threads", f"{r['ik_batch_targets_per_s_2'] / 1e3:.0f} k targets/s", ""),
        ("pure-NumPy FK, one pose", f"{r['numpy_fk_us']:.1f} us", ""),
        ("pure-NumPy FK, vectorised", f"{r['numpy_batch_poses_per_s'] / 1e6:.2f} M poses/s", ""),
        ("armkin vs NumPy, one pose", f"{r['numpy_single_ratio']:.0f}x", "numpy_single_ratio"),
        ("armkin (2 threads) vs NumPy, vectorised", f"{r['numpy_batch_ratio_2']:.1f}x", ""),
    ]
    if "lerobot_fk_us" in r:
        rows += [("lerobot.RobotKinematics.forward_kinematics", f"{r['lerobot_fk_us']:.2f} us", ""),
                 ("lerobot.RobotKinematics.inverse_kinematics", f"{r['lerobot_ik_us']:.2f} us", "")]
    rows += [("arm.fk(q), one pose, the makers' URDF", f"{r['urdf_fk_us']:.3f} us", ""),
             ("arm.ik(target, tol=1e-6), the makers' URDF", f"{r['urdf_ik_us']:.3f} us {r['urdf_ik_solved_fraction']:.2f}",
              "")]
    for name, p in r["peers"].items():
        f = lambda v, u: "-" if v is None else f"{v:.2f} {u}"  # noqa: E731
        rows.append((f"peer {name} {p['version']} ({p['arm']}): fk / jacobian", f"{f(p['fk_us'], 'us')} / {f(p['jacobian_us'], 'us')}", ""))
        if p["ik_us"] is not None:
            rows.append((f"peer {name}: ik, solved 1 um / 0.1 mm",
                         f"{p['ik_us']:.1f} us {p['ik_solved_fraction']:.2f}/{p['ik_solved_fraction_0p1mm']:.2f}", ""))
    rows += [(f"fastest peer FK ({r['peer_fk_fastest']}) / arm.fk, same arm, p and R arrays", "-" if r["peer_fk_ratio"] is None else
              f"{r['peer_fk_ratio']:.1f}x", "peer_fk_ratio"),
             ("pin's FK, its SE3 alone (no arrays read) / arm.fk", "-" if r["peer_fk_ratio_pin_pose_only"] is None else
              f"{r['peer_fk_ratio_pin_pose_only']:.1f}x", ""),
             (f"fastest converged peer IK ({r['peer_ik_fastest']}) / arm.ik, same arm", "-" if r["peer_ik_ratio"] is None else
              f"{r['peer_ik_ratio']:.1f}x", "peer_ik_ratio")]
    for name, value, key in rows:
        verdict = ""
        if key:
            t = r["targets"][key]
            verdict = f"target {t['target']}: {'-' if t['met'] is None else 'met' if t['met'] else 'NOT met'}"
        print(f"  {name:<52} {value:>18}  {verdict}")


if __name__ == "__main__":
    main()
