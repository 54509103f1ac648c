// bench: armkin's FK, Jacobian, IK and batch FK beside MuJoCo and KDL, measured in one run.
#include "cmd_bench.hpp"

#include "armkin/experiments/framework/spec.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sys/wait.h>

#include "armkin/text.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"

namespace armkin::cli {

namespace {

// A table cell: the figure through armkin's one formatter (armkin/text.hpp), "-" when there is none.
std::string cell(const char* format, double x) { return std::isfinite(x) ? format_number(format, x) : "-"; }
std::string ratio(double x) { return cell("%.1fx", x); }
std::string ns(double x) { return cell("%.0f ns", x); }
std::string us(double x) { return cell("%.1f us", x); }
std::string pct(double x) { return cell("%.0f%%", 100 * x); }

// The batch's ratios (#29): one line, after the batch FK's.
void print_batch_ratios(const experiments::BenchResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out),
                 "  batch ratios: SIMD {:.2f}x the single-pose rate (AVX2 build {:.2f}x), 2 threads {:.2f}x 1 ({:.2f}x in "
                 "the threads' computing time), workspace ({} samples, 2 threads) {:.2f}x the bare batch FK\n",
                 r.batch_simd_speedup(), r.batch_simd_speedup_avx2(), r.batch_thread_scaling(),
                 r.batch_thread_scaling_compute(), r.workspace_samples, r.workspace_overhead());
}

// The batch's ratios for each SIMD build this CPU runs (#43), side by side.
void print_isa_ratios(const experiments::BenchResult& r, fmt::memory_buffer& out) {
  if (r.by_isa.empty()) return;
  fmt::format_to(std::back_inserter(out), "  {:<34}", "by SIMD build (what a CPU with it sees)");
  for (const auto& f : r.by_isa) fmt::format_to(std::back_inserter(out), " {:>10}", f.isa);
  const auto row = [&](const char* label, auto ratio_of) {
    fmt::format_to(std::back_inserter(out), "\n  {:<34}", label);
    for (const auto& f : r.by_isa) fmt::format_to(std::back_inserter(out), " {:>10}", cell("%.2fx", ratio_of(f)));
  };
  row("  batch FK, 1 thread x single-pose", [&](const auto& f) { return r.batch_simd_speedup(f); });
  row("  workspace over bare batch FK", [&](const auto& f) { return r.workspace_overhead(f); });
  row("  Jacobians, 1 thread x single-pose", [&](const auto& f) { return r.batch_jacobian_speedup(f); });
  fmt::format_to(std::back_inserter(out), "\n");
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
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "inverse dynamics (RNE)", ns(r.rne_ns),
             ns(r.mj_rne_ns), "", ratio(r.rne_vs_mj()), "");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "gravity torques", ns(r.gravity_ns), "", "",
             "", "");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "IK default, 1 um (median/target)", us(r.ik_us), "",
             us(r.kdl_lma_us), "", ratio(r.ik_vs_kdl_lma()));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "IK dls, 0.1 mm (median/target)", us(r.ik_dls_us), "",
             us(r.kdl_lma_us), "", ratio(r.kdl_lma_us / r.ik_dls_us));
  fmt::format_to(std::back_inserter(out), "\n  IK solved: default {}, dls {}; KDL LMA {} (1e-5 m, within the limits)\n", pct(r.ik_solved_fraction),
             pct(r.ik_dls_solved_fraction), pct(r.kdl_lma_solved_fraction));
  fmt::format_to(std::back_inserter(out), "  batch FK ({} poses a run, {} build): {:.1f} M poses/s on 1 thread, {:.1f} M poses/s on 2 threads\n",
             r.batch_poses, r.batch_fk_simd, 1e-6 * r.batch_fk_poses_per_s_1, 1e-6 * r.batch_fk_poses_per_s_2);
  print_batch_ratios(r, out);
  print_isa_ratios(r, out);
  fmt::format_to(std::back_inserter(out), "\n  MuJoCo: copy qpos + mj_kinematics (every body, geom and site of the model); for the\n"
             "  Jacobian, + mj_comPos + mj_jacSite. KDL: ChainFkSolverPos_recursive, ChainJntToJacSolver,\n"
             "  ChainIkSolverPos_LMA (position-only weights, eps 1e-5) from a zero seed. armkin: only\n"
             "  the chain to the end frame; IK from the same zero seed. armkin's FK is its fast kernel\n"
             "  ({} build) unless marked MuJoCo-order.\n", r.fk_simd);
}

