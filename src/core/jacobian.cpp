#include "armkin/jacobian.hpp"

#include <limits>

namespace armkin {

namespace {
[[gnu::cold, gnu::noinline]] void fill_nan(int n, double* jacp, double* jacr) {
  for (int k = 0; k < 3 * n; ++k) {
    if (jacp) jacp[k] = std::numeric_limits<double>::quiet_NaN();
    if (jacr) jacr[k] = std::numeric_limits<double>::quiet_NaN();
  }
}
}  // namespace

void jacobian(const Chain& chain, const FkWorkspace& ws, double* jacp, double* jacr) {
  const int n = chain.dof();
  // Made for another chain: no out-of-bounds read, every entry NaN. Only the arrays read here
  // are checked (the per-call cost is part of the Jacobian's benchmark figure).
  const size_t nj = chain.joints().size();
  if (ws.axis_W.size() != nj || ws.anchor_W.size() != nj) [[unlikely]] {
    fill_nan(n, jacp, jacr);
    return;
  }
  for (int c = 0; c < n; ++c) {
    const int j = chain.coord_joint()[c];
    const Vec3& axis = ws.axis_W[j];
    Vec3 lin, ang;
    if (chain.joints()[j].type == JointType::kSlide) {
      lin = axis;
      ang = {0, 0, 0};
    } else {
      lin = cross(axis, sub(ws.p_WE, ws.anchor_W[j]));
      ang = axis;
    }
    for (int r = 0; r < 3; ++r) {
      if (jacp) jacp[r * n + c] = lin[r];
      if (jacr) jacr[r * n + c] = ang[r];
    }
  }
}

DerivativeWorkspace::DerivativeWorkspace(const Chain& chain)
    : fk(chain), fk_c(chain), q(chain.dof()), q_c(chain.dof()) {}

void jacobian_fd(const Chain& chain, const double* q, double eps, FdScheme scheme,
                 DerivativeWorkspace& ws, double* jacp) {
  const int n = chain.dof();
  std::copy(q, q + n, ws.q.begin());
  if (scheme == FdScheme::kForward) {
    forward_kinematics(chain, q, ws.fk);
    ws.p0 = ws.fk.p_WE;
  }
  for (int c = 0; c < n; ++c) {
    ws.q[c] = q[c] + eps;
    forward_kinematics(chain, ws.q.data(), ws.fk);
    const Vec3 plus = ws.fk.p_WE;
    Vec3 minus = ws.p0;
    double span = eps;
    if (scheme == FdScheme::kCentral) {
      ws.q[c] = q[c] - eps;
      forward_kinematics(chain, ws.q.data(), ws.fk);
      minus = ws.fk.p_WE;
      span = 2 * eps;
    }
    ws.q[c] = q[c];
    for (int r = 0; r < 3; ++r) jacp[r * n + c] = (plus[r] - minus[r]) / span;
  }
}

void jacobian_complex_step(const Chain& chain, const double* q, double h,
                           DerivativeWorkspace& ws, double* jacp) {
  const int n = chain.dof();
  for (int c = 0; c < n; ++c) ws.q_c[c] = q[c];
  for (int c = 0; c < n; ++c) {
    ws.q_c[c] = std::complex<double>(q[c], h);
    forward_kinematics(chain, ws.q_c.data(), ws.fk_c);
    ws.q_c[c] = q[c];
    for (int r = 0; r < 3; ++r) jacp[r * n + c] = ws.fk_c.p_WE[r].imag() / h;
  }
}

}  // namespace armkin
