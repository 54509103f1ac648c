// ik: one target, the lesson's batch of targets, and the batch beside Orocos KDL.
#include "cmd_ik.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"

namespace armkin::cli {
void add_ik_command(Registry& reg) {
  namespace ex = experiments;
  const auto& spec = ex::ik_spec();
  // Values that another would silently override are refused by the spec's check (the words
  // Python gives too).
  add_spec_command(reg, spec, [&spec](const ex::IkConfig& c, const CommandOptions& opts, const ex::Args&) {
    const ex::IkRunResult r = spec.run(c);
    // One target not solved: exit code 1 (the batch's "status" is a list).
    const int code = r.mode == ex::IkMode::kSingle && r.single.ik.status != IkStatus::kSolved ? 1 : 0;
    if (opts.json) {
      print_json(spec.json(r, c));
    } else if (r.mode == ex::IkMode::kSingle) {
      print_text([&](fmt::memory_buffer& out) { print_table(r.single, out); });
    } else if (r.mode == ex::IkMode::kCompareKdl) {
      print_text([&](fmt::memory_buffer& out) { print_table(r.compare, out); });
    } else {
      print_text([&](fmt::memory_buffer& out) { print_table(r.batch, out); });
    }
    return code;
  });
}

}  // namespace armkin::cli
