"""armkin.experiments (src/python/experiments.cpp): the same dicts as the CLI's --json."""
import json
import os

import pytest

import armkin
import armkin.experiments as ex
from conftest import ROOT, run_cli


def cli_json(*args):
    code, out, err = run_cli(*args, "--json")
    assert code == 0, err
    return json.loads(out)


@pytest.mark.parametrize("function, kwargs, command", [
    (ex.fk_diff, dict(poses=100, seed=3), ["fk-diff", "--poses", "100", "--seed", "3"]),
    (ex.break_, dict(poses=100, swap=(1, 3)), ["break", "--poses", "100", "--swap", "1,3"]),
    (ex.break_, dict(poses=50, all_pairs=True), ["break", "--poses", "50", "--all-pairs"]),
    (ex.jacobian_diff, dict(poses=50), ["jacobian-diff", "--poses", "50"]),
    (ex.eps_sweep, dict(poses=20, eps=[1e-3, 1e-7]), ["eps-sweep", "--poses", "20", "--eps", "1e-3,1e-7"]),
    (ex.rank, dict(poses=100, joints=["shoulder_lift", "elbow_flex", "wrist_flex"]),
     ["rank", "--poses", "100", "--joints", "shoulder_lift,elbow_flex,wrist_flex"]),
    (ex.ik, dict(target=[0.2, 0.05, 0.1], from_=[0, 0.1, 0, 0, 0]),
     ["ik", "--target", "0.2,0.05,0.1", "--from", "0,0.1,0,0,0"]),
    (ex.settle, dict(targets=6, seconds=0.5, kp=4000), ["settle", "--targets", "6", "--seconds", "0.5", "--kp", "4000"]),
    (ex.settle, dict(targets=4, seconds=0.3, start="solution", method="dls"),
     ["settle", "--targets", "4", "--seconds", "0.3", "--start", "solution", "--method", "dls"]),
    (ex.fk_diff, dict(poses=30, offsets_from="text"), ["fk-diff", "--poses", "30", "--offsets-from", "text"]),
])
def test_same_dict_as_the_cli(function, kwargs, command):
    assert function(**kwargs) == cli_json(*command)


def test_ik_batch_same_dict_and_no_wall_time():
    got = ex.ik(targets=30, method="dls", seed=2)
    want = cli_json("ik", "--targets", "30", "--method", "dls", "--seed", "2")
    assert "median_time_us" not in got  # wall time only with the CLI's --timing
    assert got == want


def test_kp_sweep_ladder_and_bench_run():
    k = ex.kp_sweep(targets=4, seconds=0.2, kp_list=[998.22, 4000])
    assert [row["kp"] for row in k["rows"]] == [998.22, 4000]
    b = ex.bench(quick=True)
    assert b["command"] == "bench" and b["fk_ns"] > 0


def test_bad_input_raises_value_error_with_the_cli_message():
    # The CLI's message, naming the parameter where the CLI names its flag (test_bad_input_parity.py).
    code, _, err = run_cli("fk-diff", "--offsets-from", "typed")
    assert code == 2
    with pytest.raises(ValueError) as e:
        ex.fk_diff(offsets_from="typed")
    assert "armkin: error: " + str(e.value).replace("offsets_from", "--offsets-from") == err.strip()
    code, _, err = run_cli("settle", "--targets", "0")
    with pytest.raises(ValueError) as e:
        ex.settle(targets=0)
    assert str(e.value) == "targets must be from 1 to 10000, got 0"
    assert "armkin: error: --" + str(e.value) == err.strip()
    with pytest.raises(ValueError, match="not found"):
        ex.rank(model="no/such.xml")


