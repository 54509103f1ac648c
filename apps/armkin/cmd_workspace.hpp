// `armkin workspace`: its registration (its table: armkin/experiments/tables.hpp; its SVG heat
// maps: armkin/experiments/figures/svg.hpp; both shared with the lesson's report).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "armkin/experiments/workspace.hpp"
#include "armkin/experiments/tables.hpp"
#include "cli.hpp"

namespace armkin::cli {

void add_workspace_command(Registry& reg);

}  // namespace armkin::cli
