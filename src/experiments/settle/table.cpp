// The physics family's tables as text (settle, kp-sweep, ladder; armkin/experiments/tables.hpp):
// what each subcommand prints and the lesson's report shows.
#include <fmt/format.h>
#include <fmt/ranges.h>  // fmt::join (in ranges.h since fmt 11)

#include <iterator>
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
// The tables' number forms (armkin/text.hpp).
std::string sci(double v, int digits = 2) { return format_sci(v, digits); }
}  // namespace

namespace {

// "0.220 mm"; below a micrometre "3.1e-06 mm", so that what gravity compensation leaves shows;
// "-" for an empty group or a figure that is not available.
std::string gap_mm(double m) {
  if (!std::isfinite(m)) return "-";
  return m < 1e-6 && m != 0 ? format_sci(m * 1e3, 1) + " mm" : format_mm(m, 3);
}

// A ratio to three decimals, "-" when there is none.
std::string ratio(double v) { return std::isfinite(v) ? format_fixed(v, 3) : "-"; }

void group_row(const std::string& name, const experiments::GroupStats& g, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", name, g.poses, gap_mm(g.median_gap_m), gap_mm(g.worst_gap_m));
}

// --targets, --seed, --seconds; the experiment checks their values.
std::string start_text(experiments::SettleStart s) {
  return s == experiments::SettleStart::kSolution ? "at rest at the IK solution (qpos = solution, mj_forward)"
                                                  : "home pose (mj_resetData: qpos0, at rest)";
}

}  // namespace

void print_table(const experiments::SettleResult& r, fmt::memory_buffer& out, bool per_pose) {
  fmt::format_to(std::back_inserter(out), "settle: IK solutions commanded to MuJoCo's position servos ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n", r.run.model, r.run.end_frame);
  fmt::format_to(std::back_inserter(out), "  targets    {} (seed {}), {} solved by the {} IK solver and commanded\n", r.run.count, r.run.seed,
             r.solved, to_string(r.method));
  fmt::format_to(std::back_inserter(out), "  start      {}\n", start_text(r.start));
  fmt::format_to(std::back_inserter(out), "  servos     kp {:g} N m/rad, {:g} s = {} steps, gravity compensation {}\n", r.kp, r.seconds, r.steps,
             r.gravity_comp ? "on (ideal feed-forward)" : r.compensate ? "by the servo targets (--compensate)" : "off");
  fmt::format_to(std::back_inserter(out), "\n  {:<28} {:>6} {:>14} {:>14}\n", "group", "poses", "median gap", "worst gap");
  group_row("free space", r.free, out);
  group_row("touching the floor", r.contact, out);
  group_row("arm touching itself", r.self_contact, out);
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6}\n", "unsettled (> " + format_g(r.unsettled_speed * 1e3) + " mm/s)", r.unsettled);
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", "lesson: free space", 145, "0.220 mm", "0.540 mm");
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", "lesson: touching the floor", 53, "86.300 mm", "237.700 mm");
  fmt::format_to(std::back_inserter(out), "\n  prediction, free space: gravity bias at rest / kp, through jacp\n");
  if (r.gravity_comp || r.compensate) {
    fmt::format_to(std::back_inserter(out), "    not applicable: the {} cancels the gravity bias (measured median {})\n",
               r.gravity_comp ? "feed-forward" : "compensated command", gap_mm(r.free.median_gap_m));
  } else {
    fmt::format_to(std::back_inserter(out), "    MuJoCo's bias:       predicted median {}, measured median {}, median predicted/measured {}\n",
               gap_mm(r.predicted_median_m), gap_mm(r.free.median_gap_m), ratio(r.predicted_over_measured));
    fmt::format_to(std::back_inserter(out), "    armkin's torques:    predicted median {}, median predicted/measured {}\n",
               gap_mm(r.predicted_ours_median_m), ratio(r.predicted_ours_over_measured));
  }
  fmt::format_to(std::back_inserter(out), "    gravity torques, armkin's against MuJoCo's bias: worst {:.2e} N m\n", r.gravity_ours_vs_mujoco_nm);
  if (r.compensate) {
    fmt::format_to(std::back_inserter(out), "    sag (settled tool against the commanded solution's): median free {}, floor {}\n",
               gap_mm(r.free.median_sag_m), gap_mm(r.contact.median_sag_m));
    std::string names;
    for (int k : r.clipped_poses) names += (names.empty() ? "" : "; ") + fmt::format("{} ({})", k, fmt::join(r.poses[k].clipped, ", "));
    fmt::format_to(std::back_inserter(out), "    commands clipped by ctrlrange or forcerange: {} pose(s){}\n", r.clipped_poses.size(),
               names.empty() ? "" : ": " + names);
  }
  fmt::format_to(std::back_inserter(out), "    friction-loss band (frictionloss / kp through |jacp|): median {}\n", gap_mm(r.friction_band_median_m));
  fmt::format_to(std::back_inserter(out), "  MuJoCo warnings: {}{}\n", r.warnings, r.first_warning.empty() ? "" : " (" + r.first_warning + ")");
  if (per_pose) {
    fmt::format_to(std::back_inserter(out), "\n  {:>5} {:>14} {:>14} {:>8} {:>14}\n", "pose", "predicted", "measured", "ratio", "friction band");
    for (const auto& p : r.poses) {
      if (p.group != experiments::PoseGroup::kFree) continue;
      fmt::format_to(std::back_inserter(out), "  {:>5} {:>14} {:>14} {:>8.3f} {:>14}\n", p.index, gap_mm(p.predicted_m), gap_mm(p.gap_m),
                 p.gap_m > 0 ? p.predicted_m / p.gap_m : NAN, gap_mm(p.friction_band_m));
    }
  }
}

