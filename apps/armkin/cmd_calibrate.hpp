// `armkin calibrate`: its registration.
#pragma once

#include "cli.hpp"

namespace armkin::cli {

void add_calibrate_command(Registry& reg);

}  // namespace armkin::cli
