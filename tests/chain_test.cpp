// Chain extraction: what lands in the chain, and the errors for what cannot.
#include "armkin/chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "armkin/error.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

// Two joints in one body, a fixed body first, a distractor free body and an unrelated hinge.
constexpr const char* kTwoJointBody = R"(
<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="floater" pos="0 0 1"><freejoint name="float"/><geom size="0.1"/></body>
    <body name="mount" pos="0 0 0.1" quat="0.9 0 0.1 0"><geom size="0.02"/>
      <body name="arm" pos="0.1 0 0">
        <joint name="slide_x" type="slide" axis="1 0 0" ref="0.02" range="-0.1 0.1" limited="true"/>
        <joint name="hinge_z" axis="0 0.6 0.8" pos="0.01 0 0" ref="0.3"/>
        <geom size="0.02"/>
        <site name="tip" pos="0.2 0 0" quat="0 1 0 0"/>
      </body>
    </body>
    <body name="other" pos="1 0 0"><joint name="other_hinge"/><geom size="0.02"/></body>
  </worldbody>
</mujoco>)";

TEST(ExtractChain, PathBodiesJointsAndAddresses) {
  auto m = test::load_xml(kTwoJointBody);
  const auto arrays = mj::kinematic_arrays(m.get());
  const Chain c = extract_chain(arrays, {"tip", "", {}});
  ASSERT_EQ(c.bodies().size(), 2u);
  EXPECT_EQ(c.bodies()[0].name, "mount");
  EXPECT_EQ(c.bodies()[1].name, "arm");
  ASSERT_EQ(c.dof(), 2);
  EXPECT_EQ(c.joints()[0].name, "slide_x");
  EXPECT_EQ(c.joints()[0].type, JointType::kSlide);
  EXPECT_EQ(c.joints()[0].qposadr, 7);  // after the free joint's 7 numbers
  EXPECT_EQ(c.joints()[0].dofadr, 6);
  EXPECT_DOUBLE_EQ(c.joints()[0].qpos0, 0.02);
  EXPECT_DOUBLE_EQ(c.joints()[1].qpos0, 0.3);
  EXPECT_TRUE(c.joints()[0].limited);
  EXPECT_FALSE(c.joints()[1].limited);
  EXPECT_NEAR(c.joints()[1].axis[2], 0.8, 1e-15);
  EXPECT_EQ(c.end().kind, EndKind::kSite);
  EXPECT_NEAR(c.end().quat[1], 1.0, 1e-15);
  EXPECT_EQ(c.first_moving_body(), 1);  // "mount" is the fixed base
  EXPECT_EQ(c.num_link_offsets(), 2);
  EXPECT_EQ(c.link_offset(0).name, "arm");
  EXPECT_EQ(c.link_offset(1).name, "tip");
}

TEST(ExtractChain, JointSubsetInGivenOrder) {
  auto m = test::load_xml(kTwoJointBody);
  const Chain c = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {"hinge_z"}});
  ASSERT_EQ(c.dof(), 1);
  EXPECT_EQ(c.coord_names(), std::vector<std::string>{"hinge_z"});
  EXPECT_EQ(c.joints()[0].coord, -1);  // slide_x is held at qpos0
}

