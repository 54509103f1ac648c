// Usable, not only reachable: does a chain configuration push any arm geom into the floor, as
// MuJoCo's collision detection sees it? This header does not include <mujoco/mujoco.h>.
#pragma once

#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/ik.hpp"
#include "armkin/mujoco/model.hpp"

namespace armkin::mj {

// Everything one floor check needs, made once per run: the mjData of the SO-101 scene is about
// 160 MB (njmax 2000), so never make one per target.
struct FloorCheck {
  // floor_geom names the floor geom; throws InputError (listing the geoms) when the model has
  // none of that name.
  FloorCheck(const mjModel_* m, const Chain& chain, const std::string& floor_geom = "floor");
  const mjModel_* model;
  const Chain* chain;
  DataPtr data;
  int floor_id = -1;                    // geom id of the floor
  double floor_z = 0;                   // height of the floor plane's origin in W, m
  std::vector<unsigned char> arm_geom;  // (ngeom) 1: a geom on the arm's bodies
  int checks = 0;                       // configurations checked so far
};

struct FloorContact {
  int contacts = 0;       // arm-floor contacts with dist < 0
  double deepest_m = 0;   // most negative dist among them, m (0: none)
};

// Sets qpos to qpos0 with q at the chain's joints, runs mj_kinematics and mj_collision, and
// counts the arm-floor contacts that penetrate (dist < 0). Geoms whose contype/conaffinity can
// never pair with the floor's (visual-only geoms) produce no contact in MuJoCo and are not
// counted: they pass through the floor in the simulation too.
FloorContact floor_contact(FloorCheck& fc, const double* q);

// An IkAcceptFn: user is a FloorCheck*; accepts q when no arm geom penetrates the floor.
bool accept_above_floor(const double* q, void* user);

// The one rule for usable IK (a solution that pushes no arm geom into the floor), for the ik
// command, the IK experiment and the Python module: solve_ik with the floor check as its
// acceptance test, restarting until a solution passes. A target below the floor has no usable
// solution (the end frame sits between the jaws, so some arm geom is under the floor with it):
// the reachable one is computed instead and reported as kUnreachable. Returns whether the target
// is below the floor.
bool solve_usable_ik(const Chain& chain, FloorCheck& floor, const IkTarget& target, const double* q_init,
                     IkOptions options, IkWorkspace& ws, IkResult& out);

}  // namespace armkin::mj
