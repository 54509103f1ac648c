// Table, JSON and SVG renderings of the workspace map, shared by `armkin workspace` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "armkin/experiments/workspace.hpp"
#include "cli.hpp"

namespace armkin::cli {

void print_table(const experiments::WorkspaceResult& r, fmt::memory_buffer& out, bool timing = false);
// The heat maps as <svg> elements: top view (x, y) and side view (x, z).
std::string workspace_svg_top(const experiments::WorkspaceResult& r);
std::string workspace_svg_side(const experiments::WorkspaceResult& r);
void add_workspace_command(Registry& reg);

}  // namespace armkin::cli
