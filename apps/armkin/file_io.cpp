#include "file_io.hpp"

#include <unistd.h>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"

namespace armkin::cli {

namespace fs = std::filesystem;

fs::path prepare_out_dir(const std::string& flag, const std::string& out) {
  if (out.empty()) throw InputError(flag + " needs a folder name");
  const fs::path dir(out);
  const std::string name = flag + " '" + out + "'";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    const std::string kind = file_kind(dir);
    if (kind == "a regular file") throw InputError(name + " is an existing file; give a folder (it is created if missing)");
    throw InputError(name + " is not a folder: it is " + kind);
  }
  if (!fs::is_directory(dir, ec)) {
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
      throw InputError(name + " cannot be created: " + parent.string() + " is a file");
    if (!fs::is_directory(parent, ec))
      throw InputError(name + ": the folder " + parent.string() + " does not exist (only the last folder is created)");
    fs::create_directory(dir, ec);
    if (ec || !fs::is_directory(dir, ec)) throw InputError(name + " cannot be created: " + ec.message());
  }
  if (access(dir.c_str(), W_OK) != 0) throw InputError(name + " is not writable");
  return dir;
}

std::vector<InputFile> model_inputs(const std::string& label, const std::string& model) {
  return model_input_files(label, model.empty() ? mj::default_model_path() : model);
}

}  // namespace armkin::cli
