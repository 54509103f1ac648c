// armkin._armkin: the Python extension. A loaded arm (Arm) with FK, Jacobian and IK over NumPy
// arrays, single and batched; the experiments live in experiments.cpp.
//
// Single calls hold the GIL (they take tens of nanoseconds: releasing it would cost more) and use
// the arm's own workspaces, which the GIL protects. Batches release the GIL and run on a
// BatchWorkspace guarded by the arm's mutex, so two Python threads may share an arm.
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <dlfcn.h>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "armkin/batch.hpp"
#include "armkin/chain.hpp"
#include "armkin/mujoco/collision.hpp"
#include "armkin/error.hpp"
#include "armkin/dynamics.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/version.hpp"
#include "armkin/random.hpp"
#include "common.hpp"

namespace armkin::py_bind {
namespace {

using Array = py::array_t<double>;

// Large batch outputs (fk's (N, 3) and (N, 3, 3), jacobian's (N, 6, n)) are blocks of their
// own that go back to a small cache when their NumPy array is freed (the capsule below), and the
// next batch takes them from there. Why: a fresh block is new pages, which the kernel zeroes on
// first touch, inside the batch's threads: 10^6 poses' outputs are 96 MB, and touching them fresh
// costs about as long as the C++ batch FK of those poses (10 ms). A NumPy view holds its base
// (the array, which holds the capsule), so a block is reused only once no array sees it: every
// array returned is new memory that no other live array shares, and the batch writes every entry.
// Held when free: at most kCachedBlocks blocks and kCachedBytes in all (the oldest dropped first),
// all of it freed when the last Arm is destroyed; _output_cache() reports it (the tests read it).
// (MADV_HUGEPAGE on the blocks was tried: 54 page faults instead of 23,440 for a fresh 96 MB pair,
// but 3.5 times the CPU time on this VM, where fresh huge pages are slow to come by.)
class BlockCache {
 public:
  static constexpr size_t kMinBytes = size_t{1} << 20;  // smaller arrays: NumPy's own allocation
  static constexpr size_t kCachedBlocks = 4;
  static constexpr size_t kCachedBytes = size_t{512} << 20;
  static constexpr size_t kHeader = 64;  // the block's size, then the data at 64-byte alignment
  static constexpr unsigned kNumpyDomain = 389047;  // NumPy's tracemalloc domain

  static Array make(std::vector<py::ssize_t> shape) {
    size_t bytes = sizeof(double);
    for (py::ssize_t d : shape) bytes *= static_cast<size_t>(d);
    if (bytes < kMinBytes) return Array(shape);
    char* block = instance().take(bytes);
    // Reported to tracemalloc in NumPy's domain, as NumPy reports its own data (the tests measure it).
    if (const auto track = tracemalloc().track) track(kNumpyDomain, reinterpret_cast<uintptr_t>(block), bytes);
    py::capsule owner(block + kHeader, [](void* data) {
      char* b = static_cast<char*>(data) - kHeader;
      if (const auto untrack = tracemalloc().untrack) untrack(kNumpyDomain, reinterpret_cast<uintptr_t>(b));
      instance().give(b);
    });
    return Array(shape, reinterpret_cast<double*>(block + kHeader), owner);
  }

  // The arms alive: while there is none, nothing is kept.
  static void arm_made() {
    std::lock_guard<std::mutex> lock(instance().mutex_);
    ++instance().arms_;
  }
  static void arm_gone() {
    BlockCache& c = instance();
    std::vector<char*> drop;
    {
      std::lock_guard<std::mutex> lock(c.mutex_);
      if (--c.arms_ == 0) {
        drop.swap(c.free_);
        c.held_ = 0;
      }
    }
    for (char* b : drop) std::free(b);
  }

