// bench: armkin's FK, Jacobian, IK and batch FK beside MuJoCo and KDL, measured in one run.
#include "cmd_bench.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "emit.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::BenchResult& r) {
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
              {"jacobian_vs_kdl", r.jacobian_vs_kdl()},
              {"ik_vs_kdl_lma", r.ik_vs_kdl_lma()}}}});
  // The batch's ratios (#29) and the figures behind the workspace's.
  j["batch_fk_rotations_poses_per_s_2"] = r.batch_fk_rotations_poses_per_s_2;
  j["workspace_samples"] = r.workspace_samples;
  j["workspace_map_s"] = r.workspace_map_s;
  j["workspace_bare_fk_s"] = r.workspace_bare_fk_s;
  j["ratios"]["batch_simd_speedup"] = r.batch_simd_speedup();
  j["ratios"]["batch_thread_scaling"] = r.batch_thread_scaling();
  j["ratios"]["workspace_overhead"] = r.workspace_overhead();
  return j;
}

namespace {

std::string ratio(double x) { return std::isfinite(x) ? fmt::format("{:.1f}x", x) : "-"; }
std::string ns(double x) { return std::isfinite(x) ? fmt::format("{:.0f} ns", x) : "-"; }
std::string us(double x) { return std::isfinite(x) ? fmt::format("{:.1f} us", x) : "-"; }
std::string pct(double x) { return std::isfinite(x) ? fmt::format("{:.0f}%", 100 * x) : "-"; }

// The batch's ratios (#29): one line, after the batch FK's.
void print_batch_ratios(const experiments::BenchResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out),
                 "  batch ratios: SIMD {:.2f}x the single-pose rate, 2 threads {:.2f}x 1, workspace ({} samples, 2 threads) "
                 "{:.2f}x the bare batch FK\n",
                 r.batch_simd_speedup(), r.batch_thread_scaling(), r.workspace_samples, r.workspace_overhead());
}

}  // namespace

void print_table(const experiments::BenchResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "bench: armkin beside MuJoCo {} and Orocos KDL, one process, the same inputs\n", r.mujoco_version);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {} ({} joints)\n", r.run.model, r.run.end_frame, r.dof);
  fmt::format_to(std::back_inserter(out), "  inputs     {} random poses x {} passes (median), {} IK targets, seed {}\n", r.run.count,
             r.repetitions, r.targets, r.run.seed);
  if (!r.optimized) fmt::format_to(std::back_inserter(out), "  WARNING    not a Release build (no NDEBUG): these timings mean nothing\n");
  if (!r.kdl_available) fmt::format_to(std::back_inserter(out), "  KDL        {}\n", r.kdl_note);
  fmt::format_to(std::back_inserter(out), "\n  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "per call", "armkin", "MuJoCo", "KDL",
             "vs MuJoCo", "vs KDL");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "FK, end frame", ns(r.fk_ns), ns(r.mj_kinematics_ns),
             ns(r.kdl_fk_ns), ratio(r.fk_vs_mj()), ratio(r.fk_vs_kdl()));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "FK, end frame, MuJoCo-order kernel",
             ns(r.fk_mujoco_kernel_ns), ns(r.mj_kinematics_ns), ns(r.kdl_fk_ns),
             ratio(r.mj_kinematics_ns / r.fk_mujoco_kernel_ns), ratio(r.kdl_fk_ns / r.fk_mujoco_kernel_ns));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "FK, every chain frame", ns(r.fk_all_frames_ns),
             ns(r.mj_kinematics_ns), "", ratio(r.mj_kinematics_ns / r.fk_all_frames_ns), "");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "FK + Jacobian", ns(r.fk_jacobian_ns),
             ns(r.mj_jacobian_ns), ns(r.kdl_jacobian_ns), ratio(r.jacobian_vs_mj()), ratio(r.jacobian_vs_kdl()));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "IK default, 1 um (median/target)", us(r.ik_us), "",
             us(r.kdl_lma_us), "", ratio(r.ik_vs_kdl_lma()));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "IK dls, 0.1 mm (median/target)", us(r.ik_dls_us), "",
             us(r.kdl_lma_us), "", ratio(r.kdl_lma_us / r.ik_dls_us));
  fmt::format_to(std::back_inserter(out), "\n  IK solved: default {}, dls {}; KDL LMA {} (1e-5 m, within the limits)\n", pct(r.ik_solved_fraction),
             pct(r.ik_dls_solved_fraction), pct(r.kdl_lma_solved_fraction));
  fmt::format_to(std::back_inserter(out), "  batch FK ({} poses a run, {} build): {:.1f} M poses/s on 1 thread, {:.1f} M poses/s on 2 threads\n",
             r.batch_poses, r.batch_fk_simd, 1e-6 * r.batch_fk_poses_per_s_1, 1e-6 * r.batch_fk_poses_per_s_2);
  print_batch_ratios(r, out);
  fmt::format_to(std::back_inserter(out), "\n  MuJoCo: copy qpos + mj_kinematics (every body, geom and site of the model); for the\n"
             "  Jacobian, + mj_comPos + mj_jacSite. KDL: ChainFkSolverPos_recursive, ChainJntToJacSolver,\n"
             "  ChainIkSolverPos_LMA (position-only weights, eps 1e-5) from a zero seed. armkin: only\n"
             "  the chain to the end frame; IK from the same zero seed. armkin's FK is its fast kernel\n"
             "  ({} build) unless marked MuJoCo-order.\n", r.fk_simd);
}

void add_bench_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("bench", "FK, Jacobian and IK timings beside MuJoCo and KDL, in one run");
  auto cfg = std::make_shared<experiments::BenchConfig>();
  auto quick = std::make_shared<bool>(false);
  auto opts = add_command_options(sub);
  add_seed_option(sub, cfg->seed);
  sub->add_option("--poses", cfg->poses, "random poses for the per-call timings")->capture_default_str();
  sub->add_option("--targets", cfg->targets, "IK targets")->capture_default_str();
  sub->add_flag("--quick", *quick, "a tiny budget (for tests; the figures are rough)");
  auto batch_poses = std::make_shared<int>(0);
  CLI::Option* batch_opt =
      sub->add_option("--batch-poses", *batch_poses, "poses per batch FK run (default 65536; --quick 2048)");
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    experiments::BenchConfig c = *cfg;
    if (*quick) {
      c = experiments::BenchConfig::quick();
      c.seed = cfg->seed;
    }
    if (batch_opt->count() > 0) c.batch_poses = *batch_poses;  // checked by run_bench
    opts->apply(c);
    const auto r = experiments::run_bench(c);
    if (!r.optimized) std::cerr << "armkin: warning: not a Release build; the timings are not representative\n";
    return emit(r, opts->json);
  });
}

}  // namespace armkin::cli
