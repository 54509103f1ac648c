"""Arm.fk's CPython fast path (src/python/fast_path.cpp): the binding's bits and the binding's errors."""
import numpy as np
import pytest

import armkin


def test_fk_fast_path_gives_the_binding_bits_and_the_batch_numbers(arm):
    Q = arm.random_poses(300, seed=28)
    P, R = arm.fk(Q)
    for k in range(len(Q)):
        q = Q[k]
        p_bind, R_bind = arm.fk(q=q, threads=None)  # the binding
        for same in (q, list(q), tuple(q), [float(v) for v in q]):
            p, r = arm.fk(same)
            assert type(p) is np.ndarray and p.shape == (3,) and r.shape == (3, 3)
            assert p.flags.c_contiguous and p.flags.writeable and p.flags.owndata and r.flags.owndata
            assert np.array_equal(p, p_bind) and np.array_equal(r, R_bind)
        # The batch path: its documented bound on the single calls.
        assert np.max(np.abs(P[k] - p_bind)) <= 5e-16 and np.max(np.abs(R[k] - R_bind)) <= 1e-15
    # Each call returns new arrays: writing one result changes no other.
    p1, _ = arm.fk(Q[0])
    p2, _ = arm.fk(Q[0])
    p1[:] = 0
    assert not np.array_equal(p1, p2) and np.array_equal(p2, arm.fk(q=Q[0])[0])
    # Ints, bools, huge ints and NumPy scalars in a list: converted as NumPy converts them.
    for values in ([0, 1, 0, -1, 2], [True, False, 0, 0, 1], [2**60, 0, 0, 0, 0], [2**53 + 1, 0, 0, 0, 0],
                   [np.float64(0.5), 0.1, 0.2, 0.3, 0.4], [0.5, 1, 0.25, -2, 0.0]):
        p, r = arm.fk(values)
        p_ref, r_ref = arm.fk(np.asarray(values, dtype=np.float64))
        assert np.array_equal(p, p_ref) and np.array_equal(r, r_ref), values


@pytest.mark.parametrize("bad", [
    [0, 0, float("nan"), 0, 0], (0.0, float("inf"), 0.0, 0.0, 0.0), np.array([0, 0, 0, 0, -np.inf]),
    [0.0] * 4, (0.0,) * 6, np.zeros(4), np.zeros(6), [], np.zeros((1, 5, 1)), np.zeros(5, dtype=complex),
    [0.0, 0.0, 1j, 0.0, 0.0], ["a"] * 5, [0.0, None, 0.0, 0.0, 0.0], np.zeros(5, dtype=object), "abcde",
])
def test_fk_fast_path_errors_are_the_bindings(arm, bad):
    with pytest.raises(Exception) as fast:
        arm.fk(bad)
    with pytest.raises(Exception) as bound:
        arm.fk(q=bad)
    assert type(fast.value) is type(bound.value) and str(fast.value) == str(bound.value)
    if isinstance(fast.value, ValueError):
        assert "\n" not in str(fast.value)
