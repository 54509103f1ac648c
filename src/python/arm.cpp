// armkin.Arm's FK, Jacobian and dynamics, its batches and its helpers (arm.hpp).
#include "arm.hpp"

#include <algorithm>
#include <atomic>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/random.hpp"
#include "output_cache.hpp"

namespace armkin::py_bind {
namespace {

// The first non-finite entry of values (rows x row_length), or -1, scanned on the batch's
// threads (a 10^6-pose batch is 40 MB to read).
struct FiniteScan {
  const double* values;
  long row_length;
  mutable std::atomic<long> first{-1};
  static void run(const void* ctx, BatchWorkspace::Slot&, int begin, int end) {
    const auto& s = *static_cast<const FiniteScan*>(ctx);
    const long bad = first_non_finite(s.values + begin * s.row_length, (end - begin) * s.row_length);
    if (bad < 0) return;
    const long index = begin * s.row_length + bad;
    long seen = s.first.load();
    while ((seen < 0 || index < seen) && !s.first.compare_exchange_weak(seen, index)) {
    }
  }
};
long scan_finite(BatchWorkspace& ws, const double* values, long rows, long row_length) {
  const FiniteScan scan{values, row_length};
  ws.run(&FiniteScan::run, &scan, static_cast<int>(rows), 8192);
  return scan.first.load();
}

// The batch FK with the finiteness check folded in: each thread checks a block of poses and
// runs forward_kinematics_end_many (what batch_fk runs, so the same bits) on it while it is
// still in cache, instead of a separate pass over the whole input first. Returns the first
// non-finite entry's index, or -1 (then every pose was computed).
struct FkCheckedJob {
  const Chain* chain;
  const double* q;
  double* p;
  double* R;
  long dof;
  mutable std::atomic<long> first{-1};
  static void run(const void* ctx, BatchWorkspace::Slot&, int begin, int end) {
    const auto& j = *static_cast<const FkCheckedJob*>(ctx);
    constexpr int kBlock = 512;  // poses: 20 KB of angles for the SO-101, well inside L1/L2
    for (int b = begin; b < end; b += kBlock) {
      const int n = std::min(kBlock, end - b);
      const double* qb = j.q + static_cast<size_t>(b) * j.dof;
      const long bad = first_non_finite(qb, n * j.dof);
      if (bad >= 0) {
        const long index = b * j.dof + bad;
        long seen = j.first.load();
        while ((seen < 0 || index < seen) && !j.first.compare_exchange_weak(seen, index)) {
        }
        return;
      }
      forward_kinematics_end_many(*j.chain, qb, n, j.p + 3 * static_cast<size_t>(b), j.R + 9 * static_cast<size_t>(b));
    }
  }
};

struct JacobianJob {
  const Chain* chain;
  const double* q;
  double* out;
  int dof;
  // Each item is forward_kinematics + jacobian, as in the single call: the same bits.
  static void run(const void* ctx, BatchWorkspace::Slot& slot, int begin, int end) {
    const auto& j = *static_cast<const JacobianJob*>(ctx);
    for (int k = begin; k < end; ++k) {
      forward_kinematics(*j.chain, j.q + static_cast<size_t>(k) * j.dof, slot.fk);
      double* J = j.out + static_cast<size_t>(k) * 6 * j.dof;
      armkin::jacobian(*j.chain, slot.fk, J, J + 3 * j.dof);
    }
  }
};


mj::Arm from_arrays(KinematicArrays arrays, const ChainSpec& spec) {
  mj::Arm a;
  a.arrays = std::move(arrays);
  try {
    a.chain = extract_chain(a.arrays, spec);
  } catch (const InputError& e) {
    throw ModelError(e.what());
  }
  return a;
}

mj::Arm load(const std::string& path, const ChainSpec& spec) {
  try {
    return with_mujoco_messages([&] { return mj::load_arm(path, spec); });
  } catch (const InputError& e) {
    throw ModelError(e.what());
  }
}

}  // namespace

Arm::Arm(const std::string& path, const ChainSpec& spec) : arm_(load(path, spec)), fk_(arm_.chain) {
  output_cache_arm_made();
}
Arm::Arm(KinematicArrays arrays, const ChainSpec& spec) : arm_(from_arrays(std::move(arrays), spec)), fk_(arm_.chain) {
  output_cache_arm_made();
}
Arm::~Arm() { output_cache_arm_gone(); }

Array Arm::limits(bool upper) const {
  Array out(n());
  for (int c = 0; c < n(); ++c) out.mutable_data()[c] = upper ? limit_range(chain(), c).upper : limit_range(chain(), c).lower;
  return out;
}

py::tuple Arm::fk(py::handle q_in, py::object threads) {
  check_threads(threads);
  // One pose of float64 in C order, the common case: read in place, with no wrapper.
  if (is_float64_c(q_in.ptr())) {
    const auto* a = py::detail::array_proxy(q_in.ptr());
    if (a->nd == 1 && a->dimensions[0] == n()) return fk_one(reinterpret_cast<const double*>(a->data));
  }
  std::optional<experiments::MemoryRequest> memory;
  const Array q = as_float64(q_in, "q", &memory, 3 + 9);
  if (q.ndim() == 1 && q.shape(0) == n()) return fk_one(q.data());
  const long N = batch_rows(q, "q", n());
  Array P = output_array({N, 3}), R = output_array({N, 3, 3});
  const double* qd = q.data();
  double* pd = P.mutable_data();
  double* rd = R.mutable_data();
  const long bad = on_batch(threads, N, [&](BatchWorkspace& ws) { return fk_checked(ws, qd, N, pd, rd); });
  if (bad >= 0) throw_non_finite("q", qd, bad, n(), "joint coordinates");
  return py::make_tuple(std::move(P), std::move(R));
}

Array Arm::jacobian(py::handle q_in, py::object threads) {
  check_threads(threads);
  const int dof = n();
  std::optional<experiments::MemoryRequest> memory;
  const Array q = as_float64(q_in, "q", &memory, 6.0 * dof);
  if (q.ndim() == 1 && q.shape(0) == dof) {
    check_finite(q.data(), dof, 0, "q");
    Array J(std::vector<py::ssize_t>{6, dof});
    forward_kinematics(chain(), q.data(), fk_);
    armkin::jacobian(chain(), fk_, J.mutable_data(), J.mutable_data() + 3 * dof);
    return J;
  }
  const long N = batch_rows(q, "q", dof);
  Array J = output_array({N, 6, dof});
  const JacobianJob job{&chain(), q.data(), J.mutable_data(), dof};
  const long bad = on_batch(threads, N, [&](BatchWorkspace& ws) {
    const long first = scan_finite(ws, job.q, N, dof);
    if (first < 0) ws.run(&JacobianJob::run, &job, static_cast<int>(N), 256);
    return first;
  });
  if (bad >= 0) throw_non_finite("q", job.q, bad, dof, "joint coordinates");
  return J;
}

Array Arm::dynamics(py::handle q_in, py::handle qd_in, py::handle qdd_in) {
  const Array q = as_float64(q_in, "q");
  const bool one = q.ndim() == 1 && q.shape(0) == n();
  const long N = one ? 1 : batch_rows(q, "q", n());
  check_finite(q.data(), N * n(), n(), "q");
  const auto same_shape = [&](py::handle h, const char* name) -> std::optional<Array> {
    if (h.is_none()) return std::nullopt;
    Array a = as_float64(h, name);
    if (a.ndim() != q.ndim() || (a.ndim() == 2 && a.shape(0) != N) || a.shape(a.ndim() - 1) != n())
      throw ArgumentError(std::string(name) + " must have the shape of q, " + shape_string(q) + ", got " + shape_string(a));
    const long bad = first_non_finite(a.data(), N * n());
    if (bad >= 0) throw_non_finite(name, a.data(), bad, n(), "joint velocities or accelerations");
    return a;
  };
  const std::optional<Array> qd = same_shape(qd_in, "qd"), qdd = same_shape(qdd_in, "qdd");
  if (!dyn_) {
    try {
      dyn_ = std::make_unique<DynamicsWorkspace>(chain());
    } catch (const InputError& e) {
      throw ModelError(e.what());
    }
  }
  Array out = one ? Array(n()) : Array(std::vector<py::ssize_t>{N, n()});
  for (long k = 0; k < N; ++k) {
    const size_t at = static_cast<size_t>(k) * n();
    try {
      inverse_dynamics(chain(), *dyn_, q.data() + at, qd ? qd->data() + at : nullptr, qdd ? qdd->data() + at : nullptr,
                       out.mutable_data() + at);
    } catch (const InputError& e) {
      throw ModelError(e.what());
    }
  }
  return out;
}

py::tuple Arm::mujoco_fk(py::handle q_in) {
  need_model("Arm.mujoco_fk", "call mujoco.mj_kinematics on your model");
  const Array q = as_float64(q_in, "q");
  if (q.ndim() != 1 || q.shape(0) != n())
    throw ArgumentError("q must have shape (" + std::to_string(n()) + ",), got " + shape_string(q));
  check_finite(q.data(), n(), 0, "q");
  if (!data_) data_ = mj::make_data(arm_.model.get());
  mj::reference(arm_.model.get(), data_.get(), chain(), q.data(), false, reference_);
  Array p(3), R(std::vector<py::ssize_t>{3, 3});
  std::copy(reference_.p_WE.begin(), reference_.p_WE.end(), p.mutable_data());
  std::copy(reference_.R_WE.begin(), reference_.R_WE.end(), R.mutable_data());
  return py::make_tuple(std::move(p), std::move(R));
}

Array Arm::random_poses(py::handle count_in, py::handle seed) const {
  const long count = static_cast<long>(whole_number(count_in, "count", 0, kMaxBatchRows));
  Rng rng(seed_arg(seed, "seed"));
  std::optional<experiments::MemoryRequest> memory;
  request_memory(memory, 8.0 * count * n(), experiments::param_mark("count") + " " + std::to_string(count),
                 "for its (" + std::to_string(count) + ", " + std::to_string(n()) + ") poses");
  Array out(std::vector<py::ssize_t>{count, n()});
  for (long k = 0; k < count; ++k) sample_q(chain(), rng, out.mutable_data() + k * n());
  return out;
}

py::dict Arm::geometry() const {
  auto vec = [](const auto& v) {
    Array a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::list bodies;
  for (const ChainBody& b : chain().bodies()) {
    py::list joints;
    for (int j = b.joint_begin; j < b.joint_end; ++j) {
      const ChainJoint& cj = chain().joints()[j];
      py::dict d;
      d["name"] = cj.name;
      d["type"] = cj.type == JointType::kSlide ? "slide" : "hinge";
      d["axis"] = vec(cj.axis);
      d["pos"] = vec(cj.pos);
      d["qpos0"] = cj.qpos0;
      d["coord"] = cj.coord;
      joints.append(d);
    }
    py::dict d;
    d["name"] = b.name;
    d["pos"] = vec(b.pos);
    d["quat"] = vec(b.quat);
    d["joints"] = joints;
    bodies.append(d);
  }
  py::dict end;
  end["name"] = chain().end().name;
  end["kind"] = chain().end().kind == EndKind::kSite ? "site" : "body";
  end["pos"] = vec(chain().end().pos);
  end["quat"] = vec(chain().end().quat);
  py::dict g;
  g["bodies"] = bodies;
  g["end"] = end;
  return g;
}

py::tuple Arm::fk_one(const double* q) {
  check_finite(q, n(), 0, "q");
  forward_kinematics_end(chain(), q, fk_);
  static constexpr Py_intptr_t kP[1] = {3}, kR[2] = {3, 3};
  Array p = new_float64(1, kP), R = new_float64(2, kR);
  std::copy(fk_.p_WE.begin(), fk_.p_WE.end(), p.mutable_data());
  std::copy(fk_.R_WE.begin(), fk_.R_WE.end(), R.mutable_data());
  PyObject* t = PyTuple_New(2);
  if (!t) throw py::error_already_set();
  PyTuple_SET_ITEM(t, 0, p.release().ptr());
  PyTuple_SET_ITEM(t, 1, R.release().ptr());
  return py::reinterpret_steal<py::tuple>(t);
}

long Arm::fk_checked(BatchWorkspace& ws, const double* q, long N, double* p, double* R) const {
  const FkCheckedJob job{&chain(), q, p, R, n()};
  ws.run(&FkCheckedJob::run, &job, static_cast<int>(N), kBatchFkChunk, BatchWorkspace::Schedule::kGuided);  // as batch_fk
  return job.first.load();
}

void Arm::need_model(const char* what, const char* instead) const {
  if (arm_.model) return;
  throw std::runtime_error(std::string(what) + " needs the compiled model that armkin.load(path) keeps; this Arm was "
                           "made by armkin.from_mujoco (load the model file with armkin.load(path), " + instead + ")");
}

void Arm::check_threads(const py::object& threads) const {
  if (!threads.is_none()) thread_count(threads, 1);
}

int Arm::thread_count(const py::object& threads, long items) const {
  if (threads.is_none()) return experiments::default_threads(items);
  // Any Python int (numpy's too), read whole: 10**30 is refused by the same rule as 65, not
  // cut to an int first.
  const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(threads.ptr()));
  if (!n) {
    PyErr_Clear();
    throw py::type_error("threads must be a whole number (1 to " + std::to_string(experiments::kMaxThreads) +
                         "), got " + type_name(threads));
  }
  int overflow = 0;
  const long long t = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
  if (overflow != 0) experiments::refuse_threads(py::str(n).cast<std::string>());
  experiments::check_threads(t);
  return static_cast<int>(t);
}

BatchWorkspace& Arm::batch(int threads) {
  auto& ws = batch_[threads];
  if (!ws) ws = std::make_unique<BatchWorkspace>(chain(), threads);
  return *ws;
}

long batch_rows(const Array& q, const char* name, int dof) {
  if (q.ndim() != 2 || q.shape(1) != dof)
    throw ArgumentError(std::string(name) + " must have shape (" + std::to_string(dof) + ",) or (N, " + std::to_string(dof) +
                        "), got " + shape_string(q));
  if (q.shape(0) > kMaxBatchRows) throw ArgumentError("at most 2^30 poses per batch");
  return q.shape(0);
}

void check_finite(const double* v, long count, long row_length, const char* name) {
  const long bad = first_non_finite(v, count);
  if (bad < 0) return;
  // What the numbers are, by the argument's name: q and q0 are joint coordinates.
  const std::string n = name;
  throw_non_finite(name, v, bad, row_length,
                   n == "target" ? "target positions (m)" : n == "rotation" ? "a rotation's entries" : "joint coordinates");
}

}  // namespace armkin::py_bind
