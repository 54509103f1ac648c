// libFuzzer target: the one writer's target check (armkin/files.hpp). The input is a path inside a
// scratch folder that holds a data file, a symlink and a hard link to it, a FIFO, a folder and
// links to the last two. check_output_target either refuses in one line or accepts a target that
// is missing or a regular file other than the input; write_output_file then writes it, and the
// input's bytes never change. Anything else (a crash, another exception, an accepted FIFO, folder
// or input) is a failure.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "armkin/error.hpp"
#include "armkin/files.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kData = "q,x\n1,2\n";

fs::path scratch() {
  static const fs::path dir = [] {
    char name[] = "/tmp/armkin-files-fuzz-XXXXXX";
    const fs::path d = mkdtemp(name);
    std::ofstream(d / "input.csv") << kData;
    fs::create_symlink(d / "input.csv", d / "link.csv");
    fs::create_hard_link(d / "input.csv", d / "hard.csv");
    mkfifo((d / "fifo").c_str(), 0600);
    fs::create_directory(d / "dir");
    fs::create_symlink(d / "fifo", d / "link-fifo");
    fs::create_symlink(d / "dir", d / "link-dir");
    fs::create_symlink(d / "nowhere" / "x", d / "dangling");
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(dir, ec);
    });
    return d;
  }();
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 200) return 0;
  std::string rel(reinterpret_cast<const char*>(data), size);
  // No NUL (not a path) and no line break: a message quotes the path as given, and each face folds
  // it to one line (the CLI's one_line), so the check here is on paths a message keeps whole.
  if (rel.find_first_of(std::string("\0\n\r", 3)) != std::string::npos) return 0;
  // Stay inside the scratch folder: no absolute path, no climbing out of it.
  if (!rel.empty() && rel[0] == '/') return 0;
  if (rel.find("..") != std::string::npos && rel.find("dir/..") == std::string::npos) return 0;
  const fs::path dir = scratch();
  const fs::path target = dir / rel;
  const std::vector<armkin::InputFile> inputs{{"--data", dir / "input.csv"}};
  struct stat before {};
  const bool existed = stat(target.c_str(), &before) == 0;
  struct stat input {};
  stat((dir / "input.csv").c_str(), &input);
  try {
    armkin::check_output_target(target, "--out", inputs);
  } catch (const armkin::InputError& e) {
    const std::string msg = e.what();
    if (msg.empty() || msg.find('\n') != std::string::npos) __builtin_trap();
    return 0;
  }
  // Accepted: nothing there, or a regular file that is not the input.
  if (existed && (!S_ISREG(before.st_mode) || (before.st_dev == input.st_dev && before.st_ino == input.st_ino)))
    __builtin_trap();
  try {
    armkin::write_output_file(target, "out", "--out", inputs);
  } catch (const armkin::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
  }
  if (slurp(dir / "input.csv") != kData) __builtin_trap();
  std::error_code ec;
  if (!existed) fs::remove(target, ec);
  return 0;
}
