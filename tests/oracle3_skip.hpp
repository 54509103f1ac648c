// Skips a test, saying why, when the MuJoCo 3 oracle (Node and mujoco-js) is not installed.
// scripts/setup.sh installs both, so CI always runs these tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "armkin/error.hpp"
#include "armkin/mujoco/oracle3.hpp"

namespace armkin::test {

// "" when Node and mujoco-js are both there, else why not.
inline std::string oracle_missing() {
  try {
    oracle3::node_executable();
    oracle3::oracle_script();
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace armkin::test

#define SKIP_WITHOUT_ORACLE()                                                                  \
  do {                                                                                         \
    if (const std::string why = ::armkin::test::oracle_missing(); !why.empty())                \
      GTEST_SKIP() << "MuJoCo 3 oracle unavailable (" << why << "); scripts/setup.sh installs " \
                      "Node and mujoco-js";                                                    \
  } while (0)
