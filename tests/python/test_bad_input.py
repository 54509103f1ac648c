# Python parity with the CLI's bad-input catalogue (tests/bad_input_test.cpp, docs/bad-input.md):
# each case that has a Python equivalent is run both ways. The CLI must refuse it (exit 2, one
# line on stderr, nothing on stdout); the module must raise an exception naming the same problem
# (with the parameter's name where the CLI names the flag), print nothing on stdout, and not crash.
import numpy as np
import pytest

import armkin
from armkin.lerobot import RobotKinematics
from conftest import run_cli, so101_scene

URDF = """<robot name='r'>
  <link name='base'/>
  <link name='l1'><inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='1e-4' iyz='0' izz='1e-4'/></inertial></link>
  <link name='l2'><inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='1e-4' iyz='0' izz='1e-4'/></inertial></link>
  <joint name='j1' {joint1}><parent link='base'/><child link='l1'/><origin {origin1}/><axis xyz='0 0 1'/>
    {limit1}</joint>
  <joint name='j2' type='revolute'><parent link='l1'/><child link='l2'/><origin xyz='0 0 0.1'/><axis xyz='0 1 0'/>
    <limit lower='-1' upper='1' effort='1' velocity='1'/>{extra2}</joint>
</robot>
"""
LIMIT = "<limit lower='-1' upper='1' effort='1' velocity='1'/>"


def urdf(tmp_path, name, joint1="type='revolute'", origin1="xyz='0 0 0.1' rpy='0 0 0'", limit1=LIMIT, extra2=""):
    p = tmp_path / name
    p.write_text(URDF.format(joint1=joint1, origin1=origin1, limit1=limit1, extra2=extra2))
    return str(p)


def mjcf(tmp_path, name, l2_body="pos='0 0 0.1'", j2_joint="axis='0 1 0'"):
    p = tmp_path / name
    p.write_text("<mujoco><worldbody><body name='l1' pos='0 0 0.1'><joint name='j1' type='hinge' axis='0 0 1'/>"
                 "<geom size='0.02' mass='0.1'/><body name='l2' " + l2_body + "><joint name='j2' type='hinge' " +
                 j2_joint + "/><geom size='0.02' mass='0.1'/><site name='tip' pos='0 0 0.1'/></body></body>"
                 "</worldbody></mujoco>")
    return str(p)


def many_links(tmp_path, n):
    links = "".join(f"<link name='l{i}'/>" for i in range(n + 1))
    joints = "".join(f"<joint name='j{i}' type='fixed'><parent link='l{i}'/><child link='l{i + 1}'/></joint>"
                     for i in range(n))
    p = tmp_path / "many.urdf"
    p.write_text(f"<robot name='many'>{links}{joints}</robot>")
    return str(p)


