// `armkin fk-diff`: its registration (its table: armkin/experiments/tables.hpp, shared with the lesson's report).
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/tables.hpp"
#include "cli.hpp"

namespace armkin::cli {

void add_fk_diff_command(Registry& reg);

}  // namespace armkin::cli
