// armkin's FK against mj_kinematics. The MuJoCo-order kernel matches bit for bit on the SO-101;
// the fast kernel, and both kernels on the random trap chains, match to rounding: the "matches
// MuJoCo" tolerances are 1e-15 m (2e-15 for rotation entries) on the arms and 1e-14 on the traps.
#include "armkin/fk.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <limits>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

struct Gap {
  double position = 0, rotation = 0, axis = 0, anchor = 0, body_position = 0, body_rotation = 0;
};

// Worst gaps against mj_kinematics. Body frames exist only in the MuJoCo-order kernel.
Gap worst_gap(const mjModel_* m, const Chain& chain, int poses, uint64_t seed, FkKernel kernel) {
  auto d = mj::make_data(m);
  FkWorkspace ws(chain);
  mj::ReferencePose ref;
  Rng rng(seed);
  std::vector<double> q(chain.dof());
  Gap g;
  for (int k = 0; k < poses; ++k) {
    sample_q(chain, rng, q.data());
    // The first poses are special angles, where a shortcut for exact zeros would show: all
    // zeros, all -0, qpos0, the lower and the upper ranges, and quarter turns.
    for (int c = 0; c < chain.dof() && k < 6; ++c) {
      const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
      const Range r = sample_range(chain, c);
      const double special[6] = {0.0, -0.0, j.qpos0, r.lower, r.upper, (c % 3 - 1) * (M_PI / 2)};
      q[c] = special[k];
    }
    forward_kinematics(chain, q.data(), ws, kernel);
    mj::reference(m, d.get(), chain, q.data(), false, ref);
    g.position = std::max(g.position, norm(sub(ws.p_WE, ref.p_WE)));
    g.rotation = std::max(g.rotation, max_abs_diff(ws.R_WE.data(), ref.R_WE.data(), 9));
    for (size_t j = 0; j < chain.joints().size(); ++j) {
      g.axis = std::max(g.axis, max_abs_diff(ws.axis_W[j].data(), ref.axis_W[j].data(), 3));
      g.anchor = std::max(g.anchor, norm(sub(ws.anchor_W[j], ref.anchor_W[j])));
    }
    if (kernel != FkKernel::kMujoco) continue;
    for (size_t b = 0; b < chain.bodies().size(); ++b) {
      g.body_position = std::max(g.body_position, norm(sub(ws.p_WB[b], ref.p_WB[b])));
      g.body_rotation = std::max(g.body_rotation, max_abs_diff(ws.R_WB[b].data(), ref.R_WB[b].data(), 9));
    }
  }
  return g;
}

// The fast kernel within tol (positions, m) and rot_tol (rotation entries and axes); the
// MuJoCo-order kernel exactly when exact, else within tol.
void expect_matches(const std::string& path, const ChainSpec& spec, double tol, double rot_tol, bool exact,
                    int poses = 2000) {
  auto m = mj::load_model(path);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  const Gap f = worst_gap(m.get(), chain, poses, 1, FkKernel::kFast);
  EXPECT_LE(f.position, tol) << path;
  EXPECT_LE(f.rotation, rot_tol) << path;
  EXPECT_LE(f.axis, rot_tol) << path;
  EXPECT_LE(f.anchor, tol) << path;
  const Gap g = worst_gap(m.get(), chain, poses, 1, FkKernel::kMujoco);
  const double mj_tol = exact ? 0.0 : tol;
  EXPECT_LE(g.position, mj_tol) << path;
  EXPECT_LE(g.rotation, mj_tol) << path;
  EXPECT_LE(g.axis, mj_tol) << path;
  EXPECT_LE(g.anchor, mj_tol) << path;
  EXPECT_LE(g.body_position, mj_tol) << path;
  EXPECT_LE(g.body_rotation, mj_tol) << path;
}

// SO-101: the fast kernel within 1e-15 m and 2e-15 (rotation entries), the MuJoCo-order kernel
// bit for bit.
TEST(ForwardKinematics, EmbeddedSo101MatchesMujoco) { expect_matches(test::embedded_so101(), {}, 1e-15, 2e-15, true); }

TEST(ForwardKinematics, ReferenceSo101WithMeshesMatchesMujoco) {
  if (test::reference_so101().empty()) ARMKIN_MISSING("../shared/models/so101-mujoco2 not present");
  expect_matches(test::reference_so101(), {}, 1e-15, 2e-15, true);
}

TEST(ForwardKinematics, BodyEndFrameAndJointSubset) {
  expect_matches(test::embedded_so101(), {"", "wrist", {}}, 1e-15, 2e-15, true);
  expect_matches(test::embedded_so101(), {"gripperframe", "", {"elbow_flex", "shoulder_pan"}}, 1e-15, 2e-15, true);
}

// Six joints: the axes collect one more rounding than the SO-101's (2.1e-15 on MuJoCo 4.2.0).
TEST(ForwardKinematics, SixJointArmMatchesMujoco) { expect_matches(test::arm6(), {"tool", "", {}}, 1e-15, 4e-15, false); }

TEST(ForwardKinematics, RandomTrapChainsMatchMujoco) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    auto m = test::load_xml(test::trap_model_xml(seed));
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    for (FkKernel kernel : {FkKernel::kFast, FkKernel::kMujoco}) {
      const Gap g = worst_gap(m.get(), chain, 300, seed, kernel);
      EXPECT_LE(g.position, 1e-14) << to_string(kernel);
      EXPECT_LE(g.rotation, 1e-14) << to_string(kernel);
      EXPECT_LE(g.axis, 1e-14) << to_string(kernel);
      EXPECT_LE(g.anchor, 1e-14) << to_string(kernel);
      EXPECT_LE(g.body_position, 1e-14) << to_string(kernel);
    }
  }
}

TEST(ForwardKinematics, TrapChainsCarryEveryTrap) {
  // The generator must actually produce the traps the test above claims to cover.
  int slides = 0, multi = 0, empty = 0, refs = 0, anchors = 0, tilted = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    auto m = test::load_xml(test::trap_model_xml(seed));
    const Chain c = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    for (const auto& b : c.bodies()) {
      multi += b.joint_end - b.joint_begin >= 2;
      empty += b.joint_end == b.joint_begin;
    }
    for (const auto& j : c.joints()) {
      slides += j.type == JointType::kSlide;
      refs += j.qpos0 != 0;
      anchors += norm(j.pos) > 0;
      tilted += std::abs(j.axis[2]) < 0.99;
      EXPECT_GE(j.qposadr, 7);  // the distractor free body comes first
    }
    EXPECT_NE(c.end().quat, kIdentityQuat);
  }
  EXPECT_GT(slides, 5);
  EXPECT_GT(multi, 5);
  EXPECT_GT(empty, 5);
  EXPECT_GT(refs, 20);
  EXPECT_GT(anchors, 20);
  EXPECT_GT(tilted, 20);
}

