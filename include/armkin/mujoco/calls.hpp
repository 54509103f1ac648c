// The bare MuJoCo calls that the benchmarks time, behind the bridge so that only src/mujoco/
// includes <mujoco/mujoco.h>. Each call does exactly what its name says and nothing else (no
// copies into armkin structures), so that MuJoCo's side of a timing is not inflated.
#pragma once

#include "armkin/chain.hpp"

struct mjModel_;
struct mjData_;

namespace armkin::mj {

// Copies qpos (nq values) into d->qpos and runs mj_kinematics: every body, geom and site.
void kinematics(const mjModel_* m, mjData_* d, const double* qpos);

// kinematics, then mj_comPos (mj_jac needs cdof and subtree_com), then mj_jacSite (or
// mj_jacBody for a body end frame) into jacp and jacr (3 x nv each, row-major).
void end_jacobian(const mjModel_* m, mjData_* d, const double* qpos, const EndFrame& end,
                  double* jacp, double* jacr);

}  // namespace armkin::mj
