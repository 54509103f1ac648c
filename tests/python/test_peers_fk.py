"""The peers' FK of the SO-101's tool frame agrees with armkin's within 1e-14 m over 1000 poses:
Pinocchio and MuJoCo on the makers' URDF and on the embedded MJCF, placo (URDF only) on the URDF
(issue 28). A comparison of two different arms would be no benchmark."""
import os
import re
import subprocess
import sys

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


_BIND = re.compile(r"binding file (\S+) \[\d+\] to (\S+) \[\d+\]: normal symbol `([^']+)'")


def _side(path):
    """'debian' for armkin and the urdfdom/tinyxml2 it links, 'cmeel' for the pin wheel's prefix."""
    name = os.path.basename(path)
    if "cmeel.prefix" in path:
        return "cmeel"
    if name.startswith("_armkin") or name.startswith("liburdfdom") or name.startswith("libtinyxml2"):
        return "debian"
    return None


def test_one_urdfdom_each_in_a_process_with_both(tmp_path, meshless_urdf):
    """armkin (Debian's urdfdom 3.0, tinyxml2 9) and Pinocchio/placo (the prefix's urdfdom 4.0,
    tinyxml2 10) in one Python process, each parsing a URDF: the dynamic linker binds no symbol of
    one side to the other (LD_DEBUG=bindings)."""
    peer("pinocchio")
    code = (f"import armkin; armkin.load({SHARED_URDF!r}, body={URDF_FRAME!r})\n"
            f"import pinocchio, placo; pinocchio.buildModelFromUrdf({meshless_urdf!r}); placo.RobotWrapper({meshless_urdf!r})\n"
            f"armkin.load({SHARED_URDF!r}, body={URDF_FRAME!r})\n")
    env = dict(os.environ, LD_DEBUG="bindings", LD_DEBUG_OUTPUT=str(tmp_path / "ld"))
    subprocess.run([sys.executable, "-c", code], check=True, env=env, timeout=300)
    crossings, seen = [], set()
    for log in tmp_path.glob("ld.*"):
        for line in log.read_text(errors="replace").splitlines():
            m = _BIND.search(line)
            if not m:
                continue
            a, b = _side(m.group(1)), _side(m.group(2))
            seen.update(x for x in (a, b) if x)
            # urdfdom's and tinyxml2's symbols, or any symbol they export or import. (GNU unique
            # symbols are unified process-wide by design and cross: Eigen's cache-size statics,
            # std::_Sp_make_shared_tag; Eigen is 3.4 on both sides.)
            xml = any(os.path.basename(f).startswith(("liburdfdom", "libtinyxml2")) for f in m.group(1, 2))
            if a and b and a != b and (xml or "urdf" in m.group(3) or "tinyxml2" in m.group(3)):
                crossings.append(f"{m.group(1)} -> {m.group(2)}: {m.group(3)}")
    assert seen == {"debian", "cmeel"}  # both sides were loaded and resolved symbols
    assert not crossings, crossings[:10]