def cases(tmp_path):
    """(id, CLI args, what the CLI names, Python call, what Python names, exception type)."""
    good = urdf(tmp_path, "good.urdf")
    swapped = urdf(tmp_path, "swapped.urdf", limit1="<limit lower='1' upper='-1' effort='1' velocity='1'/>")
    nolimit = urdf(tmp_path, "nolimit.urdf", limit1="")
    mimic = urdf(tmp_path, "mimic.urdf", extra2="<mimic joint='j1' multiplier='1' offset='0'/>")
    capital = urdf(tmp_path, "capital.urdf", joint1="type='Revolute'")
    nan_rpy = urdf(tmp_path, "nanrpy.urdf", origin1="xyz='0 0 0.1' rpy='nan 0 0'")
    nan_pos = mjcf(tmp_path, "nanpos.xml", l2_body="pos='nan -0.028 0'")
    big = many_links(tmp_path, 1001)
    p_far = [1e7, 0, 0.1]

    def lerobot(path):
        return RobotKinematics(path, target_frame_name="l2")

    def to_l2(name, path, needle, load=lambda path: armkin.load(path, body="l2")):
        """A model refused in the same words by `fk-diff --body l2` and by load(path)."""
        return (name, ["fk-diff", "--model", path, "--body", "l2"], needle, lambda: load(path), needle, ValueError)

    return [
        ("missing file", ["fk-diff", "--model", "/no/such/model.xml"], "not found",
         lambda: armkin.load("/no/such/model.xml"), "not found", ValueError),
        ("empty model", ["fk-diff", "--model", ""], "--model",
         lambda: armkin.load(""), "path is empty", ValueError),
        ("empty site", ["fk-diff", "--site", ""], "--site",
         lambda: armkin.load(site=""), "site is empty", ValueError),
        ("empty body", ["fk-diff", "--body", ""], "--body",
         lambda: armkin.load(body=""), "body is empty", ValueError),
        ("empty joints", ["fk-diff", "--joints", ""], "--joints",
         lambda: armkin.load(joints=[]), "joints is empty", ValueError),
        ("unknown site", ["fk-diff", "--site", "nope"], "unknown site 'nope'",
         lambda: armkin.load(site="nope"), "unknown site 'nope'", ValueError),
        ("joint twice", ["fk-diff", "--joints", "shoulder_pan,shoulder_pan"], "named twice",
         lambda: armkin.load(joints=["shoulder_pan", "shoulder_pan"]), "named twice", ValueError),
        to_l2("urdf type", capital, "which is not a URDF joint type"),
        to_l2("urdf type lerobot", capital, "which is not a URDF joint type", lerobot),
        to_l2("nan in urdf", nan_rpy, "rpy is not finite"),
        ("nan in mjcf", ["fk-diff", "--model", nan_pos, "--site", "tip"], "body 'l2' pos is not finite",
         lambda: armkin.load(nan_pos, site="tip"), "body 'l2' pos is not finite", ValueError),
        to_l2("urdf lower above upper", swapped, "has lower 1 above upper -1"),
        to_l2("urdf lower above upper lerobot", swapped, "above upper", lerobot),
        to_l2("urdf revolute without limit", nolimit, "has no <limit>"),
        to_l2("urdf mimic", mimic, "has <mimic>"),
        ("too many bodies", ["fk-diff", "--model", big, "--body", "l5"], "armkin loads at most 1000",
         lambda: armkin.load(big, body="l5"), "armkin loads at most 1000", ValueError),
        ("ik target too far", ["ik", "--target", "1e7,0,0.1"], "within 1e6 m of the origin",
         lambda: armkin.load().ik(p_far), "within 1e6 m of the origin", ValueError),
        ("ik target too far batch", ["ik", "--target", "1e7,0,0.1"], "within 1e6 m of the origin",
         lambda: armkin.load().ik([[0.2, 0, 0.1], p_far]), "within 1e6 m of the origin", ValueError),
        ("ik target nan", ["ik", "--target", "0.1,0,nan"], "not a finite number",
         lambda: armkin.load().ik([0.1, 0, float("nan")]), "is nan", ValueError),
        ("ik zero direction", ["ik", "--target", "0.2,0,0.15", "--direction", "z:0,0,0"], "zero vector",
         lambda: armkin.load().ik([0.2, 0, 0.15], direction=[0, 0, 0]), "zero vector", ValueError),
        ("threads", ["workspace", "--samples", "10", "--threads", "65"], "--threads must be from 1 to 64",
         lambda: armkin.load().fk(np.zeros((5000, 5)), threads=65), "threads must be from 1 to 64, got 65", ValueError),
        ("threads zero", ["workspace", "--samples", "10", "--threads", "0"], "--threads must be from 1 to 64",
         lambda: armkin.load().fk(np.zeros((5000, 5)), threads=0), "threads must be from 1 to 64, got 0", ValueError),
    ]


def test_each_cli_case_has_a_python_exception(tmp_path, capfd):
    for name, args, cli_needle, call, py_needle, kind in cases(tmp_path):
        code, out, err = run_cli(*args)
        assert code == 2, (name, err)
        assert out == "" and err.count("\n") == 1 and cli_needle in err, (name, err)
        capfd.readouterr()
        with pytest.raises(kind) as e:
            call()
        assert py_needle in str(e.value), (name, str(e.value))
        assert capfd.readouterr().out == "", name


def test_experiments_refuse_the_same_empty_values(capfd):
    for kwargs, needle in [(dict(model=""), "model is empty"), (dict(site=""), "site is empty"),
                           (dict(joints=[]), "joints is empty"), (dict(body=""), "body is empty")]:
        with pytest.raises(ValueError, match=needle):
            armkin.experiments.fk_diff(poses=5, **kwargs)
    assert capfd.readouterr().out == ""


