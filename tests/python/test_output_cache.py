"""The cache of large batch outputs (src/python/output_cache.cpp): reused blocks give the same bits,
are never shared by live arrays, stay within their bounds and go with the last Arm."""
import subprocess
import sys
import textwrap

import numpy as np

import armkin


def test_batch_outputs_reused_blocks_same_bits_independent_and_bounded(arm):
    # Large batch outputs come from a cache of blocks freed by earlier results (output_cache.cpp's
    # BlockCache). Reused, a block must give the bits a fresh one gives, every entry rewritten.
    from armkin import _armkin
    N = 200_000  # P 4.8 MB and R 14.4 MB: both above the smallest cached array
    bound = _armkin._output_cache()
    assert N * 3 * 8 >= bound["min_array_bytes"]
    Q = arm.random_poses(N, seed=21)
    Q2 = arm.random_poses(N, seed=22)
    held = [arm.fk(Q) for _ in range(6)]  # more than the cache holds: fresh blocks among them
    P0, R0 = held[0]
    for P, R in held[1:]:
        assert np.array_equal(P, P0) and np.array_equal(R, R0)
    # Arrays alive at once never share memory, and each is the caller's own, writable.
    blocks = [a for pr in held for a in pr]
    assert all(a.flags.writeable and a.flags.c_contiguous for a in blocks)
    assert not any(np.shares_memory(a, b) for i, a in enumerate(blocks) for b in blocks[i + 1:])
    expected = (P0.copy(), R0.copy())
    held[1][0][:] = np.nan
    assert np.array_equal(held[2][0], expected[0])
    # Poisoned, then freed: the next batches reuse those blocks and write every entry.
    for P, R in held:
        P.fill(np.nan)
        R.fill(-1.0)
    del held, blocks, P, R, P0, R0
    c = _armkin._output_cache()
    assert 0 < c["blocks"] <= bound["max_blocks"] and 0 < c["bytes"] <= bound["max_bytes"]
    for threads in (1, 2):
        P, R = arm.fk(Q, threads=threads)
        assert np.array_equal(P, expected[0]) and np.array_equal(R, expected[1])
        del P, R
    # A view outlives its parent: its block is not reused while it lives.
    view = arm.fk(Q)[1][::3, 1]
    kept = view.copy()
    others = [arm.fk(Q2) for _ in range(3)]
    assert np.array_equal(view, kept)
    assert not any(np.shares_memory(view, a) for pr in others for a in pr)
    del others
    # Jacobians (bit for bit the single calls) from blocks that held other numbers.
    Qj = Q[:20_000]  # (N, 6, 5) is 4.8 MB
    Jf = arm.jacobian(Qj)
    Jf.fill(np.nan)
    del Jf
    J = arm.jacobian(Qj, threads=2)
    assert all(np.array_equal(J[k], arm.jacobian(Qj[k])) for k in range(0, len(Qj), 97))
    # Bounded: many sizes, none held by the caller.
    for n in range(50_000, 400_000, 25_000):
        arm.fk(Q[:n] if n <= N else np.tile(Q, (2, 1))[:n])
        c = _armkin._output_cache()
        assert c["blocks"] <= bound["max_blocks"] and c["bytes"] <= bound["max_bytes"], (n, c)
    # Small outputs are NumPy's own: not in the cache.
    before = _armkin._output_cache()
    arm.fk(Q[:1000])
    assert _armkin._output_cache() == before


def test_batch_output_cache_is_released_with_the_last_arm():
    code = textwrap.dedent("""
        import gc
        import numpy as np
        import armkin
        from armkin import _armkin
        arm = armkin.load()
        Q = arm.random_poses(200_000, seed=3)
        P, R = arm.fk(Q)
        expected = R.copy()
        del P
        assert _armkin._output_cache()["blocks"] == 1
        other = armkin.load()
        del arm
        gc.collect()
        assert _armkin._output_cache()["blocks"] == 1  # another arm is alive
        del other
        gc.collect()
        assert _armkin._output_cache() == {**_armkin._output_cache(), "blocks": 0, "bytes": 0}
        assert np.array_equal(R, expected)  # an array outlives the arms
        del R
        assert _armkin._output_cache()["blocks"] == 0  # not kept: no arm to use it
        print("ok")
    """)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and p.stdout == "ok\n", p.stderr
