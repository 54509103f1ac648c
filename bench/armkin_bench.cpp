// armkin-bench: FK, Jacobian and IK on the embedded SO-101, beside mj_kinematics and Orocos KDL.
//
// Every benchmark cycles over the same random poses (and targets, the end-frame positions of
// other random poses), generated once outside the timed loops. The batch benchmarks report
// poses per second in the "items_per_second" counter.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "armkin/batch.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#if defined(ARMKIN_HAVE_KDL) && !defined(__SANITIZE_ADDRESS__)  // see src/experiments/bench.cpp
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "kdl/kdl_chain.hpp"
#endif

namespace {

using namespace armkin;

constexpr int kPoses = 1024;  // a power of two, so the cycling index is a mask
constexpr int kTargets = 64;  // IK is slow enough that a few dozen targets cover the spread
constexpr uint64_t kSeed = 1;

// The inputs every benchmark shares, made once.
struct Inputs {
  mj::Arm arm;
  int n = 0;
  std::vector<double> q;     // (kPoses x dof)
  std::vector<double> qpos;  // (kPoses x nq) the same poses as full MuJoCo qpos
  std::vector<IkTarget> targets;

  Inputs() : arm(mj::load_arm("", ChainSpec{})) {
    const Chain& chain = arm.chain;
    n = chain.dof();
    q.resize(kPoses * n);
    qpos.resize(kPoses * arm.arrays.nq);
    Rng rng(kSeed);
    for (int i = 0; i < kPoses; ++i) {
      sample_q(chain, rng, &q[i * n]);
      chain_to_qpos(chain, arm.arrays, &q[i * n], &qpos[i * arm.arrays.nq]);
    }
    FkWorkspace ws(chain);
    std::vector<double> qt(n);
    for (int i = 0; i < kTargets; ++i) {
      sample_q(chain, rng, qt.data());
      forward_kinematics(chain, qt.data(), ws);
      IkTarget t;
      t.p_WE = ws.p_WE;
      targets.push_back(t);
    }
  }
};

Inputs& inputs() {
  static Inputs in;
  return in;
}

// The timed loop of the per-pose benchmarks: one_pose(i) on the poses' indices in turn, cycling.
template <class OnePose>
void over_poses(benchmark::State& state, OnePose&& one_pose) {
  int i = 0;
  for (auto _ : state) {
    one_pose(i);
    i = (i + 1) & (kPoses - 1);
  }
}

// The per-pose FK benchmarks: fk(chain, q, ws), one of armkin's FK calls, on each pose in turn.
template <class Fk>
void fk_bench(benchmark::State& state, Fk&& fk) {
  Inputs& in = inputs();
  FkWorkspace ws(in.arm.chain);
  over_poses(state, [&](int i) {
    fk(in.arm.chain, &in.q[i * in.n], ws);
    benchmark::DoNotOptimize(ws.p_WE);
  });
}

void BM_ArmkinFkEndFrame(benchmark::State& state) {
  fk_bench(state, [](const Chain& c, const double* q, FkWorkspace& ws) { forward_kinematics_end(c, q, ws); });
}
BENCHMARK(BM_ArmkinFkEndFrame);

// The bit-exact kernel (mj_kinematics' operations in its order), for comparison.
void BM_ArmkinFkEndFrameMujocoKernel(benchmark::State& state) {
  fk_bench(state, [](const Chain& c, const double* q, FkWorkspace& ws) {
    forward_kinematics_end(c, q, ws, FkKernel::kMujoco);
  });
}
BENCHMARK(BM_ArmkinFkEndFrameMujocoKernel);

// Every chain frame with each build of the fast kernel: the baseline (SSE2) one, which CPUs
// without AVX2 run, and the AVX2 one (skipped where the CPU lacks it).
void BM_ArmkinFkAllFramesSimd(benchmark::State& state) {
  const auto simd = static_cast<detail::FkSimd>(state.range(0));
  if (!detail::fk_simd_available(simd)) {
    state.SkipWithError("this CPU has no AVX2");
    return;
  }
  fk_bench(state, [simd](const Chain& c, const double* q, FkWorkspace& ws) {
    detail::forward_kinematics_simd(c, q, ws, simd);
  });
  state.SetLabel(simd == detail::FkSimd::kAvx2 ? "avx2" : "baseline");
}
BENCHMARK(BM_ArmkinFkAllFramesSimd)->Arg(static_cast<int>(detail::FkSimd::kBaseline))->Arg(static_cast<int>(detail::FkSimd::kAvx2));

void BM_ArmkinFkAllFrames(benchmark::State& state) {
  fk_bench(state, [](const Chain& c, const double* q, FkWorkspace& ws) {
    forward_kinematics(c, q, ws);
    benchmark::DoNotOptimize(ws.anchor_W.data());
  });
}
BENCHMARK(BM_ArmkinFkAllFrames);

void BM_ArmkinFkJacobian(benchmark::State& state) {
  Inputs& in = inputs();
  FkWorkspace ws(in.arm.chain);
  std::vector<double> jacp(3 * in.n), jacr(3 * in.n);
  over_poses(state, [&](int i) {
    forward_kinematics(in.arm.chain, &in.q[i * in.n], ws);
    jacobian(in.arm.chain, ws, jacp.data(), jacr.data());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacr.data());
  });
}
BENCHMARK(BM_ArmkinFkJacobian);

