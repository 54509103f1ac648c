// The files armkin reads and writes, each way through one function: read_regular_file for every
// input (a model, an included file, a data CSV) and write_output_file for every output (a picture,
// a figure, a report, a calibrated model), whichever face asked for it. No MuJoCo.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace armkin {

// What is at path, links followed, for messages: "a directory", "a FIFO", "a character device",
// "a block device", "a socket", "a symlink to a FIFO" (and so on); "a regular file"; "" when
// nothing is there.
std::string file_kind(const std::filesystem::path& path);

// The whole of a regular file; `what` names it in messages ("data file"). Throws InputError, one
// line: an empty path, nothing there ("data file 'x' not found"), anything but a regular file
// ("data file 'x' is not a regular file: it is a FIFO"; checked before the open, which is
// non-blocking, so that a FIFO never hangs and a serial port is never opened), more than
// max_bytes, or unreadable.
std::string read_regular_file(const std::filesystem::path& path, const std::string& what,
                              uintmax_t max_bytes = std::numeric_limits<uintmax_t>::max());

// A file a command reads, which none of its outputs may replace.
struct InputFile {
  std::string label;  // as messages name it: "--model", "--data", "model A", "the file --model includes"
  std::filesystem::path path;
};

// The model file and every file it includes, resolved (read_model_file: it throws as that does).
std::vector<InputFile> model_input_files(const std::string& label, const std::string& model_path);

// Whether `path` may be written by the command whose inputs are `inputs`, checked before any work
// (each command, at validation) and again by write_output_file. Throws InputError starting with
// flag, one line: an empty name or one that names a folder; a target that exists and is not a
// regular file ("--out '/dev/zero' is not a regular file: it is a character device"); a folder
// that is missing or not writable; a target that is the same file as one of the inputs, through
// any path, link or hard link.
void check_output_target(const std::filesystem::path& path, const std::string& flag,
                         const std::vector<InputFile>& inputs = {});

// Writes bytes to path: check_output_target, then a temporary file in the target's folder
// (".NAME.tmp-PID.EXT", the extension kept for a loader), flushed to disk, then renamed into place,
// so that a reader never sees half a file and a failed write leaves the old one. `check`, when
// given, runs on the temporary file before the rename (e.g. loading it back); what it throws
// leaves path untouched. An existing target keeps its permissions; through a symlink, the file it
// names is replaced and the link stays. Throws InputError starting
// with flag ("--out: cannot write 'x': No space left on device").
void write_output_file(const std::filesystem::path& path, std::string_view bytes, const std::string& flag,
                       const std::vector<InputFile>& inputs = {},
                       const std::function<void(const std::filesystem::path& tmp)>& check = {});

// An output that names a folder (`--out`, Python's `out`; docs/bad-input.md): the folder is
// created when missing, but its parent must exist, so that a mistyped path never creates a tree
// of folders; an existing file, anything else that is not a folder, or a folder that cannot be
// written, is refused (InputError starting with flag). Checked before any work; returns the
// folder. Each file in it goes through write_output_file.
std::filesystem::path prepare_out_dir(const std::string& flag, const std::string& out);

// The temporary file being written, for a signal handler to remove ("" when none): a plain C
// string, as an async-signal-safe handler needs it.
const char* partial_output_file();

}  // namespace armkin
