// break's table as text (armkin/experiments/tables.hpp): what `armkin break` prints and the
// lesson's report shows.
#include <fmt/format.h>

#include <iterator>
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {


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

}  // namespace armkin::experiments