NOT_ROTATIONS = [
    np.diag([1.0, 1.0, -1.0]),                      # a reflection: det -1
    np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, 1]]),  # a permutation with det -1
    2 * np.eye(3),
    np.zeros((3, 3)),
    np.eye(3) + 1e-4,                              # not orthonormal beyond 1e-6
    -np.eye(3),
]


@pytest.mark.parametrize("R", NOT_ROTATIONS)
def test_ik_rotation_must_be_a_rotation(arm, R, capfd):
    with pytest.raises(ValueError, match="^rotation is not a rotation matrix"):
        arm.ik([0.2, 0, 0.1], rotation=R)
    with pytest.raises(ValueError, match="^rotation is not a rotation matrix"):
        arm.ik([[0.2, 0, 0.1], [0.1, 0, 0.1]], rotation=R)
    assert capfd.readouterr().out == ""


def test_ik_rotation_in_float32_and_a_cyclic_permutation_pass(arm):
    c, s = np.cos(0.3), np.sin(0.3)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]], dtype=np.float32)
    assert arm.ik([0.2, 0, 0.1], rotation=R).status != armkin.IkStatus.INVALID_INPUT
    cyclic = np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]])  # det +1: a rotation
    arm.ik([0.2, 0, 0.1], rotation=cyclic)


def test_lerobot_pose_must_be_a_pose(capfd):
    kin = RobotKinematics(so101_scene(), target_frame_name="gripperframe")
    q = np.zeros(5)
    T = kin.forward_kinematics(q)
    for R in NOT_ROTATIONS:
        bad = T.copy()
        bad[:3, :3] = R
        with pytest.raises(ValueError, match="desired_ee_pose's rotation .* is not a rotation matrix"):
            kin.inverse_kinematics(q, bad)
        with pytest.raises(ValueError, match="desired_ee_pose's rotation"):
            kin.inverse_kinematics(q, bad, orientation_weight=0)
    for row in ([0, 0, 0, 2], [1, 0, 0, 1], [0, 0, 0, 0]):
        bad = T.copy()
        bad[3] = row
        with pytest.raises(ValueError, match=r"last row must be \(0, 0, 0, 1\)"):
            kin.inverse_kinematics(q, bad)
    far = T.copy()
    far[0, 3] = 1e7
    with pytest.raises(ValueError, match="within 1e6 m"):
        kin.inverse_kinematics(q, far)
    with pytest.raises(ValueError, match="path is empty"):
        RobotKinematics("")
    with pytest.raises(ValueError):
        RobotKinematics(so101_scene(), target_frame_name="")
    kin.inverse_kinematics(q, T.astype(np.float32))  # a pose in float32 passes
    assert capfd.readouterr().out == ""


@pytest.mark.parametrize("kwargs, kind, needle", [
    (dict(threads=1.5), TypeError, "threads must be a whole number"),
    (dict(max_iterations=10**12), ValueError, "max_iterations 1000000000000 is out of range; use 1 to 1000000"),
    (dict(max_iterations=0), ValueError, "max_iterations 0 is out of range"),
    (dict(max_iterations=2.5), TypeError, "max_iterations must be a whole number"),
    (dict(max_restarts=-1), ValueError, "max_restarts -1 is out of range; use 0 to"),
    (dict(max_restarts="3"), TypeError, "max_restarts must be a whole number"),
    (dict(tol="small"), TypeError, "tol must be a real number"),
    (dict(rotation_weight=1j), TypeError, "rotation_weight must be a real number"),
])
def test_argument_types_are_type_or_value_errors_not_runtime_errors(arm, kwargs, kind, needle):
    targets = np.array([[0.2, 0, 0.1]] * 5000) if "threads" in kwargs else [0.2, 0, 0.1]
    with pytest.raises(kind) as e:
        arm.ik(targets, **kwargs)
    assert needle in str(e.value)
    assert "Unable to cast" not in str(e.value)


