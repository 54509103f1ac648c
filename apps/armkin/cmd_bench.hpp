// Table and JSON renderings of the speed comparison (`armkin bench`), shared with `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/bench.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::BenchResult& r, fmt::memory_buffer& out);
void add_bench_command(Registry& reg);

}  // namespace armkin::cli
