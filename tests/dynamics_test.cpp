// armkin's recursive Newton-Euler against MuJoCo's mj_rne, on the SO-101, arm6, a UR5e-like and a
// Panda-like arm and random trap chains with inertial traps, and against finite differences of
// the potential energy. Two kinds of tolerance, never mixed: "matches MuJoCo" is relative to
// max(1 N m, the pose's largest torque), 1e-12 for gravity and 1e-11 with velocities and
// accelerations; "matches finite differences" is 1e-6 of the same scale.
#include "armkin/dynamics.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "armkin/error.hpp"
#include "armkin/mjcf_text.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "error_of.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

constexpr double kGravityTol = 1e-12;  // relative, matches mj_rne at rest
constexpr double kRneTol = 1e-11;      // relative, matches mj_rne in motion
constexpr double kFdTol = 1e-6;        // relative, matches a central difference

ChainSpec to_site(const std::string& site) {
  ChainSpec spec;
  spec.site = site;
  return spec;
}

double scale_of(const std::vector<double>& tau) {
  double s = 1;
  for (double t : tau) s = std::max(s, std::abs(t));
  return s;
}

double relative_gap(const std::vector<double>& a, const std::vector<double>& b) {
  double g = 0;
  for (size_t i = 0; i < a.size(); ++i) g = std::max(g, std::abs(a[i] - b[i]));
  return g / scale_of(b);
}

struct Worst {
  double gravity = 0, rne = 0;
};

// The worst relative gaps to mj_rne over random poses, velocities and accelerations.
Worst worst_against_mujoco(const mjModel* m, const ChainSpec& spec, int poses, uint64_t seed) {
  const Chain chain = extract_chain(mj::kinematic_arrays(m), spec);
  auto d = mj::make_data(m);
  DynamicsWorkspace ws(chain);
  const int n = chain.dof();
  std::vector<double> q(n), qd(n), qdd(n), ours(n), theirs(n);
  Rng rng(seed);
  Worst w;
  for (int k = 0; k < poses; ++k) {
    sample_q(chain, rng, q.data());
    for (int c = 0; c < n; ++c) {
      qd[c] = rng.uniform(-3, 3);
      qdd[c] = rng.uniform(-10, 10);
    }
    gravity_torques(chain, ws, q.data(), ours.data());
    mj::reference_rne(m, d.get(), chain, q.data(), nullptr, nullptr, theirs.data());
    w.gravity = std::max(w.gravity, relative_gap(ours, theirs));
    inverse_dynamics(chain, ws, q.data(), qd.data(), qdd.data(), ours.data());
    mj::reference_rne(m, d.get(), chain, q.data(), qd.data(), qdd.data(), theirs.data());
    w.rne = std::max(w.rne, relative_gap(ours, theirs));
  }
  EXPECT_EQ(mj::warning_count(d.get()), 0);
  return w;
}

void expect_matches(const std::string& xml_or_path, const ChainSpec& spec, bool is_path, const std::string& what,
                    int poses = 500) {
  const mj::ModelPtr m = is_path ? mj::load_model(xml_or_path) : test::load_xml(xml_or_path);
  const Worst w = worst_against_mujoco(m.get(), spec, poses, 1);
  EXPECT_LE(w.gravity, kGravityTol) << what;
  EXPECT_LE(w.rne, kRneTol) << what;
}