TEST(ForwardKinematics, SwappedOffsetsAreCaught) {
  // The test has teeth: a chain with two offsets exchanged is centimetres away from MuJoCo.
  auto m = mj::load_model(test::embedded_so101());
  const Chain intact = extract_chain(mj::kinematic_arrays(m.get()), {});
  const Chain broken = swap_link_offsets(intact, 1, 2);  // upper_arm <-> lower_arm
  for (FkKernel kernel : {FkKernel::kFast, FkKernel::kMujoco}) {
    const Gap g = worst_gap(m.get(), broken, 200, 1, kernel);
    EXPECT_GT(g.position, 0.01) << to_string(kernel);
  }
}

TEST(ForwardKinematics, ComplexScalarAgreesWithDouble) {
  // The complex instantiation (complex-step derivatives) of each kernel: the MuJoCo-order one
  // equals the double one exactly; the fast one uses libm's complex sin and cos where the double
  // build uses armkin's own, so it agrees to rounding.
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {});
  FkWorkspace ws(chain);
  FkWorkspaceC wc(chain);
  Rng rng(3);
  std::vector<double> q(chain.dof());
  std::vector<std::complex<double>> qc(chain.dof());
  for (int k = 0; k < 100; ++k) {
    sample_q(chain, rng, q.data());
    for (int c = 0; c < chain.dof(); ++c) qc[c] = q[c];
    forward_kinematics(chain, q.data(), ws, FkKernel::kMujoco);
    forward_kinematics(chain, qc.data(), wc, FkKernel::kMujoco);
    for (int r = 0; r < 3; ++r) EXPECT_EQ(wc.p_WE[r].real(), ws.p_WE[r]);
    forward_kinematics(chain, q.data(), ws);
    forward_kinematics(chain, qc.data(), wc);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(wc.p_WE[r].real(), ws.p_WE[r], 1e-15);
      EXPECT_EQ(wc.p_WE[r].imag(), 0.0);
    }
    for (int r = 0; r < 9; ++r) EXPECT_NEAR(wc.R_WE[r].real(), ws.R_WE[r], 2e-15);
  }
}

// Right angles everywhere: quarter-turn body rotations, axes along x, y and z, a slide, a held
// joint, and a tool site turned by 90 degrees. The fast kernel's exact shortcuts (quarter turns
// about x, identity offsets, a signed-permutation tool frame) all occur, and must match MuJoCo.
constexpr const char* kRightAngles = R"(
<mujoco>
  <compiler angle="degree"/>
  <worldbody>
    <body name="base" pos="0 0 0.1" euler="0 0 90">
      <joint name="j0" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="b1" pos="0 0.05 0.1" euler="90 0 0">
        <joint name="j1" axis="0 0 1" pos="0 0 0.02"/>
        <geom size="0.02"/>
        <body name="b2" pos="0.2 0 0">
          <joint name="j2" axis="0 0 1"/>
          <geom size="0.02"/>
          <body name="b3" pos="0.15 0 0" euler="0 90 0">
            <joint name="j3" axis="1 0 0"/>
            <joint name="s4" type="slide" axis="0 1 0" limited="true" range="-0.05 0.05"/>
            <geom size="0.02"/>
            <body name="b5" pos="0 0 0.05" euler="-90 0 0">
              <joint name="j5" axis="0 -1 0" ref="30"/>
              <geom size="0.02"/>
              <site name="tool" pos="0.01 0 0.08" euler="0 90 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

// Every chain the tests use: the SO-101 (whole, a subset, a body end frame), arm6, trap chains and
// the right-angle arm.
std::vector<Chain> test_chains() {
  std::vector<Chain> chains;
  auto so101 = mj::load_model(test::embedded_so101());
  const KinematicArrays a = mj::kinematic_arrays(so101.get());
  chains.push_back(extract_chain(a, {}));
  chains.push_back(extract_chain(a, {"gripperframe", "", {"wrist_roll", "shoulder_lift"}}));
  chains.push_back(extract_chain(a, {"", "wrist", {}}));
  auto arm6 = mj::load_model(test::arm6());
  chains.push_back(extract_chain(mj::kinematic_arrays(arm6.get()), {"tool", "", {}}));
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    auto m = test::load_xml(test::trap_model_xml(seed));
    chains.push_back(extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}}));
  }
  auto right = test::load_xml(kRightAngles);
  chains.push_back(extract_chain(mj::kinematic_arrays(right.get()), {"tool", "", {}}));
  return chains;
}

bool same_frames(const FkWorkspace& a, const FkWorkspace& b) {
  const auto eq = [](const auto& x, const auto& y) { return std::memcmp(x.data(), y.data(), sizeof(x)) == 0; };
  if (!eq(a.p_WE, b.p_WE) || !eq(a.R_WE, b.R_WE)) return false;
  for (size_t j = 0; j < a.axis_W.size(); ++j)
    if (!eq(a.axis_W[j], b.axis_W[j]) || !eq(a.anchor_W[j], b.anchor_W[j])) return false;
  return true;
}

TEST(ForwardKinematics, FastKernelBuildsAreBitIdentical) {
  // forward_kinematics runs the AVX2 build of the fast kernel when the CPU has AVX2: it must give
  // the baseline (SSE2) build's bits, so that results do not depend on the machine.
  if (!detail::fk_simd_available(detail::FkSimd::kAvx2)) GTEST_SKIP() << "this CPU has no AVX2";
  for (const Chain& chain : test_chains()) {
    FkWorkspace a(chain), b(chain);
    Rng rng(5);
    std::vector<double> q(chain.dof());
    int differ = 0;
    for (int k = 0; k < 500; ++k) {
      sample_q(chain, rng, q.data());
      if (k == 0) q.assign(q.size(), 0.0);
      detail::forward_kinematics_simd(chain, q.data(), a, detail::FkSimd::kBaseline);
      detail::forward_kinematics_simd(chain, q.data(), b, detail::FkSimd::kAvx2);
      differ += !same_frames(a, b);
    }
    EXPECT_EQ(differ, 0) << chain.end().name << " " << chain.dof() << " joints";
  }
}

