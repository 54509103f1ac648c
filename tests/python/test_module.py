"""armkin's Python API (src/python/module.cpp, arm.cpp, arm_binding.cpp): shapes, dtypes, errors, batches against loops,
FK against MuJoCo and against the CLI's fk-diff."""
import json
import os
import subprocess
import sys
import textwrap
import threading
import tracemalloc

import numpy as np
import pytest

import armkin
from armkin.lerobot import RobotKinematics
from conftest import SANITIZED, run_cli


def test_load_default_so101(arm):
    assert arm.n == 5
    assert arm.joint_names == ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"]
    assert arm.lower.shape == (5,) and arm.upper.shape == (5,)
    assert np.all(arm.lower < arm.upper)
    assert arm.end_frame == "gripperframe"
    assert arm.model_path.endswith("so101/scene.xml")


def test_arm_with_no_path_is_load_with_no_path(arm):
    # Both find the embedded model as the package does (armkin.default_model_path), from a build
    # tree and from an installed package alike, not relative to the interpreter.
    for made in (armkin.Arm(), armkin.Arm(None, site="gripperframe"), armkin.load()):
        assert made.model_path == arm.model_path == armkin.default_model_path()
        q = made.random_poses(3, seed=2)
        assert np.array_equal(made.fk(q)[0], arm.fk(q)[0])


def test_repr_says_what_was_loaded_and_loads_it_again(arm):
    # The repr is the call that made the arm: evaluated again, it gives the same chain.
    for made in (arm, armkin.load(body="gripper"), armkin.load(joints=["wrist_roll", "shoulder_pan"])):
        text = repr(made)
        assert text.startswith("armkin.Arm(") and repr(made.model_path) in text
        again = eval(text, {"armkin": armkin})
        assert again.joint_names == made.joint_names and again.end_frame == made.end_frame
        q = made.random_poses(2, seed=3)
        assert np.array_equal(again.fk(q)[0], made.fk(q)[0])
    assert "body='gripper'" in repr(armkin.load(body="gripper"))


def test_fk_single_shapes_and_input_kinds(arm):
    p, R = arm.fk([0] * 5)
    assert p.shape == (3,) and R.shape == (3, 3) and p.dtype == np.float64
    # A rotation matrix: orthonormal to rounding.
    assert np.max(np.abs(R @ R.T - np.eye(3))) < 1e-15
    q = arm.random_poses(1, seed=3)[0]
    p_ref, R_ref = arm.fk(q)
    for same in (list(q), tuple(q), q.astype(np.longdouble), np.asfortranarray(q), q[::-1].copy()[::-1]):
        p2, R2 = arm.fk(same)
        assert np.array_equal(p2, p_ref) and np.array_equal(R2, R_ref)
    # Integers and float32 are converted exactly.
    assert np.array_equal(arm.fk(np.zeros(5, dtype=np.int32))[0], arm.fk(np.zeros(5))[0])
    q32 = q.astype(np.float32)
    assert np.array_equal(arm.fk(q32)[0], arm.fk(q32.astype(np.float64))[0])


@pytest.mark.parametrize("bad, message", [
    (np.zeros(3), "q must have shape (5,) or (N, 5), got (3,)"),
    (np.zeros((2, 3, 5)), "q must have shape (5,) or (N, 5), got (2, 3, 5)"),
    (np.zeros((4, 6)), "q must have shape (5,) or (N, 5), got (4, 6)"),
    (np.zeros(5, dtype=complex), "q is complex (complex128); armkin takes real numbers and will not drop the imaginary part"),
    (["a"] * 5, "q has dtype <U1; armkin takes real numbers (converted to float64)"),
    ([0, 0, float("nan"), 0, 0], "q[2] is nan; joint coordinates must be finite"),
])
def test_fk_bad_input_is_value_error(arm, bad, message):
    with pytest.raises(ValueError) as e:
        arm.fk(bad)
    assert str(e.value) == message