def test_mujoco_warnings_never_reach_stdout(tmp_path, capfd):
    # A model MuJoCo warns about at load time (two coaxial hinges on one body: MuJoCo 4.2 warns
    # about the mass matrix; 2.2.2 is silent): never on stdout.
    p = tmp_path / "coaxial.xml"
    p.write_text("<mujoco><worldbody><body name='l1' pos='0 0 0.1'><joint name='a' axis='0 0 1'/>"
                 "<joint name='b' axis='0 0 1'/><geom size='0.02' mass='0.1'/><site name='tip' pos='0.1 0 0'/>"
                 "</body></worldbody></mujoco>")
    import warnings
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        armkin.load(str(p), site="tip")
    assert capfd.readouterr().out == ""


# ---- Issue 38: the error contract at the Python face -----------------------------------------
import inspect  # noqa: E402
import os  # noqa: E402
import pathlib  # noqa: E402
import re  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

import armkin.experiments as ex  # noqa: E402
from conftest import SANITIZED  # noqa: E402


def one_line_naming(e, name):
    text = str(e.value)
    assert "\n" not in text and len(text) < 300, text
    assert "incompatible function arguments" not in text and "Unable to cast" not in text, text
    assert "error_already_set" not in text, text
    assert re.search(r"(?<![\w])" + re.escape(name) + r"(?![\w])", text), (name, text)
    return text


def params_of(f):
    """A public function's parameter names: its signature, or pybind11's first docstring line."""
    try:
        return [p for p in inspect.signature(f).parameters if p != "self"]
    except ValueError:
        head = (f.__init__ if isinstance(f, type) else f).__doc__.split("\n")[0]
        inner = head[head.index("(") + 1:head.rindex(")")]
        return [a.split(":")[0].strip() for a in re.split(r",\s*(?![^\[]*\])", inner) if a.split(":")[0].strip() != "self"]


@pytest.fixture(scope="module")
def kin():
    return RobotKinematics(so101_scene(), target_frame_name="gripperframe")


def public_calls(arm, kin):
    """(label, function, good values for its required parameters) for every public function:
    armkin's, Arm's methods, every experiment and the LeRobot class's."""
    import mujoco
    model = mujoco.MjModel.from_xml_path(so101_scene())
    q, T = np.zeros(5), kin.forward_kinematics(np.zeros(5))
    good = dict(q=q, qd=q, qdd=q, kp=998.22, target=[0.2, 0, 0.1], count=2, model=model, urdf_path=so101_scene(), joint_pos_deg=q,
                current_joint_pos=q, desired_ee_pose=T, a="a.xml", b="b.xml")
    calls = [("armkin.load", armkin.load, {}), ("armkin.from_mujoco", armkin.from_mujoco, {"model": model}),
             ("armkin.Arm", armkin.Arm, {}), ("RobotKinematics", RobotKinematics, {"urdf_path": so101_scene()})]
    for name in dir(armkin.Arm):
        f = getattr(arm, name)
        if not name.startswith("_") and callable(f):
            calls.append((f"Arm.{name}", f, good))
    for name in ex.__all__:
        calls.append((f"experiments.{name}", getattr(ex, name), dict(good, model=None)))
    for name in ("forward_kinematics", "inverse_kinematics", "compute_frame_jacobian", "get_joint_v_offsets"):
        calls.append((f"RobotKinematics.{name}", getattr(kin, name), good))
    return calls


WRONG_TYPES = [object(), 1j, b"x", {"k": 1}]


def test_every_parameter_of_every_function_refuses_a_wrong_type_in_one_line(arm, kin, capfd):
    calls = public_calls(arm, kin)
    labels = {c[0] for c in calls}
    assert {"Arm.ik", "Arm.random_poses", "experiments.fk_diff", "experiments.model_diff"} <= labels
    tried = 0
    for label, f, good in calls:
        names = params_of(f)
        sig_required = [n for n in names if n in good and (label.startswith("Arm.") or label.startswith("Robot")
                                                            or n in ("a", "b", "model", "urdf_path"))]
        for name in names:
            for wrong in WRONG_TYPES:
                kwargs = {n: good[n] for n in sig_required if n != name}
                if label.startswith("experiments.") and name not in ("a", "b"):
                    kwargs = {n: v for n, v in kwargs.items() if n in ("a", "b")}
                if label == "experiments.calibrate" and name != "simulate":
                    kwargs["simulate"] = True
                kwargs[name] = wrong
                with pytest.raises((TypeError, ValueError)) as e:
                    f(**kwargs)
                one_line_naming(e, name)
                tried += 1
    assert tried > 400
    assert capfd.readouterr().out == ""