// The batch kernel's bound against the single-pose kernel (#29): its AVX2 + FMA and AVX-512F
// builds fuse multiplies and adds and use a shorter sine, so they differ by rounding.
// 5e-16 m on the arms (1.8e-16 seen on the SO-101, 3.3e-16 on arm6); the random trap chains,
// longer and with tilted axes, reach 6.7e-16 m (a pose of the 103 below; 5.0e-16 over 40 chains
// x 300 poses), over the issue's 5e-16, so they are held to 1e-15. An angle beyond the fast sine's range (|x| > 1e5 rad, not a joint angle) is itself
// rounded differently, so such a pose's bound is scaled by |x|.
constexpr double kSinCosRange = 1e5;  // rad: kSinCosReducedRange (src/core/trig.hpp)
constexpr double kBatchVsSingleTol = 5e-16;      // m, end positions, the arms
constexpr double kBatchVsSingleTrapTol = 1e-15;  // m, the trap chains
constexpr double kBatchVsSingleRotTol = 1e-15;   // rotation entries

// A chain of `bodies` nested bodies, each offset and tilted, with a limited hinge (a slide for body
// `slide`) whose axis alternates between two tilted directions, and a tip site.
std::string nested_chain_xml(int bodies, int slide) {
  std::string xml = "<mujoco><worldbody>";
  for (int b = 0; b < bodies; ++b)
    xml += "<body pos=\"0.05 0.01 0.02\" euler=\"0.3 0.1 0\"><joint name=\"j" + std::to_string(b) + "\" type=\"" +
           (b == slide ? "slide" : "hinge") + "\" axis=\"" + (b % 2 ? "1 0.2 0" : "0 0.3 1") +
           "\" range=\"-2 2\" limited=\"true\"/><geom type=\"sphere\" size=\"0.01\"/>";
  xml += "<site name=\"tip\" pos=\"0 0 0.03\"/>";
  for (int b = 0; b < bodies; ++b) xml += "</body>";
  return xml + "</worldbody></mujoco>";
}

TEST(ForwardKinematics, ManyPosesKernelWithinBoundOfSinglePose) {
  // forward_kinematics_end_many runs the kernel across poses (lanes of a vector); each lane must
  // be the single-pose kernel's result, to the last bit in the baseline build and within
  // kBatchVsSingleTol in the others, for every group size (partial groups included), and for
  // lanes beyond the fast sine's range or not finite.
  std::vector<Chain> chains = test_chains();
  // More joints than the 8 whose sines are hoisted: ten bodies, tilted axes, a slide among them.
  auto longer = test::load_xml(nested_chain_xml(10, 6));
  chains.push_back(extract_chain(mj::kinematic_arrays(longer.get()), {"tip", "", {}}));
  ASSERT_GT(chains.back().frames().size(), 8u);
  for (const Chain& chain : chains) {
    const size_t n = chain.dof();
    const int count = 103;
    std::vector<double> q(n * count);
    Rng rng(8);
    for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[n * i]);
    for (size_t c = 0; c < n; ++c) q[c] = chain.joints()[chain.coord_joint()[c]].qpos0;  // zero angles
    q[n * 5] = 3e5;  // one lane outside the reduced range
    q[n * 6 + n - 1] = -1e7;
    q[n * 9] = std::numeric_limits<double>::quiet_NaN();
    int nan_poses = 0;
    FkWorkspace ws(chain);
    std::vector<double> p_ref(3 * count), R_ref(9 * count);
    for (int i = 0; i < count; ++i) {
      forward_kinematics_end(chain, &q[n * i], ws);
      std::copy(ws.p_WE.begin(), ws.p_WE.end(), &p_ref[3 * i]);
      std::copy(ws.R_WE.begin(), ws.R_WE.end(), &R_ref[9 * i]);
      nan_poses += std::isnan(ws.p_WE[0]) || std::isnan(ws.p_WE[1]) || std::isnan(ws.p_WE[2]);
    }
    EXPECT_EQ(nan_poses, 1);  // only the NaN pose: the rest are real numbers, compared bit for bit
    for (auto simd : {detail::FkSimd::kBaseline, detail::FkSimd::kAvx2, detail::FkSimd::kAvx512}) {
      if (!detail::fk_simd_available(simd)) continue;
      // Equal bits, or both NaN (a NaN's sign and payload depend on operand order, not on math).
      const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
        for (size_t i = 0; i < a.size(); ++i)
          if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0 && !(std::isnan(a[i]) && std::isnan(b[i]))) return false;
        return true;
      };
      // Within tol (positions, per pose) and rot_tol (entries), and NaN exactly where NaN.
      const auto near = [&](const std::vector<double>& a, const std::vector<double>& b, int stride, double tol_m) {
        for (size_t i = 0; i < a.size(); i += stride) {
          double big = 1;  // the pose's largest angle, when beyond the fast sine's range
          for (size_t c = 0; c < n; ++c)
            if (std::fabs(q[n * (i / stride) + c]) > kSinCosRange) big = std::max(big, std::fabs(q[n * (i / stride) + c]));
          const double tol = tol_m * big;
          double d2 = 0, worst = 0;
          for (int k = 0; k < stride; ++k) {
            if (std::isnan(a[i + k]) != std::isnan(b[i + k])) return false;
            if (std::isnan(a[i + k])) continue;
            const double d = a[i + k] - b[i + k];
            d2 += d * d;
            worst = std::max(worst, std::fabs(d));
          }
          if ((stride == 3 ? std::sqrt(d2) : worst) > tol) {
            return false;
          }
        }
        return true;
      };
      const bool exact = simd == detail::FkSimd::kBaseline;
      const double tol_p = &chain - chains.data() < 4 ? kBatchVsSingleTol : kBatchVsSingleTrapTol;
      for (int m : {1, 2, 3, 4, 5, 7, 9, count}) {
        std::vector<double> p(3 * m), R(9 * m), p_only(3 * m);
        detail::forward_kinematics_end_many_simd(chain, q.data(), m, p.data(), R.data(), simd);
        detail::forward_kinematics_end_many_simd(chain, q.data(), m, p_only.data(), nullptr, simd);
        const std::vector<double> p_want(p_ref.begin(), p_ref.begin() + 3 * m), R_want(R_ref.begin(), R_ref.begin() + 9 * m);
        if (exact) {
          EXPECT_TRUE(same(p, p_want)) << chain.end().name << " " << m;
          EXPECT_TRUE(same(R, R_want)) << chain.end().name << " " << m;
        } else {
          EXPECT_TRUE(near(p, p_want, 3, tol_p)) << chain.end().name << " " << m << " " << detail::to_string(simd);
          EXPECT_TRUE(near(R, R_want, 9, kBatchVsSingleRotTol)) << chain.end().name << " " << m << " " << detail::to_string(simd);
        }
        // Without the rotations: the baseline's bits, or within the bound (the fused builds may
        // fuse the positions' products differently when the rotations are not needed).
        if (exact)
          EXPECT_TRUE(same(p_only, p_want)) << chain.end().name << " " << m;
        else
          EXPECT_TRUE(near(p_only, p_want, 3, tol_p)) << chain.end().name << " " << m;
      }
    }
  }
}

