// The physics experiments' subcommands (settle, kp-sweep, ladder); their tables:
// armkin/experiments/tables.hpp, shared with the lesson's report.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/tables.hpp"
#include "cli.hpp"

namespace armkin::cli {

void add_settle_family(Registry& reg);

}  // namespace armkin::cli
