// `armkin dynamics-diff`: its table and its registration.
#pragma once

#include "armkin/experiments/dynamics_diff.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::DynamicsDiffResult& r, fmt::memory_buffer& out, bool per_body);
void add_dynamics_diff_command(Registry& reg);

}  // namespace armkin::cli
