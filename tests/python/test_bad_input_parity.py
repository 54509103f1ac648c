"""30 bad inputs of the bad-input catalogue (docs/bad-input.md, tests/bad_input_test.cpp): Python
and the CLI give the same one-line message, except that the CLI's names the flag where Python's
names the parameter (the experiments layer writes it once, armkin/experiments/params.hpp); and user
text that reads like a parameter is printed as typed."""
import atexit
import os
import re
import shutil
import tempfile

import pytest

import armkin.experiments as ex
from conftest import ROOT, run_cli

# The folder outputs' bad targets (lesson's and workspace's out; the one writer's rule, armkin/files.hpp):
# a FIFO, a device, a file where a folder is wanted, a missing parent, and a file of the report
# that is the model itself. Both faces refuse them before any work, naming out (and model).
FILES = tempfile.mkdtemp(prefix="armkin-parity-files-")
atexit.register(shutil.rmtree, FILES, True)  # the suite leaves nothing behind
SO101 = os.path.join(ROOT, "models", "so101", "scene.xml")
os.mkfifo(os.path.join(FILES, "fifo"))
open(os.path.join(FILES, "plain"), "w").close()
os.mkdir(os.path.join(FILES, "rep"))
os.symlink(SO101, os.path.join(FILES, "rep", "results.json"))
os.mkdir(os.path.join(FILES, "maps"))
os.symlink(SO101, os.path.join(FILES, "maps", "workspace_side.svg"))
BAD_FOLDERS = [os.path.join(FILES, "fifo"), "/dev/null", os.path.join(FILES, "plain"),
               os.path.join(FILES, "missing", "report"), os.path.join(FILES, "plain", "report")]

