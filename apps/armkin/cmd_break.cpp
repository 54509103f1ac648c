// break: the same FK broken on purpose (two fixed offsets exchanged).
#include "cmd_break.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"

namespace armkin::cli {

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
  const auto& spec = experiments::break_spec();
  add_declared_command(reg, spec.params(), [&spec](const experiments::Args& args, fmt::memory_buffer& out) {
    print_table(spec.run(spec.config(args)), out);
  });
}

}  // namespace armkin::cli
