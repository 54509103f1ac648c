// `armkin lesson`: every experiment of the lesson in one run, and the report directory.
#pragma once

#include "cli.hpp"

namespace armkin::cli {

void add_lesson_command(Registry& reg);

}  // namespace armkin::cli
