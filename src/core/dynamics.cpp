#include "armkin/dynamics.hpp"

#include <cmath>

#include "armkin/error.hpp"
#include "motions.hpp"

namespace armkin {

DynamicsWorkspace::DynamicsWorkspace(const Chain& chain)
    : R_PJ(chain.frames().size()),
      p_PJ(chain.frames().size()),
      w(chain.frames().size()),
      dw(chain.frames().size()),
      a(chain.frames().size()),
      f(chain.frames().size()),
      n(chain.frames().size()),
      x(chain.quarter_turns().size()),
      sin_x(chain.quarter_turns().size()),
      cos_x(chain.quarter_turns().size()),
      chain_shape_(chain.shape()) {}

namespace {

Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

void check(const Chain& chain, const DynamicsWorkspace& ws) {
  if (!chain.has_inertia())
    throw InputError("the chain has no masses (its model was read without MuJoCo's compiler); inverse dynamics needs them");
  if (!ws.fits(chain)) throw InputError("the dynamics workspace was made for another chain");
}

// Each joint frame J_k in its parent P (the previous joint frame, the world for k = 0) is
// F_k M_k(q): the fixed transform, then the turn about, or the move along, J_k's z axis, by the
// FK kernel's own motions (the same sines and cosines). A forward pass carries velocities and
// accelerations out along the chain in each frame's own axes, a backward pass sums the forces each
// frame's subtree needs, and each coordinate's generalized force is the z component of its
// frame's moment (hinge) or force (slide). Without kMoving (gravity alone) every velocity and
// acceleration but the base's -g is zero, and the terms made of them are left out, not computed
// as zeros.
template <bool kMoving>
void rne(const Chain& chain, DynamicsWorkspace& ws, const double* q, const double* qd, const double* qdd,
         double* tau) {
  const std::vector<JointFrame>& frames = chain.frames();
  const std::vector<LinkInertia>& loads = chain.inertias();
  const int nf = static_cast<int>(frames.size());
  detail::joint_motions(chain, q, ws.x.data(), ws.sin_x.data(), ws.cos_x.data());
  const Vec3& g = chain.gravity();
  Vec3 w_P{}, dw_P{}, a_P{-g[0], -g[1], -g[2]};
  for (int k = 0; k < nf; ++k) {
    const JointFrame& fr = frames[k];
    const int c = fr.coord;
    Mat3& R = ws.R_PJ[k];
    Vec3& p = ws.p_PJ[k];
    R = fr.F.R;
    p = fr.F.p;
    if (c >= 0 && fr.slide) {
      p = add(p, scaled(Vec3{R[2], R[5], R[8]}, ws.x[k]));
    } else if (c >= 0) {
      const double ct = ws.cos_x[k], st = ws.sin_x[k];
      for (int i = 0; i < 3; ++i) {  // R <- R Rz(x)
        const double r0 = R[3 * i], r1 = R[3 * i + 1];
        R[3 * i] = r0 * ct + r1 * st;
        R[3 * i + 1] = r1 * ct - r0 * st;
      }
    }
    if constexpr (!kMoving) {  // only gravity, carried into J_k's axes
      ws.a[k] = a_P = rotate_transposed(R, a_P);
      continue;
    }
    const double v = c >= 0 && qd ? qd[c] : 0.0;
    const double acc = c >= 0 && qdd ? qdd[c] : 0.0;
    // The origin's acceleration, carried rigidly from P, then in J_k's axes.
    const Vec3 a_O = add(a_P, add(cross(dw_P, p), cross(w_P, cross(w_P, p))));
    Vec3 w_J = rotate_transposed(R, w_P);
    Vec3 dw_J = rotate_transposed(R, dw_P);
    Vec3 a_J = rotate_transposed(R, a_O);
    if (c >= 0 && fr.slide) {  // z (v) moves the origin: Coriolis 2 w x z v, and z acc
      const Vec3 wz = cross(w_J, Vec3{0, 0, v});
      a_J = {a_J[0] + 2 * wz[0], a_J[1] + 2 * wz[1], a_J[2] + 2 * wz[2] + acc};
    } else if (c >= 0) {  // z (v) turns the frame: (w x z) v, and z acc
      dw_J = {dw_J[0] + w_J[1] * v, dw_J[1] - w_J[0] * v, dw_J[2] + acc};
      w_J[2] += v;
    }
    ws.w[k] = w_P = w_J;
    ws.dw[k] = dw_P = dw_J;
    ws.a[k] = a_P = a_J;
  }
  Vec3 f_child{}, n_child{};  // the subtree after frame k, in J_k's axes, the moment about J_k's origin
  for (int k = nf - 1; k >= 0; --k) {
    const LinkInertia& L = loads[k];
    Vec3 f, n;
    if constexpr (kMoving) {
      const Vec3& w = ws.w[k];
      const Vec3& dw = ws.dw[k];
      // The load's centre: m a_c; about it, I dw + w x I w.
      const Vec3 a_c = add(ws.a[k], add(cross(dw, L.com), cross(w, cross(w, L.com))));
      const Vec3 F = scaled(a_c, L.mass);
      const Vec3 N = add(rotate(L.inertia, dw), cross(w, rotate(L.inertia, w)));
      f = add(F, f_child);
      n = add(add(N, cross(L.com, F)), n_child);
    } else {  // at rest: m a at the centre, no moment about it
      const Vec3 F = scaled(ws.a[k], L.mass);
      f = add(F, f_child);
      n = add(cross(L.com, F), n_child);
    }
    ws.f[k] = f;
    ws.n[k] = n;
    const JointFrame& fr = frames[k];
    if (fr.coord >= 0) tau[fr.coord] = fr.slide ? f[2] : n[2];
    // Into the parent's axes, the moment about the parent's origin.
    f_child = rotate(ws.R_PJ[k], f);
    n_child = add(rotate(ws.R_PJ[k], n), cross(ws.p_PJ[k], f_child));
  }
}

}  // namespace

void inverse_dynamics(const Chain& chain, DynamicsWorkspace& ws, const double* q, const double* qd,
                      const double* qdd, double* tau) {
  check(chain, ws);
  rne<true>(chain, ws, q, qd, qdd, tau);
}

void gravity_torques(const Chain& chain, DynamicsWorkspace& ws, const double* q, double* tau) {
  check(chain, ws);
  rne<false>(chain, ws, q, nullptr, nullptr, tau);
}

void armature_torques(const Chain& chain, const double* qdd, double* tau) {
  for (int c = 0; c < chain.dof(); ++c) tau[c] = chain.armature()[c] * qdd[c];
}

}  // namespace armkin
