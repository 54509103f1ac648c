// armkin.Arm.ik: one target or a batch, with the solver's options checked as the CLI checks them.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "arm.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/text.hpp"

namespace armkin::py_bind {
namespace {

// direction as (dx, dy, dz) for the end frame's z axis, or (axis, (dx, dy, dz)) with axis "x",
// "y", "z" or 0..2: written as the CLI's AXIS:DX,DY,DZ (17 digits: the same doubles) and read by
// its parser, experiments::parse_direction, so that both faces take the same directions.
void parse_direction(py::handle d, IkTarget& t) {
  py::object vec = py::reinterpret_borrow<py::object>(d);
  std::string axis = "z";
  if (py::isinstance<py::tuple>(d) && py::len(d) == 2) {
    py::tuple pair = py::reinterpret_borrow<py::tuple>(d);
    py::object a = pair[0];
    if (py::isinstance<py::str>(a)) {
      axis = a.cast<std::string>();
    } else {
      // An axis index (Python's spelling only): 0, 1, 2 are "x", "y", "z".
      axis = std::string(1, static_cast<char>('x' + whole_number(a, "direction axis", 0, 2)));
    }
    vec = pair[1];
  }
  const Array v = as_float64(vec, "direction");
  if (v.ndim() != 1 || v.shape(0) != 3) throw ArgumentError("direction must be three finite numbers, got shape " + shape_string(v));
  std::string text = axis + ":";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) text += ',';
    text += format_g(v.data()[i], 17);
  }
  const experiments::IkDirection parsed = experiments::parse_direction(text);
  t.axis = parsed.axis;
  t.direction_W = parsed.direction_W;
  t.has_direction = true;
}


double positive(py::handle v, const char* name, const char* unit) {
  const double x = real_number(v, name);
  if (!std::isfinite(x) || x <= 0)
    throw ArgumentError(std::string(name) + " must be a finite number > 0 (" + unit + "), got " + py::str(v).cast<std::string>());
  return x;
}

}  // namespace

