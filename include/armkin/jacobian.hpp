// Jacobians of the end frame with respect to the chain coordinates.
//
// Layout and frame are those of mj_jacSite: jacp and jacr are 3 x dof, row-major, world-aligned,
// taken at the end-frame point. jacp is in m/rad (m/m for a slide), jacr in rad/rad.
#pragma once

#include <complex>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/fk.hpp"

namespace armkin {

// Analytic (geometric) Jacobian from a workspace that forward_kinematics has just filled.
// A hinge's column is axis_W x (p_WE - anchor_W) for jacp and axis_W for jacr; a slide's is
// axis_W for jacp and zero for jacr. Either output may be null. A workspace made for another
// chain (FkWorkspace::fits) gives NaN in every entry.
void jacobian(const Chain& chain, const FkWorkspace& ws, double* jacp, double* jacr);

enum class FdScheme { kForward, kCentral };

// Workspace for the derivative checks: sized once for one chain.
struct DerivativeWorkspace {
  explicit DerivativeWorkspace(const Chain& chain);
  FkWorkspace fk;
  FkWorkspaceC fk_c;
  std::vector<double> q;                 // (dof) perturbed coordinates
  std::vector<std::complex<double>> q_c;  // (dof)
  Vec3 p0{};                              // end-frame point at the unperturbed q
};

// Finite-difference position Jacobian of armkin's own FK with step eps (jacp, 3 x dof).
void jacobian_fd(const Chain& chain, const double* q, double eps, FdScheme scheme,
                 DerivativeWorkspace& ws, double* jacp);

// Complex-step position Jacobian: Im(p_WE(q + i h e_k)) / h, with no subtraction and so no
// cancellation (jacp, 3 x dof).
void jacobian_complex_step(const Chain& chain, const double* q, double h,
                           DerivativeWorkspace& ws, double* jacp);

}  // namespace armkin