@pytest.mark.parametrize("call, kind, name", [
    (lambda a: armkin.load(site=123), TypeError, "site"),
    (lambda a: armkin.load(body=4.5), TypeError, "body"),
    (lambda a: armkin.load(joints="shoulder_pan"), ValueError, "joints"),
    (lambda a: armkin.load(joints=7), TypeError, "joints"),
    (lambda a: armkin.load(joints=["shoulder_pan", 3]), TypeError, "joints"),
    (lambda a: a.random_poses(2, seed=-1), ValueError, "seed"),
    (lambda a: a.random_poses(2, seed=2**64), ValueError, "seed"),
    (lambda a: a.random_poses(2, seed="1"), TypeError, "seed"),
    (lambda a: a.random_poses(-3), ValueError, "count"),
    (lambda a: a.random_poses(2.0), TypeError, "count"),
    (lambda a: a.ik([0.2, 0, 0.1], seed=1.5), TypeError, "seed"),
    (lambda a: a.ik([0.2, 0, 0.1], method=None), TypeError, "method"),
    (lambda a: a.ik([0.2, 0, 0.1], usable="yes"), TypeError, "usable"),
    (lambda a: a.ik([0.2, 0, 0.1], tol=np.zeros((3, 3))), TypeError, "tol"),
    (lambda a: a.fk(np.zeros((5000, 5)), threads=np.zeros((4, 4))), TypeError, "threads"),
    (lambda a: armkin.from_mujoco(object()), TypeError, "model"),
    (lambda a: ex.fk_diff(site=5), TypeError, "site"),
])
def test_wrong_types_name_the_parameter(arm, call, kind, name):
    with pytest.raises(kind) as e:
        call(arm)
    one_line_naming(e, name)


def test_numpy_seeds_and_flags_pass(arm):
    assert np.array_equal(arm.random_poses(3, seed=np.uint64(7)), arm.random_poses(3, seed=7))
    assert arm.ik([0.2, 0, 0.1], seed=np.int32(3), usable=np.bool_(False)).ok


def test_site_none_is_the_default_everywhere():
    import mujoco
    assert armkin.load(site=None).end_frame == "gripperframe"
    assert armkin.Arm(so101_scene(), site=None).end_frame == "gripperframe"
    assert armkin.load(site=None, body="gripper").end_frame == "gripper"
    model = mujoco.MjModel.from_xml_path(so101_scene())
    assert armkin.from_mujoco(model, site=None).end_frame == "gripperframe"
    assert armkin.from_mujoco(model, body="gripper").end_frame == "gripper"
    assert ex.fk_diff(poses=3, site=None)["worst_position_m"] < 1e-9


def test_site_and_body_both_are_refused_by_every_face(tmp_path):
    import mujoco
    model = mujoco.MjModel.from_xml_path(so101_scene())
    calls = [lambda: armkin.load(site="gripperframe", body="gripper"),
             lambda: armkin.load(so101_scene(), site="x", body="tool"),
             lambda: armkin.Arm(site="", body="gripper"),
             lambda: armkin.from_mujoco(model, site="gripperframe", body="gripper"),
             lambda: ex.fk_diff(poses=3, site="gripperframe", body="gripper"),
             lambda: ex.workspace(samples=10, site="gripperframe", body="gripper")]
    for call in calls:
        with pytest.raises(ValueError, match=r"^give site or body, not both$"):
            call()
    for args in (["fk-diff", "--site", "gripperframe", "--body", "gripper"],
                 ["jacobian-diff", "--body", "gripper", "--site", "x"],
                 ["render", "--pose", "0,0,0,0,0", "--site", "gripperframe", "--body", "gripper", "--out",
                  str(tmp_path / "x.png")]):
        code, out, err = run_cli(*args)
        assert (code, out, err) == (2, "", "armkin: error: give --site or --body, not both\n"), args
    assert not (tmp_path / "x.png").exists()


