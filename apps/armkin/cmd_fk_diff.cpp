// fk-diff: armkin's FK against mj_kinematics over random poses.
#include "cmd_fk_diff.hpp"

#include <fmt/format.h>

#include <iterator>

#include "armkin/experiments/fk_diff.hpp"
#include "cli.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::FkDiffResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "fk-diff"},
            {"worst_position_m", r.worst_position_m},
            {"worst_position_pose", r.worst_position_pose},
            {"worst_rotation", r.worst_rotation},
            {"worst_rotation_pose", r.worst_rotation_pose},
            {"worst_axis", r.worst_axis},
            {"worst_anchor_m", r.worst_anchor_m},
            {"kernel", "fast"},
            {"mujoco_kernel", {{"worst_position_m", r.mujoco_kernel_worst_position_m},
                               {"worst_rotation", r.mujoco_kernel_worst_rotation}}},
            {"mujoco_version", r.mujoco_version},
            {"offsets_from", experiments::to_string(r.offsets_from)}});
  if (r.offsets_from == experiments::OffsetsFrom::kText) j["text_vs_compiled"] = r.text_vs_compiled;
  j["reader"] = r.reader;
  return j;
}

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

void add_fk_diff_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("fk-diff", "armkin's FK against mj_kinematics over random poses");
  auto cfg = std::make_shared<experiments::FkDiffConfig>();
  auto per_body = std::make_shared<bool>(false);
  auto offsets = std::make_shared<std::string>("compiled");
  auto reader = std::make_shared<std::string>("mujoco");
  auto opts = add_command_options(sub);
  sub->add_option("--poses", cfg->poses, "number of random poses")->capture_default_str();
  add_seed_option(sub, cfg->seed);
  sub->add_option("--offsets-from", *offsets,
                  "where armkin's chain gets its numbers: compiled (MuJoCo's compiled model) or text (the model "
                  "file as written, read with tinyxml2)")
      ->capture_default_str();
  sub->add_option("--reader", *reader,
                  "who reads the file for armkin's chain: mujoco (the compiled model) or urdfdom (a URDF, "
                  "without MuJoCo)")
      ->capture_default_str();
  sub->add_flag("--per-body", *per_body, "frame-by-frame table for the worst pose");
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    opts->apply(*cfg);
    cfg->offsets_from = experiments::parse_offsets_from(*offsets);
    cfg->reader = experiments::parse_reader(*reader);
    const auto r = experiments::run_fk_diff(*cfg);
    if (opts->json) {
      auto j = to_json(r);
      if (*per_body) {
        for (const auto& f : r.per_body)
          j["per_body"].push_back({{"frame", f.body}, {"position_m", f.position_m}, {"rotation", f.rotation}});
      }
      print_json(j);
    } else {
      print_text([&](fmt::memory_buffer& out) { print_table(r, out, *per_body); });
    }
    return 0;
  });
}

}  // namespace armkin::cli
