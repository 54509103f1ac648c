// The core alone: a chain from arrays written by hand (no MuJoCo anywhere), its FK and Jacobian.
// Links armkin::core only; run.sh checks that the executable does not load libmujoco. It includes
// the core's umbrella header: every core header compiles without MuJoCo's.
#include <armkin/armkin.hpp>
#include <cstdio>
#include <vector>

int main(int argc, char**) {
  if (argc > 1) {  // `consumer_core version`: the installed armkin/version.hpp
    std::printf("armkin %s %d.%d.%d\n", armkin::kVersionString, ARMKIN_VERSION_MAJOR, ARMKIN_VERSION_MINOR,
                ARMKIN_VERSION_PATCH);
    return 0;
  }
  // One hinge about z at the world origin, a site 0.5 m along x.
  armkin::KinematicArrays m;
  m.nq = m.nv = m.njnt = m.nsite = 1;
  m.nbody = 2;
  m.body_names = {"world", "link"};
  m.jnt_names = {"hinge"};
  m.site_names = {"tip"};
  m.body_parentid = {0, 0};
  m.body_jntadr = {-1, 0};
  m.body_jntnum = {0, 1};
  m.body_pos = {0, 0, 0, 0, 0, 0};
  m.body_quat = {1, 0, 0, 0, 1, 0, 0, 0};
  m.jnt_type = {3};
  m.jnt_bodyid = {1};
  m.jnt_qposadr = {0};
  m.jnt_dofadr = {0};
  m.jnt_limited = {0};
  m.jnt_axis = {0, 0, 1};
  m.jnt_pos = {0, 0, 0};
  m.jnt_range = {0, 0};
  m.qpos0 = {0};
  m.site_bodyid = {1};
  m.site_pos = {0.5, 0, 0};
  m.site_quat = {1, 0, 0, 0};
  armkin::ChainSpec spec;
  spec.site = "tip";
  const armkin::Chain chain = armkin::extract_chain(m, spec);
  armkin::FkWorkspace ws(chain);
  const double q = 0.3;  // rad: the tip at 0.5 (cos q, sin q, 0), moving along 0.5 (-sin q, cos q, 0)
  std::vector<double> jacp(3);
  armkin::forward_kinematics(chain, &q, ws);
  armkin::jacobian(chain, ws, jacp.data(), nullptr);
  std::printf("core dof %d tip %.6f %.6f %.6f jacp %.6f %.6f %.6f\n", chain.dof(), ws.p_WE[0], ws.p_WE[1], ws.p_WE[2],
              jacp[0], jacp[1], jacp[2]);
  return 0;
}
