// The one reader and the one writer (armkin/files.hpp): what they refuse, each kind of special
// file and each way of naming an input again, and that a write replaces a file whole or not at all.
#include "armkin/files.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <future>
#include <string>

#include "armkin/error.hpp"
#include "cli_helpers.hpp"
#include "temp_dir.hpp"
#include "error_of.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;
using test::slurp;

// A fresh folder of this test program's temporary directory.
fs::path fresh(const std::string& name) {
  const fs::path d = test::test_temp_dir() / ("files-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using test::error_of;

// A listening Unix socket at path (closed, the node stays); false where sockets cannot be made.
bool make_socket(const fs::path& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.native().size() >= sizeof addr.sun_path) return ::close(fd), false;
  std::strcpy(addr.sun_path, path.c_str());
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return ok;
}

TEST(Files, KindsAreNamed) {
  const fs::path d = fresh("kinds");
  std::ofstream(d / "plain") << "x";
  ASSERT_EQ(mkfifo((d / "fifo").c_str(), 0600), 0);
  fs::create_symlink(d / "fifo", d / "to-fifo");
  fs::create_symlink(d / "plain", d / "to-plain");
  EXPECT_EQ(file_kind(d / "plain"), "a regular file");
  EXPECT_EQ(file_kind(d / "to-plain"), "a regular file");
  EXPECT_EQ(file_kind(d), "a directory");
  EXPECT_EQ(file_kind(d / "fifo"), "a FIFO");
  EXPECT_EQ(file_kind(d / "to-fifo"), "a symlink to a FIFO");
  EXPECT_EQ(file_kind("/dev/null"), "a character device");
  EXPECT_EQ(file_kind(d / "missing"), "");
  if (make_socket(d / "sock")) {
    EXPECT_EQ(file_kind(d / "sock"), "a socket");
  }
}

TEST(Files, ReadsOnlyRegularFilesAndNeverWaitsOnAFifo) {
  const fs::path d = fresh("read");
  std::ofstream(d / "a.csv") << "x,y\n1,2\n";
  EXPECT_EQ(read_regular_file(d / "a.csv", "data file"), "x,y\n1,2\n");
  fs::create_symlink(d / "a.csv", d / "link.csv");
  EXPECT_EQ(read_regular_file(d / "link.csv", "data file"), "x,y\n1,2\n");
  EXPECT_EQ(error_of([&] { read_regular_file(d / "a.csv", "data file", 3); }),
            "data file '" + (d / "a.csv").string() + "' has 8 bytes; at most 3 are read");
  EXPECT_EQ(error_of([&] { read_regular_file(d / "nope", "model file"); }),
            "model file '" + (d / "nope").string() + "' not found");
  EXPECT_EQ(error_of([&] { read_regular_file("", "data file"); }), "data file: the path is empty; give a file");
  EXPECT_EQ(error_of([&] { read_regular_file(d, "model file"); }),
            "model file '" + d.string() + "' is not a regular file: it is a directory");
  for (const char* dev : {"/dev/zero", "/dev/null", "/dev/full"})
    EXPECT_EQ(error_of([&] { read_regular_file(dev, "data file"); }),
              std::string("data file '") + dev + "' is not a regular file: it is a character device");
  // A FIFO: refused at once. Should the read ever wait, a writer opened after the deadline
  // releases it, so that the test fails instead of hanging.
  const fs::path fifo = d / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, d / "to-fifo.xml");
  for (const fs::path& p : {fifo, d / "to-fifo.xml"}) {
    auto read = std::async(std::launch::async, [&] { return error_of([&] { read_regular_file(p, "model file"); }); });
    if (read.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      ADD_FAILURE() << "reading " << p << " waited for a writer";
      const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (w >= 0) ::close(w);
    }
    EXPECT_NE(read.get().find("is not a regular file: it is a"), std::string::npos);
  }
  if (make_socket(d / "sock")) {
    EXPECT_NE(error_of([&] { read_regular_file(d / "sock", "data file"); }).find("it is a socket"), std::string::npos);
  }
}

TEST(Files, OutputTargetThatIsNotARegularFileIsRefused) {
  const fs::path d = fresh("special");
  ASSERT_EQ(mkfifo((d / "fifo.png").c_str(), 0600), 0);
  fs::create_directory(d / "dir.png");
  fs::create_symlink("/dev/zero", d / "zero.png");
  fs::create_symlink(d / "dir.png", d / "to-dir.png");
  const auto refusal = [](const fs::path& p) { return error_of([&] { check_output_target(p, "--out"); }); };
  for (const char* dev : {"/dev/null", "/dev/zero", "/dev/full", "/dev/urandom"})
    EXPECT_NE(refusal(dev).find(std::string("--out '") + dev + "' is not a regular file: it is a"), std::string::npos)
        << refusal(dev);
  EXPECT_EQ(refusal("/dev/full"), "--out '/dev/full' is not a regular file: it is a character device");
  EXPECT_EQ(refusal(d / "fifo.png"), "--out '" + (d / "fifo.png").string() + "' is not a regular file: it is a FIFO");
  EXPECT_EQ(refusal(d / "dir.png"),
            "--out '" + (d / "dir.png").string() + "' is not a regular file: it is a directory; give a file name");
  EXPECT_EQ(refusal(d / "zero.png"),
            "--out '" + (d / "zero.png").string() + "' is not a regular file: it is a symlink to a character device");
  EXPECT_NE(refusal(d / "to-dir.png").find("it is a symlink to a directory"), std::string::npos);
  if (make_socket(d / "sock.png")) {
    EXPECT_NE(refusal(d / "sock.png").find("it is a socket"), std::string::npos);
  }
  EXPECT_EQ(refusal(""), "--out needs a file name, got an empty value");
  EXPECT_EQ(refusal(d / "missing" / "a.png"),
            "--out '" + (d / "missing" / "a.png").string() + "': the folder " + (d / "missing").string() + " does not exist");
  std::ofstream(d / "file") << "x";
  EXPECT_EQ(refusal(d / "file" / "a.png"), "--out '" + (d / "file" / "a.png").string() + "': " + (d / "file").string() + " is not a folder");
  EXPECT_EQ(refusal(d / "new.png"), "");
  // The writer checks again: nothing is written, the FIFO is still a FIFO.
  EXPECT_NE(error_of([&] { write_output_file(d / "fifo.png", "PNG", "--out"); }).find("it is a FIFO"), std::string::npos);
  EXPECT_NE(error_of([&] { write_output_file("/dev/full", "PNG", "--out"); }).find("a character device"), std::string::npos);
  EXPECT_EQ(file_kind(d / "fifo.png"), "a FIFO");
  EXPECT_TRUE(fs::is_empty(d / "dir.png"));
}

