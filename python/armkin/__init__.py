"""armkin: kinematics of a MuJoCo arm, in armkin's own arithmetic, checked against MuJoCo.

    >>> import armkin
    >>> arm = armkin.load()              # the embedded SO-101, end frame "gripperframe"
    >>> p, R = arm.fk([0] * arm.n)       # (3,) m and (3, 3)
    >>> P, Rs = arm.fk(Q)                # Q (N, n): (N, 3) and (N, 3, 3)
    >>> sol = arm.ik([0.2, 0.0, 0.1])    # sol.status, sol.q, sol.residual, sol.ok
    >>> arm = armkin.from_mujoco(model)  # the chain of your own mujoco.MjModel, read at the call

Units are SI (m, rad); quaternions are (w, x, y, z); rotation matrices satisfy v_W = R_WE v_E.
Errors: armkin.ModelError (a ValueError) for a bad model or name, TypeError for an argument of
the wrong type, ValueError for a bad value, MemoryError for a batch larger than the memory the
process may allocate, RuntimeError for anything else; each is one line naming the parameter.
"""
import os as _os
import sys as _sys

from . import _armkin
from ._armkin import Arm, IkBatchSolution, IkSolution, IkStatus, ModelError
from . import _config

__all__ = ["load", "from_mujoco", "Arm", "IkStatus", "IkSolution", "IkBatchSolution", "ModelError", "experiments",
           "lerobot", "default_model_path"]


def default_model_path():
    """The embedded SO-101 scene (MJCF): next to an installed package, or the source tree's
    models/ for a build tree's package (both named relative to the package); None if absent."""
    rel = _config.MODEL_DIR_FROM_PACKAGE
    if rel is None:
        return None
    path = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), rel, "so101", "scene.xml"))
    return path if _os.path.isfile(path) else None


def load(path=None, site=None, body=None, joints=None):
    """Load an arm: a model file and the chain from the world to one end frame.

    path    MJCF or URDF file (str or os.PathLike; bytes are refused); None: the embedded SO-101 scene.
    site    end-frame site; None: "gripperframe", unless body is given (both raise ValueError).
    body    end-frame body instead of a site.
    joints  list of joint names that become the chain coordinates, in that order; None: every
            joint on the path (other joints on the path are held at their qpos0).

    Returns an armkin.Arm with
      n            number of chain coordinates (5 on the SO-101)
      joint_names  their joint names, in order
      lower, upper (n,) joint limits, rad (m for a slide); -inf/+inf when unlimited
      fk(q)        (n,) -> (p_WE (3,) m, R_WE (3, 3)); (N, n) -> (N, 3), (N, 3, 3)
      jacobian(q)  (n,) -> (6, n) [linear m/rad; angular rad/rad]; (N, n) -> (N, 6, n)
      ik(target)   (3,) m -> IkSolution; (N, 3) -> IkBatchSolution (see help(Arm.ik))

    Raises armkin.ModelError (a ValueError) with the CLI's one-line message for a missing or
    malformed file, or an unknown site, body or joint (the message lists the valid names).
    """
    return Arm(path, site=site, body=body, joints=joints)  # Arm finds the embedded model for None


_SIZES = ("nq", "nv", "nbody", "njnt", "nsite", "ngeom")


def from_mujoco(model, site=None, body=None, joints=None):
    """An arm from your own compiled model: the chain of a mujoco.MjModel, read at the call.

    model   a mujoco.MjModel (of the mujoco package armkin was built against: one libmujoco in
            the process). Its compiled arrays are copied now (body_pos, body_quat, jnt_*, qpos0,
            site_*, geom_*, the masses and inertias, dof_armature, opt.gravity and the names): an edit of model.body_pos after the call does not
            change this Arm; call from_mujoco again for the edited arm.
    site    end-frame site; None: "gripperframe", unless body is given (both raise ValueError).
    body    end-frame body instead of a site.
    joints  list of joint names that become the chain coordinates, in that order; None: every
            joint on the path (other joints on the path are held at their qpos0).

    Returns an armkin.Arm with fk, jacobian, ik, random_poses and geometry, as armkin.load gives.
    It keeps no compiled model of its own, so Arm.mujoco_fk and Arm.ik(usable=True) raise
    RuntimeError (use armkin.load(path) for those); model_path is None.

    Raises TypeError when model is not a mujoco.MjModel; armkin.ModelError (a ValueError) for a
    ball or free joint on the path, an unknown site, body or joint (the message lists the valid
    names), or a non-finite number or an index out of range in the arrays read.
    """
    mujoco = _sys.modules.get("mujoco")  # an MjModel comes with its module imported
    if mujoco is None or not isinstance(model, mujoco.MjModel):
        t = type(model)
        raise TypeError(f"model must be a mujoco.MjModel, got {t.__module__}.{t.__qualname__}")
    sizes = {name: getattr(model, name) for name in _SIZES}
    arrays = {name: getattr(model, name) for name in _armkin.KINEMATIC_FIELDS}
    gravity_off = model.opt.disableflags & int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)
    arrays["gravity"] = model.opt.gravity * 0.0 if gravity_off else model.opt.gravity
    return _armkin._arm_from_arrays(sizes, arrays, model.names, site=site, body=body, joints=joints)


from . import experiments  # noqa: E402  (needs _armkin)
from . import lerobot  # noqa: E402
