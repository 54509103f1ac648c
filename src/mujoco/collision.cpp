// The floor check behind `armkin ik --usable`.
#include <mujoco/mujoco.h>

#include <algorithm>

#include "armkin/mujoco/collision.hpp"
#include "armkin/error.hpp"

namespace armkin::mj {

FloorCheck::FloorCheck(const mjModel_* m, const Chain& ch, const std::string& floor_geom)
    : model(m), chain(&ch), data(make_data(m)), arm_geom(m->ngeom, 0) {
  floor_id = mj_name2id(m, mjOBJ_GEOM, floor_geom.c_str());
  if (floor_id < 0) {
    std::vector<std::string> names;
    for (int g = 0; g < m->ngeom; ++g)
      if (const char* n = mj_id2name(m, mjOBJ_GEOM, g)) names.emplace_back(n);
    throw InputError("no geom '" + floor_geom + "' to check against; named geoms: " + join_names(names));
  }
  arm_geom = arm_geoms(m, ch);
  mj_kinematics(m, data.get());
  floor_z = data->geom_xpos[3 * floor_id + 2];
}

FloorContact floor_contact(FloorCheck& fc, const double* q) {
  const mjModel* m = fc.model;
  mjData* d = fc.data.get();
  const Chain& chain = *fc.chain;
  chain_to_qpos(chain, m->qpos0, m->nq, q, d->qpos);
  // Kinematics places the geoms; collision finds the contacts (both in MuJoCo 2.2 and 3.x).
  mj_kinematics(m, d);
  mj_collision(m, d);
  ++fc.checks;
  FloorContact out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    const int other = con.geom1 == fc.floor_id ? con.geom2 : con.geom2 == fc.floor_id ? con.geom1 : -1;
    if (other < 0 || !fc.arm_geom[other] || !(con.dist < 0)) continue;
    ++out.contacts;
    out.deepest_m = std::min(out.deepest_m, static_cast<double>(con.dist));
  }
  return out;
}

bool accept_above_floor(const double* q, void* user) {
  return floor_contact(*static_cast<FloorCheck*>(user), q).contacts == 0;
}

bool solve_usable_ik(const Chain& chain, FloorCheck& floor, const IkTarget& target, const double* q_init,
                     IkOptions options, IkWorkspace& ws, IkResult& out) {
  const bool below_floor = target.p_WE[2] < floor.floor_z;
  options.accept = below_floor ? nullptr : accept_above_floor;
  options.accept_user = below_floor ? nullptr : &floor;
  solve_ik(chain, target, q_init, options, ws, out);
  if (below_floor && out.status == IkStatus::kSolved) out.status = IkStatus::kUnreachable;
  return below_floor;
}

}  // namespace armkin::mj
