// The CLI's side of writing files: the one rule for an `--out` that names a folder, and the files
// a command reads (its outputs may replace none of them). Every file itself is written by the
// library's one writer (armkin/files.hpp: check_output_target, write_output_file).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "armkin/files.hpp"

namespace armkin::cli {

// An `--out` that names a folder (docs/bad-input.md): the folder is created when missing, but its
// parent must exist, so that a mistyped path never creates a tree of folders; an existing file,
// anything else that is not a folder, or a folder that cannot be written, is refused. Checked
// before any work; returns the folder. Each file in it goes through write_output_file.
std::filesystem::path prepare_out_dir(const std::string& flag, const std::string& out);

// The model file a command loads (empty: the embedded model) and the files it includes, as
// `label` (e.g. "--model", "model A") names them.
std::vector<InputFile> model_inputs(const std::string& label, const std::string& model);

}  // namespace armkin::cli
