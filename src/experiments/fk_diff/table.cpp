// fk-diff's table as text (armkin/experiments/tables.hpp): what `armkin fk-diff` prints and the
// lesson's report shows.
#include <fmt/format.h>
#include <fmt/ranges.h>  // fmt::join (in ranges.h since fmt 11)

#include <iterator>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
// The tables' number forms (armkin/text.hpp).
std::string sci(double v, int digits = 2) { return format_sci(v, digits); }
}  // namespace

void print_table(const experiments::FkDiffResult& r, fmt::memory_buffer& out, bool per_body) {
  fmt::format_to(std::back_inserter(out), "fk-diff: armkin FK against mj_kinematics (MuJoCo {})\n", r.mujoco_version);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  joints     {}\n", r.run.model, r.run.end_frame,
             fmt::join(r.run.joints, ", "));
  if (r.reader != "mujoco")
    fmt::format_to(std::back_inserter(out), "  reader     {} (armkin's chain read without MuJoCo)\n", r.reader);
  fmt::format_to(std::back_inserter(out), "  poses      {} (seed {})\n", r.run.count, r.run.seed);
  if (r.offsets_from == experiments::OffsetsFrom::kText)
    fmt::format_to(std::back_inserter(out), "  offsets    typed from the model file's text (MuJoCo's compiled model is only the reference);\n"
               "             largest gap between a typed and a compiled number {}\n",
               sci(r.text_vs_compiled));
  fmt::format_to(std::back_inserter(out), "\n  armkin's FK (fast kernel: joint frames, rotation matrices)\n");
  fmt::format_to(std::back_inserter(out), "  worst position gap  {} m   (pose {})\n", sci(r.worst_position_m), r.worst_position_pose);
  fmt::format_to(std::back_inserter(out), "  worst rotation gap  {}     (pose {}, largest |R entry| difference)\n", sci(r.worst_rotation),
             r.worst_rotation_pose);
  fmt::format_to(std::back_inserter(out), "  worst joint axis    {}     worst joint anchor {} m\n", sci(r.worst_axis), sci(r.worst_anchor_m));
  fmt::format_to(std::back_inserter(out), "\n  the MuJoCo-order kernel (mj_kinematics' own operations, quaternions and all)\n");
  fmt::format_to(std::back_inserter(out), "  worst position gap  {} m\n", sci(r.mujoco_kernel_worst_position_m));
  fmt::format_to(std::back_inserter(out), "  worst rotation gap  {}\n", sci(r.mujoco_kernel_worst_rotation));
  if (per_body) {
    fmt::format_to(std::back_inserter(out), "\n  body by body at pose {} (MuJoCo-order kernel):\n  {:<24} {:>12} {:>12}\n", r.worst_position_pose,
               "frame", "position m", "rotation");
    for (const auto& f : r.per_body) fmt::format_to(std::back_inserter(out), "  {:<24} {:>12} {:>12}\n", f.body, sci(f.position_m), sci(f.rotation));
  }
}

}  // namespace armkin::experiments
