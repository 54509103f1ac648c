// settle, kp-sweep and ladder: IK solutions commanded to MuJoCo's position servos, and where the
// agreement between the geometry and the physics stops.
#include "cmd_settle_family.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "cli.hpp"
#include "emit.hpp"

namespace armkin::cli {

namespace {

nlohmann::json group_json(const experiments::GroupStats& g) {
  return {{"poses", g.poses}, {"median_gap_m", g.median_gap_m}, {"worst_gap_m", g.worst_gap_m}};
}

// "0.220 mm"; below a micrometre "3.1e-06 mm", so that what gravity compensation leaves shows;
// "-" for an empty group or a figure that is not available.
std::string gap_mm(double m) {
  if (!std::isfinite(m)) return "-";
  return m < 1e-6 && m != 0 ? fmt::format("{:.1e} mm", m * 1e3) : mm(m, 3);
}

// A ratio to three decimals, "-" when there is none.
std::string ratio(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "-"; }

void group_row(const std::string& name, const experiments::GroupStats& g, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", name, g.poses, gap_mm(g.median_gap_m), gap_mm(g.worst_gap_m));
}

// --targets, --seed, --seconds; the experiment checks their values.
void add_common(CLI::App* sub, int& targets, uint64_t& seed, double& seconds) {
  sub->add_option("--targets", targets, "number of IK targets (FK of random angles within the limits)")
      ->capture_default_str();
  add_seed_option(sub, seed);
  sub->add_option("--seconds", seconds, "simulated time per pose, s, at most 3600")->capture_default_str();
}

// --start and --method: where each run starts and whose IK solutions are commanded. Parsed in
// the action, so that a bad name gets the experiment's one-line error.
struct StartMethod {
  std::string start = "home";
  std::string method = "default";
  template <class Config>
  void apply(Config& cfg) const {
    cfg.start = with_flag("--start", [&] { return experiments::parse_settle_start(start); });
    cfg.method = with_flag("--method", [&] { return parse_ik_method(method); });
  }
};

std::shared_ptr<StartMethod> add_start_method(CLI::App* sub) {
  auto sm = std::make_shared<StartMethod>();
  sub->add_option("--start", sm->start,
                  "where each run starts: home (the model's qpos0) or solution (at rest at the IK solution)")
      ->capture_default_str();
  sub->add_option("--method", sm->method, "the IK solver whose solutions are commanded: default or dls (the lesson's)")
      ->capture_default_str();
  return sm;
}

std::string start_text(experiments::SettleStart s) {
  return s == experiments::SettleStart::kSolution ? "at rest at the IK solution (qpos = solution, mj_forward)"
                                                  : "home pose (mj_resetData: qpos0, at rest)";
}

void add_speed_option(CLI::App* sub, double& speed) {
  sub->add_option("--unsettled-speed", speed, "end-frame speed above which a pose has not settled, m/s")
      ->capture_default_str();
}

}  // namespace

nlohmann::json to_json(const experiments::SettleResult& r, bool per_pose) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "settle"},
            {"engine", r.engine},
            {"solved", r.solved},
            {"kp", r.kp},
            {"seconds", r.seconds},
            {"steps", r.steps},
            {"gravity_comp", r.gravity_comp},
            {"start", experiments::to_string(r.start)},
            {"method", to_string(r.method)},
            {"free", group_json(r.free)},
            {"contact", group_json(r.contact)},
            {"self_contact", group_json(r.self_contact)},
            {"unsettled", r.unsettled},
            {"unsettled_speed_mps", r.unsettled_speed},
            {"predicted_over_measured", r.predicted_over_measured},
            {"predicted_median_m", r.predicted_median_m},
            {"friction_band_median_m", r.friction_band_median_m},
            {"warnings", r.warnings}});
  if (!r.first_warning.empty()) j["first_warning"] = r.first_warning;
  if (per_pose) {
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& p : r.poses) {
      nlohmann::json pj{{"index", p.index},
                        {"group", experiments::to_string(p.group)},
                        {"target_m", p.target},
                        {"q_cmd", p.q_cmd},
                        {"p_WE_m", p.p_WE},
                        {"gap_m", p.gap_m},
                        {"speed_mps", p.speed},
                        {"deepest_m", p.deepest_m}};
      if (p.predicted_m >= 0) pj["predicted_m"] = p.predicted_m;
      if (p.friction_band_m >= 0) pj["friction_band_m"] = p.friction_band_m;
      poses.push_back(pj);
    }
    j["poses"] = poses;
  }
  return j;
}

