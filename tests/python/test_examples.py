"""examples/python: the lesson's scripts run with small counts, their printed figures checked
against the CLI's --json for the same poses, targets and seed."""
import json
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT, SANITIZED, run_cli

EXAMPLES = os.path.join(ROOT, "examples", "python")


def run_example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True,
                       timeout=600, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    return p.stdout


def cli_json(*args):
    code, out, err = run_cli(*args, "--json")
    assert code == 0, err
    return json.loads(out)


def figure(out, label, unit=""):
    m = re.search(re.escape(label) + r"\s+([-+0-9.e]+)" + re.escape(unit), out)
    assert m, f"no '{label}' in:\n{out}"
    return m.group(1)


def test_fk_so101_prints_the_diff_and_the_break():
    out = run_example("fk_so101.py", "--poses", "150", "--seed", "2")
    d = cli_json("fk-diff", "--poses", "150", "--seed", "2")
    assert figure(out, "armkin FK, worst position gap", " m") == f"{d['worst_position_m']:.3e}"
    assert figure(out, "armkin FK, worst rotation gap") == f"{d['worst_rotation']:.3e}"
    assert float(figure(out, "pure-NumPy lesson FK, worst position", " m")) < 1e-12
    assert "passes below 1e-12 m: yes" in out
    b = cli_json("break", "--poses", "150", "--seed", "2")
    line = re.search(r"armkin, tip displacement\s+median ([0-9.]+) m, worst ([0-9.]+) m", out)
    assert line.groups() == (f"{b['median_m']:.4f}", f"{b['worst_m']:.4f}")
    numpy_line = re.search(r"NumPy, tip displacement\s+median ([0-9.]+) m, worst ([0-9.]+) m", out)
    assert numpy_line.groups() == line.groups()  # the same swap, in NumPy, moves the tip as far
    model_line = re.search(r"MjModel edited, from_mujoco\s+median ([0-9.]+) m, worst ([0-9.]+) m", out)
    assert model_line.groups() == line.groups()  # and in the MjModel's own arrays
    assert 0.1 < b["median_m"] < 0.5


@pytest.mark.skipif(SANITIZED, reason="the physics runs are slow under the sanitizers; the Release pass runs them")
def test_ik_so101_prints_the_sweep_ik_and_settle():
    out = run_example("ik_so101.py", "--poses", "15", "--targets", "12", "--seed", "3")
    sweep = cli_json("eps-sweep", "--poses", "15", "--seed", "3")
    rows = re.findall(r"^\s+(1e-\d\d)\s+([0-9.e+-]+)\s+([0-9.e+-]+)\s+([0-9.e+-]+)$", out, re.M)
    assert len(rows) == 6
    for (eps, mine, cli, _), ref in zip(rows, sweep["rows"]):
        assert float(eps) == ref["eps"]
        assert cli == f"{ref['forward']:.2e}"
        # Python's finite differences of arm.fk against arm.jacobian, the CLI's against
        # mj_jacSite: the two references differ by ~1e-16, the errors are 1e-8 or more.
        assert float(mine) == pytest.approx(ref["forward"], rel=0.02)
    assert "valley bottom at eps = 1e-08" in out
    ik = cli_json("ik", "--method", "dls", "--targets", "12", "--seed", "3")
    assert figure(out, "targets solved") == str(ik["solved"])
    assert figure(out, "targets below the floor") == str(ik["below_floor"])
    for kp in ("998.22", "4000"):
        s = cli_json("settle", "--targets", "12", "--seed", "3", "--kp", kp)
        line = re.search(r"^\s+" + re.escape(kp) + r" \|\s+(\d+)\s+([0-9.]+) mm", out, re.M)
        assert line, out
        assert int(line.group(1)) == s["free"]["poses"]
        assert line.group(2) == f"{s['free']['median_gap_m'] * 1e3:.3f}"


def test_numpy_fk_baseline_matches_mujoco():
    out = run_example("numpy_fk.py", "--poses", "40")
    assert float(figure(out, "worst gap to MuJoCo (mj_kinematics)", " m")) < 1e-12
    assert float(figure(out, "worst gap, vectorised to armkin", " m")) < 1e-12
