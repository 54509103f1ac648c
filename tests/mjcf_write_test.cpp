// The calibrated chain written as MJCF: MuJoCo loads it and its mj_kinematics is the fitted
// chain's FK, on trap chains (slides, refs, anchors off the origin, tilted axes, a fixed mount)
// with every kind of fitted parameter, reversed joints included.
#include "armkin/mjcf_write.hpp"

#include <gtest/gtest.h>

#include <string>

#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"
#include "reference_poses.hpp"
#include "xml_check.hpp"

namespace armkin {
namespace {

// Random fitted values of a calibration's size (mm and degrees), every field set.
KinematicParams random_values(const Chain& chain, Rng& rng, bool flip_signs) {
  KinematicParams v = KinematicParams::identity(chain);
  auto r = [&](double a) { return rng.uniform(-a, a); };
  for (int c = 0; c < chain.dof(); ++c) {
    v.offset[c] = r(0.05);
    if (flip_signs && c % 2 == 1) v.sign[c] = -1;
  }
  for (auto& s : v.body_shift) s = {r(2e-3), r(2e-3), r(2e-3)};
  for (auto& e : v.body_euler) e = {r(0.02), r(0.02), r(0.02)};
  v.base_euler = {r(0.02), r(0.02), r(0.02)};
  v.base.p = {r(3e-3), r(3e-3), r(3e-3)};
  v.tool.p = {r(5e-3), r(5e-3), r(5e-3)};
  v.tool_euler = {r(0.02), r(0.02), r(0.02)};
  return v;
}

// Worst tool-point gap (m) and rotation entry gap between predict_pose and mj_kinematics on the
// written file, over random poses.
std::pair<double, double> written_gap(const Chain& chain, const KinematicParams& v, const std::string& site, uint64_t seed) {
  const std::string path = test::write_temp_xml(write_calibrated_mjcf(chain, v, "trap"), "written");
  ChainSpec spec;
  spec.site = site;
  spec.joints = chain.coord_names();
  const mj::Arm arm = mj::load_arm(path, spec);
  EXPECT_EQ(arm.chain.dof(), chain.dof());
  double worst_p = 0, worst_R = 0;
  test::for_reference_poses(arm, chain, seed, 200, [&](const double* q, const mj::ReferencePose& ref) {
    Vec3 p;
    Mat3 R;
    predict_pose(chain, v, q, p, R);
    worst_p = std::max(worst_p, norm(sub(p, ref.p_WE)));
    for (int i = 0; i < 9; ++i) worst_R = std::max(worst_R, std::abs(R[i] - ref.R_WE[i]));
  });
  return {worst_p, worst_R};
}

TEST(MjcfWrite, TrapChainsWithEveryParameter) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    const std::string xml = test::trap_model_xml(seed, 3);
    const mj::Arm arm = mj::load_arm(test::write_temp_xml(xml, "trap"), ChainSpec{"tip", "", {}});
    Rng rng(seed + 100);
    const auto [p, R] = written_gap(arm.chain, random_values(arm.chain, rng, seed % 2 == 0), "tip", seed);
    EXPECT_LE(p, 1e-14);
    EXPECT_LE(R, 1e-14);
  }
}

TEST(MjcfWrite, So101AtRounding) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), ChainSpec{});
  Rng rng(7);
  const auto [p, R] = written_gap(arm.chain, random_values(arm.chain, rng, false), "gripperframe", 3);
  EXPECT_LE(p, 1e-15);
  EXPECT_LE(R, 2e-15);
  // Identity values: the model's own chain again.
  const auto [p0, R0] = written_gap(arm.chain, KinematicParams::identity(arm.chain), "gripperframe", 4);
  EXPECT_LE(p0, 1e-15);
  EXPECT_LE(R0, 2e-15);
}

TEST(MjcfWrite, BodyEndFrameGetsAToolSite) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), ChainSpec{"", "gripper", {}});
  Rng rng(9);
  const auto [p, R] = written_gap(arm.chain, random_values(arm.chain, rng, true), kCalibratedToolSite, 5);
  EXPECT_LE(p, 1e-15);
  EXPECT_LE(R, 2e-15);
}

TEST(MjcfWrite, TextIsWellFormedAndSaysWhatItIs) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), ChainSpec{});
  const std::string text = write_calibrated_mjcf(arm.chain, KinematicParams::identity(arm.chain), "so<101>");
  EXPECT_NE(text.find("<mujoco model=\"so&lt;101&gt; calibrated\">"), std::string::npos);
  EXPECT_NE(text.find("<compiler angle=\"radian\"/>"), std::string::npos);
  EXPECT_NE(text.find("<joint name=\"elbow_flex\" type=\"hinge\""), std::string::npos);
  EXPECT_NE(text.find("<site name=\"gripperframe\""), std::string::npos);
  EXPECT_EQ(text.find("<geom"), std::string::npos);
  const test::XmlDoc doc = test::parse_xml(text);
  EXPECT_TRUE(doc.ok()) << doc.error;
  EXPECT_EQ(doc.count("body"), static_cast<int>(arm.chain.bodies().size()));
  EXPECT_EQ(doc.count("joint"), arm.chain.dof());
}

}  // namespace
}  // namespace armkin
