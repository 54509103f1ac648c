// Batch FK, Jacobian and IK over arrays of poses or targets, spread over a fixed set of threads.
//
// A BatchWorkspace is made once for one chain and a thread count: it starts the worker threads
// (std::thread) and gives each one its own FK and IK workspace. The batch_* calls then allocate
// nothing. It is the library's one thread pool: the workspace map runs its blocks through run()
// as well. Every item is computed by a single-call function (forward_kinematics + jacobian,
// solve_ik), or for the FK by its across-poses twin forward_kinematics_end_many, on inputs that
// depend only on the item, so the results do not depend on the thread count or on which thread
// took which item. Jacobians and IK are bit-identical to the single calls; the FK is within 5e-16
// m of them (forward_kinematics_end_many's AVX2 and AVX-512F builds fuse multiplies and adds).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"

namespace armkin {

// The most threads a batch runs on (the calling thread counts as one). The one limit of every
// face: the CLI's --threads, Python's threads=, and the library. More is a typo, not an intent:
// 10^6 threads would need gigabytes of stacks before the first pose.
constexpr int kMaxBatchThreads = 64;

// Throws InputError "thread count T is not valid; use 1 to 64" unless 1 <= threads <= kMaxBatchThreads.
void check_thread_count(long long threads);

class BatchWorkspace {
 public:
  // 1 <= threads <= kMaxBatchThreads (the calling thread counts as one; threads - 1 workers are
  // started). Throws InputError for another count (check_thread_count), and when the system
  // refuses a thread or the memory for the workspaces: every worker already started is stopped
  // and joined first, and the message says so.
  BatchWorkspace(const Chain& chain, int threads);
  // The same, with IK seed tables of `seed_table_samples` samples (0: none, for a pool that runs
  // no IK; IkWorkspace's kDefaultSeedTableSamples above).
  BatchWorkspace(const Chain& chain, int threads, int seed_table_samples);
  ~BatchWorkspace();
  BatchWorkspace(const BatchWorkspace&) = delete;
  BatchWorkspace& operator=(const BatchWorkspace&) = delete;

  int threads() const { return static_cast<int>(slots_.size()); }
  int dof() const { return dof_; }

  // Per-thread state. Public so that the batch functions (free functions) can use it.
  struct Slot {
    Slot(const Chain& chain, std::shared_ptr<const IkSeedTable> table);
    FkWorkspace fk;
    IkWorkspace ik;
    IkResult result;  // result.q sized to dof, so solve_ik allocates nothing
    int index = 0;    // the slot's thread: 0 is the thread that calls run(), 1 to threads() - 1 workers
  };
  Slot& slot(int t) { return *slots_[t]; }

  // How run() hands out items. kFixed: chunks of `chunk` items, for items whose cost varies a
  // lot (IK targets, one at a time). kGuided: each claim takes max(chunk, remaining / (2 *
  // threads)) items, for items of even cost (FK poses): a few large claims while much is left
  // and `chunk`-sized ones at the end, so that the threads finish within one small chunk of each
  // other (OpenMP's guided schedule).
  enum class Schedule { kFixed, kGuided };

  // Runs job(context, slot, begin, end) over [0, count), claimed as `schedule` says (chunk >= 1),
  // on every thread (each with its own slot; the calling thread takes slot 0), and returns when
  // all items are done; on one thread, in one call over [0, count). Which thread takes which
  // chunk varies from run to run. Allocates nothing.
  using Job = void (*)(const void* context, Slot& slot, int begin, int end);
  void run(Job job, const void* context, int count, int chunk, Schedule schedule = Schedule::kFixed);

 private:
  void worker_loop(int t);
  void work(int t);
  void stop_workers();  // tells every started worker to return, and joins it

  int dof_ = 0;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  // Bumped (under mutex_) for each run; workers wait for a new one, spinning briefly first.
  std::atomic<uint64_t> generation_{0};
  std::atomic<int> busy_{0};  // workers still working on the current generation
  bool stop_ = false;
  // The current run, read by the workers after they see a new generation.
  Job job_ = nullptr;
  const void* context_ = nullptr;
  int64_t count_ = 0, chunk_ = 1;
  Schedule schedule_ = Schedule::kFixed;
  // The next unclaimed item, on a cache line of its own: the threads' claims must not pull the
  // line the caller polls (busy_). 64-bit, so that a claim past the end near INT_MAX cannot wrap.
  alignas(64) std::atomic<int64_t> next_{0};
};

// batch_fk's smallest claim, in poses (BatchWorkspace::Schedule::kGuided): a few microseconds
// of work, so that the threads finish within that of each other.
inline constexpr int kBatchFkChunk = 256;

// End-frame FK of `count` poses (forward_kinematics_end_many, across poses, on every thread:
// within 5e-16 m of forward_kinematics_end, 1e-15 per rotation entry). q: (count x dof). p_WE: (count x 3), m. R_WE: (count x 9),
// row-major, or null to skip the rotations.
void batch_fk(const Chain& chain, BatchWorkspace& ws, const double* q, int count, double* p_WE,
              double* R_WE);

// Analytic Jacobians of `count` poses (mj_jacSite layout). q: (count x dof). jacp, jacr:
// (count x 3 x dof), either may be null.
void batch_jacobian(const Chain& chain, BatchWorkspace& ws, const double* q, int count,
                    double* jacp, double* jacr);

// IK for `count` targets with the same options. q_init: (count x dof) seeds, or null (the solver
// picks its seeds). q_out: (count x dof). status, residual (m), iterations: (count) each, and
// each may be null.
void batch_ik(const Chain& chain, BatchWorkspace& ws, const IkTarget* targets, int count,
              const double* q_init, const IkOptions& options, double* q_out, IkStatus* status,
              double* residual, int* iterations);

}  // namespace armkin
