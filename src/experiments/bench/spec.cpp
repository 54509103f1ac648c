// bench's spec: its fields (bound to BenchConfig; quick picks the budget, the counts given
// replace its own) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

namespace {
// A count whose default is the budget's (BenchConfig{} or quick()): set only when given.
template <int BenchConfig::*member>
FieldDecl<BenchConfig> count_field(const char* name, std::string help) {
  Param p{name, ArgKind::kInt, "", "", 1, kMaxBenchCount, {}, std::move(help), "", true};
  return custom_field<BenchConfig>(std::move(p), [name](const Args& args, BenchConfig& c) {
    if (args.given(name)) c.*member = static_cast<int>(args.integer(name));
  });
}
}  // namespace

nlohmann::json to_json(const BenchResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "bench"},
            {"dof", r.dof},
            {"repetitions", r.repetitions},
            {"targets", r.targets},
            {"batch_poses", r.batch_poses},
            {"optimized_build", r.optimized},
            {"mujoco_version", r.mujoco_version},
            {"kdl_available", r.kdl_available},
            {"kdl_note", r.kdl_note},
            {"fk_ns", r.fk_ns},
            {"fk_all_frames_ns", r.fk_all_frames_ns},
            {"fk_jacobian_ns", r.fk_jacobian_ns},
            {"fk_mujoco_kernel_ns", r.fk_mujoco_kernel_ns},
            {"fk_simd", r.fk_simd},
            {"ik_us", r.ik_us},
            {"ik_solved_fraction", r.ik_solved_fraction},
            {"ik_dls_us", r.ik_dls_us},
            {"ik_dls_solved_fraction", r.ik_dls_solved_fraction},
            {"mj_kinematics_ns", r.mj_kinematics_ns},
            {"mj_jacobian_ns", r.mj_jacobian_ns},
            {"rne_ns", r.rne_ns},
            {"gravity_ns", r.gravity_ns},
            {"mj_rne_ns", r.mj_rne_ns},
            {"kdl_fk_ns", r.kdl_fk_ns},
            {"kdl_jacobian_ns", r.kdl_jacobian_ns},
            {"kdl_lma_us", r.kdl_lma_us},
            {"kdl_lma_solved_fraction", r.kdl_lma_solved_fraction},
            {"batch_fk_poses_per_s", {{"threads_1", r.batch_fk_poses_per_s_1}, {"threads_2", r.batch_fk_poses_per_s_2}}},
            {"batch_fk_simd", r.batch_fk_simd},
            {"ratios",
             {{"fk_vs_mj", r.fk_vs_mj()},
              {"fk_vs_kdl", r.fk_vs_kdl()},
              {"jacobian_vs_mj", r.jacobian_vs_mj()},
              {"rne_vs_mj", r.rne_vs_mj()},
              {"jacobian_vs_kdl", r.jacobian_vs_kdl()},
              {"ik_vs_kdl_lma", r.ik_vs_kdl_lma()}}}});
  // The batch's ratios (#29) and the figures behind the workspace's.
  j["batch_fk_rotations_poses_per_s_2"] = r.batch_fk_rotations_poses_per_s_2;
  j["batch_fk_avx2_poses_per_s_1"] = r.batch_fk_avx2_poses_per_s_1;
  j["batch_fk_compute_poses_per_s_2"] = r.batch_fk_compute_poses_per_s_2;
  j["workspace_samples"] = r.workspace_samples;
  j["workspace_map_s"] = r.workspace_map_s;
  j["workspace_bare_fk_s"] = r.workspace_bare_fk_s;
  j["ratios"]["batch_simd_speedup"] = r.batch_simd_speedup();
  j["ratios"]["batch_simd_speedup_avx2"] = r.batch_simd_speedup_avx2();
  j["ratios"]["batch_thread_scaling"] = r.batch_thread_scaling();
  j["ratios"]["batch_thread_scaling_compute"] = r.batch_thread_scaling_compute();
  j["ratios"]["workspace_overhead"] = r.workspace_overhead();
  // Per SIMD build (#43): the same ratios, and the figures behind them.
  nlohmann::json by_isa = nlohmann::json::object(), figures = nlohmann::json::object();
  for (const auto& f : r.by_isa) {
    by_isa[f.isa] = {{"batch_simd_speedup", r.batch_simd_speedup(f)},
                     {"workspace_overhead", r.workspace_overhead(f)},
                     {"batch_jacobian_speedup", r.batch_jacobian_speedup(f)}};
    figures[f.isa] = {{"batch_fk_poses_per_s_1", f.batch_fk_poses_per_s_1},
                      {"workspace_map_s", f.workspace_map_s},
                      {"workspace_bare_fk_s", f.workspace_bare_fk_s},
                      {"batch_jacobian_per_s_1", f.batch_jacobian_per_s_1}};
  }
  j["ratios_by_isa"] = by_isa;
  j["figures_by_isa"] = figures;
  return j;
}

const Spec<BenchConfig, BenchResult>& bench_spec() {
  using C = BenchConfig;
  const C full{}, quick = C::quick();
  auto budget = [](int full_n, int quick_n) {
    return "default " + std::to_string(full_n) + "; {quick} " + std::to_string(quick_n);
  };
  static const Spec<C, BenchResult> spec({
      .command = "bench",
      .summary = "FK, Jacobian and IK timings beside MuJoCo and KDL, in one run",
      .fields = {seed_field<C>(),
                 count_field<&C::poses>("poses", "random poses for the per-call timings (" +
                                                     budget(full.poses, quick.poses) + ")"),
                 count_field<&C::targets>("targets", "IK targets (" + budget(full.targets, quick.targets) + ")"),
                 custom_field<C>({"quick", ArgKind::kFlag, "", "", 0, 0, {}, "a tiny budget (for tests; the figures are rough)"},
                                 [](const Args& args, C& c) {
                                   if (!args.flag("quick")) return;
                                   C q = C::quick();  // the counts already given stand
                                   q.model = c.model;
                                   q.chain = c.chain;
                                   q.seed = c.seed;
                                   if (args.given("poses")) q.poses = c.poses;
                                   if (args.given("targets")) q.targets = c.targets;
                                   c = q;
                                 }),
                 count_field<&C::batch_poses>("batch_poses", "poses per batch FK run (" +
                                                                 budget(full.batch_poses, quick.batch_poses) + ")")},
      .run = run_bench,
  });
  return spec;
}

}  // namespace armkin::experiments
