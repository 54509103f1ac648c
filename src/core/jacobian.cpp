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

// The columns, with the requested outputs fixed at compile time (no null test per entry).
template <bool kPosition, bool kRotation>
void columns(const Chain& chain, const FkWorkspace& ws, double* jacp, double* jacr) {
  const int n = chain.dof();
  const int* coord_joint = chain.coord_joint().data();
  const ChainJoint* joints = chain.joints().data();
  const Vec3* axis_W = ws.axis_W.data();
  const Vec3* anchor_W = ws.anchor_W.data();
  const Vec3 p_WE = ws.p_WE;
  for (int c = 0; c < n; ++c) {
    const int j = coord_joint[c];
    const Vec3& axis = axis_W[j];
    Vec3 lin, ang;
    if (joints[j].type == JointType::kSlide) {
      lin = axis;
      ang = {0, 0, 0};
    } else {
      lin = cross(axis, sub(p_WE, anchor_W[j]));
      ang = axis;
    }
    for (int r = 0; r < 3; ++r) {
      if constexpr (kPosition) jacp[r * n + c] = lin[r];
      if constexpr (kRotation) jacr[r * n + c] = ang[r];
    }
  }
}
}  // namespace

void jacobian(const Chain& chain, const FkWorkspace& ws, double* jacp, double* jacr) {
  // Made for another chain: no out-of-bounds read, every entry NaN. Only the arrays read here
  // are checked (the per-call cost is part of the Jacobian's benchmark figure).
  const size_t nj = chain.joints().size();
  if (ws.axis_W.size() != nj || ws.anchor_W.size() != nj) [[unlikely]]
    return fill_nan(chain.dof(), jacp, jacr);
  if (jacp && jacr)
    columns<true, true>(chain, ws, jacp, jacr);
  else if (jacp)
    columns<true, false>(chain, ws, jacp, nullptr);
  else if (jacr)
    columns<false, true>(chain, ws, nullptr, jacr);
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
