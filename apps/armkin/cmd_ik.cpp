// ik: one target, the lesson's batch of targets, and the batch beside Orocos KDL.
#include "cmd_ik.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "cli.hpp"
#include "emit.hpp"

namespace armkin::cli {

namespace {
const char* kAxisNames[] = {"x", "y", "z"};

std::string vec3(const Vec3& v, int digits = 4) {
  return "(" + num(v[0], digits) + ", " + num(v[1], digits) + ", " + num(v[2], digits) + ")";
}
}  // namespace

nlohmann::json to_json(const experiments::IkSingleResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik"},
            {"status", to_string(r.ik.status)},
            {"q", r.ik.q},
            {"residual_m", r.ik.residual},
            {"iterations", r.ik.iterations},
            {"restarts", r.ik.restarts},
            {"method", to_string(r.method)},
            {"target", r.target.p_WE},
            {"p_WE", r.p_WE}});
  if (r.target.has_direction) {
    j["direction"] = {{"axis", kAxisNames[r.target.axis]}, {"target", r.target.direction_W}, {"reached", r.axis_W}};
    j["residual_rad"] = r.ik.residual_rad;
  }
  if (r.usable_checked) {
    j["usable"] = r.ik.status == IkStatus::kSolved;
    j["below_floor"] = r.below_floor;
    j["floor_contacts"] = r.floor_contacts;
    j["rejected"] = r.ik.rejected;
  }
  return j;
}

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

nlohmann::json to_json(const experiments::IkBatchResult& r, bool per_target, bool timing) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik"},
            {"method", to_string(r.method)},
            {"solved", r.solved},
            {"median_iterations", r.median_iterations},
            {"median_residual_m", r.median_residual_m},
            {"below_floor", r.below_floor},
            {"tolerance_m", r.tolerance_m},
            {"worst_residual_m", r.worst_residual_m}});
  if (timing) j["median_time_us"] = r.median_time_us;
  if (r.usable_checked) {
    j["usable"] = r.usable;
    j["rejected"] = r.rejected;
  }
  if (per_target) {
    j["iterations"] = r.iterations;
    nlohmann::json st = nlohmann::json::array();
    for (IkStatus s : r.status) st.push_back(to_string(s));
    j["status"] = st;
    j["residual_m"] = r.residual_m;
  }
  return j;
}

void print_table(const experiments::IkBatchResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ik: {} targets from FK of random angles within the limits ({} solver, seed {})\n", r.run.count,
             to_string(r.method), r.run.seed);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n  tolerance  {} m\n\n", r.run.model, r.run.end_frame, sci(r.tolerance_m, 0));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "measure", "value");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets", r.run.count);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets solved", r.solved);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median iterations", fmt::format("{:g}", r.median_iterations));
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median residual", r.median_residual_m >= 1e-6 ? mm(r.median_residual_m, 3)
                                                                                 : sci(r.median_residual_m) + " m");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "worst residual", sci(r.worst_residual_m) + " m");
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets below the floor (z < 0)", r.below_floor);
  if (r.usable_checked) fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "targets with a usable solution", r.usable);
  fmt::format_to(std::back_inserter(out), "  {:<34} {:>12}\n", "median time per target", fmt::format("{:.1f} us", r.median_time_us));
}

nlohmann::json to_json(const experiments::IkCompareResult& r, bool timing) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    rows.push_back({{"solver", row.solver},
                    {"task", row.task},
                    {"seed", row.seed},
                    {"tolerance", row.tolerance},
                    {"targets", row.targets},
                    {"solved", row.solved},
                    {"median_residual_m", row.median_residual_m}});
    if (timing) rows.back()["median_time_us"] = row.median_time_us;
  }
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik --compare-kdl"}, {"rows", rows}});
  return j;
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

void add_ik_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("ik", "inverse kinematics: one target, or the lesson's batch of targets");
  auto target = std::make_shared<std::string>();
  auto direction = std::make_shared<std::string>();
  auto from = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("default");
  auto usable = std::make_shared<bool>(false);
  auto compare = std::make_shared<bool>(false);
  auto targets = std::make_shared<int>(200);
  auto seed = std::make_shared<uint64_t>(1);
  auto opts = add_command_options(sub);
  auto timing = std::make_shared<bool>(false);
  auto* target_opt = sub->add_option("--target", *target, "solve one target X,Y,Z (m, world frame)");
  auto* direction_opt =
      sub->add_option("--direction", *direction, "also point an end-frame axis: AXIS:DX,DY,DZ (axis x, y or z)");
  auto* from_opt =
      sub->add_option("--from", *from, "first seed Q1,...,QN within the limits (default: the solver's seeds)");
  auto* method_opt =
      sub->add_option("--method", *method, "solver: default or dls (the lesson's)")->capture_default_str();
  auto* usable_opt = sub->add_flag("--usable", *usable, "reject solutions in which an arm geom penetrates the floor");
  auto* targets_opt = sub->add_option("--targets", *targets, "batch: number of targets (at most 100000)")
                          ->capture_default_str();
  add_seed_option(sub, *seed);
  auto* compare_opt = sub->add_flag("--compare-kdl", *compare, "batch: armkin beside Orocos KDL's LMA and NR_JL");
  auto* timing_opt =
      sub->add_flag("--timing", *timing, "batch: add the wall-clock median_time_us to --json (not deterministic)");
  // Flags that would otherwise be silently ignored are refused together (one line from CLI11).
  target_opt->excludes(targets_opt)->excludes(compare_opt)->excludes(timing_opt);
  direction_opt->needs(target_opt);
  from_opt->needs(target_opt);
  compare_opt->excludes(method_opt)->excludes(usable_opt);
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    const IkMethod m = with_flag("--method", [&] { return parse_ik_method(*method); });
    // Given counts, not empty strings, decide: `--target ''` is an empty target, not no target.
    if (target_opt->count() > 0) {
      experiments::IkSingleConfig cfg;
      opts->apply(cfg);
      const auto t = parse_numbers(*target, "--target", 3);
      cfg.target = {t[0], t[1], t[2]};
      if (direction_opt->count() > 0) cfg.direction = parse_direction(*direction);
      if (from_opt->count() > 0) cfg.from = parse_numbers(*from, "--from");
      cfg.method = m;
      cfg.usable = *usable;
      cfg.seed = *seed;
      const auto r = experiments::run_ik_single(cfg);
      if (opts->json)
        print_json(to_json(r));
      else
        print_text([&](fmt::memory_buffer& out) { print_table(r, out); });
      return r.ik.status == IkStatus::kSolved ? 0 : 1;
    }
    if (*compare) {
      experiments::IkCompareConfig cfg;
      opts->apply(cfg);
      cfg.targets = *targets;
      cfg.seed = *seed;
      const auto r = experiments::run_ik_compare_kdl(cfg);
      if (opts->json)
        print_json(to_json(r, *timing));
      else
        print_text([&](fmt::memory_buffer& out) { print_table(r, out); });
      return 0;
    }
    experiments::IkBatchConfig cfg;
    opts->apply(cfg);
    cfg.targets = *targets;
    cfg.seed = *seed;
    cfg.method = m;
    cfg.usable = *usable;
    const auto r = experiments::run_ik_batch(cfg);
    if (opts->json)
      print_json(to_json(r, true, *timing));
    else
      print_text([&](fmt::memory_buffer& out) { print_table(r, out); });
    return 0;
  });
}

}  // namespace armkin::cli