  // {"blocks", "bytes"} held now, and the bounds.
  static py::dict stats() {
    BlockCache& c = instance();
    py::dict d;
    std::lock_guard<std::mutex> lock(c.mutex_);
    d["blocks"] = c.free_.size();
    d["bytes"] = c.held_;
    d["max_blocks"] = kCachedBlocks;
    d["max_bytes"] = kCachedBytes;
    d["min_array_bytes"] = kMinBytes;
    return d;
  }

 private:
  // Python 3.11's tracemalloc.h declares these without C linkage, so they are looked up by name.
  struct TraceMalloc {
    int (*track)(unsigned, uintptr_t, size_t) = nullptr;
    int (*untrack)(unsigned, uintptr_t) = nullptr;
  };
  static const TraceMalloc& tracemalloc() {
    static const TraceMalloc t = [] {
      TraceMalloc r;
      r.track = reinterpret_cast<int (*)(unsigned, uintptr_t, size_t)>(dlsym(RTLD_DEFAULT, "PyTraceMalloc_Track"));
      r.untrack = reinterpret_cast<int (*)(unsigned, uintptr_t)>(dlsym(RTLD_DEFAULT, "PyTraceMalloc_Untrack"));
      return r;
    }();
    return t;
  }
  static BlockCache& instance() {
    static BlockCache* cache = new BlockCache;  // never destroyed: arrays may outlive static destruction
    return *cache;
  }
  static size_t bytes_of(const char* block) {
    size_t bytes;
    std::memcpy(&bytes, block, sizeof bytes);
    return bytes;
  }
  static char* new_block(size_t bytes) {
    char* b = static_cast<char*>(std::aligned_alloc(64, (kHeader + bytes + 63) / 64 * 64));
    if (!b) throw std::bad_alloc();
    std::memcpy(b, &bytes, sizeof bytes);
    return b;
  }
  char* take(size_t bytes) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (size_t i = 0; i < free_.size(); ++i)
        if (bytes_of(free_[i]) == bytes) {
          char* b = free_[i];
          free_.erase(free_.begin() + static_cast<long>(i));
          held_ -= bytes;
          return b;
        }
    }
    return new_block(bytes);
  }
  void give(char* block) {
    const size_t bytes = bytes_of(block);
    std::vector<char*> drop;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (arms_ > 0 && bytes <= kCachedBytes) {
        free_.push_back(block);
        held_ += bytes;
        // Over a bound: the oldest go, so that a program that moves to another batch size keeps
        // its new blocks rather than the old ones.
        while (free_.size() > kCachedBlocks || held_ > kCachedBytes) {
          drop.push_back(free_.front());
          held_ -= bytes_of(free_.front());
          free_.erase(free_.begin());
        }
      } else {
        drop.push_back(block);
      }
    }
    for (char* b : drop) std::free(b);
  }
  std::mutex mutex_;
  std::vector<char*> free_;  // oldest first
  size_t held_ = 0;          // bytes of the arrays in free_
  long arms_ = 0;
};

// Below this many items a batch runs on the calling thread: waking the workers costs more.
constexpr long kParallelFrom = 4096;
constexpr long kMaxBatchRows = 1L << 30;  // poses or targets a batch (and random_poses) takes

int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct IkSolution {
  IkStatus status = IkStatus::kInvalidInput;
  Array q;
  double residual = 0;      // m
  double residual_rad = 0;  // rad
  int iterations = 0;
  int restarts = 0;
  bool ok() const { return status == IkStatus::kSolved; }
};

struct IkBatchSolution {
  py::array_t<int8_t> status;
  Array q;
  Array residual;
  py::array_t<int32_t> iterations;
  py::array_t<bool> ok;
};

class Arm {
 public:
  Arm(const std::string& path, const ChainSpec& spec) : arm_(load(path, spec)), fk_(arm_.chain) { BlockCache::arm_made(); }
  // armkin.from_mujoco: the chain of arrays read off a mujoco.MjModel, with no compiled model of
  // armkin's own (mujoco_fk and usable IK need one: they raise, naming armkin.load).
  Arm(KinematicArrays arrays, const ChainSpec& spec) : arm_(from_arrays(std::move(arrays), spec)), fk_(arm_.chain) {
    BlockCache::arm_made();
  }
  ~Arm() { BlockCache::arm_gone(); }
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  const Chain& chain() const { return arm_.chain; }
  int n() const { return chain().dof(); }
  py::object model_path() const { return arm_.model ? py::object(py::str(arm_.model_path)) : py::object(py::none()); }

