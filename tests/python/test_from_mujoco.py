"""armkin.from_mujoco: the chain of the user's own mujoco.MjModel, read from its arrays at the call,
against MuJoCo's mj_kinematics on that same object; edits of the model; bad input."""
import numpy as np
import pytest

import armkin
from conftest import SANITIZED, missing, so101_scene

try:
    import mujoco
except ImportError:
    missing("the mujoco package is not installed (requirements.txt)", allow_module_level=True)
pytestmark = pytest.mark.skipif(SANITIZED, reason="the sanitized build links Debian's MuJoCo, not the mujoco package's")


ROTATION_TOL = 10 * np.finfo(float).eps


@pytest.fixture()
def model():
    return mujoco.MjModel.from_xml_path(so101_scene())


def mujoco_fk(m, d, arm, Q, site):
    """mj_kinematics on m for each row of Q: (N, 3) site_xpos and (N, 3, 3) site_xmat."""
    adr = [m.jnt_qposadr[m.joint(name).id] for name in arm.joint_names]
    sid = m.site(site).id
    P, R = np.empty((len(Q), 3)), np.empty((len(Q), 3, 3))
    for k, q in enumerate(Q):
        d.qpos[:] = m.qpos0
        d.qpos[adr] = q
        mujoco.mj_kinematics(m, d)
        P[k] = d.site_xpos[sid]
        R[k] = d.site_xmat[sid].reshape(3, 3)
    return P, R


def test_from_mujoco_matches_mj_kinematics_over_2000_poses(model):
    arm = armkin.from_mujoco(model, site="gripperframe")
    assert arm.n == 5 and arm.end_frame == "gripperframe" and arm.model_path is None
    assert arm.joint_names == armkin.load().joint_names
    rng = np.random.default_rng(1)
    Q = rng.uniform(arm.lower, arm.upper, size=(2000, arm.n))
    P_mj, R_mj = mujoco_fk(model, mujoco.MjData(model), arm, Q, "gripperframe")
    P, R = arm.fk(Q)
    assert np.max(np.linalg.norm(P - P_mj, axis=1)) <= 1e-15
    # The fast kernel's rotation is a few units in the last place of MuJoCo's (1.2e-15 here; the
    # CLI's fk-diff reports the same size): 10 machine epsilons.
    assert np.max(np.abs(R - R_mj)) <= ROTATION_TOL
    # The same chain as armkin.load of the same file: the same bits.
    P_load, R_load = armkin.load(so101_scene()).fk(Q)
    assert np.array_equal(P, P_load) and np.array_equal(R, R_load)
    # Jacobian and IK work on such an arm.
    J = arm.jacobian(Q[0])
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    d = mujoco.MjData(model)
    d.qpos[[model.jnt_qposadr[model.joint(n).id] for n in arm.joint_names]] = Q[0]
    mujoco.mj_kinematics(model, d)
    mujoco.mj_comPos(model, d)
    mujoco.mj_jacSite(model, d, jacp, jacr, model.site("gripperframe").id)
    cols = [model.jnt_dofadr[model.joint(n).id] for n in arm.joint_names]
    assert np.max(np.abs(J[:3] - jacp[:, cols])) < 1e-14 and np.max(np.abs(J[3:] - jacr[:, cols])) < 1e-14
    s = arm.ik(P[0])
    assert s.ok and np.linalg.norm(arm.fk(s.q)[0] - P[0]) <= 1e-9


def test_an_edit_shows_in_a_new_arm_not_in_the_old(model):
    arm = armkin.from_mujoco(model)
    q = arm.random_poses(1, seed=4)[0]
    p_before = arm.fk(q)[0]
    b = model.body("lower_arm").id
    model.body_pos[b] += [0.0, 0.0, 0.01]  # 1 cm longer upper arm
    edited = armkin.from_mujoco(model)
    assert np.array_equal(arm.fk(q)[0], p_before)  # the Arm made before the edit keeps its copy
    P_mj, _ = mujoco_fk(model, mujoco.MjData(model), edited, q[None], "gripperframe")
    assert np.linalg.norm(edited.fk(q)[0] - P_mj[0]) <= 1e-15
    assert np.linalg.norm(edited.fk(q)[0] - p_before) > 1e-3


def test_what_needs_the_compiled_model_says_to_use_load(model):
    arm = armkin.from_mujoco(model)
    with pytest.raises(RuntimeError, match=r"^Arm.mujoco_fk needs the compiled model that armkin.load\(path\) keeps"):
        arm.mujoco_fk(np.zeros(5))
    with pytest.raises(RuntimeError, match=r"armkin.load\(path\)"):
        arm.ik([0.2, 0.0, 0.1], usable=True)


def test_body_end_frame_and_joint_subset(model):
    arm = armkin.from_mujoco(model, body="lower_arm", joints=["shoulder_lift", "elbow_flex"])
    ref = armkin.load(so101_scene(), body="lower_arm", joints=["shoulder_lift", "elbow_flex"])
    assert arm.joint_names == ["shoulder_lift", "elbow_flex"]
    assert np.array_equal(arm.fk([0.1, 0.2])[0], ref.fk([0.1, 0.2])[0])
    # No file to name: the repr says where the arm came from, not a path that would load another.
    assert repr(arm) == "<armkin.Arm from a mujoco.MjModel, body='lower_arm', joints=['shoulder_lift', 'elbow_flex']>"


def one_line(e):
    text = str(e.value)
    assert "\n" not in text and text
    return text


