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
void add_break_command(Registry& reg) {
  const auto& spec = experiments::break_spec();
  add_declared_command(reg, spec.params(), [&spec](const experiments::Args& args, fmt::memory_buffer& out) {
    print_table(spec.run(spec.config(args)), out);
  });
}

}  // namespace armkin::cli
