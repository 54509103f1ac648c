#include "armkin/experiments/bench.hpp"

#include "armkin/dynamics.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <limits>

#include "armkin/batch.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/workspace.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/calls.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
// Under AddressSanitizer, Eigen stops assuming that malloc is 16-byte aligned
// (EIGEN_MALLOC_ALREADY_ALIGNED), so this build's inline Eigen allocator differs from the one
// the KDL library was compiled with, and KDL frees memory our copy allocated (ASan: bad-free in
// ChainIkSolverPos_LMA). The comparison with KDL is left out of such builds.
#if defined(ARMKIN_HAVE_KDL) && !defined(__SANITIZE_ADDRESS__)
#define ARMKIN_BENCH_KDL 1
#endif
#ifdef ARMKIN_BENCH_KDL
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "kdl/kdl_chain.hpp"
#endif

namespace armkin::experiments {

BenchConfig BenchConfig::quick() {
  BenchConfig c;
  c.poses = 64;
  c.repetitions = 3;
  c.targets = 8;
  c.ik_repetitions = 1;
  c.batch_poses = 2048;
  c.batch_repetitions = 3;
  c.warmup_seconds = 0.002;
  c.workspace_samples = 100000;
  c.workspace_repetitions = 1;
  return c;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Results are summed into this so that no timed call can be optimised away.
volatile double g_sink = 0;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The CPU time of the calling thread, s: on a shared machine, other processes taking the core
// away do not count against a single-threaded timing (they still pollute its caches).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The per-call figures, measured together: each case is a pass of `count` calls (the loop inside
// the lambda, so that no indirect call is timed). All cases are first run in turn for at least
// warmup_seconds of CPU time (the core reaches its clock and the caches and branch predictors
// their state), then timed in rounds, one pass of every case a round, so that a drift of the
// machine's speed during the run falls on all of them alike. Each figure is the median over
// rounds of the mean thread CPU time per call, in ns.
class PerCallTimer {
 public:
  PerCallTimer(int count, int rounds, double warmup_seconds)
      : count_(count), rounds_(rounds), warmup_(warmup_seconds) {}
  template <class F>
  void add(double* out, F f) {
    const int count = count_;
    cases_.push_back({out, [f, count]() mutable {
                        for (int i = 0; i < count; ++i) f(i);
                      }});
  }
  void run() {
    const double start = thread_cpu_seconds();
    do {
      for (Case& c : cases_) c.pass();
    } while (thread_cpu_seconds() - start < warmup_);
    std::vector<std::vector<double>> samples(cases_.size(), std::vector<double>(rounds_));
    for (int r = 0; r < rounds_; ++r) {
      for (size_t k = 0; k < cases_.size(); ++k) {
        const double t0 = thread_cpu_seconds();
        cases_[k].pass();
        const double t1 = thread_cpu_seconds();
        samples[k][r] = 1e9 * (t1 - t0) / count_;
      }
    }
    for (size_t k = 0; k < cases_.size(); ++k) *cases_[k].out = median(samples[k]);
  }

 private:
  struct Case {
    double* out;
    std::function<void()> pass;
  };
  int count_, rounds_;
  double warmup_;
  std::vector<Case> cases_;
};

// The median over `reps` runs of the wall-clock time of f(), in s (for multi-threaded runs).
template <class F>
double wall_seconds(int reps, F&& f) {
  f();
  std::vector<double> t(reps);
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    const auto t1 = Clock::now();
    t[r] = seconds(t0, t1);
  }
  return median(t);
}

// Per-target IK timing: each target solved `reps` times (its median kept), then the median over
// targets, in us. solve(i) is timed; solved(i), untimed, judges its answer. A first untimed pass
// over a few targets warms up.
template <class F, class G>
double us_per_target(int targets, int reps, double* solved_fraction, F&& solve, G&& solved_ok) {
  for (int i = 0; i < std::min(targets, 4); ++i) solve(i);
  std::vector<double> per_target(targets), times(reps);
  int solved = 0;
  for (int i = 0; i < targets; ++i) {
    for (int r = 0; r < reps; ++r) {
      const auto t0 = Clock::now();
      solve(i);
      const auto t1 = Clock::now();
      times[r] = 1e6 * seconds(t0, t1);
    }
    solved += solved_ok(i);
    per_target[i] = median(times);
  }
  *solved_fraction = targets ? static_cast<double>(solved) / targets : 0.0;
  return median(per_target);
}

bool within_limits(const Chain& chain, const double* q) {
  for (int c = 0; c < chain.dof(); ++c) {
    const Range r = limit_range(chain, c);
    if (!(q[c] >= r.lower && q[c] <= r.upper)) return false;
  }
  return true;
}

void check_bench_count(int value, const std::string& flag) { check_count(flag, value, kMaxBenchCount); }

// The ISA's name in ratios_by_isa: the instruction set the build needs (AVX-512F, not "avx512").
const char* isa_name(detail::FkSimd simd) {
  return simd == detail::FkSimd::kAvx512 ? "avx512f" : detail::to_string(simd);
}
// out.by_isa's entry for the build, added (in the order of the calls) when new.
BenchResult::IsaFigures& isa_figures(BenchResult& out, detail::FkSimd simd) {
  for (BenchResult::IsaFigures& f : out.by_isa)
    if (f.isa == isa_name(simd)) return f;
  out.by_isa.push_back({});
  out.by_isa.back().isa = isa_name(simd);
  return out.by_isa.back();
}

// batch_fk's work as a pool job on 2 threads (the same kernel, claims and schedule), each claim
// timed: the poses each thread computed and the seconds it spent on them, by slot (0: the caller,
// 1: the worker).
struct TimedFkJob {
  const Chain* chain;
  const double* q;
  double* p;
  mutable double busy_s[2] = {0, 0};
  mutable int poses[2] = {0, 0};
  static void run(const void* context, BatchWorkspace::Slot& slot, int begin, int end) {
    const TimedFkJob& j = *static_cast<const TimedFkJob*>(context);
    const size_t at = static_cast<size_t>(begin);
    const auto t0 = Clock::now();
    forward_kinematics_end_many(*j.chain, j.q + j.chain->dof() * at, end - begin, j.p + 3 * at, nullptr);
    j.busy_s[slot.index] += seconds(t0, Clock::now());
    j.poses[slot.index] += end - begin;
  }
  // The two threads' rates while they computed, added: poses/s with no hand-over and no wait. A
  // thread that claimed nothing adds nothing.
  double computing_rate() const {
    double rate = 0;
    for (int t = 0; t < 2; ++t)
      if (poses[t] > 0 && busy_s[t] > 0) rate += poses[t] / busy_s[t];
    return rate;
  }
};

// The bare batch FK with a given build, as batch_fk runs it (the same claims and schedule).
struct SimdFkJob {
  const Chain* chain;
  const double* q;
  double* p;
  detail::FkSimd simd;
  static void run(const void* context, BatchWorkspace::Slot&, int begin, int end) {
    const SimdFkJob& j = *static_cast<const SimdFkJob*>(context);
    const size_t at = static_cast<size_t>(begin);
    detail::forward_kinematics_end_many_simd(*j.chain, j.q + j.chain->dof() * at, end - begin, j.p + 3 * at, nullptr,
                                             j.simd);
  }
};

// The workspace's overhead over the bare batch FK (#29), for each build (#43): workspace_map on
// `samples` samples without the floor test, and the batch FK over as many poses (qb, count poses,
// run again and again: the kernel's inputs stay in cache as the workspace's blocks do), both on 2
// threads with the build, the runs interleaved (every build's pair in each repetition), medians.
// The default build's pair is out's own.
void time_workspace_overhead(const mj::Arm& arm, const BenchConfig& config, const std::vector<double>& qb, int count,
                             BenchResult& out) {
  const Chain& chain = arm.chain;
  constexpr int kThreads = 2;
  WorkspaceConfig wc;
  wc.samples = config.workspace_samples;
  wc.seed = config.seed;
  wc.threads = kThreads;
  wc.ik_targets = 0;  // and no maps, as `armkin workspace` without --out
  BatchWorkspace batch(chain, kThreads);
  std::vector<double> p(3 * static_cast<size_t>(count));
  const std::vector<detail::FkSimd> builds = detail::fk_many_simd_builds();
  const auto bare = [&](detail::FkSimd simd) {
    for (int64_t done = 0; done < config.workspace_samples; done += count) {
      const int m = static_cast<int>(std::min<int64_t>(count, config.workspace_samples - done));
      const SimdFkJob job{&chain, qb.data(), p.data(), simd};
      batch.run(&SimdFkJob::run, &job, m, kBatchFkChunk, BatchWorkspace::Schedule::kGuided);
      g_sink = g_sink + p[0];
    }
  };
  const auto map = [&](detail::FkSimd simd) {
    wc.simd = simd;
    g_sink = g_sink + workspace_map(chain, arm.arrays, wc).reachable.all;
  };
  for (detail::FkSimd simd : builds) {
    bare(simd);
    map(simd);
  }
  std::vector<std::vector<double>> t_bare(builds.size()), t_map(builds.size());
  for (int r = 0; r < config.workspace_repetitions; ++r) {
    for (size_t k = 0; k < builds.size(); ++k) {
      auto t0 = Clock::now();
      bare(builds[k]);
      auto t1 = Clock::now();
      t_bare[k].push_back(seconds(t0, t1));
      t0 = Clock::now();
      map(builds[k]);
      t1 = Clock::now();
      t_map[k].push_back(seconds(t0, t1));
    }
  }
  out.workspace_samples = config.workspace_samples;
  for (size_t k = 0; k < builds.size(); ++k) {
    BenchResult::IsaFigures& f = isa_figures(out, builds[k]);
    f.workspace_bare_fk_s = median(t_bare[k]);
    f.workspace_map_s = median(t_map[k]);
    if (builds[k] == detail::fk_many_simd()) {
      out.workspace_bare_fk_s = f.workspace_bare_fk_s;
      out.workspace_map_s = f.workspace_map_s;
    }
  }
}

}  // namespace