@pytest.mark.parametrize("bad", [None, "so101.xml", 3, {"body_pos": np.zeros((2, 3))}])
def test_not_an_mjmodel_is_a_type_error(bad):
    with pytest.raises(TypeError, match=r"^model must be a mujoco.MjModel, got ") as e:
        armkin.from_mujoco(bad)
    one_line(e)


def test_an_mjdata_is_a_type_error(model):
    with pytest.raises(TypeError, match="got mujoco._structs.MjData"):
        armkin.from_mujoco(mujoco.MjData(model))


def test_unknown_site_and_body_name_the_valid_ones(model):
    with pytest.raises(armkin.ModelError, match=r"^unknown site 'tip'; sites: .*gripperframe") as e:
        armkin.from_mujoco(model, site="tip")
    one_line(e)
    with pytest.raises(armkin.ModelError, match=r"^unknown body 'hand'; bodies: .*lower_arm") as e:
        armkin.from_mujoco(model, body="hand")
    one_line(e)
    with pytest.raises(armkin.ModelError, match="joint 'elbow'"):
        armkin.from_mujoco(model, joints=["elbow"])
    with pytest.raises(ValueError, match="joints must be a list of joint names, not one string"):
        armkin.from_mujoco(model, joints="elbow_flex")


@pytest.mark.parametrize("kind", ["ball", "free"])
def test_ball_or_free_joint_on_the_path(kind):
    xml = f"""<mujoco><worldbody><body name="a"><joint name="j0" type="{kind}"/><geom size="0.1"/>
      <body name="b" pos="0 0 0.5"><joint name="j1" type="hinge"/><geom size="0.1"/>
      <site name="tip" pos="0 0 0.3"/></body></body></worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    with pytest.raises(armkin.ModelError, match=f"^joint 'j0' on the path to site 'tip' is a {kind} joint; "
                                                "armkin supports hinge and slide joints$") as e:
        armkin.from_mujoco(m, site="tip")
    one_line(e)


@pytest.mark.parametrize("field, index, value, message", [
    ("body_pos", (3, 1), np.nan, r"^model.body_pos\[3, 1\] is nan; the model's numbers must be finite$"),
    ("jnt_axis", (2, 0), np.inf, r"^model.jnt_axis\[2, 0\] is inf; the model's numbers must be finite$"),
    ("site_quat", (0, 3), -np.inf, r"^model.site_quat\[0, 3\] is -inf"),
    ("qpos0", (1,), np.nan, r"^model.qpos0\[1\] is nan"),
])
def test_non_finite_numbers(model, field, index, value, message):
    getattr(model, field)[index] = value
    with pytest.raises(armkin.ModelError, match=message) as e:
        armkin.from_mujoco(model)
    one_line(e)


def test_indices_out_of_range_are_refused(model):
    model.body_parentid[4] = 7
    with pytest.raises(armkin.ModelError, match=r"^model.body_parentid\[4\] is 7, not a body before it$"):
        armkin.from_mujoco(model)
    model.body_parentid[4] = 3
    model.jnt_qposadr[2] = 99
    with pytest.raises(armkin.ModelError, match=r"^model.jnt_qposadr\[2\] is 99, not a qpos address"):
        armkin.from_mujoco(model)


SAME_FRAME_ARM = """<mujoco><worldbody>
  <body name="l1" pos="0 0 0.1" quat="0.9 0.1 0.2 0">
    <joint name="a" axis="0 0 1" range="-3 3" limited="true"/>
    <geom type="sphere" size="0.02" mass="0.1"/>
    <body name="l2" pos="0.1 0 0.05" euler="0.4 0 0.3">
      <joint name="b" axis="0 1 0.2" range="-2 2" limited="true"/>
      <inertial pos="0.01 0.02 0.03" quat="0.8 0.3 0.1 0.2" mass="0.2" diaginertia="1e-4 1e-4 1e-4"/>
      <site name="near_identity" quat="1 1e-7 0 0"/>
      <site name="at_inertia" pos="0.01 0.02 0.0300001" quat="0.8 0.3 0.1 0.2000002"/>
    </body>
  </body>
</worldbody></mujoco>"""


@pytest.mark.parametrize("site", ["near_identity", "at_inertia"])
def test_a_site_mujoco_places_in_its_body_frame(site):
    """MuJoCo 3 and later copy the body's (or inertial) frame for a site within about 1e-6 of it;
    from_mujoco's arm places the site the same way (the compiled offset is 2e-7 away)."""
    m = mujoco.MjModel.from_xml_string(SAME_FRAME_ARM)
    assert m.site_sameframe[m.site(site).id] != 0
    arm = armkin.from_mujoco(m, site=site)
    Q = np.random.default_rng(2).uniform(arm.lower, arm.upper, size=(200, arm.n))
    P_mj, R_mj = mujoco_fk(m, mujoco.MjData(m), arm, Q, site)
    P, R = arm.fk(Q)
    assert np.max(np.linalg.norm(P - P_mj, axis=1)) <= 1e-15
    assert np.max(np.abs(R - R_mj)) <= ROTATION_TOL


def test_a_frame_code_out_of_range_is_refused():
    m = mujoco.MjModel.from_xml_string(SAME_FRAME_ARM)
    m.site_sameframe[1] = 9
    with pytest.raises(armkin.ModelError, match=r"^model.site_sameframe\[1\] is 9, not a frame code \(mjtSameFrame\) \(0 to 4\)$"):
        armkin.from_mujoco(m, site="near_identity")
