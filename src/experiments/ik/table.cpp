// The IK experiment's tables as text (one target, a batch, against KDL; armkin/experiments/
// tables.hpp): what `armkin ik` prints and the lesson's report shows.
#include <fmt/format.h>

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
const char* kAxisNames[] = {"x", "y", "z"};

std::string vec3(const Vec3& v, int digits = 4) {
  return fmt::format("({}, {}, {})", format_readable(v[0], digits), format_readable(v[1], digits), format_readable(v[2], digits));
}
}  // namespace

void print_table(const experiments::IkSingleResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ik: {} ({} solver)\n", to_string(r.ik.status), to_string(r.method));
  fmt::format_to(std::back_inserter(out), "  model       {}\n  end frame   {}\n", r.run.model, r.run.end_frame);
  fmt::format_to(std::back_inserter(out), "  target      {} m\n", vec3(r.target.p_WE));
  if (r.target.has_direction) {
    Vec3 d{NAN, NAN, NAN};
    normalized(r.target.direction_W, d);
    fmt::format_to(std::back_inserter(out), "  direction   end-frame {} along {}; reached {}\n", kAxisNames[r.target.axis], vec3(d), vec3(r.axis_W));
  }
  fmt::format_to(std::back_inserter(out), "  reached     {} m\n", vec3(r.p_WE));
  for (size_t c = 0; c < r.run.joints.size(); ++c) fmt::format_to(std::back_inserter(out), "  {:<14} {:>10.6f}\n", r.run.joints[c], r.ik.q[c]);
  fmt::format_to(std::back_inserter(out), "  residual    {} m", sci(r.ik.residual));
  if (r.target.has_direction) fmt::format_to(std::back_inserter(out), ", direction {} rad", sci(r.ik.residual_rad));
  fmt::format_to(std::back_inserter(out), "\n  iterations  {} ({} restarts)\n", r.ik.iterations, r.ik.restarts);
  if (r.usable_checked) {
    if (r.below_floor)
      fmt::format_to(std::back_inserter(out), "  usable      no: the target is below the floor (q is the reachable, unusable solution)\n");
    else
      fmt::format_to(std::back_inserter(out), "  usable      {} ({} solutions rejected for touching the floor; {} penetrating contacts at q)\n",
                 r.ik.status == IkStatus::kSolved ? "yes" : "no", r.ik.rejected, r.floor_contacts);
  }
  if (r.ik.status == IkStatus::kUnreachable && !r.below_floor)
    fmt::format_to(std::back_inserter(out), "  (not reachable as asked: q is the closest configuration found)\n");
}

void print_table(const experiments::IkBatchResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ik: {} targets from FK of random angles within the limits ({} solver, seed {})\n", r.run.count,
             to_string(r.method), r.run.seed);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  tolerance  {} m\n\n", r.run.model, r.run.end_frame, sci(r.tolerance_m, 0));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "measure", "value");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets", r.run.count);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets solved", r.solved);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median iterations", fmt::format("{:g}", r.median_iterations));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median residual", r.median_residual_m >= 1e-6 ? format_mm(r.median_residual_m, 3)
                                                                                 : sci(r.median_residual_m) + " m");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "worst residual", sci(r.worst_residual_m) + " m");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets below the floor (z < 0)", r.below_floor);
  if (r.usable_checked) fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets with a usable solution", r.usable);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median time per target", fmt::format("{:.1f} us", r.median_time_us));
}

void print_table(const experiments::IkCompareResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ik --compare-kdl: {} targets from FK of random angles (seed {}); success = within tolerance by armkin's\n"
             "FK and within the joint limits\n  model      {}\n  end frame  {}\n\n",
             r.run.count, r.run.seed, r.run.model, r.run.end_frame);
  fmt::format_to(std::back_inserter(out), "  {:<28} {:<9} {:<10} {:>9} {:>9} {:>13} {:>16}\n", "solver", "task", "seed", "tolerance", "solved",
             "median time", "median residual");
  for (const auto& row : r.rows)
    fmt::format_to(std::back_inserter(out), "  {:<28} {:<9} {:<10} {:>9} {:>9} {:>13} {:>16}\n", row.solver, row.task, row.seed,
               sci(row.tolerance, 0), fmt::format("{}/{}", row.solved, row.targets),
               fmt::format("{:.1f} us", row.median_time_us),
               std::isnan(row.median_residual_m) ? std::string("-") : sci(row.median_residual_m) + " m");
}

}  // namespace armkin::experiments
