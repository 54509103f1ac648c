// The error ladder's run: fk-diff, eps-sweep and settle with the ladder's counts, each rung read
// from them (ladder/rungs.cpp).
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/ladder/rungs.hpp"
#include "armkin/experiments/framework/chain_run.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

LadderResult run_ladder(const LadderConfig& config) {
  LadderResult out;
  out.start = config.start;
  out.method = config.method;

  auto fk = chain_run_of<FkDiffConfig>(config);
  fk.poses = config.fk_poses;
  const FkDiffResult g = run_fk_diff(fk);
  out.engine = "mujoco " + g.mujoco_version;

  auto eps = chain_run_of<EpsSweepConfig>(config);
  eps.poses = config.fd_poses;
  const EpsSweepResult e = run_eps_sweep(eps);

  auto sc = chain_run_of<SettleConfig>(config);
  sc.targets = config.targets;
  sc.seconds = config.seconds;
  sc.start = config.start;
  sc.method = config.method;
  const SettleResult s = run_settle(sc);
  out.run = s.run;

  for (const auto& rung : ladder_rungs(g, e, s)) out.rows.push_back(rung.row);
  return out;
}

}  // namespace armkin::experiments
