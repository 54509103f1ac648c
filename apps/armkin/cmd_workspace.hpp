// Table and JSON renderings of the workspace map (its SVG heat maps: svg.hpp), shared by `armkin workspace` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "armkin/experiments/workspace.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::WorkspaceResult& r, fmt::memory_buffer& out, bool timing = false);
void add_workspace_command(Registry& reg);

}  // namespace armkin::cli
