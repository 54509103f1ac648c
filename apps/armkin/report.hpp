// Table and JSON renderings of experiment results, shared by the subcommands and `lesson`.
#pragma once

#include <nlohmann/json.hpp>

#include "armkin/experiments/fk_diff.hpp"

namespace armkin::cli {

nlohmann::json to_json(const experiments::FkDiffResult& r);
void print_table(const experiments::FkDiffResult& r, bool per_body);
nlohmann::json to_json(const experiments::BreakResult& r);
void print_table(const experiments::BreakResult& r);

}  // namespace armkin::cli
