// The MuJoCo bridge: loads a model with the installed armkin, runs FK and the Jacobian, prints the tip.
// Through the two umbrellas: the core's and the bridge's.
#include <armkin/armkin.hpp>
#include <armkin/mujoco.hpp>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const armkin::mj::Arm arm = armkin::mj::load_arm(argv[1], {});
  armkin::FkWorkspace ws(arm.chain);
  std::vector<double> q(arm.chain.dof(), 0.1), jacp(3 * arm.chain.dof());
  armkin::forward_kinematics(arm.chain, q.data(), ws);
  armkin::jacobian(arm.chain, ws, jacp.data(), nullptr);
  std::printf("dof %d tip %.6f %.6f %.6f\n", arm.chain.dof(), ws.p_WE[0], ws.p_WE[1], ws.p_WE[2]);
  return 0;
}
