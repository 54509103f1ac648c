// armkin.Arm as Python sees it: the class, its IK result types and armkin._arm_from_arrays.
#include <pybind11/stl.h>

#include <memory>

#include "arm.hpp"

namespace armkin::py_bind {
namespace {

const char* kLoadDoc = R"(Load an arm: a model file and the chain from the world to one end frame.

path    MJCF or URDF file (str or os.PathLike; bytes are refused); None: the embedded SO-101 scene.
site    end-frame site; None: "gripperframe", unless body is given (both: ValueError).
body    end-frame body instead of a site.
joints  list of joint names that become the chain coordinates, in that order; None: every
        joint on the path. Other joints on the path are held at their qpos0.

Returns an Arm. Raises armkin.ModelError (a ValueError) with the CLI's one-line message for a
missing or malformed file, or an unknown site, body or joint (the message lists the valid ones).)";

const char* kFkDoc = R"(Forward kinematics of the end frame (E) in the world (W).

q        (n,) joint coordinates (rad for hinges, m for slides), or (N, n) for N poses.
threads  batches only: worker threads, 1 to 64 (None: all cores, at most 64, when N >= 4096,
         else 1).

Returns (p_WE, R_WE): (3,) position in m and (3, 3) rotation matrix (v_W = R_WE v_E), or
(N, 3) and (N, 3, 3) for a batch. A batch is within 5e-16 m (1e-15 per rotation entry) of the
single calls, and the same whatever the thread count. A C-contiguous float64 q is read in place; other real dtypes are converted. Raises
ValueError for a wrong shape, a complex or non-numeric dtype, or a non-finite entry. Batches
release the GIL. A batch's arrays are new and the caller's own; one of 1 MiB or more takes memory
that an earlier batch's freed array used (no page zeroing; at most 4 such blocks, 512 MB, are
kept free, none once no Arm is left), never memory a live array or view still uses.)";

const char* kJacobianDoc = R"(Geometric Jacobian of the end frame, world-aligned, at the end-frame point
(the layout of MuJoCo's mj_jacSite).

q        (n,) or (N, n) joint coordinates (rad or m).
threads  batches only: worker threads, 1 to 64 (None: all cores, at most 64, when N >= 4096,
         else 1).

Returns (6, n), or (N, 6, n): rows 0-2 are the linear part (m/rad; m/m for a slide), rows 3-5
the angular part (rad/rad; 0 for a slide). Raises ValueError as fk does. A batch's array comes
from fk's cache of freed output memory when it is 1 MiB or more.)";

const char* kGravityDoc = R"(Gravity torques: the generalized forces that hold the arm still at q, against
the model's gravity (MuJoCo's mj_rne at zero velocity and acceleration, the bias qfrc_bias at
rest), computed by armkin's own recursive Newton-Euler from the model's masses and inertias.

q  (n,) or (N, n) joint coordinates (rad or m).

Returns (n,) or (N, n): N m for hinges, N for slides. Armature, damping and friction are not in
it. Raises ValueError as fk does.)";

const char* kInverseDynamicsDoc = R"(Inverse dynamics: the generalized forces that give the chain the
velocities qd and accelerations qdd at q, gravity included (the terms of MuJoCo's mj_rne; no
armature, damping, friction loss or passive force: mj_inverse adds dof_armature * qacc).
Bodies past the end frame and joints off the chain ride along, held at qpos0.

q    (n,) or (N, n) joint coordinates (rad or m).
qd   the same shape: joint velocities (rad/s or m/s).
qdd  the same shape: joint accelerations (rad/s^2 or m/s^2).

Returns q's shape: N m for hinges, N for slides. Raises ValueError for a wrong shape or a
non-finite entry.)";

const char* kIkDoc = R"(Inverse kinematics: joint coordinates that put the end frame at target.

target     (3,) end-frame position in W, m; or (N, 3) for N targets (solved in parallel,
           GIL released).
q0         (n,) first seed within the joint limits, or (N, n) one per target; None: the
           solver's own seeds (the default method's seed table).
