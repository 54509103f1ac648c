// The error ladder's run: fk-diff, eps-sweep and settle with the ladder's counts, each rung read
// from them (ladder/rungs.cpp).
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/ladder/rungs.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

LadderResult run_ladder(const LadderConfig& config) {
  LadderResult out;
  out.start = config.start;
  out.method = config.method;

  FkDiffConfig fk;
  fk.model = config.model;
  fk.chain = config.chain;
  fk.poses = config.fk_poses;
  fk.seed = config.seed;
  const FkDiffResult g = run_fk_diff(fk);
  out.engine = "mujoco " + g.mujoco_version;

  EpsSweepConfig eps;
  eps.model = config.model;
  eps.chain = config.chain;
  eps.poses = config.fd_poses;
  eps.seed = config.seed;
  const EpsSweepResult e = run_eps_sweep(eps);

  SettleConfig sc;
  sc.model = config.model;
  sc.chain = config.chain;
  sc.targets = config.targets;
  sc.seed = config.seed;
  sc.seconds = config.seconds;
  sc.start = config.start;
  sc.method = config.method;
  const SettleResult s = run_settle(sc);
  out.run = s.run;

  for (const auto& rung : ladder_rungs(g, e, s)) out.rows.push_back(rung.row);
  return out;
}

}  // namespace armkin::experiments
