// Position servos, settle runs and the standing-error prediction (see armkin/mujoco/physics.hpp).
#include "armkin/mujoco/physics.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"

namespace armkin::mj {

namespace {

// The one rule for which joint an actuator drives: a joint transmission to a hinge or a slide
// (the joints a chain has). -1: none (a tendon, site or body transmission, a ball or free joint).
int driven_joint(const mjModel* m, int a) {
  if (m->actuator_trntype[a] != mjTRN_JOINT) return -1;
  const int j = m->actuator_trnid[2 * a];
  return j >= 0 && j < m->njnt && (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) ? j : -1;
}

bool is_position_servo(const mjModel* m, int a, int joint) {
  if (driven_joint(m, a) != joint) return false;
  if (m->actuator_dyntype[a] != mjDYN_NONE) return false;
  if (m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_AFFINE) return false;
  if (m->actuator_gear[6 * a] != 1.0) return false;
  const mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
  const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
  const double kp = gain[0];
  // A servo pulls towards ctrl: force = kp ctrl - kp q - kv qdot. The compiled numbers are
  // copies of the same literal, so the relative tolerance only absorbs a parse of "-kp".
  return kp > 0 && bias[0] == 0 && std::abs(bias[1] + kp) <= 1e-12 * kp;
}

}  // namespace

Servos find_servos(const mjModel_* m, const Chain& chain) {
  Servos s;
  std::vector<std::string> missing;
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    int found = -1;
    for (int a = 0; a < m->nu && found < 0; ++a)
      if (is_position_servo(m, a, j.mj_id)) found = a;
    if (found < 0) {
      missing.push_back(j.name);
      continue;
    }
    s.actuator.push_back(found);
    s.kp.push_back(m->actuator_gainprm[mjNGAIN * found]);
    s.kv.push_back(-m->actuator_biasprm[mjNBIAS * found + 2]);
    s.frictionloss.push_back(m->dof_frictionloss[j.dofadr]);
    const double* fr = m->actuator_forcerange + 2 * found;
    s.force_limit.push_back(m->actuator_forcelimited[found] ? std::max(std::abs(fr[0]), std::abs(fr[1]))
                                                            : std::numeric_limits<double>::infinity());
  }
  if (!missing.empty())
    throw InputError("no position actuator (joint transmission, gear 1, fixed gain kp > 0, affine bias 0,-kp,-kv) on joint" +
                     std::string(missing.size() > 1 ? "s " : " ") + join_names(missing) +
                     "; settle needs one on every chain joint");
  return s;
}

void set_servo_kp(mjModel_* m, Servos& servos, double kp) {
  if (!std::isfinite(kp) || kp <= 0) throw InputError("kp must be a finite number > 0, got " + std::to_string(kp));
  for (size_t c = 0; c < servos.actuator.size(); ++c) {
    const int a = servos.actuator[c];
    m->actuator_gainprm[mjNGAIN * a] = kp;
    m->actuator_biasprm[mjNBIAS * a + 1] = -kp;  // biasprm[2] = -kv is left alone
    servos.kp[c] = kp;
  }
}

ModelPtr copy_model(const mjModel_* m) { return ModelPtr(mj_copyModel(nullptr, m)); }

void gravity_bias(const mjModel_* m, const mjData_* d, double* qfrc_gravity) {
  // The gravity force on the subtree of dof i's body, as a spatial force about the c-frame
  // origin (subtree_com of the root body, world-aligned, the frame of cdof): torque r x F and
  // force F, with F = subtree mass * gravity and r from that origin to the subtree's COM. Its
  // power on the dof's motion cdof_i = [w; v] is the generalised gravity force. qfrc_bias holds
  // the opposite of it (bias forces sit on the mass side of the equation). This is what
  // mj_rne computes at qvel = 0, without zeroing qvel, recomputing cvel, or the recursion.
  const bool off = (m->opt.disableflags & mjDSBL_GRAVITY) != 0;
  for (int i = 0; i < m->nv; ++i) {
    const int b = m->dof_bodyid[i];
    const mjtNum* o = d->subtree_com + 3 * m->body_rootid[b];
    const mjtNum* com = d->subtree_com + 3 * b;
    const mjtNum mass = m->body_subtreemass[b];
    const mjtNum F[3] = {mass * m->opt.gravity[0], mass * m->opt.gravity[1], mass * m->opt.gravity[2]};
    const mjtNum r[3] = {com[0] - o[0], com[1] - o[1], com[2] - o[2]};
    const mjtNum tau[3] = {r[1] * F[2] - r[2] * F[1], r[2] * F[0] - r[0] * F[2], r[0] * F[1] - r[1] * F[0]};
    const mjtNum* cdof = d->cdof + 6 * i;
    const mjtNum power = cdof[0] * tau[0] + cdof[1] * tau[1] + cdof[2] * tau[2] +  //
                         cdof[3] * F[0] + cdof[4] * F[1] + cdof[5] * F[2];
    qfrc_gravity[i] = off ? 0.0 : -power;
  }
}

