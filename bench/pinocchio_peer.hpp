// The Pinocchio peer of armkin-pinocchio-bench and its test: Pinocchio's model of an armkin chain
// (the same joints, offsets and end frame), behind an interface with no Pinocchio type, so that
// only pinocchio_peer.cpp sees the cmeel prefix's headers. Never installed, never in the CLI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "armkin/chain.hpp"

namespace armkin::peer {

class PinocchioArm {
 public:
  // Throws std::invalid_argument for a chain this conversion does not cover (a held joint, a
  // nonzero qpos0, a slide). A chain with masses gives the model its loads and gravity.
  explicit PinocchioArm(const Chain& chain);
  ~PinocchioArm();
  PinocchioArm(const PinocchioArm&) = delete;
  PinocchioArm& operator=(const PinocchioArm&) = delete;

  static std::string version();  // PINOCCHIO_VERSION
  int dof() const;
  // forwardKinematics + updateFramePlacement: the end frame's position (3) and rotation (row-major 9).
  void fk(const double* q, double* p_WE, double* R_WE);
  // computeFrameJacobian, LOCAL_WORLD_ALIGNED: jac (6 x dof, row-major, linear rows first).
  void jacobian(const double* q, double* jac);
  // CLIK (Pinocchio's example): damped least squares on the frame Jacobian's linear rows,
  // integrate, joints clipped to their limits, from q (in/out) until |p - target| <= tol.
  // Returns whether it converged within max_iterations.
  bool ik(const double* target, double tol, int max_iterations, double* q);
  // rnea: the generalized forces (dof) for q, v, a; and computeGeneralizedGravity for q. The
  // model carries the chain's LinkInertia loads and gravity (a chain with masses only).
  void rne(const double* q, const double* v, const double* a, double* tau);
  void gravity(const double* q, double* tau);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armkin::peer
