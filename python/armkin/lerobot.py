"""A drop-in for LeRobot's kinematics (lerobot/model/kinematics.py) on armkin instead of placo.

    # from lerobot.model.kinematics import RobotKinematics
    from armkin.lerobot import RobotKinematics

    kin = RobotKinematics("so101_new_calib.urdf", target_frame_name="gripper_frame_link")
    T = kin.forward_kinematics(joint_pos_deg)                        # (4, 4) pose, m
    joint_pos_deg = kin.inverse_kinematics(joint_pos_deg, T_target)  # degrees in and out
    J = kin.compute_frame_jacobian(joint_pos_deg)                    # (6, n): linear rows first

The same signatures, units (degrees for joints, metres for poses) and conventions as LeRobot's.
The URDF (or MJCF) is read by armkin's model loader, meshes not needed. The IK solves the
weighted pose task to convergence within the joint limits, seeded from current_joint_pos and
restricted to that seed's branch (no random restarts): LeRobot calls it at every control tick,
and a jump to another branch of the 5-joint arm's solutions would throw the arm across the table.
"""
import numpy as np

from . import ModelError, load
from ._armkin import _as_float64, _check_path, _joint_names, _optional_text, _real_number, _rotation_problem

__all__ = ["RobotKinematics"]


class RobotKinematics:
    """Forward and inverse kinematics of one frame of a robot, LeRobot's API on armkin.

    urdf_path          URDF or MJCF file (str or os.PathLike).
    target_frame_name  the frame that FK reports and IK places: a link (body) of the model, or
                       an MJCF site (default "gripper_frame_link", the SO-101 URDF's tool frame).
    joint_names        the joints that joint_pos_deg lists, in order; None: as LeRobot's (placo's),
                       every movable joint of the URDF depth first (the SO-101's five arm joints
                       and the gripper); an MJCF: the joints on the path to the target frame.
                       Joints that do not move the frame (the gripper) pass through IK unchanged.
                       Values after these (the gripper) pass through inverse_kinematics unchanged.
    """

    def __init__(self, urdf_path, target_frame_name="gripper_frame_link", joint_names=None):
        # Each argument by Arm's converters, so that a message names this class's parameter.
        _check_path(urdf_path, "urdf_path")
        if _optional_text(target_frame_name, "target_frame_name", "a link or site name") is None:
            raise TypeError("target_frame_name must be a str (a link or site name), got NoneType")
        _joint_names(joint_names, "joint_names")
        self.urdf_path = urdf_path
        self.target_frame_name = target_frame_name
        path = _load_frame(urdf_path, target_frame_name, None)
        # placo's velocity vector: the floating base's 6, then every joint of the model in
        # Pinocchio's order (depth first from the root link); an MJCF: the path's joints.
        self._model_joints = _urdf_joints(urdf_path) or list(path.joint_names)
        self.joint_names = list(self._model_joints if joint_names is None else joint_names)
        for name in self.joint_names:
            if name not in self._model_joints:
                raise ModelError(f"unknown joint '{name}'; joints: {', '.join(self._model_joints)}")
        self._arm = _load_frame(urdf_path, target_frame_name, [j for j in self.joint_names if j in path.joint_names])
        # The chain's coordinates among joint_names (the gripper moves no tool frame).
        self._index = np.array([self.joint_names.index(j) for j in self._arm.joint_names], dtype=np.intp)
        self._n = len(self.joint_names)
        self._lower = self._arm.lower
        self._upper = self._arm.upper
        self._frames = {}

    def get_joint_v_offsets(self, joint_names=None):
        """Column indices of joints (default: joint_names) in placo's 6 x nv frame Jacobian: the
        floating base's 6 columns first, then the model's joints in Pinocchio's order."""
        names = self.joint_names if joint_names is None else _joint_names(joint_names, "joint_names")
        for name in names:
            if name not in self._model_joints:
                raise ValueError(f"unknown joint '{name}'; joints: {', '.join(self._model_joints)}")
        return [6 + self._model_joints.index(name) for name in names]

    def forward_kinematics(self, joint_pos_deg):
        """(4, 4) homogeneous pose of the target frame in the world (metres), for joint positions
        in degrees (the first len(joint_names) values of joint_pos_deg are read)."""
        q = np.deg2rad(self._angles(joint_pos_deg, "joint_pos_deg")[self._index])
        p, R = self._arm.fk(q)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = p
        return T

    def inverse_kinematics(self, current_joint_pos, desired_ee_pose, position_weight=1.0, orientation_weight=0.01):
        """Joint positions (degrees) that place the target frame at desired_ee_pose ((4, 4), m).

        Minimises position_weight^2 |p - p*|^2 + orientation_weight^2 |angle(R* R^T)|^2 (metres
        and radians) within the joint limits, iterating to convergence from current_joint_pos
        (degrees), on that seed's branch. orientation_weight=0 reaches for the position alone.
        A target out of reach gives the closest pose found. Values of current_joint_pos after
        the len(joint_names) joints (the gripper) are returned unchanged.
        """
        current = _as_float64(current_joint_pos, "current_joint_pos")
        q0 = np.clip(np.deg2rad(self._angles(current, "current_joint_pos")[self._index]), self._lower, self._upper)
        T = _as_float64(desired_ee_pose, "desired_ee_pose")
        if T.shape != (4, 4):
            raise ValueError(f"desired_ee_pose must have shape (4, 4), got {T.shape}")
        if not np.isfinite(T).all():
            raise ValueError("desired_ee_pose must be finite")
        # A pose, or refused: Arm.ik's rule for the rotation, and the homogeneous last row.
        if np.max(np.abs(T[3] - (0.0, 0.0, 0.0, 1.0))) > 1e-6:
            raise ValueError(f"desired_ee_pose's last row must be (0, 0, 0, 1), got {tuple(float(x) for x in T[3])}")
        problem = _rotation_problem(T[:3, :3])
        if problem:
            raise ValueError(f"desired_ee_pose's rotation (its upper-left 3x3) {problem}")
        if np.max(np.abs(T[:3, 3])) > 1e6:
            raise ValueError("desired_ee_pose is too far: each coordinate must be within 1e6 m of the origin")
        position_weight = _real_number(position_weight, "position_weight")
        orientation_weight = _real_number(orientation_weight, "orientation_weight")
        if not (np.isfinite(position_weight) and position_weight > 0):
            raise ValueError(f"position_weight must be a finite number > 0, got {position_weight}")
        if not (np.isfinite(orientation_weight) and orientation_weight >= 0):
            raise ValueError(f"orientation_weight must be a finite number >= 0, got {orientation_weight}")
        if orientation_weight == 0:
            sol = self._arm.ik(T[:3, 3], q0=q0, max_restarts=0, max_iterations=100)
        else:
            sol = self._arm.ik(T[:3, 3], q0=q0, rotation=T[:3, :3], rotation_weight=orientation_weight / position_weight,
                               max_restarts=0, max_iterations=100)
        # Joints that do not move the frame (the gripper) and trailing values pass through.
        out = current.copy()
        out[self._index] = np.rad2deg(sol.q)
        return out if current.shape[0] > self._n else out[: self._n]

    def compute_frame_jacobian(self, joint_pos_deg, frame_name=None, joint_names=None):
        """(6, n) Jacobian of a frame (default: the target frame) at joint_pos_deg (degrees): rows
        0-2 linear velocity (m/rad), rows 3-5 angular velocity (rad/rad), taken at the frame's
        origin with the world's axes (placo's LOCAL_WORLD_ALIGNED). Columns follow joint_names
        (default: this object's joint_names); joints that do not move the frame give zeros."""
        q = np.deg2rad(self._angles(joint_pos_deg, "joint_pos_deg"))
        frame = _optional_text(frame_name, "frame_name", "a link or site name")
        frame = self.target_frame_name if frame is None else frame
        if frame == self.target_frame_name:
            J, names = self._arm.jacobian(q[self._index]), self._arm.joint_names
        else:
            arm, index = self._frame_arm(frame)
            J, names = arm.jacobian(q[index]), arm.joint_names
        columns = self.joint_names if joint_names is None else _joint_names(joint_names, "joint_names")
        out = np.zeros((6, len(columns)))
        for c, name in enumerate(columns):
            if name not in self.joint_names:
                raise ValueError(f"unknown joint '{name}'; joints: {', '.join(self.joint_names)}")
            if name in names:
                out[:, c] = J[:, names.index(name)]
        return out

    def compensate_sag(self, joint_pos_deg, kp):
        """Servo targets (degrees) that make joint_pos_deg the position servos' resting pose under
        gravity: a model-based feed-forward for position-servo arms, which sag under their own
        weight and stop short of their target. At rest a servo holds kp (u - q) = tau_g(q), so
        u = q + tau_g(q) / kp, with tau_g armkin's own gravity torques from the model's masses
        (Arm.gravity). Only as good as the model's masses, and kp must be the servos' own
        position gain, N m/rad: one number, or one per chain joint. Joints that do not move the
        target frame (the gripper) pass through unchanged; friction is not modelled."""
        a = self._angles(joint_pos_deg, "joint_pos_deg")
        n = len(self._index)
        gains = _as_float64(kp, "kp")
        if gains.ndim == 0:
            gains = np.full(n, float(gains))
        if gains.shape != (n,) or not np.all(np.isfinite(gains)) or np.any(gains <= 0):
            raise ValueError(f"kp must be one finite number > 0 (N m/rad) or {n} of them ({', '.join(self._arm.joint_names)}), "
                             f"got {kp!r}")
        q = np.deg2rad(a[self._index])
        out = np.array(_as_float64(joint_pos_deg, "joint_pos_deg"), copy=True)
        out[self._index] = np.rad2deg(q + self._arm.gravity(q) / gains)
        return out

    def _angles(self, joint_pos_deg, name):
        # Arm.fk's rule: real numbers of any dtype, complex refused (never its real part alone).
        a = _as_float64(joint_pos_deg, name)
        if a.ndim != 1 or a.shape[0] < self._n:
            raise ValueError(f"{name} must have at least {self._n} values ({', '.join(self.joint_names)}), "
                             f"got shape {a.shape}")
        if not np.isfinite(a[: self._n]).all():
            raise ValueError(f"{name} must be finite")
        return a[: self._n]

    def _frame_arm(self, frame):
        # Another frame: its own chain over the joints it shares with this one.
        if frame not in self._frames:
            path = _load_frame(self.urdf_path, frame, None).joint_names
            shared = [j for j in path if j in self.joint_names]
            arm = _load_frame(self.urdf_path, frame, shared)
            self._frames[frame] = (arm, np.array([self.joint_names.index(j) for j in shared], dtype=np.intp))
        return self._frames[frame]


def _urdf_joints(path):
    """A URDF's movable joints in Pinocchio's (placo's) order, depth first from the root link;
    None for an MJCF. Called after armkin's loader has read the file."""
    import xml.etree.ElementTree as ET
    root = ET.parse(path).getroot()
    if root.tag != "robot":
        return None
    children, child_links = {}, set()
    for j in root.findall("joint"):
        parent, child = j.find("parent").get("link"), j.find("child").get("link")
        children.setdefault(parent, []).append((j, child))
        child_links.add(child)
    roots = [link.get("name") for link in root.findall("link") if link.get("name") not in child_links]
    out = []

    def visit(link):
        for j, child in children.get(link, []):
            if j.get("type") not in ("fixed", "floating"):
                out.append(j.get("name"))
            visit(child)
    visit(roots[0])
    return out


def _load_frame(path, frame, joints):
    """The chain to a link (body) named frame, or else to a site of that name."""
    try:
        return load(path, body=frame, joints=joints)
    except ModelError as body_error:
        try:
            return load(path, site=frame, joints=joints)
        except ModelError:
            raise body_error from None
