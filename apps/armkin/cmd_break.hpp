// `armkin break`: its table and JSON (shared with `lesson`) and its registration.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/fk_diff.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::BreakResult& r, fmt::memory_buffer& out);
void add_break_command(Registry& reg);

}  // namespace armkin::cli
