// The one reader of input files and the one writer of output files (armkin/files.hpp).
#include "armkin/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "armkin/error.hpp"
#include "armkin/model_io.hpp"

namespace armkin {

namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// The temporary file being written. One at a time in the CLI; the lock keeps two library threads
// from writing the name at once (the handler reads it without: it may take no lock).
char g_partial_file[4096] = "";
std::mutex g_partial_mutex;

void set_partial(const fs::path& tmp) {
  std::lock_guard<std::mutex> lock(g_partial_mutex);
  const std::string& s = tmp.native();
  // A name that does not fit is not kept: a handler must never remove a truncated name.
  std::snprintf(g_partial_file, sizeof g_partial_file, "%s", s.size() < sizeof g_partial_file ? s.c_str() : "");
}

std::string errno_text(int err) { return std::strerror(err); }

}  // namespace

std::string file_kind(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  struct stat link {};
  if (!S_ISREG(st.st_mode) && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
    return std::string("a symlink to ") + kind_of(st.st_mode);
  return kind_of(st.st_mode);
}

std::string read_regular_file(const fs::path& path, const std::string& what, uintmax_t max_bytes) {
  if (path.empty()) throw InputError(what + ": the path is empty; give a file");
  const std::string name = what + " '" + path.string() + "'";
  // stat before open: opening a FIFO waits for a writer, and opening a device (a serial port) can
  // act on it. O_NONBLOCK for what changes between the two, and fstat on what was opened.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError(name + " not found");
    throw InputError(name + " cannot be read: " + errno_text(errno));
  }
  if (!S_ISREG(st.st_mode)) throw InputError(name + " is not a regular file: it is " + file_kind(path));
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(name + " cannot be read: " + errno_text(errno));
  std::string text;
  int err = 0;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(name + " is not a regular file: it is " + kind_of(st.st_mode));
  }
  if (static_cast<uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw InputError(name + " has " + std::to_string(st.st_size) + " bytes; at most " + std::to_string(max_bytes) +
                     " are read");
  }
  text.resize(static_cast<size_t>(st.st_size));
  size_t done = 0;
  while (done < text.size()) {  // a file that shrinks meanwhile ends early
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) err = errno;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  ::close(fd);
  if (err) throw InputError(name + " cannot be read: " + errno_text(err));
  text.resize(done);
  return text;
}

std::vector<InputFile> model_input_files(const std::string& label, const std::string& model_path) {
  const ModelFile file = read_model_file(model_path);
  std::vector<InputFile> out{{label, model_path}};
  for (const auto& included : file.included()) out.push_back({"the file " + label + " includes", included});
  return out;
}

void check_output_target(const fs::path& path, const std::string& flag, const std::vector<InputFile>& inputs) {
  if (path.empty()) throw InputError(flag + " needs a file name, got an empty value");
  const std::string name = flag + " '" + path.string() + "'";
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode))
    throw InputError(name + " is not a regular file: it is " + file_kind(path) +
                     (S_ISDIR(st.st_mode) ? "; give a file name" : ""));
  if (!path.has_filename()) throw InputError(name + " names a folder; give a file name");
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0) throw InputError(name + ": the folder " + dir.string() + " does not exist");
  if (!S_ISDIR(ds.st_mode)) throw InputError(name + ": " + dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(name + ": the folder " + dir.string() + " is not writable");
  // The same file by its device and inode (any path, symlink or hard link); a target not made
  // yet by its resolved path.
  for (const auto& in : inputs) {
    bool same = false;
    struct stat is {};
    if (exists) {
      same = ::stat(in.path.c_str(), &is) == 0 && is.st_dev == st.st_dev && is.st_ino == st.st_ino;
    } else {
      std::error_code e1, e2;
      const fs::path a = fs::weakly_canonical(path, e1), b = fs::weakly_canonical(in.path, e2);
      same = !e1 && !e2 && a == b;
    }
    if (same)
      throw InputError(name + " is the same file as " + in.label + " '" + in.path.string() +
                       "', which armkin reads; give another file name");
  }
}

void write_output_file(const fs::path& path, std::string_view bytes, const std::string& flag,
                       const std::vector<InputFile>& inputs, const std::function<void(const fs::path& tmp)>& check) {
  check_output_target(path, flag, inputs);
  // Through a symlink, the file it names is replaced and the link stays: a rename over the link
  // itself would replace, say, the system's /dev/stdout when stdout is a file.
  struct stat link {};
  std::error_code ec;
  const bool is_link = ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode);
  const fs::path target = is_link ? fs::weakly_canonical(path, ec) : path;
  if (ec) throw InputError(flag + " '" + path.string() + "': cannot follow the symlink: " + ec.message());
  if (target != path) check_output_target(target, flag, inputs);
  // Built by appending: GCC 12 warns (-Wrestrict, falsely) on "literal" + a temporary string.
  std::string tmp_name(1, '.');
  tmp_name += target.stem().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(getpid());
  tmp_name += target.extension().string();
  const fs::path tmp = target.parent_path() / tmp_name;
  auto give_up = [&](int err) {
    ::unlink(tmp.c_str());
    set_partial({});
    std::string message = flag + ": cannot write '" + path.string() + "'";
    if (err) message += std::string(": ") + std::strerror(err);
    throw InputError(message);
  };
  set_partial(tmp);
  ::unlink(tmp.c_str());  // one left by an earlier process of the same pid
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) give_up(errno);
  int err = 0;
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<size_t>(n);
  }
  struct stat old {};
  if (!err && ::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode)) (void)::fchmod(fd, old.st_mode & 07777);
  // On disk before the rename, so that a crash leaves the old file or the new one, never an empty one.
  if (!err && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (err) give_up(err);
  if (check) {
    try {
      check(tmp);
    } catch (...) {
      ::unlink(tmp.c_str());
      set_partial({});
      throw;
    }
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) give_up(errno);
  set_partial({});
}

const char* partial_output_file() { return g_partial_file; }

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

}  // namespace armkin