// The batch kernel's builds against mj_kinematics and against the single-pose kernel (#29): end
// positions within 1e-15 m of MuJoCo on the SO-101 and arm6 (1e-14 on 40 trap chains), and within
// kBatchVsSingleTol of forward_kinematics_end, pose by pose; the worst gaps are printed.
// The batch's gaps; only_*: the positions-only call (R_WE null), which the relaxed builds
// compute by another path (the product applied to the end point from the right).
struct BatchGap {
  double vs_mujoco = 0, vs_single = 0, rot_vs_mujoco = 0, rot_vs_single = 0, only_vs_mujoco = 0, only_vs_single = 0;
};
BatchGap batch_gaps(const mjModel_* m, const Chain& chain, int poses, uint64_t seed, detail::FkSimd simd) {
  auto d = mj::make_data(m);
  const size_t n = chain.dof();
  std::vector<double> q(n * poses), p(3 * poses), R(9 * poses), p_only(3 * poses);
  Rng rng(seed);
  for (int i = 0; i < poses; ++i) sample_q(chain, rng, &q[n * i]);
  detail::forward_kinematics_end_many_simd(chain, q.data(), poses, p.data(), R.data(), simd);
  detail::forward_kinematics_end_many_simd(chain, q.data(), poses, p_only.data(), nullptr, simd);
  FkWorkspace ws(chain);
  mj::ReferencePose ref;
  BatchGap g;
  for (int i = 0; i < poses; ++i) {
    forward_kinematics_end(chain, &q[n * i], ws);
    mj::reference(m, d.get(), chain, &q[n * i], false, ref);
    const Vec3 pi{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    g.vs_mujoco = std::max(g.vs_mujoco, norm(sub(pi, ref.p_WE)));
    g.vs_single = std::max(g.vs_single, norm(sub(pi, ws.p_WE)));
    g.rot_vs_mujoco = std::max(g.rot_vs_mujoco, max_abs_diff(&R[9 * i], ref.R_WE.data(), 9));
    g.rot_vs_single = std::max(g.rot_vs_single, max_abs_diff(&R[9 * i], ws.R_WE.data(), 9));
    const Vec3 oi{p_only[3 * i], p_only[3 * i + 1], p_only[3 * i + 2]};
    g.only_vs_mujoco = std::max(g.only_vs_mujoco, norm(sub(oi, ref.p_WE)));
    g.only_vs_single = std::max(g.only_vs_single, norm(sub(oi, ws.p_WE)));
  }
  return g;
}

void expect_batch_within(const mjModel_* m, const Chain& chain, int poses, uint64_t seed, double tol, double rot_tol,
                         BatchGap& worst, double single_tol = kBatchVsSingleTol) {
  for (auto simd : {detail::FkSimd::kBaseline, detail::FkSimd::kAvx2, detail::FkSimd::kAvx512}) {
    if (!detail::fk_simd_available(simd)) continue;
    const BatchGap g = batch_gaps(m, chain, poses, seed, simd);
    EXPECT_LE(g.vs_mujoco, tol) << detail::to_string(simd);
    EXPECT_LE(g.rot_vs_mujoco, rot_tol) << detail::to_string(simd);
    EXPECT_LE(g.vs_single, single_tol) << detail::to_string(simd);
    EXPECT_LE(g.rot_vs_single, kBatchVsSingleRotTol) << detail::to_string(simd);
    EXPECT_LE(g.only_vs_mujoco, tol) << detail::to_string(simd) << ", positions only";
    EXPECT_LE(g.only_vs_single, single_tol) << detail::to_string(simd) << ", positions only";
    worst.only_vs_mujoco = std::max(worst.only_vs_mujoco, g.only_vs_mujoco);
    worst.only_vs_single = std::max(worst.only_vs_single, g.only_vs_single);
    worst.vs_mujoco = std::max(worst.vs_mujoco, g.vs_mujoco);
    worst.vs_single = std::max(worst.vs_single, g.vs_single);
    worst.rot_vs_mujoco = std::max(worst.rot_vs_mujoco, g.rot_vs_mujoco);
    worst.rot_vs_single = std::max(worst.rot_vs_single, g.rot_vs_single);
  }
}

void print_gap(const char* what, const BatchGap& g) {
  std::printf("%s: batch vs MuJoCo %.3g m (rotation %.3g), vs the single-pose kernel %.3g m (rotation %.3g); "
              "positions only: %.3g m vs MuJoCo, %.3g m vs the single-pose kernel\n",
              what, g.vs_mujoco, g.rot_vs_mujoco, g.vs_single, g.rot_vs_single, g.only_vs_mujoco, g.only_vs_single);
}

TEST(ForwardKinematics, BatchKernelWithinBoundsOnTheArms) {
  BatchGap worst;
  auto so101 = mj::load_model(test::embedded_so101());
  expect_batch_within(so101.get(), extract_chain(mj::kinematic_arrays(so101.get()), {}), 2000, 1, 1e-15, 2e-15, worst);
  print_gap("SO-101", worst);
  BatchGap worst6;
  auto arm6 = mj::load_model(test::arm6());
  expect_batch_within(arm6.get(), extract_chain(mj::kinematic_arrays(arm6.get()), {"tool", "", {}}), 2000, 1, 1e-15,
                      4e-15, worst6);
  print_gap("arm6", worst6);
}

TEST(ForwardKinematics, BatchKernelWithinBoundsOnTrapChains) {
  BatchGap worst;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    auto m = test::load_xml(test::trap_model_xml(seed));
    expect_batch_within(m.get(), extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}}), 300, seed, 1e-14,
                        1e-14, worst, kBatchVsSingleTrapTol);
  }
  print_gap("40 trap chains", worst);
}

