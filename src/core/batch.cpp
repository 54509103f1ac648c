#include "armkin/batch.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <string>
#include <utility>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"
#include "batch_testing.hpp"

namespace armkin {

namespace detail {
void (*batch_before_thread_start)(int worker) = nullptr;
}

void check_thread_count(long long threads) {
  if (threads < 1 || threads > kMaxBatchThreads)
    throw InputError("thread count " + std::to_string(threads) + " is not valid; use 1 to " +
                     std::to_string(kMaxBatchThreads));
}

BatchWorkspace::Slot::Slot(const Chain& chain, std::shared_ptr<const IkSeedTable> table)
    : fk(chain), ik(chain, std::move(table)) {
  result.q.resize(chain.dof());
}

BatchWorkspace::BatchWorkspace(const Chain& chain, int threads)
    : BatchWorkspace(chain, threads, kDefaultSeedTableSamples) {}

BatchWorkspace::BatchWorkspace(const Chain& chain, int threads, int seed_table_samples) : dof_(chain.dof()) {
  check_thread_count(threads);
  // A destructor does not run for a constructor that throws: without this, the members would be
  // destroyed under the started workers (glibc's pthread_cond_destroy then waits for them
  // forever, and a joinable std::thread terminates the process).
  int starting = 0;  // the worker being started, when that failed
  try {
    // One seed table for the chain, shared by every slot.
    const std::shared_ptr<const IkSeedTable> table = make_ik_seed_table(chain, std::max(seed_table_samples, 0));
    slots_.reserve(threads);
    workers_.reserve(threads - 1);
    for (int t = 0; t < threads; ++t) {
      slots_.push_back(std::make_unique<Slot>(chain, table));
      slots_.back()->index = t;
    }
    for (int t = 1; t < threads; ++t) {
      starting = t;
      if (detail::batch_before_thread_start) detail::batch_before_thread_start(t);
      workers_.emplace_back([this, t] { worker_loop(t); });
    }
  } catch (const std::exception& e) {
    stop_workers();
    const std::string what = starting > 0 ? "thread " + std::to_string(starting + 1) + " did not start: " + e.what()
                                          : std::string(e.what());
    throw InputError("cannot set up a batch on " + std::to_string(threads) + " threads (" + what + "); use fewer threads");
  }
}

BatchWorkspace::~BatchWorkspace() { stop_workers(); }

void BatchWorkspace::stop_workers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& w : workers_) w.join();
  workers_.clear();
}

void BatchWorkspace::work(int t) {
  // Items are claimed in chunks from a shared counter, so a slow item (a hard IK target) does
  // not hold up the others; which thread takes which chunk does not change any result.
  const int64_t guided_divisor = 2 * static_cast<int64_t>(threads());
  int64_t begin = next_.load(std::memory_order_relaxed);
  while (begin < count_) {
    const int64_t size =
        schedule_ == Schedule::kGuided ? std::max(chunk_, (count_ - begin) / guided_divisor) : chunk_;
    // On failure `begin` is reloaded with the other thread's claim, and the size worked out again.
    if (!next_.compare_exchange_weak(begin, begin + size, std::memory_order_relaxed)) continue;
    job_(context_, *slots_[t], static_cast<int>(begin), static_cast<int>(std::min(begin + size, count_)));
    begin = next_.load(std::memory_order_relaxed);
  }
}

namespace {

// Polls done() for up to kSpin before the caller blocks: a sleeping thread (and, in a VM, its
// idle virtual CPU) takes tens of microseconds to wake, as long as a whole short batch.
constexpr auto kSpin = std::chrono::microseconds(100);

template <class Done>
bool spin_until(Done&& done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int i = 1;; ++i) {
    if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if (i % 64 == 0 && std::chrono::steady_clock::now() > until) return false;
  }
}

}  // namespace

void BatchWorkspace::worker_loop(int t) {
  uint64_t seen = 0;
  for (;;) {
    spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);  // the run's fields are read under the lock
      start_cv_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
      if (stop_) return;
      seen = generation_.load();
    }
    work(t);
    if (busy_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);  // so that the caller cannot miss the wake-up
      done_cv_.notify_one();
    }
  }
}

