"""One parameter list per experiment (armkin/experiments/params.hpp): the CLI's options, the Python
signatures and the checked-in stubs must agree with the declaration; each declared experiment
returns the bytes of the CLI's --json; bad values give the CLI's words, with the parameter's name
where the CLI names its flag."""
import inspect
import json
import os
import re
import subprocess
import sys
import tempfile

import pytest

import armkin.experiments as ex
from armkin import _armkin
from conftest import ROOT, run_cli

DECLARED = _armkin._experiments.params()
CHAIN = ["model", "site", "body", "joints"]
CHAIN_FLAGS = {"--model", "--site", "--body", "--joints", "--json", "--help"}
# Options of the CLI alone, not of the experiment: none (every file output is declared).
CLI_ONLY = {}


def face_params(decl):
    """The keyword arguments every face takes besides the declared ones: the chain, or the model alone."""
    return CHAIN if decl["chain"] else ["model"] if decl["model"] else []


def cli_flag(p):
    """The CLI's spelling of a declared parameter (apps/armkin/parse.cpp, flag_spelling): the
    declaration holds only the name, and a positional argument's name."""
    negated = p["kind"] == "flag" and p["default"] == "true"  # a default-true flag: --no-render
    return p["positional"] or ("--no-" if negated else "--") + (p["name"][:-1] if p["name"].endswith("_") else
                                                               p["name"]).replace("_", "-")


def by_command(command):
    return next(d for d in DECLARED if d["command"] == command)


def test_every_parameter_is_declared_well():
    assert DECLARED, "no declared experiment"
    for d in DECLARED:
        names = [p["name"] for p in d["params"]]
        assert len(names) == len(set(names)), d["command"]
        for p in d["params"]:
            assert re.fullmatch(r"[a-z][a-z0-9_]*", p["name"]), p["name"]
            assert p["help"], p["name"]
            assert p["required"] == bool(p["positional"]), p["name"]
            assert "-" not in p["name"] and not p["positional"].startswith("-"), p["name"]
            if p["kind"] == "choice" and not p["optional"]:
                assert p["default"] in p["choices"], p["name"]


@pytest.mark.parametrize("decl", DECLARED, ids=[d["command"] for d in DECLARED])
def test_cli_options_are_the_declaration(decl):
    code, out, err = run_cli(decl["command"], "--help")
    assert code == 0, err
    flags = set(re.findall(r"^\s+(--[a-z][a-z0-9-]*)", out, re.M))
    want = {cli_flag(p) for p in decl["params"] if not p["required"]}
    assert flags - CHAIN_FLAGS - CLI_ONLY.get(decl["command"], set()) == want
    for p in decl["params"]:  # the declared default is the one the CLI shows
        if p["kind"] != "flag" and not p["optional"] and not p["required"]:
            line = next(l for l in out.splitlines() if re.match(r"\s+" + re.escape(cli_flag(p)) + r"\b", l))
            assert "=" + p["default"] + " " in line + " ", line


@pytest.mark.parametrize("decl", DECLARED, ids=[d["command"] for d in DECLARED])
def test_python_signature_is_the_declaration(decl):
    f = getattr(ex, decl["python_name"])
    sig = inspect.signature(f)
    assert list(sig.parameters) == face_params(decl) + [p["name"] for p in decl["params"]]
    for p in decl["params"]:
        want = inspect.Parameter.empty if p["required"] else ex.python_default(p)
        assert sig.parameters[p["name"]].default == want
        assert p["help"] in f.__doc__


def test_checked_in_stubs_are_generated_from_the_declaration():
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "gen-stubs.py"), "--check"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr


# Small budgets; each declared experiment at least once.
SAME_BYTES = [
    ("fk-diff", dict(poses=40, seed=3, per_body=True), ["--poses", "40", "--seed", "3", "--per-body"]),
    ("fk-diff", dict(poses=20, offsets_from="text"), ["--poses", "20", "--offsets-from", "text"]),
    ("dynamics-diff", dict(poses=30, seed=2, per_body=True), ["--poses", "30", "--seed", "2", "--per-body"]),
    ("settle", dict(targets=3, seconds=0.2, compensate=True), ["--targets", "3", "--seconds", "0.2", "--compensate"]),
    ("break", dict(poses=30, swap=(1, 3)), ["--poses", "30", "--swap", "1,3"]),
    ("break", dict(poses=20, all_pairs=True, seed=4), ["--poses", "20", "--all-pairs", "--seed", "4"]),
    ("jacobian-diff", dict(poses=30), ["--poses", "30"]),
    ("eps-sweep", dict(poses=10, eps=[1e-3, 1e-7]), ["--poses", "10", "--eps", "1e-3,1e-7"]),
    ("eps-sweep", dict(poses=5, fine=True), ["--poses", "5", "--fine"]),
    ("rank", dict(poses=40, joints=["shoulder_lift", "elbow_flex", "wrist_flex"]),
     ["--poses", "40", "--joints", "shoulder_lift,elbow_flex,wrist_flex"]),
    ("settle", dict(targets=4, seconds=0.3, kp=4000, per_pose=True),
     ["--targets", "4", "--seconds", "0.3", "--kp", "4000", "--per-pose"]),
    ("settle", dict(targets=3, seconds=0.2, start="solution", method="dls", gravity_comp=True),
     ["--targets", "3", "--seconds", "0.2", "--start", "solution", "--method", "dls", "--gravity-comp"]),
    ("kp-sweep", dict(targets=3, seconds=0.2, kp_list=[998.22, 4000]),
     ["--targets", "3", "--seconds", "0.2", "--kp-list", "998.22,4000"]),
    ("ladder", dict(targets=3, seconds=0.2), ["--targets", "3", "--seconds", "0.2"]),
    ("ik", dict(target=[0.2, 0.05, 0.1], from_=[0, 0.1, 0, 0, 0]), ["--target", "0.2,0.05,0.1", "--from", "0,0.1,0,0,0"]),
    ("ik", dict(target=[0.2, 0, 0.15], direction=("z", (0, 0, -1))), ["--target", "0.2,0,0.15", "--direction", "z:0,0,-1"]),
    ("ik", dict(targets=20, method="dls", seed=2, usable=True), ["--targets", "20", "--method", "dls", "--seed", "2", "--usable"]),
    ("workspace", dict(samples=20000, voxel=0.02, usable=True, direction=("z", (0, 0, -1)), cone=15),
     ["--samples", "2e4", "--voxel", "0.02", "--usable", "--direction", "z:0,0,-1", "--cone", "15"]),
    ("workspace", dict(samples=5000, threads=1, seed=7), ["--samples", "5000", "--threads", "1", "--seed", "7"]),
]


SO101 = os.path.join(ROOT, "models", "so101", "scene.xml")
SO101_ARM = os.path.join(ROOT, "models", "so101", "so101.xml")
SAME_BYTES += [
    ("model-diff", dict(a=SO101, b=SO101, poses=20, fit="none"), [SO101, SO101, "--poses", "20", "--fit", "none"]),
    ("model-diff", dict(a=SO101, b=SO101_ARM, poses=30, seed=2), [SO101, SO101_ARM, "--poses", "30", "--seed", "2"]),
    ("calibrate", dict(simulate=True, poses=20, no_sweep=True, params="zeros"),
     ["--simulate", "--poses", "20", "--no-sweep", "--params", "zeros"]),
    ("calibrate", dict(simulate=True, poses=30, noise=1e-4, seed=3, simulate_params="links", holdout=0.25),
     ["--simulate", "--poses", "30", "--noise", "1e-4", "--seed", "3", "--simulate-params", "links", "--holdout", "0.25"]),
]
PICTURE = os.path.join(tempfile.mkdtemp(prefix="armkin-bytes-"), "same.png")  # both faces write it, in turn
SAME_BYTES += [
    ("render", dict(pose=[0, 0.3, 0, 0, 0], out=PICTURE), ["--pose", "0,0.3,0,0,0", "--out", PICTURE]),
    ("render", dict(pose=[0, 0, 0, 0, 0], ghost=[0, 0.5, 0, 0, 0], target=(0.2, 0.1, 0.05), camera="fit", size="320x240",
                    frames=["gripperframe"], out=PICTURE),
     ["--pose", "0,0,0,0,0", "--ghost", "0,0.5,0,0,0", "--target", "0.2,0.1,0.05", "--camera", "fit", "--size", "320x240",
      "--frames", "gripperframe", "--out", PICTURE]),
]


# The result messages that name a parameter, in each face's spelling ("try --params links" from the
# CLI, "try params links" from Python): the CLI's text with its flags as Python's names.
FACE_SPELLED = {"model-diff": [("verdict",)], "calibrate": [("goodness_of_fit", "message")]}


def python_spelling(command, cli):
    names = {p["name"] for p in by_command(command)["params"]}
    for path in FACE_SPELLED.get(command, []):
        holder = cli
        for key in path[:-1]:
            holder = holder[key]
        text = holder[path[-1]]
        for n in sorted(names, key=len, reverse=True):
            text = text.replace("--" + n.rstrip("_").replace("_", "-"), n)
        holder[path[-1]] = text
    return cli


@pytest.mark.parametrize("command, kwargs, flags", SAME_BYTES)
def test_same_bytes_as_the_cli_json(command, kwargs, flags):
    code, out, err = run_cli(command, *flags, "--json")
    assert code == 0 or (command == "ik" and code == 1), err  # ik: 1 for a target not solved
    got = getattr(ex, by_command(command)["python_name"])(**kwargs)
    out = json.dumps(python_spelling(command, json.loads(out)))
    # The same bytes once both are serialised by json.dumps: the same keys in the same order, the
    # same doubles (the CLI's text is nlohmann's, which may spend a 17th digit where Python's repr
    # needs 16: 0.06387238654513511 and 0.0638723865451351 are one double).
    assert json.dumps(got, sort_keys=False) == json.dumps(json.loads(out), sort_keys=False)
    assert list(got) == list(json.loads(out))