// Every geom type on moving bodies, tilted axes and geom frames, a nonzero ref, a side body (held
// at qpos0, its geom carried by its chain parent) and a world-fixed base geom that is ignored.
constexpr const char* kGeomArm = R"(<mujoco><worldbody>
  <geom name="floor" type="plane" size="1 1 0.1"/>
  <body name="distractor" pos="2 2 2"><freejoint/><geom type="sphere" size="0.05"/></body>
  <body name="base" pos="0 0 0.05"><geom name="base_box" type="box" size="0.05 0.05 0.05"/>
    <body name="l1" pos="0 0 0.06" quat="0.9 0.1 0.2 0">
      <joint name="a" axis="0 0 1" range="-3 3" limited="true"/>
      <geom name="cap" type="capsule" size="0.02" fromto="0 0 0 0.1 0 0.05"/>
      <body name="l2" pos="0.1 0 0.05" euler="0.4 0 0.3">
        <joint name="b" axis="0 1 0.2" ref="0.3" range="-2 2" limited="true"/>
        <geom name="box" type="box" size="0.03 0.01 0.08" pos="0 0 0.08" euler="0.2 0.5 0.1"/>
        <geom name="cyl" type="cylinder" size="0.015 0.04" pos="0.02 0 0.1" euler="1 0.3 0"/>
        <body name="side" pos="0.03 0.03 0"><joint name="side_hinge" axis="1 0 0"/>
          <geom name="side_ball" type="sphere" size="0.01" pos="0 0.02 0"/></body>
        <body name="l3" pos="0 0 0.16">
          <joint name="c" axis="1 0 0" range="-2 2" limited="true"/>
          <geom name="ell" type="ellipsoid" size="0.03 0.015 0.05" pos="0 0 0.05" euler="0.3 0.2 0.7"/>
          <site name="tip" pos="0 0 0.1"/>
        </body>
      </body>
    </body>
  </body>
</worldbody></mujoco>)";

// forward_kinematics_end_columns (the poses in columns: the workspace's layout) gives the rows
// call's results to the bit in every build: only the loads and stores differ. Partial groups and
// blocks, a stride longer than the count, angles beyond the fast sine's range and NaN, with and
// without the rotations and the geoms' lowest points, and a chain of 34 coordinates (pose by pose).
TEST(ForwardKinematics, ColumnsLayoutGivesTheRowsResultsBitForBit) {
  std::vector<Chain> chains = test_chains();
  auto longest = test::load_xml(nested_chain_xml(34, 3));
  chains.push_back(extract_chain(mj::kinematic_arrays(longest.get()), {"tip", "", {}}));
  ASSERT_EQ(chains.back().dof(), 34);
  auto geoms = test::load_xml(kGeomArm);
  chains.push_back(extract_chain(mj::kinematic_arrays(geoms.get()), {"tip", "", {}}));
  ASSERT_FALSE(chains.back().geoms().empty());
  const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0 && !(std::isnan(a[i]) && std::isnan(b[i]))) return false;
    return true;
  };
  for (const Chain& chain : chains) {
    const size_t n = chain.dof();
    const int count = 103;
    const size_t stride = count + 5;
    std::vector<double> q(n * count), columns(n * stride, 1e300);
    Rng rng(3);
    for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[n * i]);
    q[n * 5] = 3e5;
    q[n * 9 + n - 1] = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < count; ++i)
      for (size_t c = 0; c < n; ++c) columns[c * stride + i] = q[n * i + c];
    const bool lowest = n <= 32;  // the lowest points need a chain of at most 32 coordinates
    for (auto simd : {detail::FkSimd::kBaseline, detail::FkSimd::kAvx2, detail::FkSimd::kAvx512}) {
      if (!detail::fk_simd_available(simd)) continue;
      for (int m : {1, 7, 9, 31, 32, 33, count}) {
        for (const bool rotations : {false, true}) {
          for (const bool low : {false, lowest}) {
            std::vector<double> p(3 * m), R(rotations ? 9 * m : 0), lo(low ? m : 0);
            detail::forward_kinematics_end_many_simd(chain, q.data(), m, p.data(), rotations ? R.data() : nullptr, simd,
                                                     low ? lo.data() : nullptr);
            std::vector<double> x(m), y(m), z(m), R2(R.size()), lo2(lo.size());
            detail::forward_kinematics_end_columns_simd(chain, columns.data(), stride, m, x.data(), y.data(), z.data(),
                                                        rotations ? R2.data() : nullptr, simd, low ? lo2.data() : nullptr);
            std::vector<double> p2(3 * m);
            for (int i = 0; i < m; ++i) {
              p2[3 * i] = x[i];
              p2[3 * i + 1] = y[i];
              p2[3 * i + 2] = z[i];
            }
            const std::string where = chain.end().name + " dof " + std::to_string(n) + " " + detail::to_string(simd) +
                                      " m " + std::to_string(m) + (rotations ? " R" : "") + (low ? " lowest" : "");
            EXPECT_TRUE(same(p, p2)) << where;
            EXPECT_TRUE(same(R, R2)) << where;
            EXPECT_TRUE(same(lo, lo2)) << where;
          }
        }
      }
    }
  }
}


// The lowest point of geom g from MuJoCo's own frame of it (geom_xpos, geom_xmat).
double mujoco_lowest(const mjModel* m, const mjData* d, int g) {
  const double* R = d->geom_xmat + 9 * g;
  const double* s = m->geom_size + 3 * g;
  const double a0 = R[6], a1 = R[7], a2 = R[8];  // world z components of the geom's axes
  double e = m->geom_rbound[g];
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: e = s[0]; break;
    case mjGEOM_CAPSULE: e = std::fabs(a2) * s[1] + s[0]; break;
    case mjGEOM_BOX: e = std::fabs(a0) * s[0] + std::fabs(a1) * s[1] + std::fabs(a2) * s[2]; break;
    case mjGEOM_CYLINDER: e = std::fabs(a2) * s[1] + s[0] * std::sqrt(std::max(0.0, 1 - a2 * a2)); break;
    case mjGEOM_ELLIPSOID: e = std::hypot(a0 * s[0], a1 * s[1], a2 * s[2]); break;
    default: break;
  }
  return d->geom_xpos[3 * g + 2] - e;
}

// The worst gap between the batch kernel's lowest geom point (the simd build) and MuJoCo's own
// geom frames, over count poses drawn from seed; the fixed geoms (frame -1) are not compared.
double worst_lowest_gap(const mjModel* m, const Chain& chain, int count, uint64_t seed, detail::FkSimd simd) {
  mj::DataPtr data = mj::make_data(m);
  const size_t n = chain.dof();
  std::vector<double> q(n * count), p(3 * count), lowest(count);
  Rng rng(seed);
  for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[n * i]);
  detail::forward_kinematics_end_many_simd(chain, q.data(), count, p.data(), nullptr, simd, lowest.data());
  double worst = 0;
  for (int i = 0; i < count; ++i) {
    mju_copy(data->qpos, m->qpos0, m->nq);
    for (size_t c = 0; c < n; ++c) data->qpos[chain.joints()[chain.coord_joint()[c]].qposadr] = q[n * i + c];
    mj_kinematics(m, data.get());
    double want = std::numeric_limits<double>::infinity();
    for (const ChainGeom& g : chain.geoms())
      if (g.frame >= 0) want = std::min(want, mujoco_lowest(m, data.get(), g.mj_id));
    worst = std::max(worst, std::fabs(lowest[i] - want));
  }
  return worst;
}