def test_empty_names_are_refused_not_read_as_not_given():
    for kwargs, needle in [(dict(site=""), "site is empty"), (dict(joints=["shoulder_pan", ""]), "an empty joint name"),
                           (dict(joints=()), "joints is empty"), (dict(body=""), "body is empty")]:
        with pytest.raises(ValueError, match=needle):
            armkin.load(**kwargs)
    code, out, err = run_cli("fk-diff", "--joints", "shoulder_pan,,elbow_flex")
    assert code == 2 and out == "" and err == "armkin: error: --joints: an empty joint name; give joint names\n"


@pytest.mark.parametrize("threads, kind", [(0, ValueError), (65, ValueError), (-1, ValueError), (10**30, ValueError),
                                           (1.5, TypeError), ("2", TypeError)])
def test_threads_is_checked_on_single_poses_as_on_batches(arm, threads, kind):
    q = np.zeros(5)
    for call in (lambda t: arm.fk(q, threads=t), lambda t: arm.fk(list(q), threads=t),
                 lambda t: arm.jacobian(q, threads=t), lambda t: arm.ik([0.2, 0, 0.1], threads=t)):
        with pytest.raises(kind) as single:
            call(threads)
    with pytest.raises(kind) as batch:
        arm.fk(np.zeros((5000, 5)), threads=threads)
    assert str(single.value) == str(batch.value)  # the same rule and words
    assert arm.fk(q, threads=1)[0].shape == (3,)


def test_lerobot_refuses_complex_input_as_arm_fk_does(arm, kin):
    z = np.zeros(6, dtype=complex)
    with pytest.raises(ValueError) as fk_error:
        arm.fk(np.zeros(5, dtype=complex))
    for call, name in [(lambda: kin.forward_kinematics(z), "joint_pos_deg"),
                       (lambda: kin.forward_kinematics([0, 0, 0, 0, 1j]), "joint_pos_deg"),
                       (lambda: kin.inverse_kinematics(z, np.eye(4)), "current_joint_pos"),
                       (lambda: kin.inverse_kinematics(np.zeros(5), np.eye(4, dtype=np.complex64)), "desired_ee_pose"),
                       (lambda: kin.compute_frame_jacobian(z), "joint_pos_deg")]:
        with pytest.raises(ValueError) as e:
            call()
        assert one_line_naming(e, name).startswith(name + " is complex (")
        assert str(e.value).split("); ", 1)[1] == str(fk_error.value).split("); ", 1)[1]  # Arm.fk's words


def test_lerobot_names_are_never_read_as_not_given(kin):
    with pytest.raises(ValueError, match="body is empty"):
        kin.compute_frame_jacobian(np.zeros(5), frame_name="")
    with pytest.raises(TypeError) as e:
        kin.compute_frame_jacobian(np.zeros(5), joint_names=5)
    one_line_naming(e, "joint_names")
    with pytest.raises(ValueError) as e:
        kin.forward_kinematics([0, 0, float("nan"), 0, 0])
    assert one_line_naming(e, "joint_pos_deg") == "joint_pos_deg must be finite"


@pytest.mark.parametrize("kwargs, kind, name", [
    (dict(position_weight="1"), TypeError, "position_weight"),
    (dict(position_weight=None), TypeError, "position_weight"),
    (dict(orientation_weight=[0.1]), TypeError, "orientation_weight"),
    (dict(orientation_weight=1j), TypeError, "orientation_weight"),
    (dict(position_weight=float("nan")), ValueError, "position_weight"),
])
def test_lerobot_weights_name_the_parameter(kin, kwargs, kind, name):
    T = kin.forward_kinematics(np.zeros(5))
    with pytest.raises(kind) as e:
        kin.inverse_kinematics(np.zeros(5), T, **kwargs)
    one_line_naming(e, name)
    kin.inverse_kinematics(np.zeros(5), T, position_weight=np.float32(2), orientation_weight=0)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_rotation_is_named_a_rotation(arm, bad):
    R = np.eye(3)
    R[1, 2] = bad
    for target in ([0.2, 0, 0.1], [[0.2, 0, 0.1], [0.1, 0, 0.1]]):
        with pytest.raises(ValueError) as e:
            arm.ik(target, rotation=R)
        text = one_line_naming(e, "rotation")
        assert text == f"rotation[1, 2] is {bad}; a rotation's entries must be finite", text
        assert "joint coordinates" not in text
    with pytest.raises(ValueError) as e:
        arm.ik([0.2, 0, 0.1], direction=("x", (0, bad, 1)))
    # The CLI's parser's words (--direction x:0,nan,1).
    assert one_line_naming(e, "direction") == f"direction: '{bad}' is not a finite number"


