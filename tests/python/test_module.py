"""armkin's Python API (src/python/module.cpp): shapes, dtypes, errors, batches against loops,
FK against MuJoCo and against the CLI's fk-diff."""
import json
import threading
import tracemalloc

import numpy as np
import pytest

import armkin
from conftest import run_cli


def test_load_default_so101(arm):
    assert arm.n == 5
    assert arm.joint_names == ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"]
    assert arm.lower.shape == (5,) and arm.upper.shape == (5,)
    assert np.all(arm.lower < arm.upper)
    assert arm.end_frame == "gripperframe"
    assert arm.model_path.endswith("so101/scene.xml")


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


def test_fk_batch_non_finite_names_the_entry(arm):
    Q = arm.random_poses(10)
    Q[7, 3] = np.inf
    with pytest.raises(ValueError, match=r"^q\[7, 3\] is inf; joint coordinates must be finite$"):
        arm.fk(Q)
    with pytest.raises(ValueError, match=r"^q\[7, 3\] is inf"):
        arm.jacobian(Q)


def test_fk_batch_equals_loop_bit_for_bit(arm):
    Q = arm.random_poses(5000, seed=11)  # above the parallel threshold
    P, R = arm.fk(Q)
    assert P.shape == (5000, 3) and R.shape == (5000, 3, 3)
    for k in range(0, 5000, 7):
        p, r = arm.fk(Q[k])
        assert np.array_equal(P[k], p) and np.array_equal(R[k], r)
    for threads in (1, 2, 3):
        P2, R2 = arm.fk(Q, threads=threads)
        assert np.array_equal(P2, P) and np.array_equal(R2, R)
    # Non-contiguous and other-dtype batches are converted, then give the same bits.
    P3, _ = arm.fk(np.asfortranarray(Q))
    assert np.array_equal(P3, P)
    empty_P, empty_R = arm.fk(np.zeros((0, 5)))
    assert empty_P.shape == (0, 3) and empty_R.shape == (0, 3, 3)
    with pytest.raises(ValueError, match="thread count 0 is not valid; use 1 or more"):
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


def test_fk_agrees_with_mujoco_and_with_the_cli_fk_diff(arm):
    poses = 300
    code, out, err = run_cli("fk-diff", "--poses", str(poses), "--json")
    assert code == 0, err
    cli = json.loads(out)
    Q = arm.random_poses(poses, seed=1)  # the poses fk-diff draws for seed 1
    P, R = arm.fk(Q)
    gaps = []
    for k in range(poses):
        p_mj, R_mj = arm.mujoco_fk(Q[k])
        gaps.append(np.sqrt(np.sum((P[k] - p_mj) ** 2)))
        assert np.max(np.abs(R[k] - R_mj)) <= cli["worst_rotation"]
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


def test_ik_single(arm):
    q_true = arm.random_poses(1, seed=9)[0]
    target = arm.fk(q_true)[0]
    s = arm.ik(target)
    assert isinstance(s, armkin.IkSolution)
    assert s.status == armkin.IkStatus.SOLVED and s.ok
    assert s.residual <= 1e-9 and s.q.shape == (5,)
    assert np.linalg.norm(arm.fk(s.q)[0] - target) == pytest.approx(s.residual, abs=1e-15)
    assert np.all(s.q >= arm.lower) and np.all(s.q <= arm.upper)
    loose = arm.ik(target, tol=1e-6)
    assert loose.ok and loose.residual <= 1e-6 and loose.iterations <= s.iterations
    d = arm.ik(target, method="dls")
    assert d.ok and d.residual <= 1e-4
    # Seeded from the true pose, the solver stays there.
    seeded = arm.ik(target, q0=q_true)
    assert seeded.ok and np.max(np.abs(seeded.q - q_true)) < 1e-6
    # A far target: not solved, and said so.
    far = arm.ik([2.0, 0.0, 0.0])
    assert not far.ok and far.status in (armkin.IkStatus.UNREACHABLE, armkin.IkStatus.NOT_CONVERGED)
    assert far.residual > 1.0


def test_ik_direction_and_usable(arm):
    q_true = arm.random_poses(1, seed=4)[0]
    p, R = arm.fk(q_true)
    s = arm.ik(p, direction=R[:, 2])
    assert s.ok and s.residual_rad <= 1e-9
    assert np.dot(arm.fk(s.q)[1][:, 2], R[:, 2]) == pytest.approx(1.0, abs=1e-12)
    s2 = arm.ik(p, direction=("x", R[:, 0]))
    assert s2.ok
    below = arm.ik([0.2, 0.0, -0.05], usable=True)
    assert below.status == armkin.IkStatus.UNREACHABLE
    above_target = p if p[2] > 0.05 else np.array([0.2, 0.0, 0.15])
    above = arm.ik(above_target, usable=True)
    assert above.ok
    both = arm.ik(np.array([[0.2, 0.0, -0.05], above_target]), usable=True)
    assert both.status[0] == int(armkin.IkStatus.UNREACHABLE) and both.ok[1] and not both.ok[0]
    assert np.array_equal(both.q[1], above.q)


@pytest.mark.parametrize("kwargs, message", [
    (dict(method="newton"), "unknown IK method 'newton'; methods: default, dls"),
    (dict(tol=-1.0), "tol must be a finite number > 0 (m), got -1.0"),
    (dict(direction=[0, 0, 0]), "direction must not be the zero vector"),
    (dict(direction=("w", [0, 0, 1])), "unknown direction axis 'w'; axes: x, y, z"),
    (dict(q0=[0, 0, 0, 0, 10]), "q0 wrist_roll = 10.0 is outside its limits"),
    (dict(q0=[0, 0, 0]), "q0 must have shape (5,), got (3,)"),
])
def test_ik_bad_input(arm, kwargs, message):
    with pytest.raises(ValueError) as e:
        arm.ik([0.2, 0, 0.1], **kwargs)
    assert str(e.value).startswith(message)
    with pytest.raises(ValueError, match=r"^target\[1\] is nan"):
        arm.ik([0.2, float("nan"), 0.1])


def test_ik_batch_equals_loop(arm):
    targets = arm.fk(arm.random_poses(64, seed=21))[0]
    b = arm.ik(targets, tol=1e-6)
    assert isinstance(b, armkin.IkBatchSolution)
    assert b.q.shape == (64, 5) and b.status.shape == (64,) and b.ok.dtype == np.bool_
    assert b.ok.all()
    for k in range(64):
        s = arm.ik(targets[k], tol=1e-6)
        assert np.array_equal(s.q, b.q[k]) and s.residual == b.residual[k]
        assert s.iterations == b.iterations[k] and int(s.status) == b.status[k]
    seeded = arm.ik(targets[:4], q0=arm.random_poses(4, seed=21))
    assert seeded.ok.all()
    with pytest.raises(ValueError, match=r"target must have shape \(3,\) or \(N, 3\), got \(4, 2\)"):
        arm.ik(np.zeros((4, 2)))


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