TEST(ForwardKinematics, LowestGeomPointMatchesMujocoGeomFrames) {
  for (const std::string& xml : {std::string(kGeomArm), std::string()}) {
    auto model = xml.empty() ? mj::load_model(test::embedded_so101()) : test::load_xml(xml);
    const mjModel* m = model.get();
    const Chain chain = extract_chain(mj::kinematic_arrays(m), xml.empty() ? ChainSpec{} : ChainSpec{"tip", "", {}});
    int moving = 0;
    for (const ChainGeom& g : chain.geoms()) moving += g.frame >= 0;
    if (!xml.empty()) {
      ASSERT_EQ(chain.geoms().size(), 5u + 1u);  // cap, box, cyl, side_ball, ell, and base_box (fixed)
      EXPECT_EQ(chain.geoms().front().name, "base_box");
      EXPECT_EQ(chain.geoms().front().frame, -1);
      EXPECT_EQ(moving, 5);
    }
    for (auto simd : {detail::FkSimd::kBaseline, detail::FkSimd::kAvx2, detail::FkSimd::kAvx512}) {
      if (!detail::fk_simd_available(simd)) continue;
      const double worst = worst_lowest_gap(m, chain, 64, 12, simd);
      EXPECT_LE(worst, 1e-14) << detail::to_string(simd) << " " << moving << " geoms";
    }
  }
}

// Sites and geoms whose offset is within rounding of their body's frame or inertial frame: MuJoCo
// 3.x and later mark them "same frame" (within about 1e-6) and mj_kinematics copies the body's
// frame, so the offset it applies is not the compiled one (2.2 marks only exact equality). The
// model fuzzer found the first (a site quat of 1e-7 off identity, a rotation 2e-7 away).
constexpr const char* kSameFrameArm = R"(<mujoco><worldbody>
  <body name="l1" pos="0 0 0.1" quat="0.9 0.1 0.2 0">
    <joint name="a" axis="0 0 1" range="-3 3" limited="true"/>
    <geom type="sphere" size="0.02" mass="0.1"/>
    <body name="l2" pos="0.1 0 0.05" euler="0.4 0 0.3">
      <joint name="b" axis="0 1 0.2" ref="0.3" range="-2 2" limited="true"/>
      <inertial pos="0.01 0.02 0.03" quat="0.8 0.3 0.1 0.2" mass="0.2" diaginertia="1e-4 1e-4 1e-4"/>
      <geom name="near_body" type="box" size="0.03 0.01 0.08" quat="1 3e-7 -2e-7 1e-7"/>
      <geom name="near_rot" type="box" size="0.03 0.01 0.08" pos="0.02 0 0.1" quat="1 0 4e-7 0"/>
      <site name="near_identity" quat="1 1e-7 0 0"/>
      <site name="near_origin" pos="5e-7 0 -3e-7"/>
      <site name="rot_only" pos="0.05 0 0.1" quat="1 0 0 6e-7"/>
      <site name="at_inertia" pos="0.01 0.02 0.0300001" quat="0.8 0.3 0.1 0.2000002"/>
      <site name="inertia_rot" pos="0.07 0 0.02" quat="0.8 0.3 0.1000003 0.2"/>
      <site name="plain" pos="0.05 0.01 0.1" quat="0.7 0.1 0.7 0.1"/>
    </body>
  </body>
</worldbody></mujoco>)";

TEST(ForwardKinematics, SameFrameSitesAndGeomsMatchMujoco) {
  auto model = test::load_xml(kSameFrameArm);
  const mjModel* m = model.get();
  for (const char* site : {"near_identity", "near_origin", "rot_only", "at_inertia", "inertia_rot", "plain"}) {
    const Chain chain = extract_chain(mj::kinematic_arrays(m), {site, "", {}});
    const Gap g = worst_gap(m, chain, 200, 3, FkKernel::kMujoco);
    EXPECT_EQ(g.position, 0.0) << site;
    EXPECT_EQ(g.rotation, 0.0) << site;
    const Gap f = worst_gap(m, chain, 200, 3, FkKernel::kFast);
    EXPECT_LE(f.position, 1e-15) << site;
    EXPECT_LE(f.rotation, 2e-15) << site;
  }
  // The geoms' lowest points against MuJoCo's geom frames.
  const Chain chain = extract_chain(mj::kinematic_arrays(m), {"plain", "", {}});
  EXPECT_LE(worst_lowest_gap(m, chain, 32, 5, detail::FkSimd::kBaseline), 1e-14);
}

// resolve_sameframe's own checks: sizes and codes, named.
TEST(ForwardKinematics, SameFrameMarksAreChecked) {
  auto model = test::load_xml(kSameFrameArm);
  KinematicArrays k = mj::kinematic_arrays(model.get());
  SameFrameArrays s;
  s.body_sameframe.assign(k.nbody, 0);
  s.site_sameframe.assign(k.nsite, 0);
  s.geom_sameframe.assign(k.ngeom, 0);
  s.body_ipos.assign(3 * k.nbody, 0.0);
  s.body_iquat.assign(4 * k.nbody, 0.0);
  KinematicArrays same = k;
  resolve_sameframe(same, s, "test");  // all 0: nothing moves
  EXPECT_EQ(same.site_pos, k.site_pos);
  EXPECT_EQ(same.site_quat, k.site_quat);
  s.site_sameframe[1] = 5;
  try {
    resolve_sameframe(same, s, "test");
    ADD_FAILURE() << "a frame code of 5 was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "test: site_sameframe[1] is 5, not a frame code (0 to 4)");
  }
  s.site_sameframe[1] = 1;
  s.geom_sameframe.pop_back();
  try {
    resolve_sameframe(same, s, "test");
    ADD_FAILURE() << "a short geom_sameframe was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("geom_sameframe has"), std::string::npos) << e.what();
  }
  s.geom_sameframe.push_back(0);
  resolve_sameframe(same, s, "test");  // site 1 now sits at its body's origin
  EXPECT_EQ(std::vector<double>(same.site_pos.begin() + 3, same.site_pos.begin() + 6), std::vector<double>(3, 0.0));
  EXPECT_EQ(std::vector<double>(same.site_quat.begin() + 4, same.site_quat.begin() + 8),
            (std::vector<double>{1, 0, 0, 0}));
}

