// Table and JSON renderings of the IK experiments, shared by `armkin ik` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/ik.hpp"
#include "cli.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::IkSingleResult& r);
void print_table(const experiments::IkSingleResult& r, fmt::memory_buffer& out);
// per_target: add the per-target arrays (iterations, status, residual_m) for histograms.
nlohmann::json to_json(const experiments::IkBatchResult& r, bool per_target = true);
void print_table(const experiments::IkBatchResult& r, fmt::memory_buffer& out);
nlohmann::json to_json(const experiments::IkCompareResult& r);
void print_table(const experiments::IkCompareResult& r, fmt::memory_buffer& out);
void add_ik_command(Registry& reg);

}  // namespace armkin::cli
