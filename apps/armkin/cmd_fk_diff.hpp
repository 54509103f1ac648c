// `armkin fk-diff`: its table and JSON (shared with `lesson`) and its registration.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/fk_diff.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::FkDiffResult& r, fmt::memory_buffer& out, bool per_body);
void add_fk_diff_command(Registry& reg);

}  // namespace armkin::cli
