// The CLI's side of writing files: the files a command reads (its outputs may replace none of
// them). Every file itself is written by the library's one writer, and an `--out` that names a
// folder follows its one rule (armkin/files.hpp: prepare_out_dir, check_output_target,
// write_output_file).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "armkin/files.hpp"

namespace armkin::cli {

// The model file a command loads (empty: the embedded model) and the files it includes, as
// `label` (e.g. "--model", "model A") names them.
std::vector<InputFile> model_inputs(const std::string& label, const std::string& model);

}  // namespace armkin::cli
