// The Jacobian family's tables as text (jacobian-diff, eps-sweep, rank; armkin/experiments/
// tables.hpp): what each subcommand prints and the lesson's report shows.
#include <fmt/format.h>
#include <fmt/ranges.h>  // fmt::join (in ranges.h since fmt 11)

#include <iterator>
#include <cmath>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/lesson/figures.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
// The tables' number forms (armkin/text.hpp).
std::string sci(double v, int digits = 2) { return format_sci(v, digits); }
}  // namespace

namespace {

// The lesson's forward-difference figure for this step, if the lesson measured it.
std::optional<double> lesson_forward(double eps) {
  for (const auto& f : experiments::lesson_forward_column())
    if (std::abs(eps - f.at) <= 1e-9 * f.at) return f.value;
  return std::nullopt;
}

std::string ranks_text(const std::vector<experiments::RankCount>& counts) {
  std::string s;
  for (const auto& c : counts) s += fmt::format("{}rank {} at {} poses", s.empty() ? "" : ", ", c.rank, c.poses);
  return s;
}

void print_nearest(const std::vector<experiments::SingularPose>& poses, const std::vector<std::string>& joints, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "  {:>6} {:>11} {:>11}", "pose", "sigma_min 6", "sigma_min 3");
  for (const auto& name : joints) fmt::format_to(std::back_inserter(out), " {:>13}", name);
  fmt::format_to(std::back_inserter(out), "\n");
  for (const auto& p : poses) {
    fmt::format_to(std::back_inserter(out), "  {:>6} {:>11} {:>11}", p.pose, sci(p.min_singular_full), sci(p.min_singular_position));
    for (double v : p.q) fmt::format_to(std::back_inserter(out), " {:>13.4f}", v);
    fmt::format_to(std::back_inserter(out), "\n");
  }
}

}  // namespace

void print_table(const experiments::JacobianDiffResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "jacobian-diff: armkin's Jacobians against mj_jacSite (MuJoCo {})\n", r.mujoco_version);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  joints     {}\n", r.run.model, r.run.end_frame, fmt::join(r.run.joints, ", "));
  fmt::format_to(std::back_inserter(out), "  poses      {} (seed {})\n", r.run.count, r.run.seed);
  fmt::format_to(std::back_inserter(out), "  analytic, position rows   worst {} m/rad   (pose {})\n", sci(r.worst_position_jacobian),
             r.worst_position_pose);
  fmt::format_to(std::back_inserter(out), "  analytic, rotation rows   worst {} rad/rad (pose {})\n", sci(r.worst_rotation_jacobian),
             r.worst_rotation_pose);
  fmt::format_to(std::back_inserter(out), "  complex step (h {}), position rows  worst {} m/rad (pose {})\n", sci(r.complex_step_h, 0),
             sci(r.worst_complex_step), r.worst_complex_step_pose);
  fmt::format_to(std::back_inserter(out), "  from the MuJoCo-order FK kernel's frames: position rows {}, rotation rows {}\n",
             sci(r.mujoco_kernel_worst_position_jacobian), sci(r.mujoco_kernel_worst_rotation_jacobian));
}

void print_table(const experiments::EpsSweepResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "eps-sweep: finite differences and the complex step of armkin's FK against mj_jacSite\n");
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  poses      {} (seed {})\n", r.run.model, r.run.end_frame, r.run.count, r.run.seed);
  fmt::format_to(std::back_inserter(out), "  worst |jacp - mj_jacSite| over the poses, m/rad; * marks the bottom of each valley\n\n");
  fmt::format_to(std::back_inserter(out), "  {:>8}  {:>10}   {:>10}   {:>12}  {:>15}\n", "eps", "forward", "central", "complex step",
             "lesson forward");
  for (size_t i = 0; i < r.rows.size(); ++i) {
    const auto& row = r.rows[i];
    const auto lesson = lesson_forward(row.eps);
    const int at = static_cast<int>(i);
    fmt::format_to(std::back_inserter(out), "  {:>8}  {:>10}{:1}  {:>10}{:1}  {:>12}  {:>15}\n", sci(row.eps, 1), sci(row.forward),
               at == r.forward.row ? "*" : "", sci(row.central), at == r.central.row ? "*" : "",
               sci(row.complex_step), lesson ? sci(*lesson, 1) : "-");
  }
  fmt::format_to(std::back_inserter(out), "\n  forward valley  eps {}  worst {}   sqrt(machine eps) = {}\n", sci(r.forward.eps, 1),
             sci(r.forward.worst), sci(r.sqrt_machine_eps));
  fmt::format_to(std::back_inserter(out), "  central valley  eps {}  worst {}   cbrt(machine eps) = {}\n", sci(r.central.eps, 1),
             sci(r.central.worst), sci(r.cbrt_machine_eps));
}

void print_table(const experiments::RankResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "rank: singular values of the end-frame Jacobian over random poses (Eigen JacobiSVD)\n");
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  joints     {}\n", r.run.model, r.run.end_frame, fmt::join(r.run.joints, ", "));
  fmt::format_to(std::back_inserter(out), "  poses      {} (seed {})\n", r.run.count, r.run.seed);
  fmt::format_to(std::back_inserter(out), "  rank: singular values above {} x the largest\n\n", sci(r.rel_tol, 0));
  fmt::format_to(std::back_inserter(out), "  full 6 x {}      rank {}   ({})\n", r.dof, r.rank_full, ranks_text(r.ranks_full));
  fmt::format_to(std::back_inserter(out), "  position 3 x {}  rank {}   ({})\n\n", r.dof, r.rank_position, ranks_text(r.ranks_position));
  fmt::format_to(std::back_inserter(out), "  smallest singular value    median      min        max\n");
  fmt::format_to(std::back_inserter(out), "  full (m/rad and rad/rad)   {:>9}  {:>9}  {:>9}\n", sci(r.min_singular.median), sci(r.min_singular.min),
             sci(r.min_singular.max));
  fmt::format_to(std::back_inserter(out), "  position (m/rad)           {:>9}  {:>9}  {:>9}\n", sci(r.min_singular_position.median),
             sci(r.min_singular_position.min), sci(r.min_singular_position.max));
  fmt::format_to(std::back_inserter(out), "\n  nearest to a singularity of the full Jacobian (joint angles in rad or m):\n");
  print_nearest(r.nearest_full, r.run.joints, out);
  fmt::format_to(std::back_inserter(out), "\n  nearest to a singularity of the position Jacobian:\n");
  print_nearest(r.nearest_position, r.run.joints, out);
}

}  // namespace armkin::experiments
