#include <mujoco/mujoco.h>

#include "armkin/mujoco/calls.hpp"

namespace armkin::mj {

void kinematics(const mjModel_* m, mjData_* d, const double* qpos) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
}

void end_jacobian(const mjModel_* m, mjData_* d, const double* qpos, const EndFrame& end,
                  double* jacp, double* jacr) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  if (end.kind == EndKind::kSite)
    mj_jacSite(m, d, jacp, jacr, end.mj_id);
  else
    mj_jacBody(m, d, jacp, jacr, end.mj_id);
}

}  // namespace armkin::mj
