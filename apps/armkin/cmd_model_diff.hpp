// `armkin model-diff`: its registration.
#pragma once

#include "cli.hpp"

namespace armkin::cli {

void add_model_diff_commands(Registry& reg);

}  // namespace armkin::cli