BenchResult run_bench(const BenchConfig& config) {
  check_bench_count(config.poses, "{poses}"_marks);
  check_bench_count(config.targets, "{targets}"_marks);
  check_bench_count(config.repetitions, "the repetitions");
  check_bench_count(config.ik_repetitions, "the IK repetitions");
  check_bench_count(config.batch_poses, "{batch_poses}"_marks);
  check_bench_count(config.batch_repetitions, "the batch repetitions");
  check_bench_count(config.workspace_repetitions, "the workspace repetitions");
  if (!(config.workspace_samples >= 1 && config.workspace_samples <= 10000000000LL))
    throw InputError("the workspace samples " + std::to_string(config.workspace_samples) +
                     " are out of range; use 1 to 1e10");
  const mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();
  const int nq = arm.arrays.nq;
  const mjModel_* m = arm.model.get();

  BenchResult out;
  out.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  out.mujoco_version = mj::version();
  out.dof = n;
  out.repetitions = config.repetitions;
  out.targets = config.targets;
  out.batch_poses = config.batch_poses;
#ifdef NDEBUG
  out.optimized = true;
#endif

  // The same inputs for every side, drawn before any timing: poses (chain coordinates and the
  // matching full qpos), and IK targets that are end-frame positions of other random poses.
  Rng rng(config.seed);
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * (n + nq), "for their joint coordinates");
  std::vector<double> q(static_cast<size_t>(config.poses) * n), qpos(static_cast<size_t>(config.poses) * nq);
  for (int i = 0; i < config.poses; ++i) {
    sample_q(chain, rng, &q[static_cast<size_t>(i) * n]);
    chain_to_qpos(chain, arm.arrays, &q[static_cast<size_t>(i) * n], &qpos[static_cast<size_t>(i) * nq]);
  }
  std::vector<IkTarget> targets(config.targets);
  FkWorkspace fk(chain);
  {
    std::vector<double> qt(n);
    for (IkTarget& t : targets) {
      sample_q(chain, rng, qt.data());
      forward_kinematics(chain, qt.data(), fk);
      t.p_WE = fk.p_WE;
    }
  }
  const std::vector<double> zero(n, 0.0);
  const double* seed_q = within_limits(chain, zero.data()) ? zero.data() : nullptr;
  const auto q_of = [&](int i) { return &q[static_cast<size_t>(i) * n]; };

  // --- the per-call figures: armkin, MuJoCo and KDL in the same rounds ---
  out.fk_simd = detail::fk_simd_available(detail::FkSimd::kAvx2) ? "avx2" : "baseline";
  out.batch_fk_simd = detail::to_string(detail::fk_many_simd());
  out.kdl_fk_ns = out.kdl_jacobian_ns = out.kdl_lma_us = out.kdl_lma_solved_fraction = kNaN;
  PerCallTimer timer(config.poses, config.repetitions, config.warmup_seconds);
  timer.add(&out.fk_ns, [&](int i) {
    forward_kinematics_end(chain, q_of(i), fk);
    g_sink = g_sink + fk.p_WE[0];
  });
  timer.add(&out.fk_mujoco_kernel_ns, [&](int i) {
    forward_kinematics_end(chain, q_of(i), fk, FkKernel::kMujoco);
    g_sink = g_sink + fk.p_WE[0];
  });
  timer.add(&out.fk_all_frames_ns, [&](int i) {
    forward_kinematics(chain, q_of(i), fk);
    g_sink = g_sink + fk.p_WE[0];
  });
  std::vector<double> jacp(3 * n), jacr(3 * n);
  timer.add(&out.fk_jacobian_ns, [&](int i) {
    forward_kinematics(chain, q_of(i), fk);
    jacobian(chain, fk, jacp.data(), jacr.data());
    g_sink = g_sink + jacp[0];
  });
  mj::DataPtr data = mj::make_data(m);
  const auto qpos_of = [&](int i) { return &qpos[static_cast<size_t>(i) * nq]; };
  timer.add(&out.mj_kinematics_ns, [&](int i) { mj::kinematics(m, data.get(), qpos_of(i)); });
  const int nv = arm.arrays.nv;
  std::vector<double> mjp(3 * nv), mjr(3 * nv);
  timer.add(&out.mj_jacobian_ns, [&](int i) {
    mj::end_jacobian(m, data.get(), qpos_of(i), chain.end(), mjp.data(), mjr.data());
    g_sink = g_sink + mjp[0];
  });
  // Inverse dynamics: the same random motions for both, from a stream of their own (the other
  // draws stay as they were).
  Rng motion_rng(config.seed ^ 0x5eed);
  std::vector<double> qd(static_cast<size_t>(config.poses) * n), qdd(qd.size());
  for (size_t i = 0; i < qd.size(); ++i) {
    qd[i] = motion_rng.uniform(-3, 3);
    qdd[i] = motion_rng.uniform(-10, 10);
  }
  DynamicsWorkspace dyn(chain);
  std::vector<double> tau(n);
  timer.add(&out.gravity_ns, [&](int i) {
    gravity_torques(chain, dyn, q_of(i), tau.data());
    g_sink = g_sink + tau[0];
  });
  timer.add(&out.rne_ns, [&](int i) {
    const size_t at = static_cast<size_t>(i) * n;
    inverse_dynamics(chain, dyn, q_of(i), &qd[at], &qdd[at], tau.data());
    g_sink = g_sink + tau[0];
  });
  timer.add(&out.mj_rne_ns, [&](int i) {
    const size_t at = static_cast<size_t>(i) * n;
    mj::reference_rne(m, data.get(), chain, q_of(i), &qd[at], &qdd[at], tau.data());
    g_sink = g_sink + tau[0];
  });