void expect_error(const KinematicArrays& a, const ChainSpec& spec, const std::string& needle) {
  try {
    extract_chain(a, spec);
    ADD_FAILURE() << "no error; wanted one containing: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

TEST(ExtractChain, ErrorsNameTheAlternatives) {
  auto m = test::load_xml(kTwoJointBody);
  const auto a = mj::kinematic_arrays(m.get());
  expect_error(a, {"nope", "", {}}, "unknown site 'nope'; sites: tip");
  expect_error(a, {"tip", "nobody", {}}, "unknown body 'nobody'; bodies: world, floater, mount, arm, other");
  expect_error(a, {"tip", "", {"elbow"}}, "joint 'elbow' is unknown; joints on the path to site 'tip': slide_x, hinge_z");
  expect_error(a, {"tip", "", {"other_hinge"}}, "joint 'other_hinge' is not on the path to site 'tip'");
  expect_error(a, {"tip", "", {"hinge_z", "hinge_z"}}, "named twice");
  expect_error(a, {"tip", "floater", {}}, "joint 'float' on the path to body 'floater' is a free joint");
  expect_error(a, {"tip", "mount", {}}, "no joint on the path from the world to body 'mount'");
}

TEST(ExtractChain, BallJointOnThePathIsRejected) {
  auto m = test::load_xml(R"(
<mujoco><worldbody><body name="b"><joint name="shoulder_ball" type="ball"/><geom size="0.1"/>
  <site name="s" pos="0.1 0 0"/></body></worldbody></mujoco>)");
  expect_error(mj::kinematic_arrays(m.get()), {"s", "", {}}, "joint 'shoulder_ball' on the path to site 's' is a ball joint; armkin supports hinge and slide joints");
}

TEST(SwapOffsets, ExchangesAndValidates) {
  auto m = test::load_xml(kTwoJointBody);
  const Chain c = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
  const Chain s = swap_link_offsets(c, 0, 1);
  EXPECT_EQ(s.bodies()[1].pos, c.end().pos);
  EXPECT_EQ(s.end().quat, c.bodies()[1].quat);
  EXPECT_EQ(s.bodies()[0].pos, c.bodies()[0].pos);  // the base mount is untouched
  EXPECT_THROW(swap_link_offsets(c, 0, 2), InputError);
  EXPECT_THROW(swap_link_offsets(c, -1, 1), InputError);
  EXPECT_THROW(swap_link_offsets(c, 1, 1), InputError);
  // The library says what is wrong; naming the command-line option is the CLI's job.
  try {
    swap_link_offsets(c, 0, 2);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0 arm, 1 tip"), std::string::npos) << e.what();
  }
}

// The joint-frame form at q: the product F_0 M_0 ... F_tip in plain 3x3 arithmetic, independent
// of the kernel's code (which is tested against MuJoCo in fk_test.cpp).
void compose_frames(const Chain& c, const std::vector<double>& q, Mat3& R, Vec3& p) {
  R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  p = {0, 0, 0};
  const auto apply = [&](const Mat3& Rf, const Vec3& pf) {
    p = add(p, rotate(R, pf));
    R = mat_multiply(R, Rf);
  };
  for (const JointFrame& f : c.frames()) {
    apply(f.F.R, f.F.p);
    if (f.coord < 0) continue;
    const double x = q[f.coord] + f.motion_offset;
    if (f.slide) {
      apply({1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, x});
    } else {
      const double a = x + f.quarter_turns * (M_PI / 2);
      apply({std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1}, {0, 0, 0});
    }
  }
  apply(c.tip().R, c.tip().p);
}

TEST(JointFrames, So101FixedRotationsAreAboutX) {
  // Between two SO-101 joints every fixed rotation is a turn about x (0 or 90 degrees once the
  // twists are absorbed), and the twists are whole quarter turns, applied exactly.
  const Chain c = extract_chain(mj::kinematic_arrays(mj::load_model(test::embedded_so101()).get()), {});
  ASSERT_EQ(c.frames().size(), 5u);
  for (size_t k = 0; k < c.frames().size(); ++k) {
    const JointFrame& f = c.frames()[k];
    EXPECT_EQ(f.coord, static_cast<int>(k));
    EXPECT_EQ(f.joint, static_cast<int>(k));
    EXPECT_FALSE(f.slide);
    EXPECT_EQ(f.motion_offset, 0.0) << k;  // qpos0 is 0 and every twist is a multiple of 90 degrees
    EXPECT_GE(f.quarter_turns, 0);
    EXPECT_LT(f.quarter_turns, 4);
    EXPECT_EQ(c.quarter_turns()[k], static_cast<uint64_t>(f.quarter_turns));
    if (k == 0) continue;
    EXPECT_NE(f.F.kind, FixedTransform::Kind::kGeneral) << k;
    if (f.F.kind == FixedTransform::Kind::kAboutX) {
      EXPECT_EQ(f.F.R[4], f.F.cos_x);
      EXPECT_EQ(f.F.R[7], f.F.sin_x);
    }
  }
  EXPECT_EQ(c.quarter_turns().size(), 8u);
  // The steps the kernel takes: the pan-to-lift and flex-to-roll turns are quarter turns about x,
  // the three pitch axes are parallel (no rotation at all), and the tool frame is a signed
  // permutation of the roll joint's frame.
  using Step = JointFrame::Step;
  EXPECT_EQ(c.frames()[1].step, Step::kTurnQuarterX);
  EXPECT_EQ(c.frames()[2].step, Step::kTurn);
  EXPECT_EQ(c.frames()[3].step, Step::kTurn);
  EXPECT_EQ(c.frames()[4].step, Step::kTurnQuarterX);
  EXPECT_EQ(c.tip().kind, FixedTransform::Kind::kGeneral);  // the gripper is tilted by about 2 degrees
  EXPECT_TRUE(c.coords_in_order());
  // A subset in another order, with the other joints held, reads q lane by lane.
  const Chain sub = extract_chain(mj::kinematic_arrays(mj::load_model(test::embedded_so101()).get()),
                                  {"gripperframe", "", {"elbow_flex", "shoulder_pan"}});
  EXPECT_FALSE(sub.coords_in_order());
  EXPECT_EQ(sub.frames()[1].step, Step::kHeld);
  EXPECT_EQ(sub.frames()[2].coord, 0);
}

TEST(JointFrames, ReproduceTheOffsetsAtEveryPose) {
  // Joint frames with their origins at the anchors and z along the axes: a slide and a tilted
  // hinge on one body, a nonzero ref on each.
  auto m = test::load_xml(kTwoJointBody);
  const Chain c = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
  ASSERT_EQ(c.frames().size(), 2u);
  EXPECT_TRUE(c.frames()[0].slide);
  EXPECT_EQ(c.frames()[0].motion_offset, -0.02);  // -ref
  // A slide cannot absorb the next frame's twist, so that frame stays a general rotation.
  EXPECT_EQ(c.frames()[1].F.kind, FixedTransform::Kind::kGeneral);
  auto d = mj::make_data(m.get());
  mj::ReferencePose ref;
  for (const std::vector<double>& q : {std::vector<double>{0.02, 0.3}, {0.05, -1.0}, {-0.1, 2.5}}) {
    Mat3 R;
    Vec3 p;
    compose_frames(c, q, R, p);
    mj::reference(m.get(), d.get(), c, q.data(), false, ref);
    EXPECT_LE(norm(sub(p, ref.p_WE)), 1e-15);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(R[k], ref.R_WE[k], 2e-15);
    // Joint 1's frame: its z axis is MuJoCo's xaxis (checked by the FK tests through the kernel).
  }
}

// A chain never changes: swapping two link offsets makes a new chain whose joint frames follow the
// swap, leaves the source as it was, and swapping back gives the source's frames exactly.
TEST(JointFrames, SwapMakesANewChainAndLeavesTheSourceAlone) {
  const Chain c = extract_chain(mj::kinematic_arrays(mj::load_model(test::embedded_so101()).get()), {});
  const std::vector<double> q{0.3, -0.4, 0.5, 0.2, -1.0};
  Mat3 Rc, Rs, Rc2, Rb;
  Vec3 pc, ps, pc2, pb;
  compose_frames(c, q, Rc, pc);
  const Chain s = swap_link_offsets(c, 1, 2);
  compose_frames(s, q, Rs, ps);
  EXPECT_GT(norm(sub(pc, ps)), 0.01);  // the swapped chain's frames moved with its offsets
  EXPECT_EQ(s.link_offset(1).pos, c.link_offset(2).pos);
  compose_frames(c, q, Rc2, pc2);
  EXPECT_EQ(pc2, pc);  // the source is untouched
  EXPECT_EQ(Rc2, Rc);
  const Chain back = swap_link_offsets(s, 1, 2);
  compose_frames(back, q, Rb, pb);
  EXPECT_EQ(pb, pc);
  EXPECT_EQ(Rb, Rc);
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

// Every number the chain is built from is checked at extraction, naming the element and field.
std::string extraction_error(const KinematicArrays& a, const ChainSpec& spec) {
  try {
    extract_chain(a, spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ExtractChain, RefusesNonFiniteAndHugeNumbers) {
  auto m = test::load_xml(kTwoJointBody);
  const KinematicArrays good = mj::kinematic_arrays(m.get());
  const ChainSpec spec{"tip", "", {}};
  ASSERT_EQ(extraction_error(good, spec), "(accepted)");
  const int arm = 3, slide = 1, hinge = 2, tip = 0;  // ids in kTwoJointBody
  ASSERT_EQ(good.body_names[arm], "arm");
  ASSERT_EQ(good.jnt_names[hinge], "hinge_z");
  struct Case {
    std::vector<double> KinematicArrays::*field;
    int index;
    double value;
    std::string message;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {&KinematicArrays::body_pos, 3 * arm + 1, nan, "body 'arm' pos is not finite"},
      {&KinematicArrays::body_pos, 3 * 2 + 2, inf, "body 'mount' pos is not finite"},
      {&KinematicArrays::body_pos, 3 * arm, 1e300, "body 'arm' pos is too large (an entry above 1e6 m in size)"},
      {&KinematicArrays::body_quat, 4 * arm, nan, "body 'arm' quat is not finite"},
      {&KinematicArrays::body_quat, 4 * arm, 2, "body 'arm' quat is not of unit length"},
      {&KinematicArrays::jnt_axis, 3 * hinge, -inf, "joint 'hinge_z' axis is not finite"},
      {&KinematicArrays::jnt_axis, 3 * hinge, 0.5, "joint 'hinge_z' axis is not of unit length"},
      {&KinematicArrays::jnt_pos, 3 * hinge + 2, nan, "joint 'hinge_z' pos is not finite"},
      {&KinematicArrays::jnt_range, 2 * slide + 1, inf, "joint 'slide_x' range is not finite"},
      {&KinematicArrays::jnt_range, 2 * slide, 1e7, "joint 'slide_x' range is too large (an entry above 1e6 m in size)"},
      {&KinematicArrays::jnt_range, 2 * slide, 0.5, "joint 'slide_x' range is empty (lower limit above the upper)"},
      {&KinematicArrays::qpos0, 0 + 7, nan, "joint 'slide_x' ref is not finite"},
      {&KinematicArrays::site_pos, 3 * tip, nan, "site 'tip' pos is not finite"},
      {&KinematicArrays::site_quat, 4 * tip + 3, inf, "site 'tip' quat is not finite"},
  };
  for (const Case& c : cases) {
    KinematicArrays bad = good;
    (bad.*c.field)[c.index] = c.value;
    EXPECT_EQ(extraction_error(bad, spec), c.message);
  }
  // A reversed range on an unlimited joint (MuJoCo's autolimits dropped it), as from_mujoco gets it.
  KinematicArrays unlimited = good;
  unlimited.jnt_limited[hinge] = 0;
  unlimited.jnt_range[2 * hinge] = 1.69;
  unlimited.jnt_range[2 * hinge + 1] = -1.69;
  EXPECT_EQ(extraction_error(unlimited, spec),
            "joint 'hinge_z' range is empty (lower limit above the upper); MuJoCo left the joint unlimited");
  // Numbers off the path do not matter: the other hinge's range, the floater's position.
  KinematicArrays off = good;
  off.jnt_range[2 * 3] = nan;
  off.body_pos[3 * 1] = inf;
  EXPECT_EQ(extraction_error(off, spec), "(accepted)");
  // An unnamed body is named by its id.
  KinematicArrays unnamed = good;
  unnamed.body_names[arm] = "";
  unnamed.body_pos[3 * arm] = nan;
  EXPECT_EQ(extraction_error(unnamed, spec), "body #3 (unnamed) pos is not finite");
}

TEST(ExtractChain, FingerprintTellsChainsApart) {
  auto m = test::load_xml(kTwoJointBody);
  const KinematicArrays a = mj::kinematic_arrays(m.get());
  const Chain c = extract_chain(a, {"tip", "", {}});
  EXPECT_EQ(fingerprint(c), fingerprint(extract_chain(a, {"tip", "", {}})));
  EXPECT_NE(fingerprint(c), fingerprint(extract_chain(a, {"tip", "", {"hinge_z"}})));
  EXPECT_NE(fingerprint(c), fingerprint(swap_link_offsets(c, 0, 1)));
}

// The loads in columns (what the inverse dynamics' vector pass reads) are the loads, frame by
// frame, the padding zero; a changed copy carries them.
TEST(ExtractChain, LoadColumnsAreTheLoads) {
  const mj::ModelPtr so101 = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(so101.get()), {});
  std::vector<LinkOffset> offsets;
  for (int i = 0; i < chain.num_link_offsets(); ++i) offsets.push_back(chain.link_offset(i));
  for (const Chain& c : {chain, with_link_offsets(chain, offsets)}) {
    const size_t nf = c.frames().size(), stride = c.quarter_turns().size();
    ASSERT_EQ(c.load_columns().size(), Chain::kLoadColumns * stride);
    for (size_t k = 0; k < stride; ++k) {
      const LinkInertia L = k < nf ? c.inertias()[k] : LinkInertia{};
      const auto at = [&](int f) { return c.load_columns()[f * stride + k]; };
      EXPECT_EQ(at(Chain::kLoadMass), L.mass) << k;
      for (int i = 0; i < 3; ++i) EXPECT_EQ(at(Chain::kLoadCom + i), L.com[i]) << k;
      for (int i = 0; i < 9; ++i) EXPECT_EQ(at(Chain::kLoadInertia + i), L.inertia[i]) << k;
    }
    EXPECT_GT(c.load_columns()[Chain::kLoadMass * stride], 0);
  }
}

}  // namespace
}  // namespace armkin