py::object Arm::ik(py::handle target_in, py::handle q0_in, py::handle method_in, py::object tol,
              py::object direction, py::handle usable_in, py::handle seed, py::object threads, py::object rotation,
              py::object rotation_weight, py::object max_iterations, py::object max_restarts) {
  const bool usable = flag_arg(usable_in, "usable");
  if (usable) need_model("Arm.ik(usable=True)", "or check the floor with MuJoCo's collision on your model");
  IkOptions options = IkOptions::preset(parse_ik_method(text_arg(method_in, "method", "'default' or 'dls'")));
  options.seed = seed_arg(seed, "seed");
  check_threads(threads);
  if (!tol.is_none()) options.tolerance = positive(tol, "tol", "m");
  if (!rotation_weight.is_none()) options.rotation_weight = positive(rotation_weight, "rotation_weight", "m/rad");
  if (!max_iterations.is_none())
    options.max_iterations = static_cast<int>(whole_number(max_iterations, "max_iterations", 1, kMaxIkIterations));
  if (!max_restarts.is_none())
    options.max_restarts = static_cast<int>(whole_number(max_restarts, "max_restarts", 0, kMaxIkIterations));
  IkTarget base;
  if (!direction.is_none()) parse_direction(direction, base);
  if (!rotation.is_none()) {
    if (!direction.is_none()) throw ArgumentError("give rotation or direction, not both");
    const Array R = as_float64(rotation, "rotation");
    if (R.ndim() != 2 || R.shape(0) != 3 || R.shape(1) != 3)
      throw ArgumentError("rotation must have shape (3, 3), got " + shape_string(R));
    check_finite(R.data(), 9, 3, "rotation");
    std::copy(R.data(), R.data() + 9, base.R_WE.begin());
    // The library's rule (armkin/ik.hpp): orthonormal with determinant +1, within 1e-6.
    const std::string problem = rotation_target_problem(base.R_WE);
    if (!problem.empty()) throw ArgumentError("rotation " + problem);
    base.has_rotation = true;
  }
  const int dof = n();
  // A batch's outputs and working arrays, a target each.
  std::optional<experiments::MemoryRequest> memory;
  const Array target = as_float64(target_in, "target", &memory,
                                  (sizeof(IkTarget) + sizeof(IkStatus) + 6) / 8.0 + 2.0 * dof + 1);
  // q0: none, one seed for every target, or one per target.
  std::optional<Array> q0;
  if (!q0_in.is_none()) q0 = as_float64(q0_in, "q0");

  if (target.ndim() == 1 && target.shape(0) == 3) {
    check_finite(target.data(), 3, 0, "target");
    experiments::check_target_range(target.data(), 3);
    base.p_WE = {target.data()[0], target.data()[1], target.data()[2]};
    const double* seed_q = nullptr;
    if (q0) {
      if (q0->ndim() != 1 || q0->shape(0) != dof)
        throw ArgumentError("q0 must have shape (" + std::to_string(dof) + ",), got " + shape_string(*q0));
      check_seed(q0->data());
      seed_q = q0->data();
    }
    return py::cast(solve_one(base, seed_q, options, usable));
  }
  if (target.ndim() != 2 || target.shape(1) != 3)
    throw ArgumentError("target must have shape (3,) or (N, 3), got " + shape_string(target));
  const long N = target.shape(0);
  if (N > kMaxBatchRows) throw ArgumentError("at most 2^30 targets per batch");
  check_finite(target.data(), N * 3, 3, "target");
  experiments::check_target_range(target.data(), N * 3);
  std::vector<double> seeds;
  if (q0) {
    if (q0->ndim() == 1 && q0->shape(0) == dof) {
      check_seed(q0->data());
      seeds.resize(static_cast<size_t>(N) * dof);
      for (long k = 0; k < N; ++k) std::copy(q0->data(), q0->data() + dof, seeds.begin() + k * dof);
    } else if (q0->ndim() == 2 && q0->shape(0) == N && q0->shape(1) == dof) {
      for (long k = 0; k < N; ++k) check_seed(q0->data() + k * dof);
      seeds.assign(q0->data(), q0->data() + N * dof);
    } else {
      throw ArgumentError("q0 must have shape (" + std::to_string(dof) + ",) or (" + std::to_string(N) + ", " +
                          std::to_string(dof) + "), got " + shape_string(*q0));
    }
  }
  std::vector<IkTarget> targets(N, base);
  for (long k = 0; k < N; ++k) targets[k].p_WE = {target.data()[3 * k], target.data()[3 * k + 1], target.data()[3 * k + 2]};
  IkBatchSolution out;
  out.q = Array(std::vector<py::ssize_t>{N, dof});
  out.residual = Array(N);
  out.iterations = py::array_t<int32_t>(N);
  out.status = py::array_t<int8_t>(N);
  out.ok = py::array_t<bool>(N);
  std::vector<IkStatus> status(N);
  double* qd = out.q.mutable_data();
  double* rd = out.residual.mutable_data();
  int* it = reinterpret_cast<int*>(out.iterations.mutable_data());
  const int t = thread_count(threads, N);
  if (usable) {
    // The floor check owns one mjData, and the single-call workspace is the GIL's: one target
    // at a time, on this thread, with the GIL held.
    for (long k = 0; k < N; ++k) {
      const IkSolution s = solve_one(targets[k], seeds.empty() ? nullptr : seeds.data() + k * dof, options, true);
      std::copy(s.q.data(), s.q.data() + dof, qd + k * dof);
      status[k] = s.status;
      rd[k] = s.residual;
      it[k] = s.iterations;
    }
  } else if (N > 0) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(batch_mutex_);
    batch_ik(chain(), batch(t), targets.data(), static_cast<int>(N), seeds.empty() ? nullptr : seeds.data(), options,
             qd, status.data(), rd, it);
  }
  for (long k = 0; k < N; ++k) {
    out.status.mutable_data()[k] = static_cast<int8_t>(status[k]);
    out.ok.mutable_data()[k] = status[k] == IkStatus::kSolved;
  }
  return py::cast(std::move(out));
}

void Arm::check_seed(const double* q) const {
  check_finite(q, n(), 0, "q0");
  experiments::check_joint_limits(chain(), q, "q0");  // the CLI's --from rule
}

IkSolution Arm::solve_one(const IkTarget& target, const double* q0, IkOptions options, bool usable) {
  if (!ik_ws_) ik_ws_ = std::make_unique<IkWorkspace>(chain());
  if (usable) {
    if (!floor_) floor_ = std::make_unique<mj::FloorCheck>(arm_.model.get(), chain());
    mj::solve_usable_ik(chain(), *floor_, target, q0, options, *ik_ws_, ik_result_);
  } else {
    solve_ik(chain(), target, q0, options, *ik_ws_, ik_result_);
  }
  IkSolution s;
  s.status = ik_result_.status;
  s.residual = ik_result_.residual;
  s.residual_rad = ik_result_.residual_rad;
  s.iterations = ik_result_.iterations;
  s.restarts = ik_result_.restarts;
  s.q = Array(n());
  std::copy(ik_result_.q.begin(), ik_result_.q.end(), s.q.mutable_data());
  return s;
}

}  // namespace armkin::py_bind
