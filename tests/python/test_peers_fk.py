"""The peers' FK of the SO-101's tool frame agrees with armkin's within 1e-14 m over 1000 poses:
Pinocchio and MuJoCo on the makers' URDF and on the embedded MJCF, placo (URDF only) on the URDF
(issue 28). A comparison of two different arms would be no benchmark."""
import os

import numpy as np
import pytest

import armkin
from conftest import ROOT, SHARED_URDF, peer

TOL = 1e-14  # m: "matches" tolerance, no finite differences here
MJCF_ROBOT = os.path.join(ROOT, "models", "so101", "so101.xml")  # the scene's robot, no floor
URDF_FRAME, MJCF_FRAME = "gripper_frame_link", "gripperframe"


def _arm(kind):
    return armkin.load(SHARED_URDF, body=URDF_FRAME) if kind == "urdf" else armkin.load(MJCF_ROBOT, site=MJCF_FRAME)


def _worst(arm, fk):
    Q = arm.random_poses(1000, seed=1428)
    P, _ = arm.fk(Q)
    return max(np.max(np.abs(fk(q) - p)) for q, p in zip(Q, P))


@pytest.mark.parametrize("kind", ["urdf", "mjcf"])
def test_pinocchio(kind, meshless_urdf):
    pin = peer("pinocchio")
    arm = _arm(kind)
    model = pin.buildModelFromUrdf(meshless_urdf) if kind == "urdf" else pin.buildModelFromMJCF(MJCF_ROBOT)
    data, frame = model.createData(), model.getFrameId(URDF_FRAME if kind == "urdf" else MJCF_FRAME)
    idx = [model.joints[model.getJointId(n)].idx_q for n in arm.joint_names]
    q_pin = pin.neutral(model)

    def fk(q):
        q_pin[idx] = q
        pin.forwardKinematics(model, data, q_pin)
        return pin.updateFramePlacement(model, data, frame).translation

    assert _worst(arm, fk) <= TOL


@pytest.mark.parametrize("kind", ["urdf", "mjcf"])
def test_mujoco(kind):
    mujoco = peer("mujoco")
    arm = _arm(kind)
    if kind == "mjcf":
        model = mujoco.MjModel.from_xml_path(MJCF_ROBOT)
        data, site = mujoco.MjData(model), model.site(MJCF_FRAME).id
        adr = [model.jnt_qposadr[model.joint(n).id] for n in arm.joint_names]

        def fk(q):
            data.qpos[adr] = q
            mujoco.mj_kinematics(model, data)
            return data.site_xpos[site]
    else:
        # MuJoCo's URDF import fuses the fixed tool link away: the URDF as armkin compiled it
        # for MuJoCo (Arm.mujoco_fk, mj_kinematics on that model).
        fk = lambda q: arm.mujoco_fk(q)[0]  # noqa: E731
    assert _worst(arm, fk) <= TOL


def test_placo_on_the_urdf(meshless_urdf):
    placo = peer("placo")
    arm = _arm("urdf")
    robot = placo.RobotWrapper(meshless_urdf)

    def fk(q):
        for name, v in zip(arm.joint_names, q):
            robot.set_joint(name, v)
        robot.update_kinematics()
        return robot.get_T_world_frame(URDF_FRAME)[:3, 3]

    assert _worst(arm, fk) <= TOL
