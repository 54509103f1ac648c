// armkin.Arm: a loaded arm with FK, Jacobian, IK and dynamics over NumPy arrays, single and
// batched. arm.cpp holds FK, the Jacobian and dynamics, arm_ik.cpp IK, fast_path.cpp Arm.fk's
// CPython fast path and arm_binding.cpp the class as Python sees it.
//
// Single calls hold the GIL (they take tens of nanoseconds: releasing it would cost more) and use
// the arm's own workspaces, which the GIL protects. Batches release the GIL and run on a
// BatchWorkspace guarded by the arm's mutex, so two Python threads may share an arm.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "armkin/batch.hpp"
#include "armkin/chain.hpp"
#include "armkin/dynamics.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/mujoco/collision.hpp"
#include "armkin/mujoco/model.hpp"
#include "common.hpp"

namespace armkin::py_bind {

using Array = py::array_t<double>;

inline constexpr long kMaxBatchRows = 1L << 30;  // poses or targets a batch (and random_poses) takes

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
  // path "": the embedded SO-101 as the library finds it (Arm's binding resolves None first).
  Arm(const std::string& path, const ChainSpec& spec);
  // armkin.from_mujoco: the chain of arrays read off a mujoco.MjModel, with no compiled model of
  // armkin's own (mujoco_fk and usable IK need one: they raise, naming armkin.load).
  Arm(KinematicArrays arrays, const ChainSpec& spec);
  ~Arm();
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  const Chain& chain() const { return arm_.chain; }
  int n() const { return chain().dof(); }
  py::object model_path() const { return arm_.model ? py::object(py::str(arm_.model_path)) : py::object(py::none()); }
  Array limits(bool upper) const;

  py::tuple fk(py::handle q_in, py::object threads);
  // Arm.fk's fast path (fast_path.cpp), with no pybind11 in the call: q one pose, as a
  // C-contiguous native float64 array of n entries, or an exact list or tuple of n Python floats
  // (or ints within 2^53, converted exactly as NumPy converts them), every entry finite. Returns
  // the new (p_WE, R_WE) tuple, nullptr with a Python error set when NumPy cannot allocate, or
  // kNotFast for any other q: the pybind11 binding then handles it (conversions, batches and
  // every error message), so both paths give the same numbers and the same errors. The GIL is
  // held throughout and guards fk_, as in fk_one.
  static inline PyObject* const kNotFast = reinterpret_cast<PyObject*>(std::uintptr_t{1});
  static constexpr int kFastMaxDof = 64;
  PyObject* fk_fast(PyObject* q_in) noexcept;
  Array jacobian(py::handle q_in, py::object threads);
  py::object ik(py::handle target_in, py::handle q0_in, py::handle method_in, py::object tol, py::object direction,
                py::handle usable_in, py::handle seed, py::object threads, py::object rotation,
                py::object rotation_weight, py::object max_iterations, py::object max_restarts);
  // tau for q, qd and qdd of one shape, (n,) or (N, n); qd and qdd None: zero (gravity alone).
  Array dynamics(py::handle q_in, py::handle qd_in, py::handle qdd_in);

  // References and helpers for tests and the lesson.
  // MuJoCo's own answer (mj_kinematics on the loaded model) for one pose.
  py::tuple mujoco_fk(py::handle q_in);
  Array random_poses(py::handle count_in, py::handle seed) const;
  // The chain's fixed offsets and joints, as the lesson's FK reads them from the model.
  py::dict geometry() const;

 private:
  py::tuple fk_one(const double* q);
  long fk_checked(BatchWorkspace& ws, const double* q, long N, double* p, double* R) const;
  // Raised by what needs MuJoCo's compiled model, which an arm made by from_mujoco has not.
  void need_model(const char* what, const char* instead) const;
  // Uses the arm's single-call IK workspace, which the GIL (held by the caller) protects.
  IkSolution solve_one(const IkTarget& target, const double* q0, IkOptions options, bool usable);
  // q0 (one seed) finite and within the limits.
  void check_seed(const double* q) const;
  // The threads of a batch of `items`; on a single-pose call threads is checked all the same.
  int thread_count(const py::object& threads, long items) const;
  void check_threads(const py::object& threads) const;
  // Caller holds batch_mutex_.
  BatchWorkspace& batch(int threads);
  // f(ws) on the batch workspace of `threads` for N items, without the GIL and under
  // batch_mutex_; -1 without a call when N is 0. Returns f's answer (the first bad entry, or -1).
  template <class F>
  long on_batch(const py::object& threads, long N, F&& f) {
    const int t = thread_count(threads, N);
    if (N == 0) return -1;
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(batch_mutex_);
    return f(batch(t));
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

// Helpers of arm.cpp that arm_ik.cpp uses too.
// (N, dof) rows of q, or ValueError naming `name`; at most kMaxBatchRows.
long batch_rows(const Array& q, const char* name, int dof);
// ValueError for the first non-finite entry of v[0, count), named by what the argument holds.
void check_finite(const double* v, long count, long row_length, const char* name);

// Arm.fk as the class holds it (fast_path.cpp): replaces cls.fk, the pybind11 binding, by a
// METH_FASTCALL method that takes Arm::fk_fast's path and hands every other call to that binding.
void add_fk_method(py::handle cls, const char* doc);

// The Arm class, its IK result types and armkin._arm_from_arrays (arm_binding.cpp).
void add_arm(py::module_& m);

}  // namespace armkin::py_bind
