// Table and JSON renderings of the physics experiments (settle, kp-sweep, ladder), shared by
// their subcommands and by `lesson`, and the registration of the family.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/settle.hpp"
#include "cli.hpp"

namespace armkin::cli {

// per_pose: list predicted against measured for every free-space pose.
void print_table(const experiments::SettleResult& r, fmt::memory_buffer& out, bool per_pose = false);
void print_table(const experiments::KpSweepResult& r, fmt::memory_buffer& out);
void print_table(const experiments::LadderResult& r, fmt::memory_buffer& out);
void add_settle_family(Registry& reg);

}  // namespace armkin::cli
