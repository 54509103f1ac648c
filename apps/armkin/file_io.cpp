#include "file_io.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "armkin/error.hpp"

namespace armkin::cli {

namespace fs = std::filesystem;

namespace {
char g_partial_file[4096] = "";
}

const char* partial_file() { return g_partial_file; }

void write_file_atomic(const fs::path& path, const std::string& text, const std::string& flag,
                       const std::function<void(const fs::path& tmp)>& check) {
  // ".NAME.tmp-PID.EXT": hidden, and with the extension kept (a loader may go by it).
  std::string tmp_name = ".";
  tmp_name += path.stem().string();
  tmp_name += ".tmp-" + std::to_string(getpid());
  tmp_name += path.extension().string();
  const fs::path tmp = path.parent_path() / tmp_name;
  const std::string name = std::string(1, '\'') + path.string() + '\'';
  std::snprintf(g_partial_file, sizeof g_partial_file, "%s", tmp.c_str());
  auto give_up = [&](const std::string& why) {
    std::error_code ec;
    fs::remove(tmp, ec);
    g_partial_file[0] = 0;
    throw InputError(flag + ": cannot write " + name + why);
  };
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) give_up("");
  }
  if (check) {
    try {
      check(tmp);
    } catch (...) {
      std::error_code ec;
      fs::remove(tmp, ec);
      g_partial_file[0] = 0;
      throw;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) give_up(": " + ec.message());
  g_partial_file[0] = 0;
}

fs::path prepare_out_dir(const std::string& flag, const std::string& out) {
  if (out.empty()) throw InputError(flag + " needs a folder name");
  const fs::path dir(out);
  const std::string name = flag + " '" + out + "'";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(name + " is an existing file; give a folder (it is created if missing)");
  if (!fs::is_directory(dir, ec)) {
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
      throw InputError(name + " cannot be created: " + parent.string() + " is a file");
    if (!fs::is_directory(parent, ec))
      throw InputError(name + ": the folder " + parent.string() + " does not exist (only the last folder is created)");
    fs::create_directory(dir, ec);
    if (ec || !fs::is_directory(dir, ec)) throw InputError(name + " cannot be created: " + ec.message());
  }
  const fs::path probe = dir / (".armkin-write-test-" + std::to_string(getpid()));
  {
    std::ofstream f(probe);
    if (!f) throw InputError(name + " is not writable");
  }
  fs::remove(probe, ec);
  return dir;
}

}  // namespace armkin::cli