void print_table(const experiments::SettleResult& r, fmt::memory_buffer& out, bool per_pose) {
  fmt::format_to(std::back_inserter(out), "settle: IK solutions commanded to MuJoCo's position servos ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  end frame  {}\n", r.run.model, r.run.end_frame);
  fmt::format_to(std::back_inserter(out), "  targets    {} (seed {}), {} solved by the {} IK solver and commanded\n", r.run.count, r.run.seed,
             r.solved, to_string(r.method));
  fmt::format_to(std::back_inserter(out), "  start      {}\n", start_text(r.start));
  fmt::format_to(std::back_inserter(out), "  servos     kp {:g} N m/rad, {:g} s = {} steps, gravity compensation {}\n", r.kp, r.seconds, r.steps,
             r.gravity_comp ? "on (ideal feed-forward)" : "off");
  fmt::format_to(std::back_inserter(out), "\n  {:<28} {:>6} {:>14} {:>14}\n", "group", "poses", "median gap", "worst gap");
  group_row("free space", r.free, out);
  group_row("touching the floor", r.contact, out);
  group_row("arm touching itself", r.self_contact, out);
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6}\n", fmt::format("unsettled (> {:g} mm/s)", r.unsettled_speed * 1e3), r.unsettled);
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", "lesson: free space", 145, "0.220 mm", "0.540 mm");
  fmt::format_to(std::back_inserter(out), "  {:<28} {:>6} {:>14} {:>14}\n", "lesson: touching the floor", 53, "86.300 mm", "237.700 mm");
  fmt::format_to(std::back_inserter(out), "\n  prediction, free space: gravity bias at rest / kp, through jacp\n");
  if (r.gravity_comp)
    fmt::format_to(std::back_inserter(out), "    not applicable: the feed-forward cancels the gravity bias (measured median {})\n",
               gap_mm(r.free.median_gap_m));
  else
    fmt::format_to(std::back_inserter(out), "    predicted median {}, measured median {}, median predicted/measured {}\n",
               gap_mm(r.predicted_median_m), gap_mm(r.free.median_gap_m), ratio(r.predicted_over_measured));
  fmt::format_to(std::back_inserter(out), "    friction-loss band (frictionloss / kp through |jacp|): median {}\n", gap_mm(r.friction_band_median_m));
  fmt::format_to(std::back_inserter(out), "  MuJoCo warnings: {}{}\n", r.warnings, r.first_warning.empty() ? "" : " (" + r.first_warning + ")");
  if (per_pose) {
    fmt::format_to(std::back_inserter(out), "\n  {:>5} {:>14} {:>14} {:>8} {:>14}\n", "pose", "predicted", "measured", "ratio", "friction band");
    for (const auto& p : r.poses) {
      if (p.group != experiments::PoseGroup::kFree) continue;
      fmt::format_to(std::back_inserter(out), "  {:>5} {:>14} {:>14} {:>8.3f} {:>14}\n", p.index, gap_mm(p.predicted_m), gap_mm(p.gap_m),
                 p.gap_m > 0 ? p.predicted_m / p.gap_m : NAN, gap_mm(p.friction_band_m));
    }
  }
}

nlohmann::json to_json(const experiments::KpSweepResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"kp", row.kp},
                    {"free", group_json(row.free)},
                    {"contact", group_json(row.contact)},
                    {"self_contact", row.self_contact},
                    {"unsettled", row.unsettled},
                    {"predicted_over_measured", row.predicted_over_measured}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "kp-sweep"}, {"engine", r.engine},
            {"seconds", r.seconds},
            {"gravity_comp", r.gravity_comp}, {"start", experiments::to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

void print_table(const experiments::KpSweepResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "kp-sweep: the settle experiment at each servo gain ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  targets    {} (seed {}), {:g} s per pose, gravity compensation {}\n", r.run.model,
             r.run.count, r.run.seed, r.seconds, r.gravity_comp ? "on" : "off");
  fmt::format_to(std::back_inserter(out), "  IK solver  {}, start {}\n", to_string(r.method), start_text(r.start));
  fmt::format_to(std::back_inserter(out), "\n  {:>10} | {:>5} {:>11} {:>11} | {:>5} {:>11} {:>11} | {:>4} {:>9} {:>10}\n", "kp N m/rad", "free",
             "median", "worst", "floor", "median", "worst", "self", "unsettled", "pred/meas");
  for (const auto& row : r.rows)
    fmt::format_to(std::back_inserter(out), "  {:>10g} | {:>5} {:>11} {:>11} | {:>5} {:>11} {:>11} | {:>4} {:>9} {:>10}\n", row.kp,
               row.free.poses, gap_mm(row.free.median_gap_m), gap_mm(row.free.worst_gap_m), row.contact.poses,
               gap_mm(row.contact.median_gap_m), gap_mm(row.contact.worst_gap_m), row.self_contact, row.unsettled,
               ratio(row.predicted_over_measured));
}

