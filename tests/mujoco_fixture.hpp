// Test helpers shared by the MuJoCo-facing tests: MuJoCo warnings and errors become test
// failures, inline XML models are compiled from strings, and random "trap" chains are generated
// from a seed.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/version.hpp"
#include "require.hpp"  // ARMKIN_MISSING: a missing ../shared file or tool

namespace armkin::test {

// Installs handlers that turn mju_warning and mju_error into test failures for the whole test
// program (registered once, from a gtest Environment).
void install_mujoco_handlers();

// Writes xml to a fresh temporary file and returns its path.
std::string write_temp_xml(const std::string& xml, const std::string& stem = "model");

// Loads an inline model; fails the test (and throws) if MuJoCo rejects it.
armkin::mj::ModelPtr load_xml(const std::string& xml);

// Paths of the models the tests use.
std::string embedded_so101();     // models/so101/scene.xml
std::string reference_so101();    // ../shared/models/so101-mujoco2/scene.xml ("" when absent)
std::string arm6();               // models/arm6/scene.xml
std::string upstream_so101();     // ../shared/models/so101-menagerie/scene.xml ("" when absent)

// The embedded SO-101's whole chain and its chain to lower_arm (fewer joints): a workspace made
// for one is the wrong one for the other.
struct FullAndShorter {
  Chain full, shorter;
};
FullAndShorter so101_full_and_shorter();

// Tests of the upstream Menagerie SO-101 need MuJoCo 3.1.3 or later. On an older MuJoCo (the
// sanitized pass links Debian's 2.2.2) they are reported as not applicable by version, a skip
// that names the reason; a missing model file is a failure.
#define ARMKIN_REQUIRE_UPSTREAM_SO101(path)                                                          \
  if (!armkin::mj::loads_upstream_so101(armkin::mj::linked_version()))                             \
    GTEST_SKIP() << "not applicable by version: the upstream SO-101 needs MuJoCo "                  \
                 << armkin::mj::kUpstreamSo101Needs << ", this build links " << armkin::mj::version(); \
  const std::string path = armkin::test::upstream_so101();                                          \
  ASSERT_FALSE(path.empty()) << "../shared/models/so101-menagerie/scene.xml is missing"

// A random chain full of traps, from seed: tilted joint axes, anchors off the body origin,
// nonzero refs (qpos0), slide joints, bodies with several joints and with none, fixed bodies
// between the world and the first joint, a rotated end site `tip`, a distractor free body listed
// before the arm (so qpos addresses shift), and a side branch with its own joint.
// min_joints bounds the number of joints on the path from below.
std::string trap_model_xml(uint64_t seed, int min_joints = 1);

}  // namespace armkin::test