#ifdef ARMKIN_BENCH_KDL
  out.kdl_available = true;
  const kdl::KdlChain k = kdl::to_kdl(chain);
  // Joint values in KDL's order and convention, converted before the timing.
  std::vector<KDL::JntArray> kq(config.poses, KDL::JntArray(n));
  for (int i = 0; i < config.poses; ++i) kdl::to_kdl_q(k, q_of(i), kq[i]);
  KDL::ChainFkSolverPos_recursive kfk(k.chain);
  KDL::Frame frame;
  timer.add(&out.kdl_fk_ns, [&](int i) {
    kfk.JntToCart(kq[i], frame);
    g_sink = g_sink + frame.p.x();
  });
  KDL::ChainJntToJacSolver kjac(k.chain);
  KDL::Jacobian jac(n);
  timer.add(&out.kdl_jacobian_ns, [&](int i) {
    kjac.JntToJac(kq[i], jac);
    g_sink = g_sink + jac(0, 0);
  });
#endif
  timer.run();

  {
    IkWorkspace ws(chain);
    IkResult res;
    res.q.resize(n);
    IkOptions fine = IkOptions::default_solver();
    fine.tolerance = 1e-6;
    const auto solved = [&](int) { return res.status == IkStatus::kSolved; };
    out.ik_us = us_per_target(
        config.targets, config.ik_repetitions, &out.ik_solved_fraction,
        [&](int i) { solve_ik(chain, targets[i], seed_q, fine, ws, res); }, solved);
    const IkOptions dls = IkOptions::dls();
    out.ik_dls_us = us_per_target(
        config.targets, config.ik_repetitions, &out.ik_dls_solved_fraction,
        [&](int i) { solve_ik(chain, targets[i], seed_q, dls, ws, res); }, solved);
  }
  {
    // Batch throughput over a larger array: the poses above, repeated.
    const int count = config.batch_poses;
    std::vector<double> qb(static_cast<size_t>(count) * n), p(3 * static_cast<size_t>(count));
    for (int i = 0; i < count; ++i)
      std::copy(q_of(i % config.poses), q_of(i % config.poses) + n, &qb[static_cast<size_t>(i) * n]);
    // 1 and 2 threads, and each SIMD build on 1 thread (the batch FK, then pose by pose the
    // Jacobian of the first `poses` poses), timed in turn within each repetition, so that a
    // change of the machine's speed falls on all of them alike. Each timed 2-thread call follows
    // an untimed one, as in a loop of batches: the worker is awake (it spins briefly after a
    // run), not asleep since the 1-thread call.
    BatchWorkspace one(chain, 1), two(chain, 2);
    const std::vector<detail::FkSimd> builds = detail::fk_many_simd_builds();
    std::vector<double> t1, t2, rate2_computing;
    std::vector<std::vector<double>> t_isa(builds.size()), t_jac(builds.size());
    const int jac_count = config.poses;
    for (int r = -1; r < config.batch_repetitions; ++r) {  // r = -1: untimed, to warm up
      const auto timed = [&](std::vector<double>& t, auto&& f) {
        const auto t0 = Clock::now();
        f();
        const auto t_end = Clock::now();
        g_sink = g_sink + p[0];
        if (r >= 0) t.push_back(seconds(t0, t_end));
      };
      timed(t1, [&] { batch_fk(chain, one, qb.data(), count, p.data(), nullptr); });
      batch_fk(chain, two, qb.data(), count, p.data(), nullptr);
      timed(t2, [&] { batch_fk(chain, two, qb.data(), count, p.data(), nullptr); });
      {  // untimed: the two threads' computing rate in one more call
        const TimedFkJob job{&chain, qb.data(), p.data()};
        two.run(&TimedFkJob::run, &job, count, kBatchFkChunk, BatchWorkspace::Schedule::kGuided);
        if (r >= 0) rate2_computing.push_back(job.computing_rate());
      }
      for (size_t k = 0; k < builds.size(); ++k) {
        timed(t_isa[k], [&] {
          detail::forward_kinematics_end_many_simd(chain, qb.data(), count, p.data(), nullptr, builds[k]);
        });
        if (builds[k] == detail::FkSimd::kAvx512) continue;  // no single-pose build
        timed(t_jac[k], [&] {
          for (int i = 0; i < jac_count; ++i) {
            detail::forward_kinematics_simd(chain, q_of(i), fk, builds[k]);
            jacobian(chain, fk, jacp.data(), jacr.data());
            g_sink = g_sink + jacp[0];
          }
        });
      }
    }
    out.batch_fk_poses_per_s_1 = count / median(t1);
    out.batch_fk_poses_per_s_2 = count / median(t2);
    out.batch_fk_compute_poses_per_s_2 = median(rate2_computing);
    out.batch_fk_avx2_poses_per_s_1 = std::numeric_limits<double>::quiet_NaN();
    for (size_t k = 0; k < builds.size(); ++k) {
      BenchResult::IsaFigures& f = isa_figures(out, builds[k]);
      f.batch_fk_poses_per_s_1 = count / median(t_isa[k]);
      f.batch_jacobian_per_s_1 = t_jac[k].empty() ? kNaN : jac_count / median(t_jac[k]);
      if (builds[k] == detail::FkSimd::kAvx2) out.batch_fk_avx2_poses_per_s_1 = f.batch_fk_poses_per_s_1;
    }
    {
      BatchWorkspace batch(chain, 2);
      std::vector<double> R(9 * static_cast<size_t>(count));
      out.batch_fk_rotations_poses_per_s_2 = count / wall_seconds(config.batch_repetitions, [&] {
        batch_fk(chain, batch, qb.data(), count, p.data(), R.data());
        g_sink = g_sink + R[0];
      });
    }
    time_workspace_overhead(arm, config, qb, count, out);
  }

  // --- KDL's IK ---