void print_table(const experiments::KpSweepResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "kp-sweep: the settle experiment at each servo gain ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  targets    {} (seed {}), {:g} s per pose, gravity compensation {}\n", r.run.model,
             r.run.count, r.run.seed, r.seconds, r.gravity_comp ? "on" : "off");
  fmt::format_to(std::back_inserter(out), "  IK solver  {}, start {}\n", to_string(r.method), start_text(r.start));
  fmt::format_to(std::back_inserter(out), "\n  {:>10} | {:>5} {:>11} {:>11} | {:>5} {:>11} {:>11} | {:>4} {:>9} {:>10}\n", "kp N m/rad", "free",
             "median", "worst", "floor", "median", "worst", "self", "unsettled", "pred/meas");
  for (const auto& row : r.rows)
    fmt::format_to(std::back_inserter(out), "  {:>10g} | {:>5} {:>11} {:>11} | {:>5} {:>11} {:>11} | {:>4} {:>9} {:>10}\n", row.kp,
               row.free.poses, gap_mm(row.free.median_gap_m), gap_mm(row.free.worst_gap_m), row.contact.poses,
               gap_mm(row.contact.median_gap_m), gap_mm(row.contact.worst_gap_m), row.self_contact, row.unsettled,
               ratio(row.predicted_over_measured));
}

void print_table(const experiments::LadderResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ladder: the gap between the point asked for and the point reached, step by step ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  settle     {} IK solver, start {}\n\n", r.run.model, to_string(r.method),
             start_text(r.start));
  fmt::format_to(std::back_inserter(out), "  {:<48} {:>10} {:>10} {:<6} {}\n", "rung", "armkin", "lesson", "unit", "measured by");
  for (const auto& row : r.rows)
    fmt::format_to(std::back_inserter(out), "  {:<48} {:>10} {:>10} {:<6} {}\n", row.name, sci(row.value),
                   std::isfinite(row.lesson) ? sci(row.lesson) : "-", row.unit, row.source);
}

}  // namespace armkin::experiments