// A six-joint industrial arm with the UR5e's published link lengths and masses (inertias
// diagonal about offset centres), gravity along -z.
const char* kUr5eLike = R"(<mujoco model="ur5e-like">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <inertial pos="0 0 0" mass="4" diaginertia="0.00443 0.00443 0.0072"/>
      <body name="shoulder_link" pos="0 0 0.163">
        <inertial pos="0 0 0" mass="3.761" diaginertia="0.0102675 0.0102675 0.00666"/>
        <joint name="shoulder_pan" axis="0 0 1" range="-6.28 6.28"/>
        <body name="upper_arm_link" pos="0 0.138 0" quat="0.7071068 0 0.7071068 0">
          <inertial pos="0 0 0.2125" mass="8.058" diaginertia="0.133886 0.133886 0.0151074"/>
          <joint name="shoulder_lift" axis="0 1 0" range="-6.28 6.28"/>
          <body name="forearm_link" pos="0 -0.131 0.425">
            <inertial pos="0 0 0.196" mass="2.846" diaginertia="0.0311796 0.0311796 0.004095"/>
            <joint name="elbow" axis="0 1 0" range="-3.14 3.14"/>
            <body name="wrist_1_link" pos="0 0 0.392" quat="0.7071068 0 0.7071068 0">
              <inertial pos="0 0.127 0" mass="1.37" diaginertia="0.0025599 0.0025599 0.0021942"/>
              <joint name="wrist_1" axis="0 1 0" range="-6.28 6.28"/>
              <body name="wrist_2_link" pos="0 0.127 0">
                <inertial pos="0 0 0.1" mass="1.3" diaginertia="0.0025599 0.0025599 0.0021942"/>
                <joint name="wrist_2" axis="0 0 1" range="-6.28 6.28"/>
                <body name="wrist_3_link" pos="0 0 0.1">
                  <inertial pos="0 0.0771 0" quat="0.7071068 0.7071068 0 0" mass="0.365" diaginertia="0.000991 0.000991 0.000185"/>
                  <joint name="wrist_3" axis="0 1 0" range="-6.28 6.28"/>
                  <site name="attachment_site" pos="0 0.1 0" quat="-0.7071068 0.7071068 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

// A seven-joint arm with the Panda's kinematics (modified DH, alternating quarter turns), full
// inertia tensors, and a two-finger hand past the end frame whose fingers slide: the hand and
// its fingers (held at qpos0) are loads on link 7.
const char* kPandaLike = R"(<mujoco model="panda-like">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="link0">
      <inertial pos="-0.041 -0.0001 0.05" mass="0.63" diaginertia="0.0031 0.0042 0.0043"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0.0034 0.0025 -0.0737" mass="4.97" fullinertia="0.7034 0.7068 0.0091 -1.4e-05 0.00068 0.00192"/>
        <joint name="joint1" axis="0 0 1" range="-2.9 2.9"/>
        <body name="link2" quat="1 -1 0 0">
          <inertial pos="-0.0039 -0.0293 -0.0045" mass="0.647" fullinertia="0.008 0.0282 0.0284 -0.00039 0.00102 7e-05"/>
          <joint name="joint2" axis="0 0 1" range="-1.76 1.76"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial pos="0.0272 0.0392 -0.0667" mass="3.229" fullinertia="0.0372 0.0361 0.0108 -0.00048 -0.00114 -0.00128"/>
            <joint name="joint3" axis="0 0 1" range="-2.9 2.9"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial pos="-0.0530 0.1044 0.0275" mass="3.588" fullinertia="0.0259 0.0195 0.0283 0.00078 -0.00013 0.00086"/>
              <joint name="joint4" axis="0 0 1" range="-3.07 -0.07"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial pos="-0.0119 0.0417 -0.1231" mass="1.226" fullinertia="0.0356 0.0294 0.0087 -0.00021 -4e-05 2e-05"/>
                <joint name="joint5" axis="0 0 1" range="-2.9 2.9"/>
                <body name="link6" quat="1 1 0 0">
                  <inertial pos="0.0601 -0.0141 -0.0105" mass="1.666" fullinertia="0.002 0.004 0.0054 1e-05 -0.00012 3e-05"/>
                  <joint name="joint6" axis="0 0 1" range="-0.02 3.75"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial pos="0.0105 -0.0043 0.0617" mass="0.735" fullinertia="0.0125 0.01 0.0048 -4e-05 -0.00012 -7e-05"/>
                    <joint name="joint7" axis="0 0 1" range="-2.9 2.9"/>
                    <site name="flange" pos="0 0 0.107"/>
                    <body name="hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <body name="left_finger" pos="0 0 0.0584">
                        <inertial pos="0 0.01 0.02" mass="0.015" diaginertia="2.4e-06 2.3e-06 7.5e-07"/>
                        <joint name="finger_joint1" type="slide" axis="0 1 0" range="0 0.04" ref="0.01"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <inertial pos="0 0.01 0.02" mass="0.015" diaginertia="2.4e-06 2.3e-06 7.5e-07"/>
                        <joint name="finger_joint2" type="slide" axis="0 1 0" range="0 0.04"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A random chain with inertial traps, from seed: inertial frames rotated and offset from the