#if defined(ARMKIN_HAVE_KDL) && !defined(ARMKIN_BENCH_KDL)
  out.kdl_note = "left out of an AddressSanitizer build (Eigen's allocator differs from the KDL library's)";
#elif !defined(ARMKIN_HAVE_KDL)
  out.kdl_note = "armkin was built without Orocos KDL";
#endif
#ifdef ARMKIN_BENCH_KDL
  {
    // LMA with position-only weights, KDL's default eps 1e-5 and 500 iterations, from the zero
    // seed; success is judged by armkin's FK of the answer (1e-5 m) and the joint limits.
    Eigen::Matrix<double, 6, 1> L;
    L << 1, 1, 1, 0, 0, 0;
    KDL::ChainIkSolverPos_LMA lma(k.chain, L, 1e-5, 500, 1e-15);
    KDL::JntArray q_init(n), q_out(n);
    kdl::to_kdl_q(k, zero.data(), q_init);
    std::vector<KDL::Frame> goals(config.targets);
    for (int i = 0; i < config.targets; ++i) goals[i] = KDL::Frame(kdl::to_kdl(targets[i].p_WE));
    std::vector<double> qk(n);
    out.kdl_lma_us = us_per_target(
        config.targets, config.ik_repetitions, &out.kdl_lma_solved_fraction,
        [&](int i) { lma.CartToJnt(q_init, goals[i], q_out); },
        [&](int i) {
          kdl::from_kdl_q(k, q_out, qk.data());
          forward_kinematics(chain, qk.data(), fk);
          return norm(sub(fk.p_WE, targets[i].p_WE)) <= 1e-5 && within_limits(chain, qk.data());
        });
  }
#endif
  return out;
}

}  // namespace armkin::experiments
