// Table and JSON renderings of the IK experiments, shared by `armkin ik` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/ik.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::IkSingleResult& r, fmt::memory_buffer& out);
void print_table(const experiments::IkBatchResult& r, fmt::memory_buffer& out);
void print_table(const experiments::IkCompareResult& r, fmt::memory_buffer& out);
void add_ik_command(Registry& reg);

}  // namespace armkin::cli
