// Table, JSON and SVG renderings of the workspace map, shared by `armkin workspace` and `lesson`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "armkin/experiments/workspace.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::WorkspaceResult& r);
void print_table(const experiments::WorkspaceResult& r);
// The heat maps as <svg> elements: top view (x, y) and side view (x, z).
std::string workspace_svg_top(const experiments::WorkspaceResult& r);
std::string workspace_svg_side(const experiments::WorkspaceResult& r);

}  // namespace armkin::cli
