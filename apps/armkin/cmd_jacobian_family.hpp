// Table and JSON renderings of the Jacobian experiments (jacobian-diff, eps-sweep, rank), shared
// by their subcommands and by `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/jacobian.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::JacobianDiffResult& r, fmt::memory_buffer& out);
void print_table(const experiments::EpsSweepResult& r, fmt::memory_buffer& out);
void print_table(const experiments::RankResult& r, fmt::memory_buffer& out);
void add_jacobian_family(Registry& reg);

}  // namespace armkin::cli
