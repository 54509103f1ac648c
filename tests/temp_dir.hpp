// The test program's own temporary directory, $TMPDIR/armkin-test-<pid>: every file a test writes
// goes under it, and it is removed with everything in it when the program exits, so that runs of
// the suite leave nothing behind (ARMKIN_KEEP_TEST_FILES=1 keeps it, to look at what a test wrote).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace armkin::test {

// Made on first use; the same directory for the whole program.
std::filesystem::path test_temp_dir();

// The file targets the one writer refuses (armkin/files.hpp), made in a fresh folder `name` of the
// test's directory: a FIFO, a folder, a file in a missing folder ("no/"), /dev/null; each with the
// words its refusal puts after "PARAM 'TARGET'".
struct RefusedTargets {
  std::filesystem::path dir;
  std::vector<std::pair<std::string, std::string>> targets;  // (target, the words after it)
};
RefusedTargets refused_targets(const std::string& name, const std::string& extension);

}  // namespace armkin::test