method     "default" (Levenberg-Marquardt with an active set for the limits, seeded from a
           table of sampled poses) or "dls" (the lesson's damped least squares, 0.1 mm).
tol        position tolerance, m (None: 1e-9 for "default", 1e-4 for "dls").
direction  also point an end-frame axis: (dx, dy, dz) for its z axis, or (axis, (dx, dy, dz))
           with axis "x", "y" or "z". Tolerance 1e-9 rad.
usable     reject solutions that push an arm geom into the floor (MuJoCo collision; the
           model needs a geom named "floor"). A target below the floor is UNREACHABLE.
seed       restart generator seed: the same seed gives the same answer.
threads    batches only: worker threads, 1 to 64 (None: all cores, at most 64, when N >= 4096,
           else 1).
rotation   (3, 3) target rotation R_WE instead of a direction: the full pose (6 rows). On a
           5-joint arm most poses are out of reach; the solver then stops at the weighted
           least-squares optimum and says UNREACHABLE (armkin.lerobot uses this). It must be a
           rotation: orthonormal with determinant +1 within 1e-6 (float32 passes), else ValueError.
rotation_weight  m per rad: how a radian of orientation error weighs against a metre (0.1).
max_iterations   per attempt (default 40); max_restarts: attempts after the first (default 50;
           0 keeps the answer on q0's branch); whole numbers up to 1000000 (TypeError for 2.5).

Returns an IkSolution (one target) with
  status        armkin.IkStatus: SOLVED (within tol), NOT_CONVERGED (budget ran out),
                UNREACHABLE (stopped short of the target, or every solution was rejected),
                INVALID_INPUT
  q             (n,) joint coordinates, always within the limits (the closest found on failure)
  residual      position error |p_WE(q) - target|, m
  residual_rad  direction error, rad (0 without direction)
  iterations    total solver iterations; restarts: attempts after the first
  ok            status == SOLVED
or an IkBatchSolution (N targets) with arrays status (N,) int8 (IkStatus values), q (N, n),
residual (N,) m, iterations (N,) int32 and ok (N,) bool. Raises ValueError (same messages as the
CLI) for an unknown method, a non-finite target, a bad direction or a q0 outside the limits.)";

}  // namespace

