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
        ("urdf type", ["fk-diff", "--model", capital, "--body", "l2"], "which is not a URDF joint type",
         lambda: armkin.load(capital, body="l2"), "which is not a URDF joint type", ValueError),
        ("urdf type lerobot", ["fk-diff", "--model", capital, "--body", "l2"], "which is not a URDF joint type",
         lambda: RobotKinematics(capital, target_frame_name="l2"), "which is not a URDF joint type", ValueError),
        ("nan in urdf", ["fk-diff", "--model", nan_rpy, "--body", "l2"], "rpy is not finite",
         lambda: armkin.load(nan_rpy, body="l2"), "rpy is not finite", ValueError),
        ("nan in mjcf", ["fk-diff", "--model", nan_pos, "--site", "tip"], "body 'l2' pos is not finite",
         lambda: armkin.load(nan_pos, site="tip"), "body 'l2' pos is not finite", ValueError),
        ("urdf lower above upper", ["fk-diff", "--model", swapped, "--body", "l2"], "has lower 1 above upper -1",
         lambda: armkin.load(swapped, body="l2"), "has lower 1 above upper -1", ValueError),
        ("urdf lower above upper lerobot", ["fk-diff", "--model", swapped, "--body", "l2"], "above upper",
         lambda: RobotKinematics(swapped, target_frame_name="l2"), "above upper", ValueError),
        ("urdf revolute without limit", ["fk-diff", "--model", nolimit, "--body", "l2"], "has no <limit>",
         lambda: armkin.load(nolimit, body="l2"), "has no <limit>", ValueError),
        ("urdf mimic", ["fk-diff", "--model", mimic, "--body", "l2"], "has <mimic>",
         lambda: armkin.load(mimic, body="l2"), "has <mimic>", ValueError),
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
         lambda: armkin.load().fk(np.zeros((5000, 5)), threads=65), "use 1 to 64", ValueError),
        ("threads zero", ["workspace", "--samples", "10", "--threads", "0"], "--threads must be from 1 to 64",
         lambda: armkin.load().fk(np.zeros((5000, 5)), threads=0), "use 1 to 64", ValueError),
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
