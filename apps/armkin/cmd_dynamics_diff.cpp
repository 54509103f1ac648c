// dynamics-diff: armkin's inverse dynamics against mj_rne over random poses and motions.
#include "cmd_dynamics_diff.hpp"

#include <fmt/format.h>

#include <iterator>

#include "armkin/experiments/framework/spec.hpp"
#include "declared.hpp"

namespace armkin::cli {

void print_table(const experiments::DynamicsDiffResult& r, fmt::memory_buffer& out, bool per_body) {
  auto o = std::back_inserter(out);
  fmt::format_to(o, "dynamics-diff: armkin's inverse dynamics against mj_rne (MuJoCo {})\n", r.mujoco_version);
  fmt::format_to(o, "  model      {}\n  end frame  {}\n  joints     {}\n", r.run.model, r.run.end_frame,
                 fmt::join(r.run.joints, ", "));
  fmt::format_to(o, "  poses      {} (seed {}), each with random joint velocities and accelerations\n", r.run.count,
                 r.run.seed);
  for (const auto& note : r.notes)
    fmt::format_to(o, "  loading    {}: the masses of those geoms are gone from both sides\n", note);
  fmt::format_to(o, "\n  relative: over max(1 N m, the pose's largest |torque|)\n");
  fmt::format_to(o, "  gravity (mj_rne, qvel = qacc = 0)  worst {} N m (pose {})   relative {} (pose {})\n",
                 sci(r.worst_gravity_nm), r.worst_gravity_pose, sci(r.worst_gravity_relative), r.worst_gravity_relative_pose);
  fmt::format_to(o, "  in motion (mj_rne, qvel, qacc)     worst {} N m (pose {})   relative {} (pose {})\n",
                 sci(r.worst_rne_nm), r.worst_rne_pose, sci(r.worst_rne_relative), r.worst_rne_relative_pose);
  if (per_body) {
    fmt::format_to(o, "\n  joint by joint at pose {}:\n  {:<20} {:<20} {:>14} {:>14} {:>10}\n", r.worst_rne_relative_pose,
                   "body", "joint", "armkin", "mj_rne", "gap");
    for (const auto& f : r.per_body)
      fmt::format_to(o, "  {:<20} {:<20} {:>14.6f} {:>14.6f} {:>10}\n", f.body, f.joint, f.ours, f.mujoco, sci(f.gap));
    fmt::format_to(o, "  first divergence (from the end frame back): {}\n",
                   r.first_divergence.empty() ? "none" : r.first_divergence);
  }
}

void add_dynamics_diff_command(Registry& reg) {
  const auto& spec = experiments::dynamics_diff_spec();
  add_declared_command(reg, spec.params(), [&spec](const experiments::Args& args, fmt::memory_buffer& out) {
    const auto c = spec.config(args);
    print_table(spec.run(c), out, c.per_body);
  });
}

}  // namespace armkin::cli