# Arm.fk takes a fast path (no pybind11 in the call) for one positional q that is a C-contiguous
# float64 array, or a list or tuple of floats (or ints within 2^53); every other call goes through
# the pybind11 binding, which a keyword argument always reaches. Both must give the same bits.
def test_fk_arguments_and_signature(arm):
    import inspect
    q = arm.random_poses(1, seed=5)[0]
    p, _ = arm.fk(q)
    for call in (lambda: arm.fk(q, None), lambda: arm.fk(q, threads=None), lambda: arm.fk(q, 1),
                 lambda: armkin.Arm.fk(arm, q), lambda: arm.fk(q=q)):
        assert np.array_equal(call()[0], p)
    # The batch's thread argument is checked as before.
    with pytest.raises(ValueError, match="threads must be from 1 to 64, got 65"):
        arm.fk(np.zeros((5000, 5)), threads=65)
    with pytest.raises(TypeError):
        arm.fk()
    with pytest.raises(TypeError):
        arm.fk(q, None, None)
    with pytest.raises(TypeError):
        arm.fk(q, nope=1)
    with pytest.raises(TypeError):
        armkin.Arm.fk(None, q)
    assert list(inspect.signature(armkin.Arm.fk).parameters) == ["self", "q", "threads"]
    assert inspect.signature(arm.fk).parameters["threads"].default is None


