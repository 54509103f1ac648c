// settle, kp-sweep and ladder: IK solutions commanded to MuJoCo's position servos, and where the
// agreement between the geometry and the physics stops.
#include "cmd_settle_family.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/text.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"

namespace armkin::cli {
void add_settle_family(Registry& reg) {
  namespace ex = experiments;
  // Each table printed from its spec's run (the CLI's options are the spec's fields).
  const auto& st = ex::settle_spec();
  add_declared_command(reg, st.params(), [&st](const ex::Args& args, fmt::memory_buffer& out) {
    const auto c = st.config(args);
    print_table(st.run(c), out, c.per_pose);
  });
  const auto& kp = ex::kp_sweep_spec();
  add_declared_command(reg, kp.params(), [&kp](const ex::Args& args, fmt::memory_buffer& out) {
    print_table(kp.run(kp.config(args)), out);
  });
  const auto& ld = ex::ladder_spec();
  add_declared_command(reg, ld.params(), [&ld](const ex::Args& args, fmt::memory_buffer& out) {
    print_table(ld.run(ld.config(args)), out);
  });
}

}  // namespace armkin::cli