def test_workspace_out_writes_the_same_maps_in_both_faces(tmp_path):
    code, out, err = run_cli("workspace", "--samples", "2000", "--voxel", "0.02", "--json", "--out", str(tmp_path / "cli"))
    assert code == 0, err
    got = ex.workspace(samples=2000, voxel=0.02, out=str(tmp_path / "py"))
    assert json.dumps(got) == json.dumps(json.loads(out))
    for name in ("workspace_top.svg", "workspace_side.svg"):
        cli = (tmp_path / "cli" / name).read_bytes()
        assert cli.startswith(b"<?xml") and cli == (tmp_path / "py" / name).read_bytes(), name
    assert sorted(os.listdir(tmp_path / "py")) == ["workspace_side.svg", "workspace_top.svg"]


def test_every_declared_experiment_is_in_the_bytes_test():
    # lesson and bench have tests of their own below (the lesson writes a report folder; bench's
    # timings differ from run to run).
    assert {d["command"] for d in DECLARED} <= {c for c, _, _ in SAME_BYTES} | {"lesson", "bench"}


def test_lesson_is_the_cli_json(tmp_path):
    # Python returns what `armkin lesson --no-render --json` prints: the rows, verdicts, ladder and
    # every experiment's JSON (the CLI also writes the report folder).
    code, out, err = run_cli("lesson", "--quick", "--no-render", "--json", "--model", SO101, "--seed", "3",
                             "--seeds", "2", "--out", str(tmp_path / "report"))
    assert code == 0, err
    got = ex.lesson(model=SO101, seed=3, quick=True, seeds=2, out=str(tmp_path / "py"), render=False)
    cli = json.loads(out)
    assert json.dumps(got, sort_keys=False) == json.dumps(cli, sort_keys=False)
    # Both faces write the same report: results.json (what each returned) and every figure, byte
    # for byte (report.html and report.md differ in their wall times only).
    cli_files = sorted(os.listdir(tmp_path / "report"))
    assert cli_files == sorted(os.listdir(tmp_path / "py")) and "results.json" in cli_files and "ladder.svg" in cli_files
    for name in cli_files:
        if name.endswith((".json", ".svg")):
            assert (tmp_path / "report" / name).read_bytes() == (tmp_path / "py" / name).read_bytes(), name
    assert json.loads((tmp_path / "py" / "results.json").read_text()) == got
    assert got["experiments"]["ik"]["targets"] > 0 and got["ladder"], got.keys()
    assert got["pictures"] == [] and got["seed"] == 3 and got["seeds"] == 2
    # The verdicts, as every face prints them: a spread over the 2 seeds on the settle rows.
    settle = next(s for s in got["sections"] if s["id"] == "settle")
    assert settle["setting"]["method"] == "dls" and settle["setting"]["seeds"] == 2
    spread = next(r["spread"] for r in settle["rows"] if r["quantity"] == "floor contact, median gap")
    assert spread["seeds"] == 2 and spread["p10"] <= spread["median"] <= spread["p90"]


# The keys `armkin bench` adds from the Pinocchio peer's own process (apps/armkin/cmd_bench.cpp).
PINOCCHIO_KEYS = {"pinocchio_available", "pinocchio_note", "pinocchio_version", "pinocchio_fk_ns",
                  "pinocchio_jacobian_ns", "pinocchio_ik_us", "pinocchio_ik_solved_fraction", "pinocchio_fk_agreement_m",
                  "pinocchio_rne_ns", "pinocchio_gravity_ns", "pinocchio_rne_agreement_relative"}
PINOCCHIO_RATIOS = {"fk_vs_pinocchio", "jacobian_vs_pinocchio", "ik_vs_pinocchio", "rne_vs_pinocchio",
                    "gravity_vs_pinocchio"}


def test_bench_is_the_cli_json_without_the_peer():
    # The timings differ from run to run: the same keys in the same order, and the same counts,
    # run facts and solved fractions' presence; the CLI adds the Pinocchio peer's keys.
    flags = ["--quick", "--poses", "16", "--targets", "3", "--batch-poses", "256", "--seed", "5"]
    code, out, err = run_cli("bench", *flags, "--json", "--model", SO101)
    assert code == 0, err
    cli = json.loads(out)
    got = ex.bench(model=SO101, quick=True, poses=16, targets=3, batch_poses=256, seed=5)
    assert [k for k in cli if k not in PINOCCHIO_KEYS] == list(got)
    assert [k for k in cli["ratios"] if k not in PINOCCHIO_RATIOS] == list(got["ratios"])
    for key in ("command", "model", "end_frame", "joints", "poses", "seed", "dof", "repetitions", "targets",
                "batch_poses", "mujoco_version", "kdl_available", "fk_simd"):
        assert got[key] == cli[key], key
    assert got["poses"] == 16 and got["seed"] == 5 and got["targets"] == 3 and got["batch_poses"] == 256
