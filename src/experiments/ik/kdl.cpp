// ik --compare-kdl: armkin's solvers and Orocos KDL's on the same targets. Its own file, so that
// a program using the other experiments never pulls KDL in.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "targets.hpp"

#ifdef ARMKIN_HAVE_KDL
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "kdl/kdl_chain.hpp"
#endif

namespace armkin::experiments {

#ifdef ARMKIN_HAVE_KDL

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

bool within_limits(const Chain& chain, const double* q) {
  for (int c = 0; c < chain.dof(); ++c) {
    const Range r = limit_range(chain, c);
    if (!(q[c] >= r.lower && q[c] <= r.upper)) return false;
  }
  return true;
}

// Success is judged the same way for every solver: armkin's FK of the returned angles, within
// the tolerance, and every angle within its limits.
struct Scorer {
  const Chain& chain;
  FkWorkspace fk;
  std::vector<double> times, residuals;
  IkSolverRow row;
  explicit Scorer(const Chain& c) : chain(c), fk(c) {}
  void add(const double* q, const Vec3& p_target, const Mat3* R_target, double time_us) {
    times.push_back(time_us);
    forward_kinematics(chain, q, fk);
    const double pos = norm(sub(fk.p_WE, p_target));
    double rot = 0;
    if (R_target)
      for (int i = 0; i < 9; ++i) rot = worst_of(rot, std::abs(fk.R_WE[i] - (*R_target)[i]));
    if (pos <= row.tolerance && rot <= 10 * row.tolerance && within_limits(chain, q)) {
      ++row.solved;
      residuals.push_back(pos);
    }
  }
  IkSolverRow finish() {
    row.median_time_us = median(times);
    row.median_residual_m = median(residuals);
    return row;
  }
};

}  // namespace

IkCompareResult run_ik_compare_kdl(const IkCompareConfig& config) {
  const TargetsRun start = load_targets(config);
  const Chain& chain = start.arm.chain;
  const int n = chain.dof();
  IkCompareResult out;
  out.run = start.run;

  const std::vector<Vec3>& targets = start.targets;
  const std::vector<double>& q_source = start.q_source;
  std::vector<Mat3> rotations(config.targets);
  {
    FkWorkspace fk(chain);
    for (int k = 0; k < config.targets; ++k) {
      forward_kinematics(chain, &q_source[static_cast<size_t>(k) * n], fk);
      rotations[k] = fk.R_WE;
    }
  }
  // The zero seed, clipped into the limits: KDL's usual starting point.
  std::vector<double> zero(n, 0.0);
  for (int c = 0; c < n; ++c) zero[c] = std::clamp(0.0, limit_range(chain, c).lower, limit_range(chain, c).upper);

  // armkin, both methods; the default also from the zero seed at KDL's 1e-5 m.
  struct ArmkinRun {
    const char* name;
    IkOptions options;
    bool zero_seed;
  };
  IkOptions d1 = IkOptions::default_solver();
  IkOptions dz = IkOptions::default_solver();
  dz.tolerance = 1e-5;
  const ArmkinRun runs[] = {{"armkin default", d1, false},
                            {"armkin default", dz, true},
                            {"armkin dls", IkOptions::dls(), false}};
  IkWorkspace ws(chain);
  IkResult ik;
  ik.q.resize(n);
  for (const ArmkinRun& run : runs) {
    Scorer s(chain);
    s.row = {run.name, "position", run.zero_seed ? "zero" : "own seeds", run.options.tolerance, config.targets};
    for (int k = 0; k < config.targets; ++k) {
      IkTarget t;
      t.p_WE = targets[k];
      IkOptions o = run.options;
      o.seed = target_seed(config.seed, k);
      const auto t0 = Clock::now();
      solve_ik(chain, t, run.zero_seed ? zero.data() : nullptr, o, ws, ik);
      const auto t1 = Clock::now();
      // A solver's word is not enough: re-measure (unsolved angles fail the tolerance anyway,
      // except by luck, which then counts).
      if (ik.status == IkStatus::kSolved) s.add(ik.q.data(), t.p_WE, nullptr, micros(t0, t1));
      else s.times.push_back(micros(t0, t1));
    }
    out.rows.push_back(s.finish());
  }

  const kdl::KdlChain k = kdl::to_kdl(chain);
  KDL::JntArray q_init(n), q_out(n);
  kdl::to_kdl_q(k, zero.data(), q_init);
  std::vector<double> q(n);
  // One KDL solver on every target from the zero seed, scored as armkin's are (pose: the
  // rotation too).
  const auto kdl_row = [&](const IkSolverRow& row, KDL::ChainIkSolverPos& solver, bool pose) {
    Scorer s(chain);
    s.row = row;
    for (int i = 0; i < config.targets; ++i) {
      const KDL::Frame goal(kdl::to_kdl(rotations[i]), kdl::to_kdl(targets[i]));
      const auto t0 = Clock::now();
      solver.CartToJnt(q_init, goal, q_out);
      const auto t1 = Clock::now();
      kdl::from_kdl_q(k, q_out, q.data());
      s.add(q.data(), targets[i], pose ? &rotations[i] : nullptr, micros(t0, t1));
    }
    out.rows.push_back(s.finish());
  };
  {
    // LMA with position-only weights: KDL's default eps 1e-5, 500 iterations. It knows no limits.
    Eigen::Matrix<double, 6, 1> L;
    L << 1, 1, 1, 0, 0, 0;
    KDL::ChainIkSolverPos_LMA lma(k.chain, L, 1e-5, 500, 1e-15);
    kdl_row({"KDL LMA (position weights)", "position", "zero", 1e-5, config.targets}, lma, false);
  }
  {
    // NR_JL on the full pose (it has no position-only mode): pinv velocity solver, limits by
    // clamping, KDL's defaults of 100 iterations and eps 1e-6.
    KDL::ChainFkSolverPos_recursive fk(k.chain);
    KDL::ChainIkSolverVel_pinv vel(k.chain);
    KDL::ChainIkSolverPos_NR_JL nr(k.chain, k.q_min, k.q_max, fk, vel, 100, 1e-6);
    kdl_row({"KDL NR_JL", "pose", "zero", 1e-6, config.targets}, nr, true);
  }
  {
    // armkin's default on the same full-pose task, for the NR_JL row (on a 5-joint arm most
    // FK-made poses are exactly reachable, being made by FK).
    Scorer s(chain);
    s.row = {"armkin default", "pose", "own seeds", 1e-6, config.targets};
    IkOptions o = IkOptions::default_solver();
    o.tolerance = 1e-6;
    o.tolerance_rad = 1e-6;
    for (int i = 0; i < config.targets; ++i) {
      IkTarget t;
      t.p_WE = targets[i];
      t.has_rotation = true;
      t.R_WE = rotations[i];
      o.seed = target_seed(config.seed, i);
      const auto t0 = Clock::now();
      solve_ik(chain, t, nullptr, o, ws, ik);
      const auto t1 = Clock::now();
      if (ik.status == IkStatus::kSolved) s.add(ik.q.data(), t.p_WE, &rotations[i], micros(t0, t1));
      else s.times.push_back(micros(t0, t1));
    }
    out.rows.push_back(s.finish());
  }
  return out;
}

#else

IkCompareResult run_ik_compare_kdl(const IkCompareConfig& config) {
  // A bad count is refused as in a build with KDL, before the missing peer is named.
  check_count("{targets}", config.targets, kMaxIkTargets);
  throw ParamError("{compare_kdl} needs Orocos KDL: install liborocos-kdl-dev and rebuild armkin");
}

#endif

}  // namespace armkin::experiments
