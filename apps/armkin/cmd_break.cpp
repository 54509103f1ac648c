// break: the same FK broken on purpose (two fixed offsets exchanged).
#include "cmd_break.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "cli.hpp"
#include "emit.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::BreakResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "break"},
            {"offsets", r.offsets},
            {"swap", {r.swap.i, r.swap.j}},
            {"swap_names", {r.swap.name_i, r.swap.name_j}},
            {"median_m", r.swap.median_m},
            {"worst_m", r.swap.worst_m}});
  if (!r.pairs.empty()) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& p : r.pairs)
      pairs.push_back({{"swap", {p.i, p.j}}, {"names", {p.name_i, p.name_j}}, {"median_m", p.median_m}, {"worst_m", p.worst_m}});
    j["pairs"] = pairs;
  }
  return j;
}

void print_table(const experiments::BreakResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "break: swap two fixed offsets and measure how far the tip moves\n");
  fmt::format_to(std::back_inserter(out), "  offsets    ");
  for (size_t i = 0; i < r.offsets.size(); ++i) fmt::format_to(std::back_inserter(out), "{}{} {}", i ? ", " : "", i, r.offsets[i]);
  fmt::format_to(std::back_inserter(out), "\n  poses      {} (seed {})\n", r.run.count, r.run.seed);
  fmt::format_to(std::back_inserter(out), "  swap {},{} ({} <-> {}): median {} m, worst {} m\n", r.swap.i, r.swap.j, r.swap.name_i,
             r.swap.name_j, fmt::format("{:.3f}", r.swap.median_m), fmt::format("{:.3f}", r.swap.worst_m));
  if (!r.pairs.empty()) {
    fmt::format_to(std::back_inserter(out), "\n  {:<6} {:<32} {:>10} {:>10}\n", "swap", "offsets", "median m", "worst m");
    for (const auto& p : r.pairs)
      fmt::format_to(std::back_inserter(out), "  {:<6} {:<32} {:>10.4f} {:>10.4f}\n", fmt::format("{},{}", p.i, p.j),
                 p.name_i + " <-> " + p.name_j, p.median_m, p.worst_m);
  }
}

void add_break_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("break", "swap two chain offsets and measure the tip disagreement");
  auto cfg = std::make_shared<experiments::BreakConfig>();
  auto swap = std::make_shared<std::string>();
  auto opts = add_command_options(sub);
  sub->add_option("--swap", *swap, "two offset indices I,J (default: upper_arm,lower_arm)");
  sub->add_flag("--all-pairs", cfg->all_pairs, "a table over every pair of offsets");
  sub->add_option("--poses", cfg->poses, "number of random poses")->capture_default_str();
  add_seed_option(sub, cfg->seed);
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    opts->apply(*cfg);
    if (!swap->empty()) {
      const auto v = parse_numbers(*swap, "--swap", 2);
      for (double x : v)
        if (x != std::floor(x) || std::abs(x) > 1e6)
          throw InputError("--swap takes two whole offset indices, got " + *swap);
      cfg->swap = std::array<int, 2>{static_cast<int>(v[0]), static_cast<int>(v[1])};
    }
    return emit(experiments::run_break(*cfg), opts->json);
  });
}

}  // namespace armkin::cli