def test_model_paths_name_the_parameter_and_bytes_are_refused(tmp_path):
    cases = [(lambda: armkin.load(123), TypeError, "path", "got int"),
             (lambda: armkin.load(b"/no/such.xml"), TypeError, "path", "got bytes"),
             (lambda: armkin.load(4.5), TypeError, "path", "got float"),
             (lambda: armkin.load("models/a\0b.xml"), ValueError, "path", "NUL byte"),
             (lambda: ex.fk_diff(model=123), TypeError, "model", "got int"),
             (lambda: ex.fk_diff(model=b"scene.xml"), TypeError, "model", "got bytes"),
             (lambda: ex.lesson(model=["scene.xml"]), TypeError, "model", "got list"),
             (lambda: RobotKinematics(b"robot.urdf"), TypeError, "urdf_path", "got bytes"),
             (lambda: RobotKinematics(42), TypeError, "urdf_path", "got int")]
    for call, kind, name, words in cases:
        with pytest.raises(kind) as e:
            call()
        assert words in one_line_naming(e, name)
    # str and os.PathLike paths work alike.
    scene = so101_scene()
    assert armkin.load(pathlib.Path(scene)).n == armkin.load(scene).n == 5


# ---- memory sized by the input: checked before anything is allocated ---------------------------
HUGE = 3 * 10**8  # poses: 12 GB of angles as float64, 29 GB of fk outputs


@pytest.mark.parametrize("call, name", [
    (lambda a: a.fk(np.broadcast_to(np.zeros(5), (HUGE, 5))), "q"),
    (lambda a: a.fk(np.broadcast_to(np.zeros(5, dtype=np.float32), (HUGE, 5))), "q"),
    (lambda a: a.jacobian(np.broadcast_to(np.zeros(5), (10**8, 5))), "q"),
    (lambda a: a.ik(np.broadcast_to(np.array([0.2, 0, 0.1]), (10**9, 3))), "target"),
    (lambda a: a.random_poses(10**9), "count"),
])
def test_batches_too_large_for_memory_are_one_line_memory_errors(arm, call, name):
    with pytest.raises(MemoryError) as e:
        call(arm)
    text = one_line_naming(e, name)
    assert re.search(r"needs [\d.]+ GB .*over the [\d.]+ [GM]B allowed \(half this machine's memory\)$", text), text
    assert arm.fk(np.zeros((10, 5)))[0].shape == (10, 3)  # the arm is as it was


LIMITED = r"""
import resource, sys
import numpy as np
import armkin
arm = armkin.load()
with open("/proc/self/statm") as f:
    mapped = int(f.read().split()[0]) * resource.getpagesize()
resource.setrlimit(resource.RLIMIT_AS, (mapped + 400 * 2**20, resource.RLIM_INFINITY))
assert arm.fk(np.broadcast_to(np.zeros(5), (10**4, 5)))[0].shape == (10**4, 3)  # within the limit: computed
for call in (lambda: arm.fk(np.broadcast_to(np.zeros(5), (5 * 10**6, 5))),   # 680 MB
             lambda: arm.jacobian(np.broadcast_to(np.zeros(5), (2 * 10**6, 5))),  # 560 MB
             lambda: arm.random_poses(2 * 10**7)):                                 # 800 MB
    try:
        call()
        sys.exit("no MemoryError")
    except MemoryError as e:
        print(e)
"""


def test_batches_are_checked_against_the_address_space_limit():
    if SANITIZED:
        pytest.skip("ASan's shadow memory needs an unlimited address space")
    p = subprocess.run([sys.executable, "-c", LIMITED], capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == 3, p.stdout
    for line, head in zip(lines, ["q of shape (5000000, 5) needs", "q of shape (2000000, 5) needs",
                                  "count 20000000 needs 800 MB for its (20000000, 5) poses"]):
        assert line.startswith(head), line
        assert "allowed (the address-space limit (ulimit -v) less what is mapped)" in line, line
