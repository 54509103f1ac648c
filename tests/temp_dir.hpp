// The test program's own temporary directory, $TMPDIR/armkin-test-<pid>: every file a test writes
// goes under it, and it is removed with everything in it when the program exits, so that runs of
// the suite leave nothing behind (ARMKIN_KEEP_TEST_FILES=1 keeps it, to look at what a test wrote).
#pragma once

#include <filesystem>

namespace armkin::test {

// Made on first use; the same directory for the whole program.
std::filesystem::path test_temp_dir();

}  // namespace armkin::test
