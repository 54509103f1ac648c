// MuJoCo's physics of a chain: its position servos, the settle run (command a joint solution,
// step the dynamics, see where the end frame ends up) and the standing error predicted from the
// model. This header does not include <mujoco/mujoco.h>; the MuJoCo types are only declared.
#pragma once

#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/spatial.hpp"

namespace armkin::mj {

// The position servos of a chain, one actuator per chain coordinate. A position servo is an
// actuator with a joint transmission (trntype joint, trnid[0] the joint, gear 1), no activation
// dynamics, a fixed gain kp = gainprm[0] > 0 and an affine bias (0, -kp, -kv): its force is
// kp (ctrl - q) - kv qdot, clamped to its forcerange. This is what MuJoCo 3's `position`
// element compiles to.
struct Servos {
  std::vector<int> actuator;          // (dof) actuator id driving chain coordinate c
  std::vector<double> kp;             // (dof) gainprm[0], N m/rad (N/m for a slide)
  std::vector<double> kv;             // (dof) -biasprm[2], N m s/rad
  std::vector<double> frictionloss;   // (dof) dof_frictionloss of the joint, N m
  std::vector<double> force_limit;    // (dof) max |forcerange| when forcelimited, else +inf, N m
};

// Finds the servo of every chain joint. Throws InputError naming the chain joints that have
// none (and what a position servo is).
Servos find_servos(const mjModel_* m, const Chain& chain);

// Sets the position gain of the chain's servos in the compiled model, in place: gainprm[0] = kp,
// biasprm[1] = -kp; biasprm[2] (-kv) is kept. No XML is edited. The caller owns m and decides
// whether to copy it first (copy_model). Throws InputError unless kp is finite and > 0.
void set_servo_kp(mjModel_* m, Servos& servos, double kp);

// An independent copy of a compiled model (mj_copyModel).
ModelPtr copy_model(const mjModel_* m);

// The gravity part of qfrc_bias (nv values, N m or N): the generalised force the joints must
// supply to hold the current configuration at rest, i.e. qfrc_bias evaluated with qvel = 0.
// Reads cdof and subtree_com, so mj_comPos (or mj_fwdPosition / mj_step1) must have run at the
// current qpos. O(nv); no velocity terms, no mj_rne call.
void gravity_bias(const mjModel_* m, const mjData_* d, double* qfrc_gravity);

struct SettleOptions {
  double seconds = 2.0;       // simulated time, s; the step count is round(seconds / timestep)
  bool gravity_comp = false;  // qfrc_applied = gravity_bias before every step (ideal feed-forward)
  // false: start at the model's qpos0 (mj_resetData). true: start at rest at the command, the
  // chain's joints at q_cmd (other joints at qpos0), then mj_forward.
  bool start_at_command = false;
  // The chain servos' ctrl (dof), or null: q_cmd itself. settle --compensate sends the servo
  // targets of compensate_servos here, and q_cmd stays the pose to hold (and to start from).
  const double* ctrl = nullptr;
};

// Everything a run of settles needs, made once. data is the one mjData of the run: for the
// SO-101 (njmax 2000) it is about 160 MB, so make one workspace per experiment and reuse it.
struct SettleWorkspace {
  // floor_geom: the name of the floor geom for the contact flag; "" or a name the model lacks
  // leaves floor_id at -1 (no contact is ever reported).
  SettleWorkspace(const mjModel_* m, const Chain& chain, const std::string& floor_geom);
  DataPtr data;
  std::vector<double> hold_ctrl;     // (nu) ctrl of the actuators off the chain (see settle)
  std::vector<unsigned char> arm_geom;  // (ngeom) 1: a geom of the arm (arm_geom_mask, chain.hpp)
  int floor_id = -1;                 // geom id of the floor, -1: none
  std::vector<double> qfrc;          // (nv) scratch for the gravity feed-forward
  FkWorkspace fk;                    // for the prediction's Jacobian
  std::vector<double> jacp;          // (3 x dof)
  std::vector<double> gravity;       // (dof) scratch: the chain's part of qfrc
};

// Where a settle run ended. Kinematics, velocities and contacts are those of a final mj_forward
// at the last state, so they are mutually consistent.
struct SettleOutcome {
  Vec3 p_WE{};                 // end-frame position, m (site_xpos, or xpos for a body end frame)
  double speed = 0;            // |linear velocity| of the end-frame point, m/s (mj_objectVelocity)
  bool floor_checked = true;   // false: the model has no floor geom, and floor_contact is false
  bool floor_contact = false;  // an active arm-floor contact (see floor_contacts)
  int floor_contacts = 0;      // contacts between the floor and an arm geom that MuJoCo passes to
                               // the constraint solver (exclude == 0, i.e. dist < margin - gap;
                               // with the zero margin of these models, a penetration dist < 0)
  double deepest_m = 0;        // most negative dist among them, m (0: none)
  int self_contacts = 0;       // active contacts between two arm geoms (the arm touching itself)
  std::vector<double> q;       // (dof) final chain coordinates
  int steps = 0;               // mj_step calls
  int warnings = 0;            // MuJoCo warnings during the run (mj::warning_count)
  std::string first_warning;   // "" when none
  int ncon = 0;                // contacts in the final state
  double time = 0;             // simulated time, s
};

// One settle run: mj_resetData (then, with start_at_command, qpos = q_cmd at the chain joints,
// qvel 0, mj_forward); ctrl = q_cmd for the chain's servos (MuJoCo clamps ctrl into
// ctrlrange); every other actuator holds hold_ctrl (its joint's qpos0 clamped into ctrlrange,
// or 0 clamped, for an actuator without a joint transmission); mj_step for options.seconds
// (through mj_step1 / mj_step2 so that the gravity feed-forward sees the step's own kinematics);
// then mj_forward and the measurements. Throws InputError for seconds that are not finite and
// > 0, or that would take more than 1e7 steps.
void settle(const mjModel_* m, const Chain& chain, const Servos& servos, const double* q_cmd,
            const SettleOptions& options, SettleWorkspace& ws, SettleOutcome& out);

// The standing error of a position servo at rest in free space, predicted from the model. At
// equilibrium kp (ctrl - q) = qfrc_bias(q, qvel = 0), so each chain joint sags by
// dq_c = -g_c / kp_c, and the end frame moves by dp = jacp dq. Leaves out friction loss (see
// friction_band_m), contact, and the servo's force limit (torque_ratio says when it bites);
// damping, armature and kv do not act at rest.
struct StandingError {
  Vec3 dp_W{};                  // predicted end-frame displacement, m
  double gap_m = 0;             // |dp_W|
  double friction_band_m = 0;   // sum_c |jacp column c| frictionloss_c / kp_c: how far from the
                                // gravity equilibrium friction loss can hold the end frame, m
  double torque_ratio = 0;      // max_c |g_c| / force_limit_c (> 1: the servo saturates)
  std::vector<double> gravity;  // (dof) g_c, the gravity bias at the chain joints, N m
};

// Evaluates the prediction at the chain coordinates q (every other joint at qpos0). Uses
// ws.data (mj_kinematics, mj_comPos), ws.fk and ws.jacp.
void predict_standing_error(const mjModel_* m, const Chain& chain, const Servos& servos,
                            const double* q, SettleWorkspace& ws, StandingError& out);
// The same prediction from given gravity torques (dof, N m: armkin's own, armkin/dynamics.hpp),
// without MuJoCo's bias. Uses ws.fk and ws.jacp.
void predict_standing_error(const Chain& chain, const Servos& servos, const double* q, const double* gravity,
                            SettleWorkspace& ws, StandingError& out);

// The servo targets that make q the servos' equilibrium under the gravity torques tau (dof, N m):
// at rest each actuator's force gain ctrl + bias0 + bias1 q, times its gear, must equal tau
// (kp (u - q) = tau for a position servo), so u = (tau / gear - bias0 - bias1 q) / gain. ctrl
// (dof) gets u clamped into ctrlrange; the return value says whether ctrlrange clipped u or
// forcerange cannot give tau / gear, and clipped (dof) which coordinates.
bool compensate_servos(const mjModel_* m, const Chain& chain, const Servos& servos, const double* q, const double* tau,
                       double* ctrl, std::vector<unsigned char>& clipped);

}  // namespace armkin::mj
