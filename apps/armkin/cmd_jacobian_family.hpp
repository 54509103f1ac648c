// The Jacobian experiments' subcommands (jacobian-diff, eps-sweep, rank); their tables:
// armkin/experiments/tables.hpp, shared with the lesson's report.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/tables.hpp"
#include "cli.hpp"

namespace armkin::cli {

void add_jacobian_family(Registry& reg);

}  // namespace armkin::cli