nlohmann::json to_json(const experiments::LadderResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name}, {"value", row.value}, {"unit", row.unit}, {"source", row.source},
                    {"lesson", row.lesson}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ladder"}, {"engine", r.engine}, {"start", experiments::to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

void print_table(const experiments::LadderResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "ladder: the gap between the point asked for and the point reached, step by step ({})\n", r.engine);
  fmt::format_to(std::back_inserter(out), "  model      {}\n  settle     {} IK solver, start {}\n\n", r.run.model, to_string(r.method),
             start_text(r.start));
  fmt::format_to(std::back_inserter(out), "  {:<48} {:>10} {:>10} {:<6} {}\n", "rung", "armkin", "lesson", "unit", "measured by");
  for (const auto& row : r.rows)
    fmt::format_to(std::back_inserter(out), "  {:<48} {:>10} {:>10} {:<6} {}\n", row.name, sci(row.value), sci(row.lesson), row.unit, row.source);
}

void add_settle_family(Registry& reg) {
  {
    auto* sub = reg.app->add_subcommand("settle", "command IK solutions to MuJoCo's servos and measure the gap");
    auto cfg = std::make_shared<experiments::SettleConfig>();
    auto kp = std::make_shared<double>(0);
    auto per_pose = std::make_shared<bool>(false);
    auto opts = add_command_options(sub);
    opts->use = mj::ModelUse::kPhysics;
    add_common(sub, cfg->targets, cfg->seed, cfg->seconds);
    auto sm = add_start_method(sub);
    auto* kp_opt = sub->add_option("--kp", *kp, "position gain of the chain's servos, N m/rad (default: the model's)");
    sub->add_flag("--gravity-comp", cfg->gravity_comp, "add the gravity torque as a feed-forward on every step");
    add_speed_option(sub, cfg->unsettled_speed);
    sub->add_flag("--per-pose", *per_pose, "predicted against measured for every free-space pose (JSON: all poses)");
    add_json_flag(sub, *opts);
    reg.on_run(sub, [=] {
      opts->apply(*cfg);
      sm->apply(*cfg);
      if (kp_opt->count() > 0) cfg->kp = *kp;
      const auto r = experiments::run_settle(*cfg);
      if (opts->json)
        print_json(to_json(r, *per_pose));
      else
        print_text([&](fmt::memory_buffer& out) { print_table(r, out, *per_pose); });
      return 0;
    });
  }
  {
    auto* sub = reg.app->add_subcommand("kp-sweep", "the settle experiment at several servo gains");
    auto cfg = std::make_shared<experiments::KpSweepConfig>();
    auto list = std::make_shared<std::string>();
    auto opts = add_command_options(sub);
    opts->use = mj::ModelUse::kPhysics;
    add_common(sub, cfg->targets, cfg->seed, cfg->seconds);
    auto sm = add_start_method(sub);
    auto* list_opt = sub->add_option("--kp-list", *list, "comma-separated gains, N m/rad (default: 250,500,998.22,2000,4000,8000)");
    sub->add_flag("--gravity-comp", cfg->gravity_comp, "add the gravity feed-forward in every run");
    add_speed_option(sub, cfg->unsettled_speed);
    add_json_flag(sub, *opts);
    reg.on_run(sub, [=] {
      opts->apply(*cfg);
      sm->apply(*cfg);
      if (list_opt->count() > 0) cfg->kp_list = parse_numbers(*list, "--kp-list");
      return emit(experiments::run_kp_sweep(*cfg), opts->json);
    });
  }
  {
    auto* sub = reg.app->add_subcommand("ladder", "the error ladder: geometry, finite differences, servo, contact");
    auto cfg = std::make_shared<experiments::LadderConfig>();
    auto opts = add_command_options(sub);
    opts->use = mj::ModelUse::kPhysics;
    add_common(sub, cfg->targets, cfg->seed, cfg->seconds);
    auto sm = add_start_method(sub);
    add_json_flag(sub, *opts);
    reg.on_run(sub, [=] {
      opts->apply(*cfg);
      sm->apply(*cfg);
      return emit(experiments::run_ladder(*cfg), opts->json);
    });
  }
}

}  // namespace armkin::cli
