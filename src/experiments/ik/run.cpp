// ik's runs: one target, the lesson's batch (and the mode a config chooses).
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/framework/chain_run.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "armkin/mujoco/collision.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "armkin/text.hpp"
#include "targets.hpp"

namespace armkin::experiments {

std::vector<Vec3> make_ik_targets(const Chain& chain, int n, uint64_t seed, std::vector<double>* q_source) {
  Rng rng(seed);
  FkWorkspace fk(chain);
  const int dof = chain.dof();
  std::vector<double> q(dof);
  std::vector<Vec3> out(n);
  if (q_source) q_source->resize(static_cast<size_t>(n) * dof);
  for (int k = 0; k < n; ++k) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), fk);
    out[k] = fk.p_WE;
    if (q_source) std::copy(q.begin(), q.end(), q_source->begin() + static_cast<size_t>(k) * dof);
  }
  return out;
}

uint64_t target_seed(uint64_t seed, int k) {
  return seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(k);
}

TargetsRun load_targets(const IkTargetsConfig& config) {
  check_count("{targets}", config.targets, kMaxIkTargets);
  TargetsRun t{mj::load_arm(config.model, config.chain), {}, {}, {}};
  t.run = run_info(t.arm.model_path, t.arm.chain, RunInfo::Items::kTargets, config.targets, config.seed);
  t.targets = make_ik_targets(t.arm.chain, config.targets, config.seed, &t.q_source);
  return t;
}

namespace {


}  // namespace

IkSingleResult run_ik_single(const IkSingleConfig& config) {
  for (double v : config.target)
    if (!std::isfinite(v)) throw ParamError("{target} must be three finite numbers (m)");
  check_target_range(config.target.data(), 3);
  if (config.direction) check_direction(*config.direction);
  mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();
  if (!config.from.empty()) {
    if (static_cast<int>(config.from.size()) != n)
      throw ParamError("{from_} takes " + std::to_string(n) + " values (" + join_names(chain.coord_names()) +
                       "), got " + std::to_string(config.from.size()));
    check_joint_limits(chain, config.from.data(), "from_");
  }

  IkSingleResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kTargets, 1, config.seed);
  r.method = config.method;
  r.options = IkOptions::preset(config.method);
  r.options.seed = config.seed;
  r.target.p_WE = config.target;
  if (config.direction) {
    r.target.has_direction = true;
    r.target.axis = config.direction->axis;
    r.target.direction_W = config.direction->direction_W;
  }
  IkWorkspace ws(chain);
  std::unique_ptr<mj::FloorCheck> floor;
  const double* from = config.from.empty() ? nullptr : config.from.data();
  if (config.usable) {
    floor = std::make_unique<mj::FloorCheck>(arm.model.get(), chain, config.floor);
    r.usable_checked = true;
    r.below_floor = mj::solve_usable_ik(chain, *floor, r.target, from, r.options, ws, r.ik);
  } else {
    solve_ik(chain, r.target, from, r.options, ws, r.ik);
  }
  forward_kinematics(chain, r.ik.q.data(), ws.fk);
  r.p_WE = ws.fk.p_WE;
  const int k = r.target.axis;
  r.axis_W = {ws.fk.R_WE[k], ws.fk.R_WE[3 + k], ws.fk.R_WE[6 + k]};
  if (floor) {
    const mj::FloorContact fc = mj::floor_contact(*floor, r.ik.q.data());
    r.floor_contacts = fc.contacts;
    r.deepest_m = fc.deepest_m;
  }
  return r;
}