SettleWorkspace::SettleWorkspace(const mjModel_* m, const Chain& chain, const std::string& floor_geom)
    : data(make_data(m)),
      hold_ctrl(m->nu, 0.0),
      arm_geom(m->ngeom, 0),
      qfrc(m->nv, 0.0),
      fk(chain),
      jacp(3 * chain.dof(), 0.0),
      gravity(chain.dof(), 0.0) {
  if (!data) throw InputError("MuJoCo could not allocate mjData for this model");
  for (int a = 0; a < m->nu; ++a) {
    double v = 0;
    if (const int j = driven_joint(m, a); j >= 0) v = m->qpos0[m->jnt_qposadr[j]];
    if (m->actuator_ctrllimited[a]) v = std::clamp(v, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    hold_ctrl[a] = v;
  }
  floor_id = floor_geom.empty() ? -1 : mj_name2id(m, mjOBJ_GEOM, floor_geom.c_str());
  arm_geom = arm_geoms(m, chain);
}

void settle(const mjModel_* m, const Chain& chain, const Servos& servos, const double* q_cmd,
            const SettleOptions& options, SettleWorkspace& ws, SettleOutcome& out) {
  if (!std::isfinite(options.seconds) || options.seconds <= 0)
    throw InputError("seconds must be a finite number > 0, got " + std::to_string(options.seconds));
  const double steps_d = std::round(options.seconds / m->opt.timestep);
  if (steps_d > 1e7)
    throw InputError("seconds " + std::to_string(options.seconds) + " would take more than 1e7 steps of " +
                     std::to_string(m->opt.timestep) + " s");
  const int steps = std::max(1, static_cast<int>(steps_d));

  mjData* d = ws.data.get();
  mj_resetData(m, d);  // qpos0, zero velocity, zero qfrc_applied, warnings cleared
  if (options.start_at_command) {
    // At rest at the command: the servos start with no error to pull through, so the run
    // measures where the arm settles from there, not the path from home.
    for (int c = 0; c < chain.dof(); ++c) d->qpos[chain.joints()[chain.coord_joint()[c]].qposadr] = q_cmd[c];
    mj_forward(m, d);
  }
  mju_copy(d->ctrl, ws.hold_ctrl.data(), m->nu);
  const double* ctrl = options.ctrl ? options.ctrl : q_cmd;
  for (int c = 0; c < chain.dof(); ++c) d->ctrl[servos.actuator[c]] = ctrl[c];

  for (int k = 0; k < steps; ++k) {
    if (options.gravity_comp) {
      // step1 runs the position stage (kinematics, cdof, subtree_com) at this step's qpos, so
      // the feed-forward is exact for the state being integrated. It is not capped by the
      // actuator forcerange (qfrc_applied bypasses actuators): an ideal compensator.
      mj_step1(m, d);
      gravity_bias(m, d, d->qfrc_applied);
      mj_step2(m, d);
    } else {
      mj_step(m, d);
    }
  }
  mj_forward(m, d);  // kinematics, velocities and contacts of the final state

  const bool site = chain.end().kind == EndKind::kSite;
  const int id = chain.end().mj_id;
  std::memcpy(out.p_WE.data(), (site ? d->site_xpos : d->xpos) + 3 * id, sizeof(Vec3));
  mjtNum vel[6];  // [angular; linear] at the end-frame point, world-aligned
  mj_objectVelocity(m, d, site ? mjOBJ_SITE : mjOBJ_XBODY, id, vel, 0);
  out.speed = std::sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]);

  out.floor_contacts = 0;
  out.self_contacts = 0;
  out.deepest_m = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    if (con.exclude != 0) continue;  // in the margin gap, or not passed to the solver
    if (ws.arm_geom[con.geom1] && ws.arm_geom[con.geom2]) {
      ++out.self_contacts;
      continue;
    }
    const int other = con.geom1 == ws.floor_id ? con.geom2 : con.geom2 == ws.floor_id ? con.geom1 : -1;
    if (ws.floor_id < 0 || other < 0 || !ws.arm_geom[other]) continue;
    ++out.floor_contacts;
    out.deepest_m = std::min(out.deepest_m, static_cast<double>(con.dist));
  }
  out.floor_checked = ws.floor_id >= 0;
  out.floor_contact = out.floor_contacts > 0;
  out.q.resize(chain.dof());
  for (int c = 0; c < chain.dof(); ++c) out.q[c] = d->qpos[chain.joints()[chain.coord_joint()[c]].qposadr];
  out.steps = steps;
  out.ncon = d->ncon;
  out.time = d->time;
  out.first_warning.clear();
  out.warnings = warning_count(d, &out.first_warning);
}

