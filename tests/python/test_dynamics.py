"""Arm.gravity and Arm.inverse_dynamics: armkin's own recursive Newton-Euler against MuJoCo's mj_rne
on the user's own mujoco.MjModel, in one process; shapes; bad input."""
import numpy as np
import pytest

import armkin
from conftest import SANITIZED, missing, so101_scene

try:
    import mujoco
except ImportError:
    missing("the mujoco package is not installed (requirements.txt)", allow_module_level=True)
pytestmark = pytest.mark.skipif(SANITIZED, reason="the sanitized build links Debian's MuJoCo, not the mujoco package's")

GRAVITY_TOL = 1e-12  # N m, against mj_rne at rest
RNE_TOL = 1e-11      # relative to max(1 N m, the pose's largest torque)


@pytest.fixture()
def model():
    return mujoco.MjModel.from_xml_path(so101_scene())


def mj_rne(m, d, arm, q, qd=None, qdd=None):
    """mj_rne at the chain's dofs: qpos0, qvel = qacc = 0 off the chain."""
    jid = [m.joint(name).id for name in arm.joint_names]
    d.qpos[:] = m.qpos0
    d.qpos[m.jnt_qposadr[jid]] = q
    d.qvel[:] = 0
    d.qacc[:] = 0
    if qd is not None:
        d.qvel[m.jnt_dofadr[jid]] = qd
        d.qacc[m.jnt_dofadr[jid]] = qdd
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    mujoco.mj_comVel(m, d)
    res = np.zeros(m.nv)
    mujoco.mj_rne(m, d, 0 if qd is None else 1, res)
    return res[m.jnt_dofadr[jid]]


def test_gravity_and_inverse_dynamics_match_mj_rne(model):
    arm = armkin.from_mujoco(model)
    d = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    Q = arm.random_poses(500, seed=3)
    QD = rng.uniform(-3, 3, Q.shape)
    QDD = rng.uniform(-10, 10, Q.shape)
    G = arm.gravity(Q)
    T = arm.inverse_dynamics(Q, QD, QDD)
    assert G.shape == Q.shape and T.shape == Q.shape
    for k in range(len(Q)):
        assert np.max(np.abs(G[k] - mj_rne(model, d, arm, Q[k]))) <= GRAVITY_TOL
        ref = mj_rne(model, d, arm, Q[k], QD[k], QDD[k])
        assert np.max(np.abs(T[k] - ref)) / max(1.0, np.max(np.abs(ref))) <= RNE_TOL
    # One pose gives the batch's row, bit for bit.
    np.testing.assert_array_equal(arm.gravity(Q[7]), G[7])
    np.testing.assert_array_equal(arm.inverse_dynamics(Q[7], QD[7], QDD[7]), T[7])


def test_edits_of_the_model_are_read_at_the_call(model):
    """A heavier gripper and a tilted gravity, set on the MjModel, reach the next from_mujoco."""
    before = armkin.from_mujoco(model).gravity(np.zeros(5))
    model.body_mass[model.body("gripper").id] *= 3
    model.opt.gravity[:] = [1.0, -2.0, -9.0]
    arm = armkin.from_mujoco(model)
    q = np.zeros(5)
    after = arm.gravity(q)
    assert not np.allclose(before, after)
    assert np.max(np.abs(after - mj_rne(model, mujoco.MjData(model), arm, q))) <= GRAVITY_TOL
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)
    np.testing.assert_array_equal(armkin.from_mujoco(model).gravity(q), np.zeros(5))


def test_load_gives_the_same_torques(model):
    q = armkin.from_mujoco(model).random_poses(20, seed=5)
    np.testing.assert_array_equal(armkin.load(so101_scene()).gravity(q), armkin.from_mujoco(model).gravity(q))


@pytest.mark.parametrize("field,index,value,words", [
    ("body_mass", "gripper", -1.0, "body 'gripper' mass is negative or not finite"),
    ("body_inertia", "gripper", [1.0, 0.0, 0.0], "body 'gripper' inertia breaks the triangle inequality"),
    ("body_inertia", "gripper", [-1e-4, 1e-4, 1e-4], "body 'gripper' inertia is negative or not finite"),
    ("body_mass", "gripper", np.nan, "model.body_mass["),
    ("body_inertia", "gripper", [np.inf, 1.0, 1.0], "model.body_inertia["),
])
def test_bad_mass_properties_are_refused(model, field, index, value, words):
    getattr(model, field)[model.body(index).id] = value
    with pytest.raises(armkin.ModelError) as e:
        armkin.from_mujoco(model)
    assert words in str(e.value) and "\n" not in str(e.value)


def test_bad_arguments(model):
    arm = armkin.from_mujoco(model)
    with pytest.raises(ValueError, match="q must have shape"):
        arm.gravity(np.zeros(4))
    with pytest.raises(ValueError, match="qd must have the shape of q"):
        arm.inverse_dynamics(np.zeros((2, 5)), np.zeros((3, 5)), np.zeros((2, 5)))
    with pytest.raises(ValueError, match="qdd"):
        arm.inverse_dynamics(np.zeros(5), np.zeros(5), np.array([0, 0, np.nan, 0, 0]))
    with pytest.raises(ValueError, match="q"):
        arm.gravity(np.array([0, np.inf, 0, 0, 0]))