// body (as diaginertia with a quat, or as fullinertia), masses from 1e-9 to 5 kg, a massless
// fixed body between two joints, hinges and slides on tilted axes with refs, a branch with its own
// joint, bodies past the end site (one with a joint), and gravity along a tilted axis.
std::string inertial_trap_xml(uint64_t seed) {
  Rng rng(seed * 104729 + 3);
  const auto vec = [&](double lo, double hi) {
    return num(rng.uniform(lo, hi)) + " " + num(rng.uniform(lo, hi)) + " " + num(rng.uniform(lo, hi));
  };
  const auto quat = [&] { return num(rng.uniform(0.2, 1)) + " " + vec(-1, 1); };
  std::ostringstream x;
  x << "<mujoco model=\"inertial-trap" << seed << "\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option gravity=\"" << vec(-6, 6) << "\"/>\n  <worldbody>\n"
    << "    <body name=\"distractor\" pos=\"1 1 1\"><freejoint/><geom type=\"sphere\" size=\"0.05\"/></body>\n";
  const auto inertial = [&](double mass) {
    // Principal moments that keep the triangle inequality: a + b >= c for any order.
    const double a = rng.uniform(0.5, 1), b = rng.uniform(0.5, 1), c = rng.uniform(0.5, 1);
    const double s = mass * 0.01;
    if (rng.uniform() < 0.5)
      return "<inertial pos=\"" + vec(-0.1, 0.1) + "\" quat=\"" + quat() + "\" mass=\"" + num(mass) + "\" diaginertia=\"" +
             num(s * a) + " " + num(s * b) + " " + num(s * c) + "\"/>";
    return "<inertial pos=\"" + vec(-0.1, 0.1) + "\" mass=\"" + num(mass) + "\" fullinertia=\"" + num(s * 2) + " " +
           num(s * 1.5) + " " + num(s * 1.8) + " " + num(s * 0.1 * a) + " " + num(-s * 0.2 * b) + " " + num(s * 0.05 * c) + "\"/>";
  };
  const int nbodies = 3 + static_cast<int>(rng.uniform(0, 3.999));
  int depth = 0, jid = 0;
  const auto pad = [&] { return std::string(4 + 2 * depth, ' '); };
  for (int b = 0; b < nbodies; ++b) {
    x << pad() << "<body name=\"link" << b << "\" pos=\"" << vec(-0.2, 0.2) << "\" quat=\"" << quat() << "\">\n";
    ++depth;
    const double mass = b == 1 ? 1e-9 : rng.uniform(0.05, 5);
    // Link 2 is massless and has no joint (MuJoCo refuses a massless moving body): the load of
    // the joint before it is all in the bodies around it.
    if (b != 2) x << pad() << inertial(mass) << "\n";
    const int nj = b == 0 ? 1 : b == 2 ? 0 : static_cast<int>(rng.uniform(1, 2.999));
    for (int k = 0; k < nj; ++k) {
      const bool slide = rng.uniform() < 0.3;
      x << pad() << "<joint name=\"j" << jid++ << "\" type=\"" << (slide ? "slide" : "hinge") << "\" axis=\""
        << vec(-1, 1) << "\" pos=\"" << vec(-0.05, 0.05) << "\" ref=\"" << num(rng.uniform(-0.5, 0.5) * (slide ? 0.1 : 1))
        << "\" range=\"" << (slide ? "-0.2 0.2" : "-2.5 2.5") << "\"/>\n";
    }
    if (b == 1)
      x << pad() << "<body name=\"side\" pos=\"0.1 0 0\"><joint name=\"side_hinge\" axis=\"0 1 0\"/>"
        << inertial(0.7) << "</body>\n";
  }
  x << pad() << "<site name=\"tip\" pos=\"" << vec(-0.1, 0.1) << "\" quat=\"" << quat() << "\"/>\n";
  // Past the end frame: a fixed gripper body and a jaw on its own slide, both loads.
  x << pad() << "<body name=\"gripper\" pos=\"" << vec(-0.05, 0.05) << "\">" << inertial(0.4) << "\n"
    << pad() << "  <body name=\"jaw\" pos=\"0.02 0 0\"><joint name=\"jaw\" type=\"slide\" axis=\"1 0 0\" ref=\"0.01\"/>"
    << inertial(0.05) << "</body>\n" << pad() << "</body>\n";
  for (; depth > 0; --depth) x << std::string(2 + 2 * depth, ' ') << "</body>\n";
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

TEST(Dynamics, So101MatchesMjRne) {
  expect_matches(test::embedded_so101(), {}, true, "so101", 2000);
  // The upper arm as end frame: the bodies past it (wrist, gripper, jaw) are loads.
  ChainSpec upper;
  upper.body = "upper_arm";
  expect_matches(test::embedded_so101(), upper, true, "so101 to upper_arm");
  // A subset of the joints as coordinates: the rest held at qpos0.
  ChainSpec some;
  some.joints = {"elbow_flex", "shoulder_lift"};
  expect_matches(test::embedded_so101(), some, true, "so101 two coordinates");
}

TEST(Dynamics, IndustrialArmsMatchMjRne) {
  expect_matches(test::arm6(), to_site("tool"), true, "arm6");
  expect_matches(kUr5eLike, to_site("attachment_site"), false, "ur5e-like", 1000);
  expect_matches(kPandaLike, to_site("flange"), false, "panda-like", 1000);
}

TEST(Dynamics, TrapChainsMatchMjRne) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    expect_matches(test::trap_model_xml(seed), to_site("tip"), false, "trap " + std::to_string(seed), 100);
    expect_matches(inertial_trap_xml(seed), to_site("tip"), false, "inertial trap " + std::to_string(seed), 100);
  }
}

