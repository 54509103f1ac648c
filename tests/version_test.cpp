// Tests for src/mujoco/version.cpp: the one place that decides what differs between MuJoCo
// versions.
#include "armkin/mujoco/version.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace {

using armkin::MujocoArithmetic;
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
  EXPECT_EQ(mj::mujoco_arithmetic(222), MujocoArithmetic::kV2);
  EXPECT_EQ(mj::mujoco_arithmetic(338), MujocoArithmetic::kV3);
  EXPECT_EQ(mj::mujoco_arithmetic(4002000), MujocoArithmetic::kV4);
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

// The chain records the linked MuJoCo's arithmetic.
TEST(Version, TheChainCarriesTheLinkedRule) {
  const mj::Arm arm = mj::load_arm(armkin::test::embedded_so101(), {});
  EXPECT_EQ(arm.chain.mujoco_arithmetic(), mj::mujoco_arithmetic(mj::linked_version()));
  EXPECT_EQ(arm.arrays.mujoco_arithmetic, arm.chain.mujoco_arithmetic());
}

// Each rule, on a quaternion that is unit to rounding (|q| summed left to right is 1 - 1.1e-16,
// summed in pairs exactly 1) and on one that is not.
TEST(Version, NormalisationRules) {
  const armkin::Quat near_unit{-0.8129450346023392, -0.1935968356742532, -0.1349568294591933,
                               -0.5323788971349633};
  armkin::Quat a = near_unit, b = near_unit, c = near_unit;
  armkin::quat_normalize<MujocoArithmetic::kV2>(a);
  armkin::quat_normalize<MujocoArithmetic::kV3>(b);
  armkin::quat_normalize<MujocoArithmetic::kV4>(c);
  EXPECT_NE(a, near_unit);  // multiplied by 1/|q|, which moves the last bits
  EXPECT_EQ(a[0], -0.8129450346023395);
  EXPECT_EQ(b, near_unit);  // left as it is
  EXPECT_EQ(c, near_unit);
  armkin::Quat far{2, 0, 0, 0};
  armkin::quat_normalize<MujocoArithmetic::kV4>(far);
  EXPECT_EQ(far, (armkin::Quat{1, 0, 0, 0}));
  armkin::Quat tiny{1e-16, 0, 0, 0};
  armkin::quat_normalize<MujocoArithmetic::kV3>(tiny);
  EXPECT_EQ(tiny, (armkin::Quat{1, 0, 0, 0}));
}

// The helpers the MuJoCo-order kernel mirrors, under the linked MuJoCo's arithmetic, equal MuJoCo's
// own to the bit on random unit quaternions (mju_mulQuat, mju_quat2Mat, mju_normalize4).
TEST(Version, HelpersMatchTheLinkedMujocoToTheBit) {
  armkin::Rng rng(11);
  const MujocoArithmetic a = mj::mujoco_arithmetic(mj::linked_version());
  auto unit = [&] {
    armkin::Quat q{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& x : q) x /= n;
    return q;
  };
  int mismatches = 0;
  for (int i = 0; i < 5000; ++i) {
    const armkin::Quat x = unit(), y = unit();
    armkin::Quat prod{}, ours{}, scaled = x, ours_n{};
    mju_mulQuat(prod.data(), x.data(), y.data());
    armkin::Mat3 m{}, ours_m{};
    mju_quat2Mat(m.data(), x.data());
    for (double& v : scaled) v *= 1.0 + 1e-9 * (i % 7);  // off unit on most draws
    ours_n = scaled;
    mju_normalize4(scaled.data());
    switch (a) {
      case MujocoArithmetic::kV2:
        ours = armkin::quat_multiply<MujocoArithmetic::kV2>(x, y);
        ours_m = armkin::quat_to_matrix<MujocoArithmetic::kV2>(x);
        armkin::quat_normalize<MujocoArithmetic::kV2>(ours_n);
        break;
      case MujocoArithmetic::kV3:
        ours = armkin::quat_multiply<MujocoArithmetic::kV3>(x, y);
        ours_m = armkin::quat_to_matrix<MujocoArithmetic::kV3>(x);
        armkin::quat_normalize<MujocoArithmetic::kV3>(ours_n);
        break;
      case MujocoArithmetic::kV4:
        ours = armkin::quat_multiply<MujocoArithmetic::kV4>(x, y);
        ours_m = armkin::quat_to_matrix<MujocoArithmetic::kV4>(x);
        armkin::quat_normalize<MujocoArithmetic::kV4>(ours_n);
        break;
    }
    mismatches += ours != prod || ours_m != m || ours_n != scaled;
  }
  EXPECT_EQ(mismatches, 0) << "MuJoCo " << mj::version();
}

}  // namespace