void BatchWorkspace::run(Job job, const void* context, int count, int chunk, Schedule schedule) {
  if (count <= 0) return;
  if (workers_.empty()) {  // one thread: no hand-over at all
    job(context, *slots_[0], 0, count);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    count_ = count;
    chunk_ = std::max(chunk, 1);
    schedule_ = schedule;
    next_.store(0, std::memory_order_relaxed);
    busy_.store(static_cast<int>(workers_.size()));
    generation_.fetch_add(1);
  }
  start_cv_.notify_all();
  work(0);
  if (spin_until([&] { return busy_.load(std::memory_order_acquire) == 0; })) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return busy_.load() == 0; });
}

namespace {

void check_sizes(const Chain& chain, const BatchWorkspace& ws, int count) {
  if (ws.dof() != chain.dof())
    throw InputError("the batch workspace was made for a chain with " + std::to_string(ws.dof()) +
                     " coordinates, not " + std::to_string(chain.dof()));
  if (count < 0) throw InputError("batch count " + std::to_string(count) + " is negative");
}

struct FkJob {
  const Chain* chain;
  const double* q;
  double* p_WE;
  double* R_WE;
};

void fk_job(const void* context, BatchWorkspace::Slot& slot, int begin, int end) {
  const FkJob& c = *static_cast<const FkJob*>(context);
  (void)slot;
  const size_t at = static_cast<size_t>(begin);
  forward_kinematics_end_many(*c.chain, c.q + c.chain->dof() * at, end - begin, c.p_WE + 3 * at,
                              c.R_WE ? c.R_WE + 9 * at : nullptr);
}

struct JacobianJob {
  const Chain* chain;
  const double* q;
  double* jacp;
  double* jacr;
};

void jacobian_job(const void* context, BatchWorkspace::Slot& slot, int begin, int end) {
  const JacobianJob& c = *static_cast<const JacobianJob*>(context);
  const size_t n = c.chain->dof();
  for (int i = begin; i < end; ++i) {
    forward_kinematics(*c.chain, c.q + i * n, slot.fk);
    jacobian(*c.chain, slot.fk, c.jacp ? c.jacp + 3 * n * i : nullptr,
             c.jacr ? c.jacr + 3 * n * i : nullptr);
  }
}

struct IkJob {
  const Chain* chain;
  const IkTarget* targets;
  const double* q_init;
  const IkOptions* options;
  double* q_out;
  IkStatus* status;
  double* residual;
  int* iterations;
};

void ik_job(const void* context, BatchWorkspace::Slot& slot, int begin, int end) {
  const IkJob& c = *static_cast<const IkJob*>(context);
  const size_t n = c.chain->dof();
  for (int i = begin; i < end; ++i) {
    solve_ik(*c.chain, c.targets[i], c.q_init ? c.q_init + n * i : nullptr, *c.options, slot.ik,
             slot.result);
    std::copy(slot.result.q.begin(), slot.result.q.end(), c.q_out + n * i);
    if (c.status) c.status[i] = slot.result.status;
    if (c.residual) c.residual[i] = slot.result.residual;
    if (c.iterations) c.iterations[i] = slot.result.iterations;
  }
}

}  // namespace

void batch_fk(const Chain& chain, BatchWorkspace& ws, const double* q, int count, double* p_WE,
              double* R_WE) {
  check_sizes(chain, ws, count);
  const FkJob job{&chain, q, p_WE, R_WE};
  ws.run(fk_job, &job, count, kBatchFkChunk, BatchWorkspace::Schedule::kGuided);
}

void batch_jacobian(const Chain& chain, BatchWorkspace& ws, const double* q, int count,
                    double* jacp, double* jacr) {
  check_sizes(chain, ws, count);
  const JacobianJob job{&chain, q, jacp, jacr};
  ws.run(jacobian_job, &job, count, 32, BatchWorkspace::Schedule::kGuided);  // 32 Jacobians: a few microseconds
}

void batch_ik(const Chain& chain, BatchWorkspace& ws, const IkTarget* targets, int count,
              const double* q_init, const IkOptions& options, double* q_out, IkStatus* status,
              double* residual, int* iterations) {
  check_sizes(chain, ws, count);
  const IkJob job{&chain, targets, q_init, &options, q_out, status, residual, iterations};
  ws.run(ik_job, &job, count, 1);  // targets differ a lot in cost: balance one at a time
}

}  // namespace armkin