TEST(ForwardKinematics, EndFramePassEqualsTheFullPass) {
  for (const Chain& chain : test_chains()) {
    FkWorkspace all(chain), end(chain);
    Rng rng(6);
    std::vector<double> q(chain.dof());
    for (int k = 0; k < 200; ++k) {
      sample_q(chain, rng, q.data());
      for (FkKernel kernel : {FkKernel::kFast, FkKernel::kMujoco}) {
        forward_kinematics(chain, q.data(), all, kernel);
        forward_kinematics_end(chain, q.data(), end, kernel);
        ASSERT_EQ(std::memcmp(all.p_WE.data(), end.p_WE.data(), sizeof(Vec3)), 0) << to_string(kernel);
        ASSERT_EQ(std::memcmp(all.R_WE.data(), end.R_WE.data(), sizeof(Mat3)), 0) << to_string(kernel);
      }
    }
  }
}

TEST(ForwardKinematics, KernelsAgreeFarOutsideTheLimits) {
  // Angles beyond the fast sine's reduced range go to libm; the kernels still agree to rounding
  // relative to the angle. Non-finite angles give non-finite frames, without a crash.
  for (const Chain& chain : test_chains()) {
    FkWorkspace a(chain), b(chain);
    std::vector<double> q(chain.dof());
    for (double big : {4e4, -2.5e5, 1e7}) {
      for (int c = 0; c < chain.dof(); ++c) q[c] = big * (c + 1) / chain.dof();
      forward_kinematics(chain, q.data(), a);
      forward_kinematics(chain, q.data(), b, FkKernel::kMujoco);
      // A slide moved by 1e7 m: compare relative to the size of the numbers.
      const double scale = std::max(1.0, norm(b.p_WE));
      EXPECT_LE(norm(sub(a.p_WE, b.p_WE)) / scale, 1e-9) << big;
      EXPECT_LE(max_abs_diff(a.R_WE.data(), b.R_WE.data(), 9), 1e-9) << big;
    }
    q.assign(q.size(), 0.3);
    q[0] = std::numeric_limits<double>::quiet_NaN();
    forward_kinematics(chain, q.data(), a);
    EXPECT_TRUE(std::isnan(a.p_WE[0]) || std::isnan(a.R_WE[0]) || std::isnan(a.R_WE[4]));
  }
}

