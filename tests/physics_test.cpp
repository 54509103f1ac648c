// Position servos, the gravity bias, settle runs and the standing-error prediction.
#include "armkin/mujoco/physics.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::mj {
namespace {

// A horizontal pendulum: one hinge about y at the origin, 0.5 kg at 0.2 m along x, a position
// servo with kp 100 and kv 5 (overdamped), no floor. Its standing error is known in closed form:
// kp dq = m g L cos(q), so the tip sags by L m g L / kp = 1.962 mm at q = 0.
constexpr const char* kPendulum = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <body name="link">
      <joint name="hinge" type="hinge" axis="0 1 0" limited="true" range="-1 1" armature="0.01"/>
      <inertial pos="0.2 0 0" mass="0.5" diaginertia="1e-4 1e-4 1e-4"/>
      <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.01" mass="0" contype="0" conaffinity="0"/>
      <site name="tip" pos="0.2 0 0"/>
    </body>
  </worldbody>
  <actuator>
    <general name="servo" joint="hinge" gainprm="100" biasprm="0 -100 -5" biastype="affine"/>
  </actuator>
</mujoco>)";

struct Loaded {
  ModelPtr model;
  Chain chain;
};

Loaded load(const std::string& xml, const std::string& site) {
  Loaded l;
  l.model = test::load_xml(xml);
  ChainSpec spec;
  spec.site = site;
  l.chain = extract_chain(kinematic_arrays(l.model.get()), spec);
  return l;
}

Loaded so101() {
  Loaded l;
  l.model = load_model(test::embedded_so101());
  l.chain = extract_chain(kinematic_arrays(l.model.get()), ChainSpec{});
  return l;
}

TEST(Servos, EmbeddedSo101HasTheSts3215OnEveryArmJoint) {
  const Loaded a = so101();
  const Servos s = find_servos(a.model.get(), a.chain);
  ASSERT_EQ(s.actuator.size(), 5u);
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(s.kp[c], 998.22);
    EXPECT_EQ(s.kv[c], 2.731);
    EXPECT_EQ(s.frictionloss[c], 0.052);
    EXPECT_EQ(s.force_limit[c], 2.94);
    // The actuators carry the joints' names in this model.
    EXPECT_STREQ(mj_id2name(a.model.get(), mjOBJ_ACTUATOR, s.actuator[c]), a.chain.coord_names()[c].c_str());
  }
}

TEST(Servos, MissingServosAreNamed) {
  // j1 has a motor (no position feedback), j2 nothing, j3 a servo.
  const Loaded a = load(R"(
<mujoco>
  <worldbody>
    <body><joint name="j1" axis="0 0 1"/><geom size="0.05" mass="1"/>
      <body pos="0.1 0 0"><joint name="j2" axis="0 1 0"/><geom size="0.05" mass="1"/>
        <body pos="0.1 0 0"><joint name="j3" axis="0 1 0"/><geom size="0.05" mass="1"/><site name="tip"/></body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="j1"/>
    <general joint="j3" gainprm="50" biasprm="0 -50 -1" biastype="affine"/>
  </actuator>
</mujoco>)",
                        "tip");
  try {
    find_servos(a.model.get(), a.chain);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("joints j1, j2;"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(Servos, SetKpChangesGainAndBiasAndKeepsDamping) {
  Loaded a = so101();
  Servos s = find_servos(a.model.get(), a.chain);
  set_servo_kp(a.model.get(), s, 4000);
  for (int c = 0; c < 5; ++c) {
    const int id = s.actuator[c];
    EXPECT_EQ(a.model->actuator_gainprm[mjNGAIN * id], 4000);
    EXPECT_EQ(a.model->actuator_biasprm[mjNBIAS * id + 1], -4000);
    EXPECT_EQ(a.model->actuator_biasprm[mjNBIAS * id + 2], -2.731);
    EXPECT_EQ(s.kp[c], 4000);
  }
  // The gripper servo (off the chain) is untouched, and the result is still a servo.
  const int gripper = mj_name2id(a.model.get(), mjOBJ_ACTUATOR, "gripper");
  EXPECT_EQ(a.model->actuator_gainprm[mjNGAIN * gripper], 998.22);
  EXPECT_EQ(find_servos(a.model.get(), a.chain).kp[0], 4000);
  EXPECT_THROW(set_servo_kp(a.model.get(), s, 0), InputError);
  EXPECT_THROW(set_servo_kp(a.model.get(), s, -1), InputError);
  EXPECT_THROW(set_servo_kp(a.model.get(), s, std::nan("")), InputError);
  EXPECT_THROW(set_servo_kp(a.model.get(), s, INFINITY), InputError);
}

TEST(Servos, CopyModelIsIndependent) {
  Loaded a = so101();
  ModelPtr copy = copy_model(a.model.get());
  Servos s = find_servos(copy.get(), a.chain);
  set_servo_kp(copy.get(), s, 2000);
  EXPECT_EQ(find_servos(a.model.get(), a.chain).kp[0], 998.22);
  EXPECT_EQ(find_servos(copy.get(), a.chain).kp[0], 2000);
}

// gravity_bias must be qfrc_bias at rest, which MuJoCo computes by mj_rne at qvel = 0.
void expect_gravity_matches_rne(const mjModel* m, uint64_t seed) {
  DataPtr d = make_data(m);
  Rng rng(seed);
  std::vector<double> g(m->nv);
  for (int k = 0; k < 20; ++k) {
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)
        d->qpos[m->jnt_qposadr[j]] += rng.uniform(-1, 1);
    }
    mju_zero(d->qvel, m->nv);
    mj_forward(m, d.get());
    gravity_bias(m, d.get(), g.data());
    double scale = 1;
    for (int i = 0; i < m->nv; ++i) scale = std::max(scale, std::abs(d->qfrc_bias[i]));
    for (int i = 0; i < m->nv; ++i) EXPECT_NEAR(g[i], d->qfrc_bias[i], 1e-14 * scale) << "dof " << i;
  }
}