TEST(Dynamics, DisabledGravityIsZero) {
  std::string xml = kUr5eLike;
  xml.replace(xml.find("<worldbody>"), 11, "<option><flag gravity=\"disable\"/></option><worldbody>");
  const mj::ModelPtr m = test::load_xml(xml);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), to_site("attachment_site"));
  DynamicsWorkspace ws(chain);
  std::vector<double> q(chain.dof(), 0.3), tau(chain.dof(), 1.0);
  gravity_torques(chain, ws, q.data(), tau.data());
  for (double t : tau) EXPECT_EQ(t, 0.0);
  const Worst w = worst_against_mujoco(m.get(), to_site("attachment_site"), 200, 3);
  EXPECT_LE(w.rne, kRneTol);
}

// The gravity pass (subtree masses and first moments summed at extraction) and the moving pass at
// zero velocity and acceleration are two computations of one thing: they agree on every arm kind,
// and on a chain whose link offsets were changed after extraction (the sums must follow them).
TEST(Dynamics, GravityPassAgreesWithTheMovingPassAfterNewLinkOffsets) {
  const auto agree = [](const Chain& chain, const std::string& what) {
    DynamicsWorkspace ws(chain);
    const int n = chain.dof();
    std::vector<double> q(n), at_rest(n), gravity(n);
    Rng rng(11);
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
      sample_q(chain, rng, q.data());
      inverse_dynamics(chain, ws, q.data(), nullptr, nullptr, at_rest.data());
      gravity_torques(chain, ws, q.data(), gravity.data());
      worst = std::max(worst, relative_gap(gravity, at_rest));
    }
    EXPECT_LE(worst, kGravityTol) << what;
    EXPECT_GT(scale_of(gravity), 0) << what;
  };
  const mj::ModelPtr so101 = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(so101.get()), {});
  agree(chain, "so101");
  std::vector<LinkOffset> offsets;
  for (int i = 0; i < chain.num_link_offsets(); ++i) {
    LinkOffset o = chain.link_offset(i);
    for (double& x : o.pos) x *= 1.3;
    offsets.push_back(o);
  }
  const Chain longer = with_link_offsets(chain, offsets);
  agree(longer, "so101, link offsets 1.3 times as long");
  // The new offsets move the loads' frames: the torques are not the original chain's.
  DynamicsWorkspace ws(chain), ws_longer(longer);
  std::vector<double> q(chain.dof(), 0.4), a(chain.dof()), b(chain.dof());
  gravity_torques(chain, ws, q.data(), a.data());
  gravity_torques(longer, ws_longer, q.data(), b.data());
  EXPECT_GT(relative_gap(a, b), 1e-6);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const mj::ModelPtr m = test::load_xml(inertial_trap_xml(seed));
    agree(extract_chain(mj::kinematic_arrays(m.get()), to_site("tip")), "inertial trap " + std::to_string(seed));
    const mj::ModelPtr t = test::load_xml(test::trap_model_xml(seed));
    agree(extract_chain(mj::kinematic_arrays(t.get()), to_site("tip")), "trap " + std::to_string(seed));
  }
}

