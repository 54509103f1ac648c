// Inverse dynamics over a chain: recursive Newton-Euler in armkin's own arithmetic.
//
// The generalized forces are exactly the terms of MuJoCo's mj_rne (mjData.qfrc_bias with qacc
// zero, or the whole of mj_rne(m, d, 1, .)): gravity, Coriolis and centrifugal forces, and the
// inertial forces of qdd. Nothing else: no armature (mj_inverse adds dof_armature * qacc after
// mj_rne; armature_torques gives that term on its own), damping, friction loss or passive force.
// The masses are the chain's LinkInertia loads (chain.hpp), placed once at extraction, and the
// joints off the coordinates are held at qpos0 with zero velocity. MuJoCo is only the reference
// this is diffed against (armkin dynamics-diff); nothing here calls it.
#pragma once

#include <vector>

#include "armkin/chain.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

// Workspace for one chain, sized in the constructor and never reallocated: per joint frame k,
// its origin in its parent frame (p_PJ, written by inverse_dynamics), and, at rest
// (gravity_torques), its origin's linear acceleration a in J_k's axes. inverse_dynamics keeps its
// per-frame values in columns (value v of frame k at columns[v * stride + k], stride the frames
// rounded up to 8, the padding zero and unread): J_k's angular velocity (rad/s), acceleration
// (rad/s^2) and its origin's linear acceleration (m/s^2, gravity included: the base accelerates
// up by -g), each in J_k's axes, then the load's force (N) and moment about J_k's origin (N m).
// Then each frame's motion value and its sine and cosine (the FK kernel's).
struct DynamicsWorkspace {
  explicit DynamicsWorkspace(const Chain& chain);
  bool fits(const Chain& chain) const { return chain_shape_ == chain.shape() && p_PJ.size() == chain.frames().size(); }

  enum Column : int { kW = 0, kDw = 3, kA = 6, kForce = 9, kMoment = 12, kColumns = 15 };
  std::vector<Vec3> p_PJ;   // (frames) m
  std::vector<Vec3> a;      // (frames) m/s^2, at rest
  std::vector<double> columns;  // (kColumns x stride)
  std::vector<double> x, sin_x, cos_x;  // (frames rounded up to 8) rad or m; the padding unread

 private:
  uint64_t chain_shape_;
};

// tau (dof, N m or N) = the generalized forces that give the chain coordinates q (rad or m) the
// velocities qd and accelerations qdd, against gravity: mj_rne(m, d, 1, .) at the chain's dofs.
// qd or qdd may be null (zero). Throws InputError when the chain has no mass properties (a chain
// read without MuJoCo) or ws was made for another chain; no allocation otherwise.
void inverse_dynamics(const Chain& chain, DynamicsWorkspace& ws, const double* q, const double* qd,
                      const double* qdd, double* tau);

// The gravity torques alone (qd = qdd = 0): what a servo must hold at q; mj_rne's bias at rest.
void gravity_torques(const Chain& chain, DynamicsWorkspace& ws, const double* q, double* tau);

// The armature term mj_inverse adds after mj_rne: tau[c] = armature[c] * qdd[c] (dof).
void armature_torques(const Chain& chain, const double* qdd, double* tau);

}  // namespace armkin
