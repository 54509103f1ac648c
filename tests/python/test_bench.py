"""bench/python_bench.py runs and reports every figure the issue asks for (no timing is asserted:
speed goals are benchmark figures, not tests)."""
import json
import os
import statistics
import subprocess
import sys

import pytest

from conftest import ROOT, SANITIZED, missing

PROBES = os.environ.get("ARMKIN_PROBE_DIR", os.path.join(ROOT, "build", "bench", "probes"))


def test_python_bench_quick_json():
    p = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "python_bench.py"), "--quick", "--json"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    for key in ("fk_us", "mujoco_fk_us", "mujoco_fk_ratio", "jacobian_us", "ik_us", "fk_batch_poses_per_s_1", "fk_batch_poses_per_s_2",
                "numpy_fk_us", "numpy_batch_poses_per_s", "numpy_single_ratio", "numpy_batch_ratio_2"):
        assert r[key] > 0, key
    assert r["ik_solved_fraction"] == 1.0
    assert set(r["targets"]) == {"fk_us", "fk_batch_poses_per_s_2", "ik_us", "numpy_single_ratio",
                                 "fk_over_bare_call", "mujoco_fk_ratio", "peer_fk_ratio", "peer_ik_ratio",
                                 "python_batch_vs_cpp"}
    # The peers are part of the set-up: a missing one fails here (the sanitized pass runs none).
    assert set(r["peers"]) == {"mujoco", "pin", "placo", "lerobot_placo_one_step", "mink", "ikpy"}
    if not SANITIZED:
        assert r["peers_missing"] == [], r["peers_missing"]
        for name, p in r["peers"].items():
            assert p["version"], name
            assert (p["fk_us"] or 0) > 0 or name == "mink", name
            if name != "mujoco":
                assert p["ik_us"] > 0 and 0 <= p["ik_solved_fraction"] <= p["ik_solved_fraction_0p1mm"] <= 1, name
                assert p["ik_limit_violations"] >= 0, name
        assert r["peer_fk_ratio"] > 0
        for key in ("urdf_fk_us", "urdf_jacobian_us", "urdf_ik_us"):
            assert r[key] > 0, key
        assert r["urdf_ik_solved_fraction"] == 1.0
        assert {p["arm"] for p in r["peers"].values()} == {"urdf", "mjcf"}
    # The C++ side comes from build/bin/armkin (ARMKIN_CLI) when it was built.
    # Timed in turns with arm.fk(Q): the ratio is the median of the rounds' ratios.
    if r["cpp_fk_batch_poses_per_s_2"] is not None:
        rounds = r["python_batch_vs_cpp_rounds"]
        assert len(rounds) == 1 and all(x > 0 for x in rounds), rounds  # --quick: one round
        assert r["python_batch_vs_cpp"] == statistics.median(rounds)
    assert r["binding"] == "pybind11"
    if not os.path.isdir(PROBES):
        missing(f"no binding probes in {PROBES} (built by the bench/ targets)")
    for key in ("bare_call_us", "bare_call_pybind11_us", "bare_call_nanobind_us", "fk_over_bare_call"):
        assert r[key] > 0, key
    assert r["bare_call_us"] == r["bare_call_pybind11_us"]
    assert len(r["machine"]["load_average_start"]) == 3