// Gravity torques are the gradient of the potential energy -g . sum(m_b xipos_b) (MuJoCo's
// kinematics place the centres; mj_rne is not used), by a central difference.
TEST(Dynamics, GravityIsTheGradientOfThePotential) {
  for (const auto& [xml, site] : {std::pair{std::string(kPandaLike), "flange"}, std::pair{inertial_trap_xml(5), "tip"}}) {
    const mj::ModelPtr m = test::load_xml(xml);
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), to_site(site));
    auto d = mj::make_data(m.get());
    const auto potential = [&](const std::vector<double>& q) {
      chain_to_qpos(chain, m->qpos0, m->nq, q.data(), d->qpos);
      mj_kinematics(m.get(), d.get());
      double v = 0;
      for (int b = 1; b < m->nbody; ++b)
        for (int i = 0; i < 3; ++i) v -= m->body_mass[b] * chain.gravity()[i] * d->xipos[3 * b + i];
      return v;
    };
    DynamicsWorkspace ws(chain);
    Rng rng(9);
    const int n = chain.dof();
    std::vector<double> q(n), tau(n), fd(n);
    for (int k = 0; k < 20; ++k) {
      sample_q(chain, rng, q.data());
      gravity_torques(chain, ws, q.data(), tau.data());
      const double h = 1e-6;
      for (int c = 0; c < n; ++c) {
        std::vector<double> a = q, b = q;
        a[c] += h;
        b[c] -= h;
        fd[c] = (potential(a) - potential(b)) / (2 * h);
      }
      EXPECT_LE(relative_gap(tau, fd), kFdTol) << site << " pose " << k;
    }
  }
}

// The inertial part is a symmetric mass matrix M(q) (column j: tau(q, 0, e_j) - tau(q, 0, 0)),
// positive on the diagonal; the velocity part is quadratic in qd: tau(q, 2 qd) - g = 4 (tau(q, qd) - g).
TEST(Dynamics, MassMatrixIsSymmetricAndVelocityTermsQuadratic) {
  const mj::ModelPtr m = test::load_xml(kPandaLike);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), to_site("flange"));
  DynamicsWorkspace ws(chain);
  const int n = chain.dof();
  std::vector<double> q(n), g(n), col(n), M(n * n), qd(n), qd2(n), t1(n), t2(n), e(n, 0.0);
  Rng rng(4);
  sample_q(chain, rng, q.data());
  gravity_torques(chain, ws, q.data(), g.data());
  for (int j = 0; j < n; ++j) {
    e.assign(n, 0.0);
    e[j] = 1;
    inverse_dynamics(chain, ws, q.data(), nullptr, e.data(), col.data());
    for (int i = 0; i < n; ++i) M[i * n + j] = col[i] - g[i];
  }
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(M[i * n + i], 0);
    for (int j = 0; j < i; ++j) EXPECT_NEAR(M[i * n + j], M[j * n + i], 1e-13 * scale_of(M));
  }
  for (int c = 0; c < n; ++c) {
    qd[c] = rng.uniform(-2, 2);
    qd2[c] = 2 * qd[c];
  }
  inverse_dynamics(chain, ws, q.data(), qd.data(), nullptr, t1.data());
  inverse_dynamics(chain, ws, q.data(), qd2.data(), nullptr, t2.data());
  for (int c = 0; c < n; ++c) EXPECT_NEAR(t2[c] - g[c], 4 * (t1[c] - g[c]), 1e-12 * scale_of(t2));
}

TEST(Dynamics, ArmatureIsItsOwnTerm) {
  std::string xml = kUr5eLike;
  xml.replace(xml.find("name=\"elbow\""), 12, "name=\"elbow\" armature=\"0.25\"");
  const mj::ModelPtr m = test::load_xml(xml);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), to_site("attachment_site"));
  std::vector<double> qdd(chain.dof(), 2.0), tau(chain.dof());
  armature_torques(chain, qdd.data(), tau.data());
  for (int c = 0; c < chain.dof(); ++c) EXPECT_EQ(tau[c], chain.coord_names()[c] == "elbow" ? 0.5 : 0.0);
  // mj_rne leaves armature out, and so does inverse_dynamics.
  const Worst w = worst_against_mujoco(m.get(), to_site("attachment_site"), 100, 2);
  EXPECT_LE(w.rne, kRneTol);
}

