// Table and JSON renderings of the IK experiments, shared by `armkin ik` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/ik.hpp"
#include "cli.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::IkSingleResult& r);
void print_table(const experiments::IkSingleResult& r, fmt::memory_buffer& out);
// per_target: add the per-target arrays (iterations, status, residual_m) for histograms.
// timing: add the wall-clock figures (median_time_us), which differ from run to run; without it
// the JSON is the same bytes for the same seed.
nlohmann::json to_json(const experiments::IkBatchResult& r, bool per_target = true, bool timing = false);
void print_table(const experiments::IkBatchResult& r, fmt::memory_buffer& out);
nlohmann::json to_json(const experiments::IkCompareResult& r, bool timing = false);
void print_table(const experiments::IkCompareResult& r, fmt::memory_buffer& out);
void add_ik_command(Registry& reg);

}  // namespace armkin::cli
