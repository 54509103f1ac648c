// The one rule for which geoms are the arm's (arm_geom_mask): the chain's own geoms and MuJoCo's
// floor check, settle runs and renderer all take the same geoms from a model with traps (a plane
// on the base, a jaw off the path, a free cube, the world's floor).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <set>
#include <string>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

const char* kModel = R"(<mujoco><compiler angle="radian"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <geom name="world_post" type="box" size="0.01 0.01 0.01" pos="0.5 0 0"/>
    <body name="base">
      <geom name="base_box" type="box" size="0.05 0.05 0.02"/>
      <geom name="base_wall" type="plane" size="0.1 0.1 0.1" pos="0 0.2 0" quat="0.7071068 0.7071068 0 0"/>
      <body name="link" pos="0 0 0.05">
        <joint name="j1" axis="0 1 0"/>
        <geom name="link_capsule" type="capsule" size="0.01" fromto="0 0 0 0 0 0.1"/>
        <body name="jaw" pos="0.02 0 0.1"><joint name="jaw_j" axis="1 0 0"/>
          <geom name="jaw_box" type="box" size="0.005 0.005 0.02"/></body>
        <site name="tip" pos="0 0 0.1"/>
      </body>
    </body>
    <body name="cube" pos="0.3 0 0.05"><freejoint/><geom name="cube_box" type="box" size="0.02 0.02 0.02"/></body>
  </worldbody></mujoco>)";

std::set<std::string> names(const mjModel* m, const std::vector<unsigned char>& mask) {
  std::set<std::string> out;
  for (int g = 0; g < m->ngeom; ++g)
    if (mask[g]) out.insert(mj_id2name(m, mjOBJ_GEOM, g));
  return out;
}

TEST(ArmGeoms, OneRuleForTheChainAndMujocosChecks) {
  const mj::ModelPtr m = test::load_xml(kModel);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), ChainSpec{"tip", "", {}});
  const std::set<std::string> arm{"base_box", "link_capsule", "jaw_box"};
  EXPECT_EQ(names(m.get(), mj::arm_geoms(m.get(), chain)), arm);
  std::set<std::string> placed;
  for (const ChainGeom& g : chain.geoms()) placed.insert(g.name);
  EXPECT_EQ(placed, arm);
}

TEST(ArmGeoms, BodiesOutOfRangeAreNotTheArms) {
  const mj::ModelPtr m = test::load_xml(kModel);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), ChainSpec{"tip", "", {}});
  std::vector<int> bodyid(m->geom_bodyid, m->geom_bodyid + m->ngeom);
  const int box = mj_name2id(m.get(), mjOBJ_GEOM, "base_box");
  bodyid[box] = m->nbody;  // out of range
  const auto mask = arm_geom_mask(chain, m->nbody, m->body_parentid, m->ngeom, bodyid.data(), m->geom_type);
  EXPECT_EQ(mask[box], 0);
  EXPECT_EQ(mask[mj_name2id(m.get(), mjOBJ_GEOM, "jaw_box")], 1);
}

}  // namespace
}  // namespace armkin