TEST(GravityBias, MatchesQfrcBiasAtRestOnTheSo101) {
  const Loaded a = so101();
  expect_gravity_matches_rne(a.model.get(), 3);
}

TEST(GravityBias, MatchesQfrcBiasAtRestOnTrapChains) {
  // Trap chains have a free distractor body, slides, tilted axes and a side branch.
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const ModelPtr m = test::load_xml(test::trap_model_xml(seed, 3));
    expect_gravity_matches_rne(m.get(), seed);
  }
}

TEST(GravityBias, PendulumClosedForm) {
  const Loaded a = load(kPendulum, "tip");
  DataPtr d = make_data(a.model.get());
  d->qpos[0] = 0.3;
  mj_forward(a.model.get(), d.get());
  double g = 0;
  gravity_bias(a.model.get(), d.get(), &g);
  // +q turns the +x arm towards -z, so gravity drives +q and the bias (what holds it) is -m g L cos q.
  EXPECT_NEAR(g, -0.5 * 9.81 * 0.2 * std::cos(0.3), 1e-15);
}

// mj_step1 + mj_step2 (used for the gravity feed-forward) must be mj_step, implicit integrator
// included, or the two settle paths would differ by more than the feed-forward.
TEST(Settle, SplitStepIsMjStep) {
  const Loaded a = so101();
  const mjModel* m = a.model.get();
  ASSERT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  DataPtr d1 = make_data(m), d2 = make_data(m);
  for (mjData* d : {d1.get(), d2.get()}) {
    mj_resetData(m, d);
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = 0.5;
  }
  for (int k = 0; k < 200; ++k) {
    mj_step(m, d1.get());
    mj_step1(m, d2.get());
    mj_step2(m, d2.get());
  }
  EXPECT_EQ(std::memcmp(d1->qpos, d2->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(d1->qvel, d2->qvel, sizeof(mjtNum) * m->nv), 0);
}

TEST(Settle, PendulumSagsAsPredictedAndGravityCompRemovesIt) {
  const Loaded a = load(kPendulum, "tip");
  const Servos s = find_servos(a.model.get(), a.chain);
  SettleWorkspace ws(a.model.get(), a.chain, "floor");  // no floor in this model
  EXPECT_EQ(ws.floor_id, -1);
  const double q = 0;
  SettleOutcome out;
  settle(a.model.get(), a.chain, s, &q, SettleOptions{}, ws, out);
  EXPECT_EQ(out.steps, 1000);
  EXPECT_EQ(out.warnings, 0);
  EXPECT_FALSE(out.floor_contact);
  EXPECT_LT(out.speed, 1e-9);
  const double closed_form = 0.2 * 0.5 * 9.81 * 0.2 / 100;  // L * m g L / kp
  const double gap = norm(sub(out.p_WE, Vec3{0.2, 0, 0}));
  EXPECT_NEAR(gap, closed_form, 1e-3 * closed_form);
  EXPECT_GT(out.q[0], 0);  // it sags downwards, towards +q

  StandingError se;
  predict_standing_error(a.model.get(), a.chain, s, &q, ws, se);
  EXPECT_NEAR(se.gap_m, closed_form, 1e-12);
  EXPECT_NEAR(se.dp_W[2], -closed_form, 1e-12);  // straight down
  EXPECT_NEAR(se.torque_ratio, 0, 0);            // no force limit: ratio 0 of infinity
  EXPECT_EQ(se.friction_band_m, 0);              // no frictionloss

  SettleOptions gc;
  gc.gravity_comp = true;
  settle(a.model.get(), a.chain, s, &q, gc, ws, out);
  EXPECT_LT(norm(sub(out.p_WE, Vec3{0.2, 0, 0})), 1e-9);
}

TEST(Settle, So101FreeSpacePoseMatchesThePrediction) {
  const Loaded a = so101();
  const Servos s = find_servos(a.model.get(), a.chain);
  SettleWorkspace ws(a.model.get(), a.chain, "floor");
  ASSERT_GE(ws.floor_id, 0);
  const std::vector<double> q{0.3, -0.4, 0.5, 0.3, 0.1};  // arm raised, clear of floor and itself
  FkWorkspace fk(a.chain);
  forward_kinematics(a.chain, q.data(), fk);
  ASSERT_GT(fk.p_WE[2], 0.1);
  SettleOutcome out;
  settle(a.model.get(), a.chain, s, q.data(), SettleOptions{}, ws, out);
  EXPECT_EQ(out.warnings, 0) << out.first_warning;
  EXPECT_FALSE(out.floor_contact);
  EXPECT_EQ(out.self_contacts, 0);
  EXPECT_LT(out.speed, 1e-6);
  StandingError se;
  predict_standing_error(a.model.get(), a.chain, s, q.data(), ws, se);
  const double gap = norm(sub(out.p_WE, fk.p_WE));
  EXPECT_GT(gap, 2e-5);
  EXPECT_NEAR(se.gap_m / gap, 1.0, 0.05);
  EXPECT_LT(se.torque_ratio, 1);  // the servo is not saturated
  EXPECT_GT(se.friction_band_m, 0);
}

TEST(Settle, StartAtTheCommandBeginsThereAndEndsAtTheSameEquilibrium) {
  const Loaded a = so101();
  const Servos s = find_servos(a.model.get(), a.chain);
  SettleWorkspace ws(a.model.get(), a.chain, "floor");
  const std::vector<double> q{0.3, -0.4, 0.5, 0.3, 0.1};  // free space, as above
  FkWorkspace fk(a.chain);
  forward_kinematics(a.chain, q.data(), fk);
  SettleOptions one_step;
  one_step.seconds = a.model->opt.timestep;
  SettleOptions at_command = one_step;
  at_command.start_at_command = true;
  SettleOutcome home, start;
  settle(a.model.get(), a.chain, s, q.data(), one_step, ws, home);
  settle(a.model.get(), a.chain, s, q.data(), at_command, ws, start);
  EXPECT_EQ(start.steps, 1);
  EXPECT_GT(norm(sub(home.p_WE, fk.p_WE)), 0.05);   // one step from qpos0: still near home
  EXPECT_LT(norm(sub(start.p_WE, fk.p_WE)), 1e-4);  // one step from the command: barely sagged
  // After 2 s both rest at the same static equilibrium, kp (ctrl - q) = gravity.
  SettleOptions full;
  settle(a.model.get(), a.chain, s, q.data(), full, ws, home);
  full.start_at_command = true;
  settle(a.model.get(), a.chain, s, q.data(), full, ws, start);
  EXPECT_EQ(start.warnings, 0) << start.first_warning;
  EXPECT_LT(start.speed, 1e-6);
  EXPECT_LT(norm(sub(start.p_WE, home.p_WE)), 1e-9);
}

TEST(Settle, So101PressedIntoTheFloorTouchesIt) {
  const Loaded a = so101();
  const Servos s = find_servos(a.model.get(), a.chain);
  SettleWorkspace ws(a.model.get(), a.chain, "floor");
  // Shoulder and elbow driven down: the commanded tip is far below z = 0.
  const std::vector<double> q{0.74, 1.66, 1.02, -1.38, 1.99};
  FkWorkspace fk(a.chain);
  forward_kinematics(a.chain, q.data(), fk);
  ASSERT_LT(fk.p_WE[2], -0.05);
  SettleOutcome out;
  settle(a.model.get(), a.chain, s, q.data(), SettleOptions{}, ws, out);
  EXPECT_EQ(out.warnings, 0) << out.first_warning;
  EXPECT_TRUE(out.floor_contact);
  EXPECT_GT(out.floor_contacts, 0);
  EXPECT_LT(out.deepest_m, 0);
  EXPECT_GT(out.deepest_m, -0.005);  // soft contact: a fraction of a millimetre, not through the floor
  EXPECT_GT(norm(sub(out.p_WE, fk.p_WE)), 0.01);
  EXPECT_GT(out.p_WE[2], -0.005);
}

TEST(Settle, RejectsBadSeconds) {
  const Loaded a = load(kPendulum, "tip");
  const Servos s = find_servos(a.model.get(), a.chain);
  SettleWorkspace ws(a.model.get(), a.chain, "");
  const double q = 0;
  SettleOutcome out;
  for (double seconds : {0.0, -1.0, std::nan(""), double(INFINITY), 1e6}) {
    SettleOptions o;
    o.seconds = seconds;
    EXPECT_THROW(settle(a.model.get(), a.chain, s, &q, o, ws, out), InputError) << seconds;
  }
}

}  // namespace
}  // namespace armkin::mj