TEST(Dynamics, RefusesBadMassProperties) {
  const mj::ModelPtr m = test::load_xml(kUr5eLike);
  const KinematicArrays good = mj::kinematic_arrays(m.get());
  const int fore = 4;  // forearm_link
  ASSERT_EQ(good.body_names[fore], "forearm_link");
  const double nan = std::nan(""), inf = INFINITY;
  struct Case {
    std::vector<double> KinematicArrays::*field;
    int index;
    double value;
    const char* message;
  } cases[] = {
      {&KinematicArrays::body_mass, fore, -1, "body 'forearm_link' mass is negative or not finite"},
      {&KinematicArrays::body_mass, fore, nan, "body 'forearm_link' mass is negative or not finite"},
      {&KinematicArrays::body_mass, fore, inf, "body 'forearm_link' mass is negative or not finite"},
      {&KinematicArrays::body_inertia, 3 * fore + 1, -1e-3, "body 'forearm_link' inertia is negative or not finite"},
      {&KinematicArrays::body_inertia, 3 * fore, nan, "body 'forearm_link' inertia is negative or not finite"},
      {&KinematicArrays::body_inertia, 3 * fore + 2, 1.0,
       "body 'forearm_link' inertia breaks the triangle inequality (each principal moment at most the sum of the other two)"},
      {&KinematicArrays::body_inertia, 3 * fore, 0.07,
       "body 'forearm_link' inertia breaks the triangle inequality (each principal moment at most the sum of the other two)"},
      {&KinematicArrays::body_mass, fore, 1e7, "body 'forearm_link' mass or inertia is too large (above 1e6 kg or kg m^2)"},
      {&KinematicArrays::body_ipos, 3 * fore, nan, "body 'forearm_link' ipos is not finite"},
      {&KinematicArrays::body_iquat, 4 * fore, 3, "body 'forearm_link' iquat is not of unit length"},
      {&KinematicArrays::dof_armature, 2, -0.1, "joint 'elbow' armature is negative or not finite"},
  };
  for (const Case& c : cases) {
    KinematicArrays bad = good;
    (bad.*c.field)[c.index] = c.value;
    EXPECT_EQ(test::error_of([&] { extract_chain(bad, to_site("attachment_site")); }), c.message);
  }
  // Non-finite gravity, and a field of the wrong size.
  KinematicArrays g = good;
  g.gravity[2] = nan;
  EXPECT_THROW(extract_chain(g, to_site("attachment_site")), InputError);
  KinematicArrays shortened = good;
  shortened.body_inertia.pop_back();
  EXPECT_THROW(extract_chain(shortened, to_site("attachment_site")), InputError);
  // The base, which the chain does not move, may be anything (MuJoCo ignores it too).
  KinematicArrays base = good;
  base.body_mass[1] = 0;
  EXPECT_NO_THROW(extract_chain(base, to_site("attachment_site")));
}

TEST(Dynamics, ChainWithoutMassesRefusesDynamics) {
  const KinematicArrays text = read_mjcf_text(test::arm6());
  ASSERT_FALSE(text.has_inertia());
  const Chain chain = extract_chain(text, to_site("tool"));
  DynamicsWorkspace ws(chain);
  std::vector<double> q(chain.dof()), tau(chain.dof());
  EXPECT_THROW(gravity_torques(chain, ws, q.data(), tau.data()), InputError);
}

TEST(Dynamics, RefusesAWorkspaceOfAnotherChain) {
  const mj::ModelPtr m = mj::load_model(test::embedded_so101());
  const KinematicArrays a = mj::kinematic_arrays(m.get());
  const Chain full = extract_chain(a, {});
  ChainSpec upper;
  upper.body = "upper_arm";
  const Chain part = extract_chain(a, upper);
  DynamicsWorkspace ws(part);
  std::vector<double> q(full.dof()), tau(full.dof());
  EXPECT_THROW(gravity_torques(full, ws, q.data(), tau.data()), InputError);
}

}  // namespace
}  // namespace armkin