def test_fk_single_poses_from_two_threads(arm):
    import threading
    Q = arm.random_poses(2000, seed=9)
    expected = [arm.fk(q=q) for q in Q]
    bad = []

    def work(offset):
        for k in range(len(Q)):
            j = (k + offset) % len(Q)
            p, R = arm.fk(Q[j])
            if not (np.array_equal(p, expected[j][0]) and np.array_equal(R, expected[j][1])):
                bad.append(j)

    threads = [threading.Thread(target=work, args=(i * 1000,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert bad == []


def test_fk_batch_non_finite_names_the_entry(arm):
    Q = arm.random_poses(10)
    Q[7, 3] = np.inf
    with pytest.raises(ValueError, match=r"^q\[7, 3\] is inf; joint coordinates must be finite$"):
        arm.fk(Q)
    with pytest.raises(ValueError, match=r"^q\[7, 3\] is inf"):
        arm.jacobian(Q)


def test_fk_batch_within_bound_of_loop(arm):
    # The batch kernel (FMA, its own sine) is within 5e-16 m of the single call, 1e-15 per
    # rotation entry; its own bits do not depend on the thread count.
    Q = arm.random_poses(5000, seed=11)  # above the parallel threshold
    P, R = arm.fk(Q)
    assert P.shape == (5000, 3) and R.shape == (5000, 3, 3)
    for k in range(0, 5000, 7):
        p, r = arm.fk(Q[k])
        assert np.linalg.norm(P[k] - p) <= 5e-16 and np.max(np.abs(R[k] - r)) <= 1e-15
    for threads in (1, 2, 3):
        P2, R2 = arm.fk(Q, threads=threads)
        assert np.array_equal(P2, P) and np.array_equal(R2, R)
    # Non-contiguous and other-dtype batches are converted, then give the same bits.
    P3, _ = arm.fk(np.asfortranarray(Q))
    assert np.array_equal(P3, P)
    empty_P, empty_R = arm.fk(np.zeros((0, 5)))
    assert empty_P.shape == (0, 3) and empty_R.shape == (0, 3, 3)
    with pytest.raises(ValueError, match="^threads must be from 1 to 64, got 0$"):
        arm.fk(Q, threads=0)


def test_fk_batch_reads_c_contiguous_float64_in_place(arm):
    N = 100_000
    Q = arm.random_poses(N, seed=2)
    outputs = N * 12 * 8  # P and R
    for q, copies in ((Q, 0), (np.asfortranarray(Q), 1)):
        arm.fk(q[:10])
        tracemalloc.start()
        arm.fk(q)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        # A copy of the input would add N * 5 * 8 bytes to the peak.
        assert outputs <= peak < outputs + (copies + 0.5) * N * 5 * 8, (copies, peak)


@pytest.mark.parametrize("value", [np.inf, -np.inf, np.nan, -np.nan])
def test_batch_non_finite_found_in_any_block(arm, value):
    # The batch checks its input block by block on its threads, eight entries at a time: the
    # first bad entry is named wherever it is, and the largest finite numbers pass.
    Q = arm.random_poses(300_001, seed=4)
    Q[5, :] = [np.finfo(float).max, -np.finfo(float).max, np.finfo(float).tiny, 5e-324, -0.0]
    arm.fk(Q)  # no error
    for at in ((299_999, 4), (300_000, 0), (123_457, 2), (8, 1)):
        bad = Q.copy()
        bad[at] = value
        bad[at[0] + 1:, 0] = np.inf  # a later bad entry is not the one named
        word = ("-" if np.signbit(value) else "") + ("nan" if np.isnan(value) else "inf")
        for threads in (1, 2):
            with pytest.raises(ValueError, match=rf"^q\[{at[0]}, {at[1]}\] is {word}; joint coordinates must be finite$"):
                arm.fk(bad, threads=threads)
        with pytest.raises(ValueError, match=rf"^q\[{at[0]}, {at[1]}\] is {word}"):
            arm.jacobian(bad[:at[0] + 2])


def test_fk_agrees_with_mujoco_and_with_the_cli_fk_diff(arm):
    poses = 300
    code, out, err = run_cli("fk-diff", "--poses", str(poses), "--json")
    assert code == 0, err
    cli = json.loads(out)
    Q = arm.random_poses(poses, seed=1)  # the poses fk-diff draws for seed 1
    # fk-diff runs the single-pose kernel: so do these calls. The batch (its own kernel, with
    # FMA) is within 1e-15 m of MuJoCo too, but its worst pose need not be the same one.
    P_batch, _ = arm.fk(Q)
    gaps = []
    for k in range(poses):
        p, r = arm.fk(Q[k])
        p_mj, R_mj = arm.mujoco_fk(Q[k])
        gaps.append(np.sqrt(np.sum((p - p_mj) ** 2)))
        assert np.max(np.abs(r - R_mj)) <= cli["worst_rotation"]
        assert np.sqrt(np.sum((P_batch[k] - p_mj) ** 2)) < 1e-15
    assert int(np.argmax(gaps)) == cli["worst_position_pose"]
    assert max(gaps) == pytest.approx(cli["worst_position_m"], rel=1e-12, abs=0)
    assert 0 < max(gaps) < 1e-15


def test_jacobian_shapes_batch_and_finite_differences(arm):
    Q = arm.random_poses(300, seed=5)
    Jb = arm.jacobian(Q)
    assert Jb.shape == (300, 6, 5)
    for k in range(300):
        assert np.array_equal(arm.jacobian(Q[k]), Jb[k])
    assert np.array_equal(arm.jacobian(Q, threads=2), Jb)
    q = Q[0]
    h = 1e-6
    fd = np.empty((3, 5))
    for c in range(5):
        dq = np.zeros(5)
        dq[c] = h
        fd[:, c] = (arm.fk(q + dq)[0] - arm.fk(q - dq)[0]) / (2 * h)
    assert np.max(np.abs(fd - Jb[0, :3])) < 1e-8
    # Every joint of the SO-101 is a hinge: the angular rows are the world joint axes (unit).
    assert np.allclose(np.linalg.norm(Jb[0, 3:], axis=0), 1.0, atol=1e-15)


def test_model_errors_carry_the_cli_message(tmp_path):
    code, _, err = run_cli("fk-diff", "--model", "no/such.xml")
    assert code == 2
    with pytest.raises(armkin.ModelError) as e:
        armkin.load("no/such.xml")
    assert "armkin: error: " + str(e.value) == err.strip()
    assert isinstance(e.value, ValueError)
    code, _, err = run_cli("fk-diff", "--site", "tip")
    with pytest.raises(armkin.ModelError) as e:
        armkin.load(site="tip")
    assert "armkin: error: " + str(e.value) == err.strip()
    assert "gripperframe" in str(e.value)
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body></mujoco>")
    with pytest.raises(armkin.ModelError, match="looks like MJCF but is not well-formed XML"):
        armkin.load(bad)
    bad.write_text("<mujoco><worldbody><body><geom type='nope'/></body></worldbody></mujoco>")
    with pytest.raises(armkin.ModelError, match="MuJoCo rejected model"):
        armkin.load(bad)
    with pytest.raises(armkin.ModelError, match="joint"):
        armkin.load(joints=["elbow"])


def test_joint_subset_and_body_end_frame():
    arm = armkin.load(joints=["shoulder_lift", "elbow_flex"], body="lower_arm")
    assert arm.n == 2 and arm.joint_names == ["shoulder_lift", "elbow_flex"] and arm.end_frame == "lower_arm"
    assert arm.fk([0.1, 0.2])[0].shape == (3,)


def test_batches_from_two_python_threads(arm):
    Q = arm.random_poses(20000, seed=8)
    expected = arm.fk(Q)[0]
    results = [None, None]

    def work(i):
        results[i] = arm.fk(Q, threads=2)[0]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, expected) for r in results)


def test_docstrings_give_shapes_units_and_statuses(arm):
    load_doc = armkin.load.__doc__
    for text in ("MJCF", "(n,)", "(N, 3)", "ModelError", "rad"):
        assert text in load_doc
    ik_doc = armkin.Arm.ik.__doc__
    for text in ("(3,)", "(N, 3)", "m", "SOLVED", "NOT_CONVERGED", "UNREACHABLE", "INVALID_INPUT", "residual"):
        assert text in ik_doc
    fk_doc = armkin.Arm.fk.__doc__
    for text in ("(N, 3, 3)", "GIL", "float64", "ValueError"):
        assert text in fk_doc


# ---------------------------------------------------------------------------------- issue 27

def in_a_child(code, timeout=120):
    """Runs code in a fresh interpreter on this module, so that a crash or a hang fails this test
    instead of killing or stopping pytest. Returns (exit code, stdout, stderr)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    try:
        p = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"the child did not return within {timeout} s (a hang)")
    return p.returncode, p.stdout, p.stderr


URDF_ARM = """<robot name="r">
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" {type}><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1" rpy="{rpy}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


@pytest.mark.parametrize("type_attribute, message", [
    ('type="Revolute"', 'joint \'j1\' has type "Revolute", which is not a URDF joint type; use revolute, continuous, '
                        'prismatic, fixed or planar (types are lower case)'),
    ('type="banana"', 'joint \'j1\' has type "banana", which is not a URDF joint type'),
    ('type="ball"', 'has type "ball"'),
    ('type="spherical"', 'has type "spherical"'),
    ('type=""', 'has type ""'),
    ('', "joint 'j1' has no type; use revolute"),
    ('type="floating"', "joint 'j1' is floating"),
])
def test_unknown_urdf_joint_type_is_model_error_not_a_crash(tmp_path, type_attribute, message):
    path = tmp_path / "arm.urdf"
    path.write_text(URDF_ARM.format(type=type_attribute, rpy="0 0 0"))
    # MuJoCo 2.2.2 used to kill the interpreter here (SIGSEGV).
    code, out, err = in_a_child(f"""
        import armkin
        from armkin.lerobot import RobotKinematics
        for load in (lambda: armkin.load({str(path)!r}, body="l1"), lambda: RobotKinematics({str(path)!r}, "l1")):
            try:
                load()
                print("loaded")
            except armkin.ModelError as e:
                print(type(e).__name__, isinstance(e, ValueError), e)
        """)
    assert code == 0, err
    lines = out.splitlines()
    assert len(lines) == 2, out
    for line in lines:
        assert line.startswith("ModelError True model '" + str(path) + "' line 4: "), line
        assert message in line
    assert err == ""
    # The CLI's line is the same.
    cli_code, _, cli_err = run_cli("fk-diff", "--model", str(path), "--body", "l1")
    assert cli_code == 2 and cli_err == "armkin: error: " + lines[0][len("ModelError True "):] + "\n"


def test_non_finite_model_text_is_model_error(tmp_path):
    # MuJoCo 2.2.2 reads a vector whose first entry is nan as zeros: this link offset was (0, 0, 0).
    mjcf = tmp_path / "arm.xml"
    mjcf.write_text("<mujoco><worldbody><body name='l1' pos='nan -0.028 0'><joint name='j1'/><geom size='0.02'/>"
                    "<site name='tip'/></body></worldbody></mujoco>")
    with pytest.raises(armkin.ModelError) as e:
        armkin.load(mjcf, site="tip")
    assert str(e.value) == (f"model '{mjcf}' line 1: body 'l1' pos is not finite (\"nan -0.028 0\", entry 1 is nan); "
                            "every number in a model file must be finite")
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(URDF_ARM.format(type='type="revolute"', rpy="NaN 0.3 0"))
    for load in (lambda: armkin.load(urdf, body="l1"), lambda: RobotKinematics(urdf, "l1")):
        with pytest.raises(armkin.ModelError, match=r"line 4: joint 'j1' origin rpy is not finite \(\"NaN 0.3 0\", entry 1 is NaN\)"):
            load()
    part = tmp_path / "part.xml"
    part.write_text("<mujoco><body name='l2'><joint name='j2' range='-1 inf' limited='true'/><geom size='0.02'/>"
                    "<site name='tip'/></body></mujoco>")
    main = tmp_path / "main.xml"
    main.write_text("<mujoco><worldbody><body name='l1'><joint name='j1'/><geom size='0.02'/><include file='part.xml'/>"
                    "</body></worldbody></mujoco>")
    with pytest.raises(armkin.ModelError, match=r"included file 'part.xml' line 1: joint 'j2' range is not finite"):
        armkin.load(main, site="tip")
    # A name that reads like a number is a name.
    mjcf.write_text("<mujoco><worldbody><body name='nan'><joint name='inf'/><geom size='0.02'/>"
                    "<site name='Infinity' pos='0.1 0 0'/></body></worldbody></mujoco>")
    assert armkin.load(mjcf, site="Infinity").joint_names == ["inf"]


@pytest.mark.parametrize("threads", [0, -1, 65, 400, 10**6, 10**30, -10**30])
def test_thread_counts_outside_1_to_64_are_value_errors(arm, threads):
    Q = arm.random_poses(5000, seed=4)
    message = f"^threads must be from 1 to 64, got {threads}$"  # the CLI's --threads words
    with pytest.raises(ValueError, match=message):
        arm.fk(Q, threads=threads)
    with pytest.raises(ValueError, match=message):
        arm.jacobian(Q, threads=threads)
    P, _ = arm.fk(Q)
    with pytest.raises(ValueError, match=message):
        arm.ik(P[:10], threads=threads)


def test_thread_count_types_and_the_largest(arm):
    Q = arm.random_poses(5000, seed=4)
    P, R = arm.fk(Q, threads=1)
    for threads in (64, np.int64(64), np.int32(3), True):
        P2, R2 = arm.fk(Q, threads=threads)
        assert np.array_equal(P2, P) and np.array_equal(R2, R)
    for threads in (2.0, "2", [2]):
        with pytest.raises(TypeError):
            arm.fk(Q, threads=threads)


def test_threads_10_to_the_6_returns_at_once():
    # This grew past 4 GB and never returned.
    code, out, err = in_a_child("""
        import armkin
        arm = armkin.load()
        Q = arm.random_poses(5000)
        for call in (arm.fk, arm.jacobian):
            try:
                call(Q, threads=10**6)
            except ValueError as e:
                print(e)
        """, timeout=60)
    assert code == 0, err
    assert out == "threads must be from 1 to 64, got 1000000\n" * 2


@pytest.mark.skipif(SANITIZED, reason="sanitizers reserve terabytes of address space: no limit can be set")
def test_threads_that_do_not_start_are_a_value_error_not_a_hang():
    # With an address-space limit too small for 64 thread stacks, the pool's error path used to
    # wait forever in pthread_cond_destroy while the workers it had started waited for work.
    code, out, err = in_a_child("""
        import resource
        import armkin
        arm = armkin.load()
        Q = arm.random_poses(5000)
        P, _ = arm.fk(Q)
        with open("/proc/self/status") as f:
            vm = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmSize:"))
        limit = vm + (48 << 20)
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        for call, x in ((arm.fk, Q), (arm.jacobian, Q), (arm.ik, P[:100])):
            try:
                call(x, threads=64)
                print("ran")
            except ValueError as e:
                print(type(e).__name__, e)
        """, timeout=120)
    assert code == 0, err
    lines = out.splitlines()
    assert len(lines) == 3, out
    if lines == ["ran"] * 3:
        pytest.skip("64 threads fit in 48 MB more address space here")
    for line in lines:
        assert line.startswith("ValueError cannot set up a batch on 64 threads (thread "), line
        assert line.endswith("); use fewer threads"), line