def test_result_messages_name_parameters_as_python_spells_them():
    # The CLI reads "--poses 37 or more", "try --params links" (cmd_model_diff_test, bad_input_test,
    # cmd_calibrate_test); Python the parameters' names.
    so101 = os.path.join(ROOT, "models", "so101", "scene.xml")
    r = ex.model_diff(so101, so101, poses=2)
    needed = r["fit"]["poses_needed"]
    assert needed > 2 and f"; poses {needed} or more reaches rank 15" in r["verdict"], r["verdict"]
    assert "--" not in r["verdict"]
    c = ex.calibrate(simulate=True, simulate_params="links", params="zeros+frames", no_sweep=True)
    assert c["goodness_of_fit"]["message"].endswith("the model lacks parameters; try params links"), c


# The file outputs declared as parameters (model-diff's render, calibrate's write_model): written
# by the run through the one writer in both faces, the same bytes and dict; a target the writer
# refuses is refused before any work, in one line naming the parameter in the face's spelling.
SO101_XML = os.path.join(ROOT, "models", "so101", "so101.xml")


def test_model_diff_render_writes_the_png_the_cli_writes(tmp_path):
    png = str(tmp_path / "diff.png")
    got = ex.model_diff(SO101_XML, SO101_XML, poses=20, fit="none", render=png)
    assert got["render"] == png
    python_bytes = open(png, "rb").read()
    assert python_bytes[:8] == b"\x89PNG\r\n\x1a\n"
    assert cli_json("model-diff", SO101_XML, SO101_XML, "--poses", "20", "--fit", "none", "--render", png) == got
    assert open(png, "rb").read() == python_bytes
    assert "render" not in ex.model_diff(SO101_XML, SO101_XML, poses=20, fit="none")


def test_calibrate_write_model_writes_the_model_the_cli_writes(tmp_path):
    xml = str(tmp_path / "calibrated.xml")
    got = ex.calibrate(simulate=True, params="links", noise=0.0, no_sweep=True, write_model=xml)
    assert got["written_model"] == xml
    python_text = open(xml).read()
    # It loads back, and MuJoCo's kinematics on it is armkin's reading of it.
    assert ex.fk_diff(model=xml, poses=200)["worst_position_m"] <= 1e-15
    assert cli_json("calibrate", "--simulate", "--params", "links", "--noise", "0", "--no-sweep",
                    "--write-model", xml) == got
    assert open(xml).read() == python_text
    assert ex.calibrate(simulate=True, no_sweep=True)["written_model"] is None


def _targets(tmp_path):
    """(target, words after it) for each refused target; the model file the run reads is arm.xml."""
    (tmp_path / "folder").mkdir()
    os.mkfifo(tmp_path / "fifo")
    model = str(tmp_path / "arm.xml")
    with open(SO101_XML) as src, open(model, "w") as dst:
        dst.write(src.read())
    return model, [(model, " is the same file as "), (str(tmp_path / "fifo"), " is not a regular file: it is a FIFO"),
                   (str(tmp_path / "folder"), " is not a regular file: it is a directory; give a file name"),
                   (str(tmp_path / "no" / "x.out"), f": the folder {tmp_path / 'no'} does not exist"),
                   ("/dev/null", " is not a regular file: it is a character device")]


@pytest.mark.parametrize("output", ["render", "write_model"])
def test_file_outputs_refuse_bad_targets_in_both_faces(tmp_path, output):
    model, targets = _targets(tmp_path)
    for target, words in targets:
        if output == "render":
            call = lambda: ex.model_diff(model, SO101_XML, poses=20, render=target)
            cli = ["model-diff", model, SO101_XML, "--poses", "20", "--render", target]
        else:
            call = lambda: ex.calibrate(model=model, simulate=True, no_sweep=True, write_model=target)
            cli = ["calibrate", "--model", model, "--simulate", "--no-sweep", "--write-model", target]
        with pytest.raises(ValueError) as e:
            call()
        py = str(e.value)
        assert py.startswith(f"{output} '{target}'{words}") and "\n" not in py, py
        code, out, err = run_cli(*cli)
        assert code == 2 and out == "" and err.count("\n") == 1, err
        flag = "--" + output.replace("_", "-")
        want = "armkin: error: " + py.replace(output, flag, 1).replace("same file as model '", "same file as --model '")
        assert err.strip() == want
    assert not os.path.exists(tmp_path / "no")
