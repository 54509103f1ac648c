"""Arm.ik (src/python/arm_ik.cpp): one target and batches, directions, the floor, and bad input in
the CLI's words."""
import numpy as np
import pytest

import armkin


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
    (dict(direction=("w", [0, 0, 1])), "unknown axis 'w' in direction; axes: x, y, z"),
    (dict(q0=[0, 0, 0, 0, 10]), "q0 wrist_roll = 10 is outside its limits"),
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