namespace {

// Pinocchio (C++) beside armkin: armkin-pinocchio-bench, built next to armkin in the build tree
// when the pin wheel is in .venv (bench/CMakeLists.txt), measures both in its own process;
// Pinocchio never links into this binary (issue 28). Its figures and ratios join this run's JSON.
struct PinocchioPeer {
  bool available = false;
  std::string note;
  nlohmann::json figures;  // the peer's object: pinocchio_* keys and ratios
};

PinocchioPeer run_pinocchio_peer(bool quick) {
  PinocchioPeer peer;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path program = self.parent_path() / "armkin-pinocchio-bench";
  if (ec || !std::filesystem::is_regular_file(program)) {
    peer.note = "armkin-pinocchio-bench is not beside this armkin (it is built in the build tree when .venv has the pin "
                "wheel, and never installed)";
    return peer;
  }
  const std::string command = "'" + program.string() + "'" + (quick ? " --quick" : "") + " 2>/dev/null";
  FILE* f = popen(command.c_str(), "r");
  if (!f) {
    peer.note = "armkin-pinocchio-bench could not be started";
    return peer;
  }
  std::string text;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  const int status = pclose(f);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (status != 0 || j.is_discarded() || !j.is_object() || !j.contains("ratios")) {
    peer.note = "armkin-pinocchio-bench failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                "): run it alone to see why";
    return peer;
  }
  peer.available = true;
  peer.figures = j;
  return peer;
}

struct BenchWithPeers {
  experiments::BenchResult bench;
  PinocchioPeer pinocchio;
};

constexpr const char* kPinocchioKeys[] = {"pinocchio_version", "pinocchio_fk_ns", "pinocchio_jacobian_ns", "pinocchio_ik_us",
                                          "pinocchio_ik_solved_fraction", "pinocchio_rne_ns", "pinocchio_gravity_ns"};
constexpr const char* kPinocchioRatios[] = {"fk_vs_pinocchio", "jacobian_vs_pinocchio", "ik_vs_pinocchio",
                                            "rne_vs_pinocchio", "gravity_vs_pinocchio"};

nlohmann::json to_json(const BenchWithPeers& r) {
  nlohmann::json j = experiments::to_json(r.bench);
  j["pinocchio_available"] = r.pinocchio.available;
  j["pinocchio_note"] = r.pinocchio.note;
  for (const char* key : kPinocchioKeys) j[key] = r.pinocchio.available ? r.pinocchio.figures.at(key) : nlohmann::json();
  for (const char* key : kPinocchioRatios)
    j["ratios"][key] = r.pinocchio.available ? r.pinocchio.figures.at("ratios").at(key) : nlohmann::json();
  if (r.pinocchio.available) j["pinocchio_fk_agreement_m"] = r.pinocchio.figures.value("fk_agreement_m", nlohmann::json());
  if (r.pinocchio.available)
    j["pinocchio_rne_agreement_relative"] = r.pinocchio.figures.value("rne_agreement_relative", nlohmann::json());
  return j;
}

void print_table(const BenchWithPeers& r, fmt::memory_buffer& out) {
  armkin::cli::print_table(r.bench, out);
  if (!r.pinocchio.available) {
    fmt::format_to(std::back_inserter(out), "\n  Pinocchio: {}\n", r.pinocchio.note);
    return;
  }
  const nlohmann::json& p = r.pinocchio.figures;
  const nlohmann::json& q = p.at("ratios");
  fmt::format_to(std::back_inserter(out),
                 "\n  Pinocchio {} (C++, its own process; the same arm to {:.1e} m): FK {} ({} for armkin there, {}), "
                 "Jacobian {} ({}), IK {} solving {} ({} for armkin, {}), rnea {} ({} for armkin there, {}), "
                 "computeGeneralizedGravity {} ({} for armkin there, {})\n",
                 p.at("pinocchio_version").get<std::string>(), p.value("fk_agreement_m", 0.0),
                 ns(p.at("pinocchio_fk_ns").get<double>()), ns(p.at("armkin_fk_ns").get<double>()),
                 ratio(q.at("fk_vs_pinocchio").get<double>()), ns(p.at("pinocchio_jacobian_ns").get<double>()),
                 ratio(q.at("jacobian_vs_pinocchio").get<double>()), us(p.at("pinocchio_ik_us").get<double>()),
                 pct(p.at("pinocchio_ik_solved_fraction").get<double>()), us(p.at("armkin_ik_us").get<double>()),
                 ratio(q.at("ik_vs_pinocchio").get<double>()), ns(p.at("pinocchio_rne_ns").get<double>()),
                 ns(p.at("armkin_rne_ns").get<double>()), ratio(q.at("rne_vs_pinocchio").get<double>()),
                 ns(p.at("pinocchio_gravity_ns").get<double>()), ns(p.at("armkin_gravity_ns").get<double>()),
                 ratio(q.at("gravity_vs_pinocchio").get<double>()));
}

}  // namespace

void add_bench_command(Registry& reg) {
  add_spec_command(reg, experiments::bench_spec(), [](const experiments::BenchConfig& c, const CommandOptions& opts,
                                                      const experiments::Args& args) {
    BenchWithPeers r{experiments::run_bench(c), {}};
    if (!r.bench.optimized) std::cerr << "armkin: warning: not a Release build; the timings are not representative\n";
    // The peer measures the default arm (its own end frame rule); other models or frames get a note.
    if (c.model.empty() && c.chain.site == ChainSpec{}.site && c.chain.body.empty() && c.chain.joints.empty())
      r.pinocchio = run_pinocchio_peer(args.flag("quick"));
    else
      r.pinocchio.note = "measured on the embedded SO-101's gripperframe only (run armkin bench without --model/--site)";
    return emit(r, opts.json);
  });
}

}  // namespace armkin::cli