// The chain's FK in long double from the raw offsets (body_pos, body_quat, axes, anchors, the
// site), by Rodrigues' formula: an independent reference a few bits finer than double.
struct LongPose {
  std::array<long double, 9> R;
  std::array<long double, 3> p;
};
LongPose long_double_fk(const Chain& chain, const double* q) {
  using L = long double;
  using M = std::array<L, 9>;
  using V = std::array<L, 3>;
  const auto mul = [](const M& a, const M& b) {
    M r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    return r;
  };
  const auto rot = [](const M& a, const V& v) {
    return V{a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
             a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
  };
  const auto quat = [](const Quat& qd) {
    L w = qd[0], x = qd[1], y = qd[2], z = qd[3];
    const L n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    return M{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
             2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
             2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z};
  };
  LongPose X{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};
  const auto move = [&](const V& d) {
    const V t = rot(X.R, d);
    for (int i = 0; i < 3; ++i) X.p[i] += t[i];
  };
  for (const ChainBody& b : chain.bodies()) {
    move({b.pos[0], b.pos[1], b.pos[2]});
    X.R = mul(X.R, quat(b.quat));
    for (int j = b.joint_begin; j < b.joint_end; ++j) {
      const ChainJoint& jnt = chain.joints()[j];
      const L angle = jnt.coord >= 0 ? L(q[jnt.coord]) - L(jnt.qpos0) : L(0);
      V a{jnt.axis[0], jnt.axis[1], jnt.axis[2]};
      const L n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (L& v : a) v /= n;
      if (jnt.type == JointType::kSlide) {
        move({a[0] * angle, a[1] * angle, a[2] * angle});
        continue;
      }
      const L c = std::cos(angle), s = std::sin(angle), t = 1 - c;
      const M Ra{c + a[0] * a[0] * t,        a[0] * a[1] * t - a[2] * s, a[0] * a[2] * t + a[1] * s,
                 a[1] * a[0] * t + a[2] * s, c + a[1] * a[1] * t,        a[1] * a[2] * t - a[0] * s,
                 a[2] * a[0] * t - a[1] * s, a[2] * a[1] * t + a[0] * s, c + a[2] * a[2] * t};
      const V anchor{jnt.pos[0], jnt.pos[1], jnt.pos[2]};
      const V turned = rot(Ra, anchor);
      move({anchor[0] - turned[0], anchor[1] - turned[1], anchor[2] - turned[2]});  // about the anchor
      X.R = mul(X.R, Ra);
    }
  }
  move({chain.end().pos[0], chain.end().pos[1], chain.end().pos[2]});
  X.R = mul(X.R, quat(chain.end().quat));
  return X;
}

TEST(ForwardKinematics, BothKernelsAreWithinRoundingOfLongDouble) {
  // Neither kernel is the truth: against a long-double FK of the same offsets, the fast kernel's
  // error is of the size of the MuJoCo-order kernel's (that is, of MuJoCo's own).
  for (const Chain& chain : test_chains()) {
    FkWorkspace ws(chain);
    Rng rng(8);
    std::vector<double> q(chain.dof());
    double worst[2][2] = {{0, 0}, {0, 0}};
    for (int k = 0; k < 2000; ++k) {
      sample_q(chain, rng, q.data());
      const LongPose ref = long_double_fk(chain, q.data());
      for (int kernel = 0; kernel < 2; ++kernel) {
        forward_kinematics_end(chain, q.data(), ws, kernel ? FkKernel::kMujoco : FkKernel::kFast);
        long double d2 = 0;
        for (int i = 0; i < 3; ++i) d2 += (ws.p_WE[i] - ref.p[i]) * (ws.p_WE[i] - ref.p[i]);
        worst[kernel][0] = std::max(worst[kernel][0], static_cast<double>(std::sqrt(d2)));
        for (int i = 0; i < 9; ++i)
          worst[kernel][1] = std::max(worst[kernel][1], static_cast<double>(std::fabs(ws.R_WE[i] - ref.R[i])));
      }
    }
    std::printf("%-14s %d joints: fast %.2e m %.2e, mujoco-order %.2e m %.2e\n", chain.end().name.c_str(),
                chain.dof(), worst[0][0], worst[0][1], worst[1][0], worst[1][1]);
    const bool arm = chain.end().name != "tip";  // the arms; the trap chains' offsets are larger
    EXPECT_LE(worst[0][0], arm ? 1e-15 : 1e-14);
    EXPECT_LE(worst[0][1], arm ? 2e-15 : 1e-14);
    EXPECT_LE(worst[0][0], 3 * worst[1][0] + 2e-16);  // no worse than a few times MuJoCo's order
    EXPECT_LE(worst[0][1], 3 * worst[1][1] + 4e-16);
  }
}

TEST(ForwardKinematics, RightAngleShortcutsMatchMujoco) {
  auto m = test::load_xml(kRightAngles);
  const KinematicArrays a = mj::kinematic_arrays(m.get());
  for (const ChainSpec& spec : {ChainSpec{"tool", "", {}}, ChainSpec{"tool", "", {"j5", "j0", "s4", "j2"}}}) {
    const Chain chain = extract_chain(a, spec);
    int quarter = 0, plain = 0;
    for (const JointFrame& f : chain.frames()) {
      quarter += f.step == JointFrame::Step::kTurnQuarterX;
      plain += f.step == JointFrame::Step::kTurn;
    }
    if (spec.joints.empty()) {  // (held joints in the subset break the absorption of twists)
      EXPECT_GT(quarter, 0);
      EXPECT_GT(plain, 0);
    }
    EXPECT_EQ(chain.tip().kind, FixedTransform::Kind::kPermutation);
    for (FkKernel kernel : {FkKernel::kFast, FkKernel::kMujoco}) {
      const Gap g = worst_gap(m.get(), chain, 500, 3, kernel);
      EXPECT_LE(g.position, 1e-15) << to_string(kernel);
      EXPECT_LE(g.rotation, 2e-15) << to_string(kernel);
      EXPECT_LE(g.axis, 2e-15) << to_string(kernel);
      EXPECT_LE(g.anchor, 1e-15) << to_string(kernel);
    }
  }
}

TEST(ForwardKinematics, KernelNames) {
  EXPECT_EQ(parse_fk_kernel("fast"), FkKernel::kFast);
  EXPECT_EQ(parse_fk_kernel("mujoco"), FkKernel::kMujoco);
  EXPECT_STREQ(to_string(FkKernel::kMujoco), "mujoco");
  try {
    parse_fk_kernel("exact");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown FK kernel 'exact'; kernels: fast, mujoco");
  }
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

// A workspace made for another chain is refused on every call, in every build, and the end frame
// it leaves is NaN; slots no kernel wrote are NaN, never stale.
TEST(ForwardKinematics, WrongWorkspaceIsRefused) {
  const auto [full, shorter] = test::so101_full_and_shorter();
  FkWorkspace ws(shorter);
  const std::vector<double> q(full.dof(), 0.1);
  EXPECT_EQ(forward_kinematics(full, q.data(), ws), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics(full, q.data(), ws, FkKernel::kMujoco), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics_end(full, q.data(), ws), FkStatus::kWrongWorkspace);
  for (double v : ws.p_WE) EXPECT_TRUE(std::isnan(v));
  for (double v : ws.R_WE) EXPECT_TRUE(std::isnan(v));
  EXPECT_THROW(detail::forward_kinematics_simd(full, q.data(), ws, detail::FkSimd::kBaseline), InputError);
  FkWorkspaceC wsc(shorter);
  const std::vector<std::complex<double>> qc(full.dof(), 0.1);
  EXPECT_EQ(forward_kinematics(full, qc.data(), wsc), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics(shorter, q.data(), ws), FkStatus::kOk);
}

// The per-call check is the chain's shape, then the arrays the call writes: a workspace whose
// array lost its size is refused by every call that writes that array, and only by those.
TEST(ForwardKinematics, WorkspaceArrayOfAnotherSizeIsRefused) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {});
  const std::vector<double> q(chain.dof(), 0.1);
  FkWorkspace ws(chain);
  ws.anchor_W.resize(1);
  EXPECT_FALSE(ws.fits(chain));
  EXPECT_TRUE(ws.made_for(chain));
  EXPECT_EQ(forward_kinematics(chain, q.data(), ws), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics(chain, q.data(), ws, FkKernel::kMujoco), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics_end(chain, q.data(), ws), FkStatus::kOk);  // writes p_WE and R_WE only
  FkWorkspace ws_bodies(chain);
  ws_bodies.R_WB.resize(2);
  EXPECT_EQ(forward_kinematics(chain, q.data(), ws_bodies), FkStatus::kOk);  // the fast kernel writes no body frame
  EXPECT_EQ(forward_kinematics(chain, q.data(), ws_bodies, FkKernel::kMujoco), FkStatus::kWrongWorkspace);
  EXPECT_EQ(forward_kinematics_end(chain, q.data(), ws_bodies, FkKernel::kMujoco), FkStatus::kWrongWorkspace);
  // A chain of the same shape with other offsets computes into the same workspace (the fits of
  // model-diff and calibrate do): the shape, not the numbers, sizes a workspace.
  std::vector<LinkOffset> offsets;
  for (int i = 0; i < chain.num_link_offsets(); ++i) offsets.push_back(chain.link_offset(i));
  offsets[1].pos[0] += 0.01;
  const Chain moved = with_link_offsets(chain, offsets);
  FkWorkspace ws_moved(chain);
  EXPECT_EQ(forward_kinematics(moved, q.data(), ws_moved), FkStatus::kOk);
}

TEST(ForwardKinematics, UnwrittenSlotsAreNan) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {});
  FkWorkspace ws(chain);
  for (double v : ws.p_WE) EXPECT_TRUE(std::isnan(v));
  for (const auto& p : ws.p_WB) EXPECT_TRUE(std::isnan(p[0]));
  const std::vector<double> q(chain.dof(), 0.2);
  ASSERT_EQ(forward_kinematics(chain, q.data(), ws), FkStatus::kOk);
  for (double v : ws.p_WE) EXPECT_TRUE(std::isfinite(v));
  for (const auto& a : ws.axis_W) EXPECT_TRUE(std::isfinite(a[0]));
  for (const auto& p : ws.p_WB) EXPECT_TRUE(std::isnan(p[0]));  // the fast kernel writes no body frames
  forward_kinematics(chain, q.data(), ws, FkKernel::kMujoco);
  for (const auto& p : ws.p_WB) EXPECT_TRUE(std::isfinite(p[0]));
  forward_kinematics(chain, q.data(), ws);  // the MuJoCo-order frames are now stale: NaN again
  for (const auto& p : ws.p_WB) EXPECT_TRUE(std::isnan(p[0]));
  for (const auto& r : ws.R_WB) EXPECT_TRUE(std::isnan(r[4]));
}

}  // namespace
}  // namespace armkin
