// The one rule for a test that cannot run because something outside the build is missing (a file
// of ../shared, a tool such as chromium or the offscreen renderer): a skip on a developer's
// machine, a failure where everything must be there. CI runs with CI=true, and scripts/test.sh
// (which installs every tool) sets ARMKIN_REQUIRE_ALL=1. tests/python/conftest.py's missing()
// is the same rule for pytest. Not for what a build or a CPU legitimately lacks (AVX2, a MuJoCo
// version, a sanitized build's KDL): those stay skips.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace armkin::test {

// The variable that makes a missing piece a failure ("" when none does).
inline std::string missing_is_failure_because() {
  for (const char* name : {"ARMKIN_REQUIRE_ALL", "CI"}) {
    const char* v = std::getenv(name);
    if (!v) continue;
    const std::string s = v;
    if (!s.empty() && s != "0" && s != "false" && s != "False" && s != "FALSE") return std::string(name) + "=" + s;
  }
  return "";
}

}  // namespace armkin::test

// In a test body: fails (with why and the variable) where everything is required, else skips.
#define ARMKIN_MISSING(why)                                                                        \
  do {                                                                                             \
    if (const std::string armkin_required_ = ::armkin::test::missing_is_failure_because();        \
        !armkin_required_.empty())                                                                 \
      GTEST_FAIL() << (why) << " (a failure, not a skip: " << armkin_required_ << ")";            \
    GTEST_SKIP() << (why);                                                                         \
  } while (0)
