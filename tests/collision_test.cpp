// The floor check: a configuration that dips the gripper under the floor is caught, a raised
// one is not, geoms that cannot collide are ignored as MuJoCo ignores them, and the check agrees
// with a full mj_forward.
#include "armkin/mujoco/collision.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

Chain so101_chain(const mj::ModelPtr& m) { return extract_chain(mj::kinematic_arrays(m.get()), ChainSpec{}); }

TEST(Collision, GripperUnderTheFloorPenetrates) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = so101_chain(m);
  mj::FloorCheck fc(m.get(), chain);
  EXPECT_EQ(fc.floor_z, 0.0);
  // Upright at qpos0: well above the floor.
  std::vector<double> q(chain.dof(), 0.0);
  EXPECT_EQ(mj::floor_contact(fc, q.data()).contacts, 0);
  EXPECT_TRUE(mj::accept_above_floor(q.data(), &fc));
  // Find a pose whose end frame is 3 cm under the floor: some arm geom must be in it.
  Rng rng(3);
  FkWorkspace fk(chain);
  int found = 0;
  for (int i = 0; i < 2000 && found < 20; ++i) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), fk);
    if (fk.p_WE[2] > -0.03) continue;
    ++found;
    const mj::FloorContact c = mj::floor_contact(fc, q.data());
    EXPECT_GT(c.contacts, 0) << "end frame at z = " << fk.p_WE[2];
    EXPECT_LT(c.deepest_m, 0.0);
    EXPECT_FALSE(mj::accept_above_floor(q.data(), &fc));
  }
  EXPECT_EQ(found, 20);
}

TEST(Collision, AgreesWithMjForward) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = so101_chain(m);
  mj::FloorCheck fc(m.get(), chain);
  auto d = mj::make_data(m.get());
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  Rng rng(5);
  std::vector<double> q(chain.dof());
  int penetrating = 0;
  for (int i = 0; i < 300; ++i) {
    sample_q(chain, rng, q.data());
    const mj::FloorContact c = mj::floor_contact(fc, q.data());
    // The same configuration through the whole forward pass.
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int k = 0; k < chain.dof(); ++k) d->qpos[chain.joints()[chain.coord_joint()[k]].qposadr] = q[k];
    mj_forward(m.get(), d.get());
    int expected = 0;
    for (int k = 0; k < d->ncon; ++k) {
      const mjContact& con = d->contact[k];
      if ((con.geom1 == floor || con.geom2 == floor) && con.dist < 0) ++expected;
    }
    EXPECT_EQ(c.contacts, expected);
    penetrating += expected > 0;
  }
  EXPECT_GT(penetrating, 30);  // the check has teeth: random poses often dip into the floor
  EXPECT_EQ(fc.checks, 300);
}

// Geoms with contype = conaffinity = 0 never make contacts in MuJoCo, so a visual-only geom under
// the floor does not make the pose unusable.
TEST(Collision, VisualOnlyGeomsAreIgnored) {
  auto m = test::load_xml(R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="link" pos="0 0 0.2">
      <joint name="hinge" axis="0 1 0" range="-3 3" limited="true"/>
      <geom name="visual" type="sphere" size="0.05" pos="0 0 -0.5" contype="0" conaffinity="0"/>
      <geom name="solid" type="sphere" size="0.05" pos="0.2 0 0"/>
      <site name="tip" pos="0.2 0 0"/>
    </body>
  </worldbody>
</mujoco>)");
  ChainSpec spec;
  spec.site = "tip";
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  mj::FloorCheck fc(m.get(), chain);
  double q = 0;  // the visual sphere sits 0.2 m under the floor, the solid one above it
  EXPECT_EQ(mj::floor_contact(fc, &q).contacts, 0);
  q = 1.9;  // the solid sphere swings down to z = 0.2 - 0.2 sin(1.9) = 0.01 < its radius
  EXPECT_GT(mj::floor_contact(fc, &q).contacts, 0);
}

TEST(Collision, UnknownFloorNamesTheGeoms) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = so101_chain(m);
  try {
    mj::FloorCheck fc(m.get(), chain, "ground");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace armkin
