// Table and JSON renderings of the Jacobian experiments (jacobian-diff, eps-sweep, rank), shared
// by their subcommands and by `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/jacobian.hpp"
#include "cli.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::JacobianDiffResult& r);
void print_table(const experiments::JacobianDiffResult& r, fmt::memory_buffer& out);
nlohmann::json to_json(const experiments::EpsSweepResult& r);
void print_table(const experiments::EpsSweepResult& r, fmt::memory_buffer& out);
nlohmann::json to_json(const experiments::RankResult& r);
void print_table(const experiments::RankResult& r, fmt::memory_buffer& out);
void add_jacobian_family(Registry& reg);

}  // namespace armkin::cli