void predict_standing_error(const mjModel_* m, const Chain& chain, const Servos& servos, const double* q,
                            SettleWorkspace& ws, StandingError& out) {
  mjData* d = ws.data.get();
  chain_to_qpos(chain, m->qpos0, m->nq, q, d->qpos);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  gravity_bias(m, d, ws.qfrc.data());
  std::vector<double>& g = ws.gravity;
  for (int c = 0; c < chain.dof(); ++c) g[c] = ws.qfrc[chain.joints()[chain.coord_joint()[c]].dofadr];
  predict_standing_error(chain, servos, q, g.data(), ws, out);
}

void predict_standing_error(const Chain& chain, const Servos& servos, const double* q, const double* gravity,
                            SettleWorkspace& ws, StandingError& out) {
  forward_kinematics(chain, q, ws.fk);
  jacobian(chain, ws.fk, ws.jacp.data(), nullptr);

  // At rest kp (ctrl - q) = g, so q - ctrl = -g / kp; friction loss can hold any point within
  // +-frictionloss / kp of that, joint by joint.
  const int n = chain.dof();
  out.gravity.resize(n);
  out.dp_W = {0, 0, 0};
  out.friction_band_m = 0;
  out.torque_ratio = 0;
  for (int c = 0; c < n; ++c) {
    const double g = gravity[c];
    out.gravity[c] = g;
    const double dq = -g / servos.kp[c];
    const Vec3 col{ws.jacp[c], ws.jacp[n + c], ws.jacp[2 * n + c]};
    for (int r = 0; r < 3; ++r) out.dp_W[r] += col[r] * dq;
    out.friction_band_m += norm(col) * servos.frictionloss[c] / servos.kp[c];
    out.torque_ratio = std::max(out.torque_ratio, std::abs(g) / servos.force_limit[c]);
  }
  out.gap_m = norm(out.dp_W);
}

bool compensate_servos(const mjModel_* m, const Chain& chain, const Servos& servos, const double* q, const double* tau,
                       double* ctrl, std::vector<unsigned char>& clipped) {
  clipped.assign(chain.dof(), 0);
  bool any = false;
  for (int c = 0; c < chain.dof(); ++c) {
    const int a = servos.actuator[c];
    const mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
    const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
    const double force = tau[c] / m->actuator_gear[6 * a];
    double u = (force - bias[0] - bias[1] * q[c]) / gain[0];
    const double* fr = m->actuator_forcerange + 2 * a;
    bool clip = m->actuator_forcelimited[a] && (force < fr[0] || force > fr[1]);
    if (m->actuator_ctrllimited[a]) {
      const double* cr = m->actuator_ctrlrange + 2 * a;
      clip = clip || u < cr[0] || u > cr[1];
      u = std::clamp(u, cr[0], cr[1]);
    }
    ctrl[c] = u;
    clipped[c] = clip;
    any = any || clip;
  }
  return any;
}

}  // namespace armkin::mj