IkBatchResult run_ik_batch(const IkBatchConfig& config) {
  TargetsRun start = load_targets(config);
  const mj::Arm& arm = start.arm;
  const Chain& chain = arm.chain;
  const int n = chain.dof();

  IkBatchResult r;
  r.run = std::move(start.run);
  r.target = std::move(start.targets);
  r.method = config.method;
  IkOptions base = IkOptions::preset(config.method);
  if (config.lambda) base.lambda = *config.lambda;
  r.tolerance_m = base.tolerance;

  IkWorkspace ws(chain);
  // One mjData for the whole run (about 160 MB for the SO-101 scene).
  std::unique_ptr<mj::FloorCheck> floor;
  if (config.usable) floor = std::make_unique<mj::FloorCheck>(arm.model.get(), chain, config.floor);
  r.usable_checked = config.usable;
  const double floor_z = floor ? floor->floor_z : 0.0;

  IkResult ik;
  ik.q.resize(n);
  std::vector<double> its, res, times;
  r.status.resize(config.targets);
  r.iterations.resize(config.targets);
  r.residual_m.resize(config.targets);
  r.q.resize(config.targets);
  r.is_below_floor.resize(config.targets);
  r.is_usable.resize(config.targets);
  for (int k = 0; k < config.targets; ++k) {
    IkTarget t;
    t.p_WE = r.target[k];
    IkOptions o = base;
    o.seed = target_seed(config.seed, k);
    const auto t0 = std::chrono::steady_clock::now();
    solve_ik(chain, t, nullptr, o, ws, ik);
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    const bool below = t.p_WE[2] < floor_z;
    r.below_floor += below;
    r.is_below_floor[k] = below;
    if (ik.status == IkStatus::kSolved) {
      ++r.solved;
      its.push_back(ik.iterations);
      res.push_back(ik.residual);
      r.worst_residual_m = worst_of(r.worst_residual_m, ik.residual);
    }
    r.status[k] = ik.status;
    r.iterations[k] = ik.iterations;
    r.residual_m[k] = ik.residual;
    r.q[k] = ik.q;
    if (floor && !below) {
      // Usable: the reachable solution if it touches nothing, else search again with the floor
      // check as the solver's acceptance test (it restarts until a solution passes).
      bool ok = ik.status == IkStatus::kSolved && mj::floor_contact(*floor, ik.q.data()).contacts == 0;
      if (!ok) {
        mj::solve_usable_ik(chain, *floor, t, nullptr, o, ws, ik);
        r.rejected += ik.rejected;
        ok = ik.status == IkStatus::kSolved;
        if (ok) r.q[k] = ik.q;
      }
      r.usable += ok;
      r.is_usable[k] = ok;
    }
  }
  // No solved target: no residual to report (JSON null; `solved` says why), never a 0.
  if (r.solved == 0) r.worst_residual_m = std::numeric_limits<double>::quiet_NaN();
  r.median_iterations = median(its);
  r.median_residual_m = median(res);
  r.median_time_us = median(times);
  return r;
}

IkMode ik_mode(const IkConfig& c) {
  if (c.target) {
    if (c.compare_kdl) throw ParamError("{compare_kdl} runs a batch of targets; drop {target}");
    return IkMode::kSingle;
  }
  if (c.direction || c.from) throw ParamError("{direction} and {from_} need {target} (one target)");
  return c.compare_kdl ? IkMode::kCompareKdl : IkMode::kBatch;
}

IkSingleConfig ik_single_config(const IkConfig& c) {
  auto s = chain_run_of<IkSingleConfig>(c);
  s.target = c.target.value_or(Vec3{});
  s.direction = c.direction;
  s.from = c.from.value_or(std::vector<double>{});
  s.method = c.method;
  s.usable = c.usable;
  return s;
}

IkBatchConfig ik_batch_config(const IkConfig& c) {
  IkBatchConfig b;
  static_cast<IkTargetsConfig&>(b) = ik_compare_config(c);  // the same targets as --compare-kdl's
  b.method = c.method;
  b.usable = c.usable;
  return b;
}

IkCompareConfig ik_compare_config(const IkConfig& c) {
  auto k = chain_run_of<IkCompareConfig>(c);
  k.targets = c.targets;
  return k;
}

IkRunResult run_ik(const IkConfig& c) {
  IkRunResult r;
  r.mode = ik_mode(c);
  switch (r.mode) {
    case IkMode::kSingle:
      r.single = run_ik_single(ik_single_config(c));
      break;
    case IkMode::kCompareKdl:
      r.compare = run_ik_compare_kdl(ik_compare_config(c));
      break;
    case IkMode::kBatch:
      r.batch = run_ik_batch(ik_batch_config(c));
      break;
  }
  return r;
}

}  // namespace armkin::experiments