void add_arm(py::module_& m) {
  py::enum_<IkStatus>(m, "IkStatus", py::arithmetic(), "IK outcome (also the int8 values of a batch's status array)")
      .value("SOLVED", IkStatus::kSolved, "residual within the tolerance")
      .value("NOT_CONVERGED", IkStatus::kNotConverged, "the iteration / restart budget ran out")
      .value("UNREACHABLE", IkStatus::kUnreachable, "every attempt stopped short of the target, or was rejected")
      .value("INVALID_INPUT", IkStatus::kInvalidInput, "the input could not be solved as given");

  py::class_<IkSolution>(m, "IkSolution", "One IK answer; see Arm.ik.")
      .def_readonly("status", &IkSolution::status, "armkin.IkStatus")
      .def_readonly("q", &IkSolution::q, "(n,) joint coordinates within the limits, rad or m")
      .def_readonly("residual", &IkSolution::residual, "position error, m")
      .def_readonly("residual_rad", &IkSolution::residual_rad, "direction error, rad")
      .def_readonly("iterations", &IkSolution::iterations, "solver iterations over all attempts")
      .def_readonly("restarts", &IkSolution::restarts, "attempts after the first")
      .def_property_readonly("ok", &IkSolution::ok, "status == IkStatus.SOLVED")
      .def("__repr__", [](const IkSolution& s) {
        return "IkSolution(status=" + std::string(to_string(s.status)) + ", q=" + py::repr(s.q).cast<std::string>() +
               ", residual=" + py::repr(py::float_(s.residual)).cast<std::string>() +
               ", iterations=" + std::to_string(s.iterations) + ")";
      });

  py::class_<IkBatchSolution>(m, "IkBatchSolution", "IK answers for N targets; see Arm.ik.")
      .def_readonly("status", &IkBatchSolution::status, "(N,) int8, IkStatus values")
      .def_readonly("q", &IkBatchSolution::q, "(N, n) joint coordinates, rad or m")
      .def_readonly("residual", &IkBatchSolution::residual, "(N,) position errors, m")
      .def_readonly("iterations", &IkBatchSolution::iterations, "(N,) int32")
      .def_readonly("ok", &IkBatchSolution::ok, "(N,) bool: status == SOLVED");

  py::class_<Arm> arm_class(m, "Arm", "A loaded arm: the model and its chain, extracted once. Make one with armkin.load.");
  arm_class
      .def(py::init([](py::object path, py::object site, py::object body, py::object joints) {
             const ChainSpec spec = make_spec(site, body, joints);
             return std::make_unique<Arm>(model_or_embedded(path, "path"), spec);
           }),
           py::arg("path") = py::none(), py::arg("site") = py::none(), py::arg("body") = py::none(),
           py::arg("joints") = py::none(), kLoadDoc)
      .def_property_readonly("n", &Arm::n, "number of chain coordinates")
      .def_property_readonly("joint_names", [](const Arm& a) { return a.chain().coord_names(); },
                             "the chain coordinates' joint names, in order")
      .def_property_readonly("lower", [](const Arm& a) { return a.limits(false); },
                             "(n,) lower joint limits, rad or m (-inf for an unlimited joint)")
      .def_property_readonly("upper", [](const Arm& a) { return a.limits(true); },
                             "(n,) upper joint limits, rad or m (+inf for an unlimited joint)")
      .def_property_readonly("model_path", &Arm::model_path,
                             "the model file that was loaded (None for an arm made by armkin.from_mujoco)")
      .def_property_readonly("end_frame", [](const Arm& a) { return a.chain().end().name; }, "the end frame's name")
      .def("__repr__", [](const Arm& a) {
        // What was loaded, as a user would pass it again: the file (an Arm made by from_mujoco has
        // none), the end frame by its kind, and the chain's coordinates.
        const auto& end = a.chain().end();
        const std::string chain = std::string(end.kind == EndKind::kSite ? "site=" : "body=") +
                                  py::repr(py::str(end.name)).cast<std::string>() +
                                  ", joints=" + py::repr(py::cast(a.chain().coord_names())).cast<std::string>();
        const py::object path = a.model_path();
        if (path.is_none()) return "<armkin.Arm from a mujoco.MjModel, " + chain + ">";
        return "armkin.Arm(" + py::repr(path).cast<std::string>() + ", " + chain + ")";
      })
      .def("fk", &Arm::fk, py::arg("q"), py::arg("threads") = py::none(), kFkDoc)
      .def("gravity", [](Arm& a, py::handle q) { return a.dynamics(q, py::none(), py::none()); }, py::arg("q"), kGravityDoc)
      .def("inverse_dynamics", &Arm::dynamics, py::arg("q"), py::arg("qd"), py::arg("qdd"), kInverseDynamicsDoc)
      .def("jacobian", &Arm::jacobian, py::arg("q"), py::arg("threads") = py::none(), kJacobianDoc)
      .def("ik", &Arm::ik, py::arg("target"), py::arg("q0") = py::none(), py::arg("method") = "default",
           py::arg("tol") = py::none(), py::arg("direction") = py::none(), py::arg("usable") = false,
           py::arg("seed") = 1, py::arg("threads") = py::none(), py::arg("rotation") = py::none(),
           py::arg("rotation_weight") = py::none(), py::arg("max_iterations") = py::none(),
           py::arg("max_restarts") = py::none(), kIkDoc)
      .def("mujoco_fk", &Arm::mujoco_fk, py::arg("q"),
           "MuJoCo's own answer for one pose: mj_kinematics on the loaded model (the reference armkin is "
           "checked against). q (n,), rad or m. Returns (p_WE (3,) m, R_WE (3, 3)).")
      .def("random_poses", &Arm::random_poses, py::arg("count"), py::arg("seed") = 1,
           "(count, n) random joint coordinates within the limits: the poses the experiments draw for the "
           "same seed (xoshiro256**; an unlimited hinge uses [-pi, pi]).")
      .def("geometry", &Arm::geometry,
           "The chain's fixed offsets and joints: {'bodies': [{'name', 'pos' (3,) m, 'quat' (4,) (w, x, y, z), "
           "'joints': [{'name', 'type', 'axis' (3,), 'pos' (3,) m, 'qpos0', 'coord'}]}], 'end': {'name', "
           "'kind', 'pos', 'quat'}}, each in its parent body's frame, as MuJoCo compiled them.");
  add_fk_method(arm_class, kFkDoc);

  // armkin.from_mujoco's binding: python/armkin/__init__.py reads these attributes off the MjModel.
  m.attr("KINEMATIC_FIELDS") = py::tuple(py::cast(kinematic_field_names()));
  m.def(
      "_arm_from_arrays",
      [](const py::dict& sizes, const py::dict& arrays, const py::bytes& names, py::object site, py::object body,
         py::object joints) {
        const ChainSpec spec = make_spec(site, body, joints);
        return std::make_unique<Arm>(kinematic_arrays_from(sizes, arrays, names), spec);
      },
      py::arg("sizes"), py::arg("arrays"), py::arg("names"), py::arg("site") = py::none(),
      py::arg("body") = py::none(), py::arg("joints") = py::none(),
      "An Arm from a compiled model's arrays (see armkin.from_mujoco, which calls it).");
}

}  // namespace armkin::py_bind