  Array limits(bool upper) const {
    Array out(n());
    for (int c = 0; c < n(); ++c) out.mutable_data()[c] = upper ? limit_range(chain(), c).upper : limit_range(chain(), c).lower;
    return out;
  }

  // ---- FK ---------------------------------------------------------------------------------
  py::tuple fk(py::handle q_in, py::object threads) {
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
    Array P = BlockCache::make({N, 3}), R = BlockCache::make({N, 3, 3});
    const double* qd = q.data();
    double* pd = P.mutable_data();
    double* rd = R.mutable_data();
    const int t = thread_count(threads, N);
    long bad = -1;
    if (N > 0) {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(batch_mutex_);
      BatchWorkspace& ws = batch(t);
      bad = fk_checked(ws, qd, N, pd, rd);
    }
    if (bad >= 0) throw_non_finite("q", qd, bad, n(), "joint coordinates");
    return py::make_tuple(std::move(P), std::move(R));
  }

  // Arm.fk's fast path (fk_method below), with no pybind11 in the call: q one pose, as a
  // C-contiguous native float64 array of n entries, or an exact list or tuple of n Python floats
  // (or ints within 2^53, converted exactly as NumPy converts them), every entry finite. Returns
  // the new (p_WE, R_WE) tuple, nullptr with a Python error set when NumPy cannot allocate, or
  // kNotFast for any other q: the pybind11 binding then handles it (conversions, batches and
  // every error message), so both paths give the same numbers and the same errors. The GIL is
  // held throughout and guards fk_, as in fk_one.
  static inline PyObject* const kNotFast = reinterpret_cast<PyObject*>(std::uintptr_t{1});
  static constexpr int kFastMaxDof = 64;
  PyObject* fk_fast(PyObject* q_in) noexcept {
    const int dof = n();
    const double* q = nullptr;
    double copy[kFastMaxDof];
    if (is_float64_c(q_in)) {
      const auto* a = py::detail::array_proxy(q_in);
      if (a->nd != 1 || a->dimensions[0] != dof) return kNotFast;
      q = reinterpret_cast<const double*>(a->data);
    } else if (PyList_CheckExact(q_in) || PyTuple_CheckExact(q_in)) {
      if (PySequence_Fast_GET_SIZE(q_in) != dof || dof > kFastMaxDof) return kNotFast;
      PyObject** items = PySequence_Fast_ITEMS(q_in);
      for (int c = 0; c < dof; ++c) {
        if (PyFloat_CheckExact(items[c])) {
          copy[c] = PyFloat_AS_DOUBLE(items[c]);
        } else if (PyLong_CheckExact(items[c])) {
          int overflow = 0;
          const long long v = PyLong_AsLongLongAndOverflow(items[c], &overflow);
          if (overflow != 0 || v > (1LL << 53) || v < -(1LL << 53)) return kNotFast;
          copy[c] = static_cast<double>(v);
        } else {
          return kNotFast;
        }
      }
      q = copy;
    } else {
      return kNotFast;
    }
    if (first_non_finite(q, dof) >= 0) return kNotFast;  // the binding raises the message
    forward_kinematics_end(chain(), q, fk_);
    const auto& api = py::detail::npy_api::get();
    static PyObject* const descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
    static constexpr Py_intptr_t kP[1] = {3}, kR[2] = {3, 3};
    Py_INCREF(descr);  // NewFromDescr steals a reference
    PyObject* p = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 1, kP, nullptr, nullptr, 0, nullptr);
    if (!p) return nullptr;
    Py_INCREF(descr);
    PyObject* R = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 2, kR, nullptr, nullptr, 0, nullptr);
    if (!R) {
      Py_DECREF(p);
      return nullptr;
    }
    std::memcpy(py::detail::array_proxy(p)->data, fk_.p_WE.data(), 3 * sizeof(double));
    std::memcpy(py::detail::array_proxy(R)->data, fk_.R_WE.data(), 9 * sizeof(double));
    PyObject* t = PyTuple_New(2);
    if (!t) {
      Py_DECREF(p);
      Py_DECREF(R);
      return nullptr;
    }
    PyTuple_SET_ITEM(t, 0, p);
    PyTuple_SET_ITEM(t, 1, R);
    return t;
  }

  // ---- Jacobian ---------------------------------------------------------------------------
  Array jacobian(py::handle q_in, py::object threads) {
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
    Array J = BlockCache::make({N, 6, dof});
    const JacobianJob job{&chain(), q.data(), J.mutable_data(), dof};
    const int t = thread_count(threads, N);
    long bad = -1;
    if (N > 0) {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(batch_mutex_);
      BatchWorkspace& ws = batch(t);
      bad = scan_finite(ws, job.q, N, dof);
      if (bad < 0) ws.run(&JacobianJob::run, &job, static_cast<int>(N), 256);
    }
    if (bad >= 0) throw_non_finite("q", job.q, bad, dof, "joint coordinates");
    return J;
  }

  // ---- IK ---------------------------------------------------------------------------------
  py::object ik(py::handle target_in, py::handle q0_in, py::handle method_in, py::object tol,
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
      check_target_range(target.data(), 3);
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
    check_target_range(target.data(), N * 3);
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

  // ---- inverse dynamics ------------------------------------------------------------------
  // tau for q, qd and qdd of one shape, (n,) or (N, n); qd and qdd None: zero (gravity alone).
  Array dynamics(py::handle q_in, py::handle qd_in, py::handle qdd_in) {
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

  // ---- references and helpers for tests and the lesson --------------------------------------
  // MuJoCo's own answer (mj_kinematics on the loaded model) for one pose.
  py::tuple mujoco_fk(py::handle q_in) {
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

  Array random_poses(py::handle count_in, py::handle seed) const {
    const long count = static_cast<long>(whole_number(count_in, "count", 0, kMaxBatchRows));
    Rng rng(seed_arg(seed, "seed"));
    std::optional<experiments::MemoryRequest> memory;
    request_memory(memory, 8.0 * count * n(), "{count} " + std::to_string(count),
                   "for its (" + std::to_string(count) + ", " + std::to_string(n()) + ") poses");
    Array out(std::vector<py::ssize_t>{count, n()});
    for (long k = 0; k < count; ++k) sample_q(chain(), rng, out.mutable_data() + k * n());
    return out;
  }

  // The chain's fixed offsets and joints, as the lesson's FK reads them from the model.
  py::dict geometry() const {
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

 private:
  py::tuple fk_one(const double* q) {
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
  static long scan_finite(BatchWorkspace& ws, const double* values, long rows, long row_length) {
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
  long fk_checked(BatchWorkspace& ws, const double* q, long N, double* p, double* R) const {
    const FkCheckedJob job{&chain(), q, p, R, n()};
    ws.run(&FkCheckedJob::run, &job, static_cast<int>(N), kBatchFkChunk, BatchWorkspace::Schedule::kGuided);  // as batch_fk
    return job.first.load();
  }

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

  static mj::Arm from_arrays(KinematicArrays arrays, const ChainSpec& spec) {
    mj::Arm a;
    a.arrays = std::move(arrays);
    try {
      a.chain = extract_chain(a.arrays, spec);
    } catch (const InputError& e) {
      throw ModelError(e.what());
    }
    return a;
  }

  // Raised by what needs MuJoCo's compiled model, which an arm made by from_mujoco has not.
  void need_model(const char* what, const char* instead) const {
    if (arm_.model) return;
    throw std::runtime_error(std::string(what) + " needs the compiled model that armkin.load(path) keeps; this Arm was "
                             "made by armkin.from_mujoco (load the model file with armkin.load(path), " + instead + ")");
  }

  static mj::Arm load(const std::string& path, const ChainSpec& spec) {
    try {
      return with_mujoco_messages([&] { return mj::load_arm(path, spec); });
    } catch (const InputError& e) {
      throw ModelError(e.what());
    }
  }

  static long batch_rows(const Array& q, const char* name, int dof) {
    if (q.ndim() != 2 || q.shape(1) != dof)
      throw ArgumentError(std::string(name) + " must have shape (" + std::to_string(dof) + ",) or (N, " + std::to_string(dof) +
                          "), got " + shape_string(q));
    if (q.shape(0) > kMaxBatchRows) throw ArgumentError("at most 2^30 poses per batch");
    return q.shape(0);
  }

  static void check_finite(const double* v, long count, long row_length, const char* name) {
    const long bad = first_non_finite(v, count);
    if (bad < 0) return;
    // What the numbers are, by the argument's name: q and q0 are joint coordinates.
    const std::string n = name;
    throw_non_finite(name, v, bad, row_length,
                     n == "target" ? "target positions (m)" : n == "rotation" ? "a rotation's entries" : "joint coordinates");
  }

  // A seed within the limits, as the CLI's --from requires (same message).
  void check_seed(const double* q) const {
    check_finite(q, n(), 0, "q0");
    for (int c = 0; c < n(); ++c) {
      const Range r = limit_range(chain(), c);
      if (q[c] < r.lower || q[c] > r.upper)
        throw ArgumentError("q0 " + chain().coord_names()[c] + " = " + py::str(py::float_(q[c])).cast<std::string>() +
                            " is outside its limits [" + py::str(py::float_(r.lower)).cast<std::string>() + ", " +
                            py::str(py::float_(r.upper)).cast<std::string>() + "]");
    }
  }

  static void parse_direction(py::handle d, IkTarget& t) {
    // (dx, dy, dz) for the end frame's z axis, or (axis, (dx, dy, dz)) with axis "x", "y", "z" or 0..2.
    py::object vec = py::reinterpret_borrow<py::object>(d);
    t.axis = 2;
    if (py::isinstance<py::tuple>(d) && py::len(d) == 2) {
      py::tuple pair = py::reinterpret_borrow<py::tuple>(d);
      py::object axis = pair[0];
      if (py::isinstance<py::str>(axis)) {
        const std::string a = axis.cast<std::string>();
        if (a != "x" && a != "y" && a != "z") throw ArgumentError("unknown direction axis '" + a + "'; axes: x, y, z");
        t.axis = a[0] - 'x';
      } else {
        const int a = axis.cast<int>();
        if (a < 0 || a > 2) throw ArgumentError("unknown direction axis " + std::to_string(a) + "; axes: x, y, z (0, 1, 2)");
        t.axis = a;
      }
      vec = pair[1];
    }
    const Array v = as_float64(vec, "direction");
    if (v.ndim() != 1 || v.shape(0) != 3) throw ArgumentError("direction must be three finite numbers, got shape " + shape_string(v));
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v.data()[i])) throw ArgumentError("direction must be three finite numbers");
    t.direction_W = {v.data()[0], v.data()[1], v.data()[2]};
    if (norm(t.direction_W) == 0) throw ArgumentError("direction must not be the zero vector");
    t.has_direction = true;
  }

  // Uses the arm's single-call IK workspace, which the GIL (held by the caller) protects.
  IkSolution solve_one(const IkTarget& target, const double* q0, IkOptions options, bool usable) {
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

  // The CLI's --target bound (armkin/ik.hpp kMaxTargetM), with its message.
  static void check_target_range(const double* v, long count) {
    for (long i = 0; i < count; ++i)
      if (!(std::abs(v[i]) <= experiments::kMaxTargetM))
        throw ArgumentError("target is too far: each coordinate must be within 1e6 m of the origin (entry " +
                            std::to_string(i) + " is " + number_text(v[i]) + ")");
  }

  static double positive(py::handle v, const char* name, const char* unit) {
    const double x = real_number(v, name);
    if (!std::isfinite(x) || x <= 0)
      throw ArgumentError(std::string(name) + " must be a finite number > 0 (" + unit + "), got " + py::str(v).cast<std::string>());
    return x;
  }

  // threads on a single-pose call: checked by the batch's rule and words, though one pose runs on
  // the calling thread.
  void check_threads(const py::object& threads) const {
    if (!threads.is_none()) thread_count(threads, 1);
  }

  int thread_count(py::object threads, long items) const {
    if (threads.is_none()) return items >= kParallelFrom ? std::min(hardware_threads(), kMaxBatchThreads) : 1;
    // Any Python int (numpy's too), read whole: 10**30 is refused by the same rule as 65, not
    // cut to an int first.
    const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(threads.ptr()));
    if (!n) {
      PyErr_Clear();
      throw py::type_error("threads must be a whole number (1 to " + std::to_string(kMaxBatchThreads) + "), got " +
                           type_name(threads));
    }
    int overflow = 0;
    const long long t = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
    if (overflow != 0)
      throw ArgumentError("thread count " + py::str(n).cast<std::string>() + " is not valid; use 1 to " +
                          std::to_string(kMaxBatchThreads));
    check_thread_count(t);
    return static_cast<int>(t);
  }

  // Caller holds batch_mutex_.
  BatchWorkspace& batch(int threads) {
    auto& ws = batch_[threads];
    if (!ws) ws = std::make_unique<BatchWorkspace>(chain(), threads);
    return *ws;
  }

  mj::Arm arm_;
  FkWorkspace fk_;
  std::unique_ptr<IkWorkspace> ik_ws_;
  std::unique_ptr<DynamicsWorkspace> dyn_;  // gravity and inverse_dynamics, under the GIL
  IkResult ik_result_;
  std::unique_ptr<mj::FloorCheck> floor_;
  mj::DataPtr data_;
  mj::ReferencePose reference_;
  std::mutex batch_mutex_;
  std::map<int, std::unique_ptr<BatchWorkspace>> batch_;
};

// Arm.fk as the class holds it: a METH_FASTCALL method that takes Arm::fk_fast's path for one
// positional q, and hands every other call (batches, other dtypes, keywords, bad input) to the
// pybind11 binding of Arm::fk, whose overhead (about 0.5 us here) is most of a single pose's cost.
PyObject* g_fk_binding = nullptr;  // that binding, the class's own until add_fk_method replaces it

PyObject* fk_method(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  if (nargs == 1 && (kwnames == nullptr || PyTuple_GET_SIZE(kwnames) == 0)) {
    // The descriptor has checked that self is an Arm; its C++ object, when its __init__ has run.
    auto* inst = reinterpret_cast<py::detail::instance*>(self);
    if (inst->simple_layout && inst->simple_holder_constructed) {
      PyObject* r = static_cast<Arm*>(inst->simple_value_holder[0])->fk_fast(args[0]);
      if (r != Arm::kNotFast) return r;
    }
  }
  const Py_ssize_t total = nargs + (kwnames ? PyTuple_GET_SIZE(kwnames) : 0);
  std::vector<PyObject*> stack(static_cast<size_t>(total) + 1);
  stack[0] = self;
  std::copy(args, args + total, stack.begin() + 1);
  return PyObject_Vectorcall(g_fk_binding, stack.data(), static_cast<size_t>(nargs) + 1, kwnames);
}

void add_fk_method(py::handle cls, const char* doc) {
  g_fk_binding = py::object(cls.attr("fk")).release().ptr();  // kept for the module's lifetime
  // The signature line makes inspect.signature(Arm.fk) work; the rest is fk's docstring.
  static const std::string text = std::string("fk($self, /, q, threads=None)\n--\n\n") + doc;
  static PyMethodDef def{"fk", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&fk_method)),
                         METH_FASTCALL | METH_KEYWORDS, text.c_str()};
  PyObject* method = PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), &def);
  if (!method) throw py::error_already_set();
  cls.attr("fk") = py::reinterpret_steal<py::object>(method);
}

}  // namespace