# (CLI words, Python call, the parameters the message names)
CASES = [
    (["fk-diff", "--poses", "0"], lambda: ex.fk_diff(poses=0), ["poses"]),
    (["fk-diff", "--poses", "1000000000"], lambda: ex.fk_diff(poses=10**9), ["poses"]),
    (["fk-diff", "--poses", "-5"], lambda: ex.fk_diff(poses=-5), ["poses"]),
    (["fk-diff", "--seed", "-1"], lambda: ex.fk_diff(seed=-1), ["seed"]),
    (["fk-diff", "--seed", "99999999999999999999999"], lambda: ex.fk_diff(seed=99999999999999999999999), ["seed"]),
    (["fk-diff", "--offsets-from", "typed"], lambda: ex.fk_diff(offsets_from="typed"), ["offsets_from"]),
    (["fk-diff", "--reader", "bogus"], lambda: ex.fk_diff(reader="bogus"), ["reader"]),
    (["fk-diff", "--reader", "urdfdom", "--offsets-from", "text"],
     lambda: ex.fk_diff(reader="urdfdom", offsets_from="text"), ["reader", "offsets_from"]),
    (["break", "--poses", "0"], lambda: ex.break_(poses=0), ["poses"]),
    (["break", "--swap", "0,99"], lambda: ex.break_(swap=(0, 99)), ["swap"]),
    (["jacobian-diff", "--poses", "0"], lambda: ex.jacobian_diff(poses=0), ["poses"]),
    (["jacobian-diff", "--poses", "1000001"], lambda: ex.jacobian_diff(poses=1000001), ["poses"]),
    (["eps-sweep", "--poses", "0"], lambda: ex.eps_sweep(poses=0), ["poses"]),
    (["eps-sweep", "--poses", "200000"], lambda: ex.eps_sweep(poses=200000), ["poses"]),
    (["eps-sweep", "--eps", "2"], lambda: ex.eps_sweep(eps=[2.0]), ["eps"]),
    (["eps-sweep", "--eps", "1e-3,nan"], lambda: ex.eps_sweep(eps=[1e-3, float("nan")]), ["eps"]),
    (["rank", "--poses", "0"], lambda: ex.rank(poses=0), ["poses"]),
    (["ik", "--targets", "0"], lambda: ex.ik(targets=0), ["targets"]),
    (["ik", "--targets", "100001"], lambda: ex.ik(targets=100001), ["targets"]),
    (["ik", "--target", "0.2,0.05,0.1", "--from", "0,0,0"], lambda: ex.ik(target=[0.2, 0.05, 0.1], from_=[0, 0, 0]),
     ["from_"]),
    (["ik", "--target", "1e7,0,0"], lambda: ex.ik(target=[1e7, 0, 0]), ["target"]),
    (["ik", "--target", "0.2,0,0.1", "--direction", "x:0,0,0"],
     lambda: ex.ik(target=[0.2, 0, 0.1], direction=("x", (0, 0, 0))), ["direction"]),
    (["settle", "--targets", "0"], lambda: ex.settle(targets=0), ["targets"]),
    (["settle", "--seconds", "0"], lambda: ex.settle(seconds=0.0), ["seconds"]),
    (["settle", "--kp", "-1"], lambda: ex.settle(kp=-1.0), ["kp"]),
    (["settle", "--unsettled-speed", "0"], lambda: ex.settle(unsettled_speed=0.0), ["unsettled_speed"]),
    (["kp-sweep", "--kp-list", "0"], lambda: ex.kp_sweep(kp_list=[0.0]), ["kp_list"]),
    (["kp-sweep", "--targets", "20000"], lambda: ex.kp_sweep(targets=20000), ["targets"]),
    (["ladder", "--targets", "0"], lambda: ex.ladder(targets=0), ["targets"]),
    (["ladder", "--seconds", "4000"], lambda: ex.ladder(seconds=4000.0), ["seconds"]),
    (["bench", "--poses", "0"], lambda: ex.bench(poses=0), ["poses"]),
    (["model-diff", "a.xml", "b.xml", "--poses", "0"], lambda: ex.model_diff("a.xml", "b.xml", poses=0), ["poses"]),
    (["model-diff", "a.xml", "b.xml", "--fit", "most"], lambda: ex.model_diff("a.xml", "b.xml", fit="most"), ["fit"]),
    (["model-diff", "a.xml", "b.xml", "--joint-map", "j1"], lambda: ex.model_diff("a.xml", "b.xml", joint_map="j1"),
     ["joint_map"]),
    (["calibrate", "--simulate", "--noise", "1e300"], lambda: ex.calibrate(simulate=True, noise=1e300), ["noise"]),
    (["calibrate", "--simulate", "--degrees"], lambda: ex.calibrate(simulate=True, degrees=True),
     ["degrees", "data", "simulate"]),
    (["calibrate", "--simulate", "--params", "most"], lambda: ex.calibrate(simulate=True, params="most"), ["params"]),
    (["calibrate", "--simulate", "--holdout", "0.95"], lambda: ex.calibrate(simulate=True, holdout=0.95), ["holdout"]),
    (["workspace", "--samples", "0"], lambda: ex.workspace(samples=0), ["samples"]),
    (["workspace", "--samples", "10", "--voxel", "0"], lambda: ex.workspace(samples=10, voxel=0), ["voxel"]),
    (["workspace", "--samples", "10", "--voxel", "0.2"], lambda: ex.workspace(samples=10, voxel=0.2), ["voxel"]),
    (["calibrate", "--data", "x.csv", "--expected-noise", "1e-12"],
     lambda: ex.calibrate(data="x.csv", expected_noise=1e-12), ["expected_noise"]),
    (["workspace", "--samples", "10", "--cone", "20"], lambda: ex.workspace(samples=10, cone=20), ["cone", "direction"]),
    (["workspace", "--samples", "10", "--threads", "0"], lambda: ex.workspace(samples=10, threads=0), ["threads"]),
    (["workspace", "--samples", "10", "--direction", "w:0,0,1"],
     lambda: ex.workspace(samples=10, direction=("w", (0, 0, 1))), ["direction"]),
] + [c for d in BAD_FOLDERS for c in (
    (["lesson", "--quick", "--out", d], lambda d=d: ex.lesson(quick=True, out=d), ["out"]),
    (["workspace", "--samples", "10", "--out", d], lambda d=d: ex.workspace(samples=10, out=d), ["out"]))] + [
    (["lesson", "--quick", "--model", SO101, "--out", os.path.join(FILES, "rep")],
     lambda: ex.lesson(model=SO101, quick=True, out=os.path.join(FILES, "rep")), ["out", "model"]),
    (["workspace", "--samples", "10", "--model", SO101, "--out", os.path.join(FILES, "maps")],
     lambda: ex.workspace(model=SO101, samples=10, out=os.path.join(FILES, "maps")), ["out", "model"]),
]


def flag(name):
    return "--" + name.rstrip("_").replace("_", "-")


@pytest.mark.parametrize("cli, call, names", CASES, ids=[" ".join(c[0]) for c in CASES])
def test_same_message_but_flag_for_parameter(cli, call, names):
    code, out, err = run_cli(*cli)
    assert code == 2 and out == "", err
    with pytest.raises(ValueError) as e:
        call()
    py = str(e.value)
    for n in names:
        assert re.search(r"(?<![-\w])" + re.escape(n) + r"(?![\w-])", py), (n, py)
        assert flag(n) not in py, py
    want = py  # each parameter is named once (the library's own words may use the word again)
    for n in names:
        want = re.sub(r"(?<![-\w])" + re.escape(n) + r"(?![\w-])", flag(n), want, count=1)
    assert err.strip() == "armkin: error: " + want


def test_thirty_cases():
    assert len(CASES) >= 30


# Every whole-number parameter of every declared experiment, at the class: a huge int (more digits
# than any int64), a huge negative one and a NumPy int give the CLI's one-line message (ValueError,
# the parameter's name for the flag); a float or a bool is a one-line TypeError naming the
# parameter. Never pybind11's multi-line TypeError.
import numpy as np  # noqa: E402

from armkin import _armkin  # noqa: E402

DECLARED = _armkin._experiments.params()
# What an experiment needs besides the value tried (Python keywords, CLI words).
NEEDS = {"model-diff": (dict(a="a.xml", b="b.xml"), ["a.xml", "b.xml"]), "calibrate": (dict(simulate=True), ["--simulate"])}
WHOLE = [(d, p) for d in DECLARED for p in d["params"] if p["kind"] in ("int", "seed")]


