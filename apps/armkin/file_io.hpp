// Writing files from the CLI, once: the atomic writer (`lesson`, `workspace --out`,
// `calibrate --write-model`) and the one rule for an `--out` that names a folder.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace armkin::cli {

// Writes `text` under a temporary name beside `path` and renames it into place, so that a reader
// never sees half a file and a failed write leaves the old one. `check`, when given, runs on the
// temporary file before the rename (e.g. loading it back); what it throws leaves `path` untouched.
// Errors are InputErrors that start with `flag` ("--out: cannot write ...").
void write_file_atomic(const std::filesystem::path& path, const std::string& text, const std::string& flag,
                       const std::function<void(const std::filesystem::path& tmp)>& check = {});

// The temporary file being written, for a signal handler to remove ("" when none): a plain C
// string, as an async-signal-safe handler needs it.
const char* partial_file();

// An `--out` that names a folder (docs/bad-input.md): the folder is created when missing, but its
// parent must exist, so that a mistyped path never creates a tree of folders; an existing file, or
// a folder that cannot be written, is refused. Checked before any work; returns the folder.
std::filesystem::path prepare_out_dir(const std::string& flag, const std::string& out);

}  // namespace armkin::cli