std::string type_name(py::handle v) {
  const py::handle t(reinterpret_cast<PyObject*>(Py_TYPE(v.ptr())));
  const std::string module = py::str(t.attr("__module__")), name = py::str(t.attr("__qualname__"));
  return module == "builtins" ? name : module + "." + name;
}

std::string text_arg(py::handle v, const char* name, const char* what) {
  if (!py::isinstance<py::str>(v))
    throw py::type_error(std::string(name) + " must be a str (" + what + "), got " + type_name(v));
  return v.cast<std::string>();
}

std::optional<std::string> optional_text(py::handle v, const char* name, const char* what) {
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(v))
    throw py::type_error(std::string(name) + " must be a str (" + what + ") or None, got " + type_name(v));
  return v.cast<std::string>();
}

bool flag_arg(py::handle v, const char* name) {
  if (py::isinstance<py::bool_>(v) || type_name(v) == "numpy.bool_" || type_name(v) == "numpy.bool")
    return PyObject_IsTrue(v.ptr()) == 1;
  throw py::type_error(std::string(name) + " must be True or False, got " + type_name(v));
}

uint64_t seed_arg(py::handle v, const char* name) {
  const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  if (!n || py::isinstance<py::bool_>(v)) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + " must be a whole number (0 to 18446744073709551615), got " + type_name(v));
  }
  return experiments::parse_seed(py::str(n).cast<std::string>(), name);  // the CLI's range and words
}