def test_every_experiment_with_a_whole_number_is_tried():
    assert {"bench", "lesson", "fk-diff", "settle", "calibrate"} <= {d["command"] for d, _ in WHOLE}
    assert {"poses", "targets", "batch_poses", "seed"} <= {p["name"] for _, p in WHOLE}


@pytest.mark.parametrize("decl, p", WHOLE, ids=[f"{d['command']} {p['name']}" for d, p in WHOLE])
@pytest.mark.parametrize("value", [10**30, -10**30, "numpy"])
def test_whole_numbers_at_the_class(decl, p, value):
    if value == "numpy":  # refused whatever the bounds: 20 characters for an int, negative for a seed
        value = np.int64(-1) if p["kind"] == "seed" else np.int64(-2**63)
    kwargs, words = NEEDS.get(decl["command"], ({}, []))
    f = getattr(ex, decl["python_name"])
    with pytest.raises(ValueError) as e:
        f(**kwargs, **{p["name"]: value})
    py = str(e.value)
    assert "\n" not in py and py.startswith(p["name"] + " must be "), py  # workspace samples: its own range words
    code, out, err = run_cli(decl["command"], *words, flag(p["name"]), str(int(value)))
    assert code == 2 and out == "", err
    assert err == "armkin: error: " + flag(p["name"]) + py[len(p["name"]):] + "\n"


@pytest.mark.parametrize("decl, p", WHOLE, ids=[f"{d['command']} {p['name']}" for d, p in WHOLE])
@pytest.mark.parametrize("value, kind", [(1.5, "float"), (True, "bool"), (np.float64(2.0), "float64")])
def test_not_an_int_is_one_line_type_error(decl, p, value, kind):
    kwargs, _ = NEEDS.get(decl["command"], ({}, []))
    with pytest.raises(TypeError) as e:
        getattr(ex, decl["python_name"])(**kwargs, **{p["name"]: value})
    assert str(e.value) == f"{p['name']} must be an int, got {kind}"


# User text that reads like a parameter ("{seed}", "{poses}" in a path or a value) is printed as
# typed by both faces: a parameter's mark is two control characters no user text holds once it
# passes through the message builders (armkin/experiments/params.hpp, param_mark), never braces.
# (CLI words, Python call, the text as typed, the parameter the message names)
SO101_XML = os.path.join(ROOT, "models", "so101", "so101.xml")
BRACED = [
    (["render", "--model", "/tmp/{seed}/{poses}/arm.xml", "--pose", "0,0,0,0,0", "--out", "/tmp/x.png"],
     lambda: ex.render(model="/tmp/{seed}/{poses}/arm.xml", pose=[0, 0, 0, 0, 0], out="/tmp/x.png"),
     "/tmp/{seed}/{poses}/arm.xml", None),
    (["model-diff", SO101_XML, SO101_XML, "--render", "/tmp/{seed}/{poses}/x.png"],
     lambda: ex.model_diff(SO101_XML, SO101_XML, render="/tmp/{seed}/{poses}/x.png"), "/tmp/{seed}/{poses}/x.png", "render"),
    (["calibrate", "--simulate", "--write-model", "/tmp/{poses}/{seed}.xml"],
     lambda: ex.calibrate(simulate=True, write_model="/tmp/{poses}/{seed}.xml"), "/tmp/{poses}/{seed}.xml", "write_model"),
    (["calibrate", "--data", "/tmp/{seed}/{poses}.csv"], lambda: ex.calibrate(data="/tmp/{seed}/{poses}.csv"),
     "/tmp/{seed}/{poses}.csv", None),
    (["fk-diff", "--offsets-from", "{seed}{poses}"], lambda: ex.fk_diff(offsets_from="{seed}{poses}"), "'{seed}{poses}'",
     "offsets_from"),
    (["ik", "--method", "{poses}"], lambda: ex.ik(method="{poses}"), "'{poses}'", "method"),
    (["calibrate", "--simulate", "--params", "{seed}"], lambda: ex.calibrate(simulate=True, params="{seed}"), "'{seed}'",
     "params"),
    (["model-diff", SO101_XML, SO101_XML, "--joint-map", "{seed}"], lambda: ex.model_diff(SO101_XML, SO101_XML, joint_map="{seed}"),
     "'{seed}'", "joint_map"),
]


@pytest.mark.parametrize("cli, call, typed, name", BRACED, ids=[" ".join(c[0][:2]) + " " + c[2] for c in BRACED])
def test_braces_in_user_text_are_printed_as_typed(cli, call, typed, name):
    code, out, err = run_cli(*cli)
    assert code == 2 and out == "" and err.count("\n") == 1, err
    with pytest.raises(ValueError) as e:
        call()
    py = str(e.value)
    assert typed in py and typed in err, (py, err)
    assert "--seed" not in err and "--poses" not in err, err
    want = py if name is None else re.sub(r"(?<![-\w])" + re.escape(name) + r"(?![\w-])", flag(name), py, count=1)
    assert err.strip() == "armkin: error: " + want
