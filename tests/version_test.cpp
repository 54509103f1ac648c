// Tests for src/mujoco/version.cpp: the one place that decides what differs between MuJoCo
// versions.
#include "armkin/mujoco/version.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "armkin/fk.hpp"
#include "mujoco_fixture.hpp"

namespace {

using armkin::QuatNormalization;
namespace mj = armkin::mj;

TEST(Version, BothNumberingSchemesDecode) {
  EXPECT_EQ(mj::version_text(222), "2.2.2");
  EXPECT_EQ(mj::version_text(338), "3.3.8");
  EXPECT_EQ(mj::version_text(4002000), "4.2.0");
  EXPECT_EQ(mj::version_text(4010003), "4.10.3");
  EXPECT_TRUE(mj::at_least(338, 3, 1, 3));
  EXPECT_FALSE(mj::at_least(312, 3, 1, 3));
  EXPECT_TRUE(mj::at_least(4000000, 3, 9, 9));
  EXPECT_FALSE(mj::at_least(222, 3, 0, 0));
}

TEST(Version, RulesFollowTheVersion) {
  EXPECT_TRUE(mj::rejects_mujoco3_attributes(222));
  EXPECT_FALSE(mj::rejects_mujoco3_attributes(300));
  EXPECT_FALSE(mj::loads_upstream_so101(312));
  EXPECT_TRUE(mj::loads_upstream_so101(313));
  EXPECT_TRUE(mj::loads_upstream_so101(4002000));
  EXPECT_EQ(mj::quat_normalization(222), QuatNormalization::kAlways);
  EXPECT_EQ(mj::quat_normalization(338), QuatNormalization::kUnlessUnit);
  EXPECT_EQ(mj::quat_normalization(4002000), QuatNormalization::kUnlessUnitPairwise);
}

// The headers this test was compiled with belong to the library it runs with.
TEST(Version, HeaderMatchesTheLinkedLibrary) {
  EXPECT_EQ(mj::header_version(), mjVERSION_HEADER);
  EXPECT_EQ(mj::linked_version(), mj_version());
  EXPECT_EQ(mj::version(), mj::version_text(mj_version()));
  EXPECT_NO_THROW(mj::check_linked_version());
  // mj_versionString() says the same as the number, in both schemes.
  EXPECT_EQ(mj::version(), std::string(mj_versionString()).substr(0, mj::version().size()));
}

// The chain records the linked MuJoCo's rule, and the MuJoCo-order kernel then matches
// mj_kinematics to the bit on a trap chain whose bodies' quaternions are unit to rounding.
TEST(Version, TheChainCarriesTheLinkedRule) {
  const mj::Arm arm = mj::load_arm(armkin::test::embedded_so101(), {});
  EXPECT_EQ(arm.chain.quat_normalization(), mj::quat_normalization(mj::linked_version()));
  EXPECT_EQ(arm.arrays.quat_normalization, arm.chain.quat_normalization());
}

// Each rule, on a quaternion that is unit to rounding (|q| summed left to right is 1 - 1.1e-16,
// summed in pairs exactly 1) and on one that is not.
TEST(Version, NormalisationRules) {
  const armkin::Quat near_unit{-0.8129450346023392, -0.1935968356742532, -0.1349568294591933,
                               -0.5323788971349633};
  armkin::Quat a = near_unit, b = near_unit, c = near_unit;
  armkin::quat_normalize(a, QuatNormalization::kAlways);
  armkin::quat_normalize(b, QuatNormalization::kUnlessUnit);
  armkin::quat_normalize(c, QuatNormalization::kUnlessUnitPairwise);
  EXPECT_NE(a, near_unit);  // multiplied by 1/|q|, which moves the last bits
  EXPECT_EQ(a[0], -0.8129450346023395);
  EXPECT_EQ(b, near_unit);  // left as it is
  EXPECT_EQ(c, near_unit);
  armkin::Quat far{2, 0, 0, 0};
  armkin::quat_normalize(far, QuatNormalization::kUnlessUnitPairwise);
  EXPECT_EQ(far, (armkin::Quat{1, 0, 0, 0}));
  armkin::Quat tiny{1e-16, 0, 0, 0};
  armkin::quat_normalize(tiny, QuatNormalization::kUnlessUnit);
  EXPECT_EQ(tiny, (armkin::Quat{1, 0, 0, 0}));
}

}  // namespace