// The chain arguments, converted, then the one rule both faces call (experiments::chain_spec).
std::optional<std::vector<std::string>> joint_names_arg(py::handle joints, const char* name) {
  if (joints.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(joints))
    throw ArgumentError(std::string(name) + " must be a list of joint names, not one string");
  if (!py::isinstance<py::list>(joints) && !py::isinstance<py::tuple>(joints))
    throw py::type_error(std::string(name) + " must be a list of joint names (str) or None, got " + type_name(joints));
  std::vector<std::string> names;
  for (py::handle j : joints) {
    if (!py::isinstance<py::str>(j))
      throw py::type_error(std::string(name) + " must be joint names (str), got " + type_name(j));
    names.push_back(j.cast<std::string>());
  }
  return names;
}

ChainSpec make_spec(py::handle site, py::handle body, py::handle joints) {
  return experiments::chain_spec(optional_text(site, "site", "a site name"), optional_text(body, "body", "a body name"),
                                 joint_names_arg(joints, "joints"));
}

std::string model_path_arg(py::handle path, const char* name) {
  const py::module_ os = py::module_::import("os");
  const auto refuse = [&](const std::string& got) {
    throw py::type_error(std::string(name) + " must be a file path (str or os.PathLike), got " + got);
  };
  // bytes are refused, as the experiments' text parameters refuse them: one kind of path for
  // every function (os.fsdecode gives the str of a bytes path).
  if (py::isinstance<py::bytes>(path)) refuse("bytes (decode it with os.fsdecode)");
  if (!py::isinstance<py::str>(path) && !py::isinstance(path, os.attr("PathLike"))) refuse(type_name(path));
  const py::object text = os.attr("fspath")(path);
  if (!py::isinstance<py::str>(text)) refuse(type_name(path) + " whose os.fspath is " + type_name(text));
  // The OS's bytes, as open() encodes a str (undecodable names arrive as surrogate escapes).
  const std::string p = os.attr("fsencode")(text).cast<std::string>();
  if (p.empty())
    throw ArgumentError(std::string(name) + " is empty; give a model file, or None for the embedded SO-101");
  if (p.find('\0') != std::string::npos) throw ArgumentError(std::string(name) + " contains a NUL byte; no file name has one");
  return p;
}

