// fk-diff: armkin's FK against mj_kinematics over random poses.
#include "cmd_fk_diff.hpp"

#include <fmt/format.h>

#include <iterator>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "cli.hpp"
#include "declared.hpp"

namespace armkin::cli {
void add_fk_diff_command(Registry& reg) {
  const auto& spec = experiments::fk_diff_spec();
  add_declared_command(reg, spec.params(), [&spec](const experiments::Args& args, fmt::memory_buffer& out) {
    const auto c = spec.config(args);
    print_table(spec.run(c), out, c.per_body);
  });
}

}  // namespace armkin::cli
