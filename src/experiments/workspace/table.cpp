// workspace's table as text (armkin/experiments/tables.hpp): what `armkin workspace` prints and
// the lesson's report shows.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {


namespace {

const char* kAxisNames[] = {"x", "y", "z"};


}  // namespace


void print_table(const experiments::WorkspaceResult& r, fmt::memory_buffer& out, bool timing) {
  fmt::format_to(std::back_inserter(out), "workspace: tool point of {} over {} samples within the joint limits (seed {})\n", r.run.end_frame,
             r.samples, r.seed);
  fmt::format_to(std::back_inserter(out), "  model      {}\n", r.run.model);
  fmt::format_to(std::back_inserter(out), "  voxels     {:.1f} mm, grid {} x {} x {} ({:.0f} MB)\n", r.voxel * 1000, r.nx, r.ny, r.nz,
             r.memory_bytes / 1e6);
  fmt::format_to(std::back_inserter(out), "\n  {:<34} {:>10} {:>10} {:>10} {:>14}\n", "volume, litres", "1/4", "1/2", "all", "1/2 -> all");
  const auto row = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    fmt::format_to(std::back_inserter(out), "  {:<34} {:>10.3f} {:>10.3f} {:>10.3f} {:>13.2f}%\n", name, v.quarter, v.half, v.all, 100 * v.change());
  };
  row("reachable", r.reachable);
  if (r.usable_checked) row("usable (above the floor)", r.usable);
  if (r.direction_checked)
    row(fmt::format("dexterous ({} within {:g} deg of {:g},{:g},{:g})", kAxisNames[r.axis], r.cone_deg,
                    r.direction_W[0], r.direction_W[1], r.direction_W[2]),
        r.dexterous);
  if (r.usable_checked)
    fmt::format_to(std::back_inserter(out), "\n  usable fraction  {:.1f}% of the reachable volume ({:.1f}% of the samples; {} arm geoms checked "
               "against the floor at z = {:g} m)\n",
               100 * r.usable_fraction(), 100.0 * r.usable_samples / r.samples, r.arm_geoms, r.floor_z);
  const auto note = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    if (std::abs(v.change()) > experiments::kConvergedChange)
      fmt::format_to(std::back_inserter(out), "  NOTE: the {} volume has not converged to 2 % (it changed {:.2f}% from 1/2 to all the samples)\n",
                 name, 100 * v.change());
    else if (!v.enough_voxels())
      fmt::format_to(std::back_inserter(out), "  NOTE: the {} volume is {:.0f} voxels, too few to say it has converged (it needs {:.0f}: "
                 "a smaller --voxel, or more samples)\n", name, v.voxels, experiments::kMinConvergedVoxels);
  };
  fmt::format_to(std::back_inserter(out), "\n");
  note("reachable", r.reachable);
  if (r.usable_checked) note("usable", r.usable);
  if (r.direction_checked) note("dexterous", r.dexterous);
  fmt::format_to(std::back_inserter(out), "  reach envelope: farthest tool point from the base's vertical axis, per height (every 5 cm)\n");
  fmt::format_to(std::back_inserter(out), "  {:>10} {:>10}\n", "z, m", "r, m");
  double next = -1e9;
  for (size_t k = 0; k < r.envelope_z.size(); ++k) {
    if (!std::isfinite(r.envelope_r[k]) || r.envelope_z[k] < next) continue;
    fmt::format_to(std::back_inserter(out), "  {:>10.3f} {:>10.3f}\n", r.envelope_z[k], r.envelope_r[k]);
    next = r.envelope_z[k] + 0.05 - 1e-9;
  }
  int below = 0;
  for (unsigned char b : r.target_below_floor) below += b;
  fmt::format_to(std::back_inserter(out), "  the lesson's {} IK targets: {} below the floor\n", r.targets.size(), below);
  if (timing)  // wall clock: not deterministic, so only when asked for
    fmt::format_to(std::back_inserter(out), "  time       {:.2f} s, {:.1f} M samples/s on {} threads\n", r.seconds,
                   1e-6 * r.samples / r.seconds, r.threads);
}

}  // namespace armkin::experiments