double real_number(py::handle v, const char* name) {
  if (py::isinstance<py::bool_>(v) || !PyNumber_Check(v.ptr()) || PyComplex_Check(v.ptr()))
    throw py::type_error(std::string(name) + " must be a real number, got " + type_name(v));
  const double x = PyFloat_AsDouble(v.ptr());
  if (x == -1 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw ArgumentError(std::string(name) + " is too large for a float64");
    throw py::type_error(std::string(name) + " must be a real number, got " + type_name(v));  // an array, ...
  }
  return x;
}

long long whole_number(py::handle v, const char* name, long long lo, long long hi) {
  const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  if (!n || py::isinstance<py::bool_>(v)) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + " must be a whole number (" + range + "), got " + type_name(v));
  }
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
  if (overflow != 0 || x < lo || x > hi)
    throw ArgumentError(std::string(name) + " " + py::str(n).cast<std::string>() + " is out of range; use " + range);
  return x;
}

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

void init_module(py::module_& m) {
  m.doc() = "armkin's C++ core: kinematics of a MuJoCo arm, checked against MuJoCo.";
  // The import fails (ImportError) when the loaded libmujoco is not the one armkin was built with.
  try {
    mj::check_linked_version();
  } catch (const std::exception& e) {
    throw py::import_error(e.what());
  }

  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      PyErr_SetString(model_error.ptr(), e.what());
    } catch (const experiments::MemoryLimitError& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, experiments::out_of_memory().what());
    } catch (const ArgumentError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const py::cast_error& e) {
      // pybind11's own "Unable to cast Python instance" would be a RuntimeError.
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });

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
             std::string p;
             if (!path.is_none()) p = model_path_arg(path, "path");
             return std::make_unique<Arm>(p, spec);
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

  // The converters, for armkin.lerobot's arguments: the same rules and words as Arm's.
  m.def("_as_float64", [](py::handle x, py::handle name) { return as_float64(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "x as a float64 array (ValueError naming `name` for complex or non-numeric x).");
  m.def("_real_number", [](py::handle x, py::handle name) { return real_number(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "x as a float (TypeError naming `name` for anything but a real number).");
  m.def(
      "_optional_text",
      [](py::handle x, py::handle name, py::handle what) {
        return optional_text(x, text_arg(name, "name", "").c_str(), text_arg(what, "what", "").c_str());
      },
      py::arg("x"), py::arg("name"), py::arg("what"), "x, a str or None (TypeError naming `name` otherwise).");
  m.def(
      "_joint_names", [](py::handle x, py::handle name) { return joint_names_arg(x, text_arg(name, "name", "").c_str()); },
      py::arg("x"), py::arg("name"), "x, None or a list or tuple of str (TypeError naming `name` otherwise).");
  m.def("_check_path", [](py::handle x, py::handle name) { model_path_arg(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "None when x is a file path (str or os.PathLike) as load takes one.");
  m.def("_output_cache", &BlockCache::stats,
        "The cache of large batch outputs (see Arm.fk): {'blocks', 'bytes'} held now, free for the next "
        "batch, and the bounds {'max_blocks', 'max_bytes', 'min_array_bytes'}.");
  m.def(
      "_rotation_problem",
      [](py::handle R_in) {
        const Array R = as_float64(R_in, "rotation");
        if (R.ndim() != 2 || R.shape(0) != 3 || R.shape(1) != 3)
          throw ArgumentError("rotation must have shape (3, 3), got " + shape_string(R));
        Mat3 m3;
        std::copy(R.data(), R.data() + 9, m3.begin());
        return rotation_target_problem(m3);
      },
      py::arg("R"), "'' for a rotation matrix (orthonormal, determinant +1, within 1e-6), else what is wrong.");

  add_experiments(m);
}

}  // namespace armkin::py_bind

PYBIND11_MODULE(_armkin, m) { armkin::py_bind::init_module(m); }
