// jacobian-diff, eps-sweep and rank: the end-frame Jacobian three ways against mj_jacSite, the
// finite-difference step valley, and the rank of the Jacobian over random poses.
#include "cmd_jacobian_family.hpp"

#include <fmt/format.h>

#include <iterator>

#include <cmath>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/lesson/figures.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"

namespace armkin::cli {
void add_jacobian_family(Registry& reg) {
  namespace ex = experiments;
  // Each table printed from its spec's run (the CLI's options are the spec's fields).
  const auto& jd = ex::jacobian_diff_spec();
  add_declared_command(reg, jd.params(), [&jd](const ex::Args& args, fmt::memory_buffer& out) {
    print_table(jd.run(jd.config(args)), out);
  });
  const auto& es = ex::eps_sweep_spec();
  auto eps = add_declared_command(reg, es.params(), [&es](const ex::Args& args, fmt::memory_buffer& out) {
    print_table(es.run(es.config(args)), out);
  });
  eps.at("fine")->excludes(eps.at("eps"));
  const auto& rk = ex::rank_spec();
  add_declared_command(reg, rk.params(), [&rk](const ex::Args& args, fmt::memory_buffer& out) {
    print_table(rk.run(rk.config(args)), out);
  });
}

}  // namespace armkin::cli
