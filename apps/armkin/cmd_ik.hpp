// `armkin ik`: its registration (its tables: armkin/experiments/tables.hpp, shared with the lesson's report).
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/tables.hpp"
#include "cli.hpp"

namespace armkin::cli {

void add_ik_command(Registry& reg);

}  // namespace armkin::cli