TEST(Files, OutputTargetThatIsAnInputByAnyNameIsRefused) {
  const fs::path d = fresh("same");
  fs::create_directory(d / "sub");
  std::ofstream(d / "obs.csv") << "measurements";
  fs::create_symlink(d / "obs.csv", d / "link.csv");
  fs::create_hard_link(d / "obs.csv", d / "hard.csv");
  fs::create_directory_symlink(d, d / "again");
  const std::vector<InputFile> inputs{{"--model", d / "model.xml"}, {"--data", d / "obs.csv"}};
  std::ofstream(d / "model.xml") << "<mujoco/>";
  const std::string same = "is the same file as --data '" + (d / "obs.csv").string() + "', which armkin reads";
  for (const fs::path& p : {d / "obs.csv", d / "sub" / ".." / "obs.csv", d / "." / "obs.csv", d / "link.csv",
                            d / "hard.csv", d / "again" / "obs.csv"}) {
    const std::string e = error_of([&] { check_output_target(p, "--write-model", inputs); });
    EXPECT_EQ(e, "--write-model '" + p.string() + "' " + same + "; give another file name") << p;
    EXPECT_NE(error_of([&] { write_output_file(p, "<mujoco/>", "--write-model", inputs); }).find(same), std::string::npos);
  }
  EXPECT_EQ(slurp(d / "obs.csv"), "measurements");
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(fs::hard_link_count(d / "obs.csv"), 2u);
  EXPECT_NE(error_of([&] { check_output_target(d / "sub/../model.xml", "--out", inputs); }).find("the same file as --model"),
            std::string::npos);
  // Not there yet, on either side: the same resolved path.
  const std::vector<InputFile> planned{{"--data", d / "later.csv"}};
  EXPECT_NE(error_of([&] { check_output_target(d / "sub" / ".." / "later.csv", "--out", planned); }).find("the same file as --data"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { check_output_target(d / "other.csv", "--out", inputs); }), "");
}

TEST(Files, WritesWholeFilesInPlaceAndLeavesNothingBehind) {
  const fs::path d = fresh("write");
  const fs::path target = d / "model.xml";
  write_output_file(target, "first", "--write-model");
  EXPECT_EQ(slurp(target), "first");
  ::chmod(target.c_str(), 0640);
  write_output_file(target, std::string(100000, 'z'), "--write-model");
  EXPECT_EQ(slurp(target), std::string(100000, 'z'));
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u) << "an existing file keeps its permissions";
  // A check that fails leaves the old file and no temporary; the check saw the new bytes beside it.
  fs::path seen;
  EXPECT_THROW(write_output_file(target, "bad", "--write-model", {},
                                 [&](const fs::path& tmp) {
                                   seen = tmp;
                                   EXPECT_EQ(slurp(tmp), "bad");
                                   EXPECT_EQ(tmp.parent_path(), d);
                                   EXPECT_EQ(tmp.extension(), ".xml");
                                   throw InputError("does not load back");
                                 }),
               InputError);
  EXPECT_EQ(slurp(target), std::string(100000, 'z'));
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_STREQ(partial_output_file(), "");
  // Through a symlink (a relative one, into another folder), the file it names is replaced and
  // the link stays.
  fs::create_directory(d / "real");
  std::ofstream(d / "real" / "named.png") << "old";
  fs::create_symlink("real/named.png", d / "link.png");
  write_output_file(d / "link.png", "new", "--out");
  EXPECT_TRUE(fs::is_symlink(d / "link.png"));
  EXPECT_EQ(slurp(d / "real" / "named.png"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(d / "real"), fs::directory_iterator{}), 1) << "no temporary left";
  write_output_file(d / "empty", "", "--out");
  EXPECT_EQ(fs::file_size(d / "empty"), 0u);
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 4);
}

TEST(Files, ModelInputsAreTheModelAndEveryIncludedFile) {
  const fs::path d = fresh("inputs");
  fs::create_directory(d / "parts");
  std::ofstream(d / "main.xml") << "<mujoco><include file='parts/a.xml'/></mujoco>";
  std::ofstream(d / "parts" / "a.xml") << "<mujoco><include file='parts/b.xml'/></mujoco>";
  std::ofstream(d / "parts" / "b.xml") << "<mujoco><worldbody/></mujoco>";
  const auto inputs = model_input_files("--model", (d / "main.xml").string());
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_EQ(inputs[0].label, "--model");
  EXPECT_EQ(inputs[2].label, "the file --model includes");
  EXPECT_EQ(fs::path(inputs[2].path), d / "parts" / "b.xml");
  EXPECT_NE(error_of([&] { check_output_target(d / "parts" / "." / "b.xml", "--out", inputs); })
                .find("the same file as the file --model includes"),
            std::string::npos);
}

}  // namespace
}  // namespace armkin