// IK per target from a zero seed (within the SO-101's limits), like KDL LMA below.
void ik_bench(benchmark::State& state, IkOptions options) {
  Inputs& in = inputs();
  IkWorkspace ws(in.arm.chain);
  IkResult out;
  out.q.resize(in.n);
  const std::vector<double> zero(in.n, 0.0);
  int i = 0, solved = 0, total = 0;
  for (auto _ : state) {
    solve_ik(in.arm.chain, in.targets[i], zero.data(), options, ws, out);
    solved += out.status == IkStatus::kSolved;
    ++total;
    i = (i + 1) % kTargets;
  }
  state.counters["solved_fraction"] = total ? double(solved) / total : 0.0;
}

void BM_ArmkinIkDefault1um(benchmark::State& state) {
  IkOptions o = IkOptions::default_solver();
  o.tolerance = 1e-6;
  ik_bench(state, o);
}
BENCHMARK(BM_ArmkinIkDefault1um)->Unit(benchmark::kMicrosecond);

void BM_ArmkinIkDls(benchmark::State& state) { ik_bench(state, IkOptions::dls()); }
BENCHMARK(BM_ArmkinIkDls)->Unit(benchmark::kMicrosecond);

// Batch FK over 64k poses a run (the 1024 poses, repeated), so that handing work to the threads
// is a small part of a run. Wall time: items_per_second is poses per second.
void BM_ArmkinBatchFk(benchmark::State& state) {
  Inputs& in = inputs();
  constexpr int kBatch = 64 * kPoses;
  std::vector<double> q(static_cast<size_t>(kBatch) * in.n), p_WE(3 * static_cast<size_t>(kBatch));
  for (int i = 0; i < kBatch; ++i)
    std::copy(&in.q[(i % kPoses) * in.n], &in.q[(i % kPoses) * in.n] + in.n, &q[static_cast<size_t>(i) * in.n]);
  const int threads = static_cast<int>(state.range(0));
  BatchWorkspace batch(in.arm.chain, threads);
  for (auto _ : state) {
    batch_fk(in.arm.chain, batch, q.data(), kBatch, p_WE.data(), nullptr);
    benchmark::DoNotOptimize(p_WE.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_ArmkinBatchFk)->Arg(1)->Arg(2)->UseRealTime();

// The batch kernel alone (forward_kinematics_end_many, one thread, 4096 poses a call) in each
// build this CPU has: CPU time per pose, so other processes on the cores matter less.
void BM_ArmkinFkManySimd(benchmark::State& state) {
  Inputs& in = inputs();
  const auto simd = static_cast<detail::FkSimd>(state.range(0));
  if (!detail::fk_simd_available(simd)) {
    state.SkipWithError("this CPU lacks the build");
    return;
  }
  constexpr int kBatch = 4 * kPoses;
  std::vector<double> q(static_cast<size_t>(kBatch) * in.n), p_WE(3 * static_cast<size_t>(kBatch));
  for (int i = 0; i < kBatch; ++i)
    std::copy(&in.q[(i % kPoses) * in.n], &in.q[(i % kPoses) * in.n] + in.n, &q[static_cast<size_t>(i) * in.n]);
  for (auto _ : state) {
    detail::forward_kinematics_end_many_simd(in.arm.chain, q.data(), kBatch, p_WE.data(), nullptr, simd);
    benchmark::DoNotOptimize(p_WE.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.SetLabel(detail::to_string(simd));
}
BENCHMARK(BM_ArmkinFkManySimd)
    ->Arg(static_cast<int>(detail::FkSimd::kBaseline))
    ->Arg(static_cast<int>(detail::FkSimd::kAvx2))
    ->Arg(static_cast<int>(detail::FkSimd::kAvx512));

// --- MuJoCo -------------------------------------------------------------------------------------

void BM_MjKinematics(benchmark::State& state) {
  Inputs& in = inputs();
  mjModel* m = in.arm.model.get();
  mj::DataPtr data = mj::make_data(m);
  mjData* d = data.get();
  over_poses(state, [&](int i) {
    mju_copy(d->qpos, &in.qpos[i * m->nq], m->nq);
    mj_kinematics(m, d);
    benchmark::DoNotOptimize(d->site_xpos);
  });
}
BENCHMARK(BM_MjKinematics);

// MuJoCo's path to a site Jacobian: mj_jacSite reads cdof and subtree_com from mj_comPos.
void BM_MjKinematicsComPosJacSite(benchmark::State& state) {
  Inputs& in = inputs();
  mjModel* m = in.arm.model.get();
  mj::DataPtr data = mj::make_data(m);
  mjData* d = data.get();
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  const int site = in.arm.chain.end().mj_id;
  over_poses(state, [&](int i) {
    mju_copy(d->qpos, &in.qpos[i * m->nq], m->nq);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    benchmark::DoNotOptimize(jacp.data());
  });
}
BENCHMARK(BM_MjKinematicsComPosJacSite);

// --- KDL ----------------------------------------------------------------------------------------
#if defined(ARMKIN_HAVE_KDL) && !defined(__SANITIZE_ADDRESS__)  // see src/experiments/bench.cpp

// The chain converted once, and the poses in KDL's joint order and convention.
struct KdlInputs {
  kdl::KdlChain k;
  std::vector<KDL::JntArray> q;
  KdlInputs() : k(kdl::to_kdl(inputs().arm.chain)) {
    Inputs& in = inputs();
    q.assign(kPoses, KDL::JntArray(in.n));
    for (int i = 0; i < kPoses; ++i) kdl::to_kdl_q(k, &in.q[i * in.n], q[i]);
  }
};

KdlInputs& kdl_inputs() {
  static KdlInputs k;
  return k;
}

void BM_KdlFk(benchmark::State& state) {
  KdlInputs& k = kdl_inputs();
  KDL::ChainFkSolverPos_recursive fk(k.k.chain);
  KDL::Frame frame;
  over_poses(state, [&](int i) {
    fk.JntToCart(k.q[i], frame);
    benchmark::DoNotOptimize(frame);
  });
}
BENCHMARK(BM_KdlFk);

void BM_KdlJacobian(benchmark::State& state) {
  KdlInputs& k = kdl_inputs();
  KDL::ChainJntToJacSolver solver(k.k.chain);
  KDL::Jacobian jac(inputs().n);
  over_poses(state, [&](int i) {
    solver.JntToJac(k.q[i], jac);
    benchmark::DoNotOptimize(jac.data.data());
  });
}
BENCHMARK(BM_KdlJacobian);

// LMA with position-only weights (KDL's default eps 1e-5, 500 iterations) from a zero seed.
// Success: within 1e-5 m by armkin's FK and within the joint limits, which LMA does not know.
void BM_KdlLma(benchmark::State& state) {
  Inputs& in = inputs();
  KdlInputs& k = kdl_inputs();
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, 0, 0, 0;
  KDL::ChainIkSolverPos_LMA lma(k.k.chain, L, 1e-5, 500, 1e-15);
  const std::vector<double> zero(in.n, 0.0);
  KDL::JntArray q_init(in.n), q_out(in.n);
  kdl::to_kdl_q(k.k, zero.data(), q_init);
  std::vector<KDL::Frame> goals;
  for (const IkTarget& t : in.targets) goals.emplace_back(kdl::to_kdl(t.p_WE));
  FkWorkspace fk(in.arm.chain);
  std::vector<double> q(in.n);
  int i = 0, solved = 0, total = 0;
  for (auto _ : state) {
    lma.CartToJnt(q_init, goals[i], q_out);
    state.PauseTiming();
    kdl::from_kdl_q(k.k, q_out, q.data());
    forward_kinematics(in.arm.chain, q.data(), fk);
    bool ok = norm(sub(fk.p_WE, in.targets[i].p_WE)) <= 1e-5;
    for (int c = 0; c < in.n; ++c) {
      const Range r = limit_range(in.arm.chain, c);
      ok = ok && q[c] >= r.lower && q[c] <= r.upper;
    }
    solved += ok;
    ++total;
    state.ResumeTiming();
    i = (i + 1) % kTargets;
  }
  state.counters["solved_fraction"] = total ? double(solved) / total : 0.0;
}
BENCHMARK(BM_KdlLma)->Unit(benchmark::kMicrosecond);

#endif  // KDL

// calibrate's fit at --params links on 60 measured tool points (the truth of
// `armkin calibrate --simulate --params links --seed 1`, 0.2 mm noise), from the model: the
// identifiability analysis, the Levenberg-Marquardt run and the standard errors.
void BM_CalibrateLinksFit60(benchmark::State& state) {
  static const auto data = [] {
    experiments::CalibrateConfig c;
    c.simulate = true;
    c.params = experiments::CalibLevel::kLinks;
    c.sweep = false;
    const experiments::CalibrateResult r = experiments::run_calibrate(c);
    PoseObservations obs;
    obs.dof = r.chain.dof();
    Rng rng(kSeed);
    std::vector<double> q(obs.dof);
    while (obs.size() < 60) {
      sample_q(r.chain, rng, q.data());
      Vec3 p;
      Mat3 R;
      predict_pose(r.chain, r.truth, q.data(), p, R);
      if (p[2] < experiments::kSimFloorClearanceM) continue;
      // Noise of standard deviation 0.2 mm per axis (a sum of three uniform numbers).
      for (int i = 0; i < 3; ++i) p[i] += 2e-4 * 2 * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5);
      obs.q.insert(obs.q.end(), q.begin(), q.end());
      obs.p_WE.push_back(p);
      obs.R_WE.push_back(R);
    }
    return std::make_pair(r.chain, obs);
  }();
  const Chain& chain = data.first;
  const auto params = experiments::calibration_params(chain, experiments::CalibLevel::kLinks, false);
  const FitOptions options = experiments::calibration_fit_options(false);
  const KinematicParams model = KinematicParams::identity(chain);
  int rank = 0;
  for (auto _ : state) {
    const FitResult r = fit_kinematic_params(chain, params, data.second, {model}, options);
    rank = r.rank;
    benchmark::DoNotOptimize(r.values.offset.data());
  }
  state.counters["rank"] = rank;
  state.counters["rows"] = data.second.size();
}
BENCHMARK(BM_CalibrateLinksFit60)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
#ifndef NDEBUG
  std::fprintf(stderr,
               "\n*** WARNING: armkin-bench was built without NDEBUG (not a Release build); ***\n"
               "*** its timings are not representative. Configure with -DCMAKE_BUILD_TYPE=Release. ***\n\n");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  inputs();  // load the model and draw the inputs before any timing
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
