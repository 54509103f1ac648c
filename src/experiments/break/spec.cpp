// break's spec: its fields (bound to BreakConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include <cmath>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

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

const Spec<BreakConfig, BreakResult>& break_spec() {
  using C = BreakConfig;
  Param swap{"swap", ArgKind::kNumbers, "", "", 0, 0, {}, "two offset indices I,J (default: upper_arm,lower_arm)", "",
             true};
  static const Spec<C, BreakResult> spec({
      .command = "break",
      .summary = "swap two chain offsets and measure the tip disagreement",
      .fields = {custom_field<C>(swap,
                                 [](const Args& args, C& c) {
                                   if (!args.given("swap")) return;
                                   const auto v = parse_numbers(args.text("swap"), "swap", 2);
                                   for (double x : v)
                                     if (x != std::floor(x) || std::abs(x) > 1e6)
                                       throw ParamError("{swap} takes two whole offset indices, got "_marks +
                                                        args.text("swap"));
                                   c.swap = std::array<int, 2>{static_cast<int>(v[0]), static_cast<int>(v[1])};
                                 }),
                 Field(&C::all_pairs, "all_pairs", "a table over every pair of offsets"), poses_field<C>(kMaxPoses),
                 seed_field<C>()},
      .run = run_break,
  });
  return spec;
}

}  // namespace armkin::experiments
