#include "armkin/dynamics.hpp"

#include <cmath>

#include "armkin/error.hpp"
#include "motions.hpp"
#include "trig.hpp"

namespace armkin {

DynamicsWorkspace::DynamicsWorkspace(const Chain& chain)
    : p_PJ(chain.frames().size()),
      a(chain.frames().size()),
      columns(kColumns * chain.quarter_turns().size()),
      x(chain.quarter_turns().size()),
      sin_x(chain.quarter_turns().size()),
      cos_x(chain.quarter_turns().size()),
      chain_shape_(chain.shape()) {}

namespace {

#if defined(__GNUC__)
#define ARMKIN_DYN_INLINE inline __attribute__((always_inline))
#define ARMKIN_DYN_LAMBDA_INLINE __attribute__((always_inline))
#else
#define ARMKIN_DYN_LAMBDA_INLINE
#define ARMKIN_DYN_INLINE inline
#endif

Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

// dst = v entry by entry: GCC otherwise assembles a Vec3 on the stack one double at a time and
// copies it as 16 bytes, a load that stalls on the failed store-to-load forwarding.
ARMKIN_DYN_INLINE void put(Vec3& dst, const Vec3& v) {
  dst[0] = v[0];
  dst[1] = v[1];
  dst[2] = v[2];
}

void check(const Chain& chain, const DynamicsWorkspace& ws) {
  if (!chain.has_inertia())
    throw InputError("the chain has no masses (its model was read without MuJoCo's compiler); inverse dynamics needs them");
  if (!ws.fits(chain)) throw InputError("the dynamics workspace was made for another chain");
}

// Frame k's rotation from its parent, R_PJ = F.R Rz(x), applied as its two factors in the form
// each takes (chain.hpp's FixedTransform kinds; the FK kernel's steps): F.R as the identity, a
// turn about x, a signed permutation (exact) or a full product, and Rz(x) as one turn of x and y
// by the FK's own sine and cosine, only for a moving hinge. The form is a template argument, so
// that each frame branches once and no 3x3 product is made unless F is general.
enum class Form : int { kIdentity, kAboutX, kPermutation, kGeneral };

Form form_of(const JointFrame& fr) {
  using Kind = FixedTransform::Kind;
  switch (fr.F.kind) {
    case Kind::kIdentity: return Form::kIdentity;
    case Kind::kAboutX:  // a quarter turn about x is also a permutation (column and sign set)
      return fr.step == JointFrame::Step::kTurnQuarterX ? Form::kPermutation : Form::kAboutX;
    case Kind::kPermutation: return Form::kPermutation;
    default: return Form::kGeneral;
  }
}

// A signed permutation's columns, as a template argument: column j of F.R is signed unit vector
// kColumns[kPerm][j], so that the entries are picked in registers, not through an index.
constexpr int kPermColumns[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

int perm_of(const FixedTransform& F) {
  for (int i = 0; i < 6; ++i)
    if (F.column[0] == kPermColumns[i][0] && F.column[1] == kPermColumns[i][1]) return i;
  return 0;
}

template <Form kForm, bool kTurns, int kPerm = 0>
struct Rotation {
  const FixedTransform& F;
  double c, s;

  // v in P's axes -> J's: Rz(x)^T F.R^T v.
  ARMKIN_DYN_INLINE Vec3 to_child(const Vec3& v) const {
    const Mat3& R = F.R;
    Vec3 u;
    if constexpr (kForm == Form::kIdentity) {
      u = v;
    } else if constexpr (kForm == Form::kAboutX) {
      u = {v[0], R[4] * v[1] + R[7] * v[2], R[5] * v[1] + R[8] * v[2]};
    } else if constexpr (kForm == Form::kPermutation) {
      for (int j = 0; j < 3; ++j) u[j] = F.sign[j] * v[kPermColumns[kPerm][j]];
    } else {
      u = rotate_transposed(R, v);
    }
    if constexpr (!kTurns) return u;
    return {c * u[0] + s * u[1], c * u[1] - s * u[0], u[2]};
  }

  // u in J's axes -> P's: F.R Rz(x) u.
  ARMKIN_DYN_INLINE Vec3 to_parent(const Vec3& u_J) const {
    const Mat3& R = F.R;
    Vec3 u = u_J;
    if constexpr (kTurns) u = {c * u_J[0] - s * u_J[1], s * u_J[0] + c * u_J[1], u_J[2]};
    if constexpr (kForm == Form::kIdentity) {
      return u;
    } else if constexpr (kForm == Form::kAboutX) {
      return {u[0], R[4] * u[1] + R[5] * u[2], R[7] * u[1] + R[8] * u[2]};
    } else if constexpr (kForm == Form::kPermutation) {
      Vec3 v;
      for (int j = 0; j < 3; ++j) v[kPermColumns[kPerm][j]] = F.sign[j] * u[j];
      return v;
    } else {
      return rotate(R, u);
    }
  }
};

// Calls body(rotation) with frame k's rotation in its form.
template <bool kTurns, class Body>
ARMKIN_DYN_INLINE void with_permutation(const JointFrame& fr, double c, double s, Body&& body) {
  switch (perm_of(fr.F)) {
    case 0: return body(Rotation<Form::kPermutation, kTurns, 0>{fr.F, c, s});
    case 1: return body(Rotation<Form::kPermutation, kTurns, 1>{fr.F, c, s});
    case 2: return body(Rotation<Form::kPermutation, kTurns, 2>{fr.F, c, s});
    case 3: return body(Rotation<Form::kPermutation, kTurns, 3>{fr.F, c, s});
    case 4: return body(Rotation<Form::kPermutation, kTurns, 4>{fr.F, c, s});
    default: return body(Rotation<Form::kPermutation, kTurns, 5>{fr.F, c, s});
  }
}
template <class Body>
ARMKIN_DYN_INLINE void with_rotation(const JointFrame& fr, double c, double s, Body&& body) {
  const bool turns = fr.coord >= 0 && !fr.slide;
  switch (form_of(fr)) {
    case Form::kIdentity:
      return turns ? body(Rotation<Form::kIdentity, true>{fr.F, c, s}) : body(Rotation<Form::kIdentity, false>{fr.F, c, s});
    case Form::kAboutX:
      return turns ? body(Rotation<Form::kAboutX, true>{fr.F, c, s}) : body(Rotation<Form::kAboutX, false>{fr.F, c, s});
    case Form::kPermutation:
      return turns ? with_permutation<true>(fr, c, s, body) : with_permutation<false>(fr, c, s, body);
    case Form::kGeneral:
      return turns ? body(Rotation<Form::kGeneral, true>{fr.F, c, s}) : body(Rotation<Form::kGeneral, false>{fr.F, c, s});
  }
}

// (Vectors pass through references: one returned by value would change the ABI of a function
// compiled for the baseline.)
template <class V>
ARMKIN_DYN_INLINE void load_lanes(V& v, const double* p) {
  __builtin_memcpy(&v, p, sizeof(V));
}
template <class V>
ARMKIN_DYN_INLINE void store_lanes(double* p, const V& v) {
  using Unaligned __attribute__((aligned(8))) = V;  // one unaligned store, not a copy through the stack
  *reinterpret_cast<Unaligned*>(p) = v;
}

// Each load's force and moment, for as many frames at once as V has lanes (none of it depends on
// the next frame's): the force m a_c at the load's centre, and about J_k's origin the moment
// I dw + w x I w + c x m a_c. Lane by lane the same IEEE operations as one frame's, in the same
// order. The frames are padded to 8 in both column sets, so whole vectors are read and written.
template <class V, int kStride>
ARMKIN_DYN_INLINE void load_forces(const double* loads, double* col, int runtime_stride, int nf) {
  const int stride = kStride > 0 ? kStride : runtime_stride;
  using W = DynamicsWorkspace;
  constexpr int kLanes = sizeof(V) / sizeof(double);
  for (int k = 0; k < nf; k += kLanes) {
    Vec3T<V> w, dw, a, com;
    V m;
    Mat3T<V> I;
    for (int i = 0; i < 3; ++i) {
      load_lanes(w[i], col + (W::kW + i) * stride + k);
      load_lanes(dw[i], col + (W::kDw + i) * stride + k);
      load_lanes(a[i], col + (W::kA + i) * stride + k);
      load_lanes(com[i], loads + (Chain::kLoadCom + i) * stride + k);
    }
    load_lanes(m, loads + Chain::kLoadMass * stride + k);
    for (int i = 0; i < 9; ++i) load_lanes(I[i], loads + (Chain::kLoadInertia + i) * stride + k);
    const Vec3T<V> a_c = add(a, add(cross(dw, com), cross(w, cross(w, com))));
    const Vec3T<V> F{a_c[0] * m, a_c[1] * m, a_c[2] * m};
    const Vec3T<V> N = add(rotate(I, dw), cross(w, rotate(I, w)));
    const Vec3T<V> n = add(N, cross(com, F));
    for (int i = 0; i < 3; ++i) {
      store_lanes(col + (W::kForce + i) * stride + k, F[i]);
      store_lanes(col + (W::kMoment + i) * stride + k, n[i]);
    }
  }
}

// Each joint frame J_k in its parent P (the previous joint frame, the world for k = 0) is
// F_k M_k(q): the fixed transform, then the turn about, or the move along, J_k's z axis, by the
// FK kernel's own motions (the same sines and cosines). A forward pass carries velocities and
// accelerations out along the chain in each frame's own axes, a vector pass over the frames makes
// each load's force and moment (load_forces), a backward pass sums them over each frame's subtree,
// and each coordinate's generalized force is the z component of its frame's moment (hinge) or
// force (slide).
template <class V, int kStride>
ARMKIN_DYN_INLINE void rne_moving_kernel(const Chain& chain, DynamicsWorkspace& ws, const double* qd, const double* qdd, double* tau) {
  using W = DynamicsWorkspace;
  const JointFrame* frames = chain.frames().data();
  const int nf = static_cast<int>(chain.frames().size());
  const int stride = kStride > 0 ? kStride : static_cast<int>(ws.x.size());
  double* col = ws.columns.data();
  const auto put_column = [&](int v, int k, const Vec3& u) ARMKIN_DYN_LAMBDA_INLINE {
    col[v * stride + k] = u[0];
    col[(v + 1) * stride + k] = u[1];
    col[(v + 2) * stride + k] = u[2];
  };
  const Vec3& g = chain.gravity();
  Vec3 w_P{}, dw_P{}, a_P{-g[0], -g[1], -g[2]};
  for (int k = 0; k < nf; ++k) {
    const JointFrame& fr = frames[k];
    const int c = fr.coord;
    Vec3 p = fr.F.p;
    if (c >= 0 && fr.slide) p = add(p, scaled(Vec3{fr.F.R[2], fr.F.R[5], fr.F.R[8]}, ws.x[k]));
    put(ws.p_PJ[k], p);
    const double v = c >= 0 && qd ? qd[c] : 0.0;
    const double acc = c >= 0 && qdd ? qdd[c] : 0.0;
    // The origin's acceleration, carried rigidly from P, then in J_k's axes.
    const Vec3 a_O = add(a_P, add(cross(dw_P, p), cross(w_P, cross(w_P, p))));
    Vec3 w_J, dw_J, a_J;
    with_rotation(fr, ws.cos_x[k], ws.sin_x[k], [&](const auto& R) ARMKIN_DYN_LAMBDA_INLINE {
      w_J = R.to_child(w_P);
      dw_J = R.to_child(dw_P);
      a_J = R.to_child(a_O);
    });
    if (c >= 0 && fr.slide) {  // z (v) moves the origin: Coriolis 2 w x z v, and z acc
      const Vec3 wz = cross(w_J, Vec3{0, 0, v});
      a_J = {a_J[0] + 2 * wz[0], a_J[1] + 2 * wz[1], a_J[2] + 2 * wz[2] + acc};
    } else if (c >= 0) {  // z (v) turns the frame: (w x z) v, and z acc
      dw_J = {dw_J[0] + w_J[1] * v, dw_J[1] - w_J[0] * v, dw_J[2] + acc};
      w_J[2] += v;
    }
    put_column(W::kW, k, w_J);
    put_column(W::kDw, k, dw_J);
    put_column(W::kA, k, a_J);
    put(w_P, w_J);
    put(dw_P, dw_J);
    put(a_P, a_J);
  }
  load_forces<V, kStride>(chain.load_columns().data(), col, stride, nf);
  Vec3 f_child{}, n_child{};  // the subtree after frame k, in J_k's axes, the moment about J_k's origin
  for (int k = nf - 1; k >= 0; --k) {
    const Vec3 F{col[W::kForce * stride + k], col[(W::kForce + 1) * stride + k], col[(W::kForce + 2) * stride + k]};
    const Vec3 N{col[W::kMoment * stride + k], col[(W::kMoment + 1) * stride + k], col[(W::kMoment + 2) * stride + k]};
    const Vec3 f = add(F, f_child);
    const Vec3 n = add(N, n_child);
    const JointFrame& fr = frames[k];
    if (fr.coord >= 0) tau[fr.coord] = fr.slide ? f[2] : n[2];
    if (k == 0) break;  // the base takes the rest: nothing reads it
    // Into the parent's axes, the moment about the parent's origin.
    with_rotation(fr, ws.cos_x[k], ws.sin_x[k], [&](const auto& R) ARMKIN_DYN_LAMBDA_INLINE {
      f_child = R.to_parent(f);
      n_child = add(R.to_parent(n), cross(ws.p_PJ[k], f_child));
    });
  }
}

// At rest every acceleration is the base's -g, carried into each frame's axes (a_k), and the
// subtree after frame k only weighs: its force is subtree_mass a_k and its moment about J_k's
// origin S_k x a_k, with S_k its first moment about that origin. S_k is the load's own first
// moment plus the later loads' at the next origin (LinkInertia::first_moment, a slide's motion
// added here), plus S_{k+1} turned into J_k's axes: one rotation per frame each way.
void rne_gravity(const Chain& chain, DynamicsWorkspace& ws, double* tau) {
  const JointFrame* frames = chain.frames().data();
  const LinkInertia* loads = chain.inertias().data();
  const int nf = static_cast<int>(chain.frames().size());
  const Vec3& g = chain.gravity();
  Vec3 a_P{-g[0], -g[1], -g[2]};
  for (int k = 0; k < nf; ++k) {
    with_rotation(frames[k], ws.cos_x[k], ws.sin_x[k], [&](const auto& R) ARMKIN_DYN_LAMBDA_INLINE { a_P = R.to_child(a_P); });
    put(ws.a[k], a_P);
  }
  Vec3 S_child{};  // S_{k+1} in J_k's axes
  for (int k = nf - 1; k >= 0; --k) {
    const LinkInertia& L = loads[k];
    const JointFrame& fr = frames[k];
    Vec3 S = add(L.first_moment, S_child);
    if (k + 1 < nf && frames[k + 1].slide && frames[k + 1].coord >= 0) {  // the next origin moved along F's z
      const JointFrame& next = frames[k + 1];
      const double d = loads[k + 1].subtree_mass * ws.x[k + 1];
      S = add(S, scaled(Vec3{next.F.R[2], next.F.R[5], next.F.R[8]}, d));
    }
    const Vec3& a = ws.a[k];
    if (fr.coord >= 0) tau[fr.coord] = fr.slide ? L.subtree_mass * a[2] : S[0] * a[1] - S[1] * a[0];
    if (k == 0) break;
    with_rotation(fr, ws.cos_x[k], ws.sin_x[k], [&](const auto& R) ARMKIN_DYN_LAMBDA_INLINE { S_child = R.to_parent(S); });
  }
}

// Baseline x86-64 (the loads' pass two frames at a time) and, chosen at run time, AVX2 (four)
// and AVX-512F (eight) builds of the moving pass: the same IEEE operations in every build (no
// FMA: the core is compiled with -ffp-contract=off), so the same bits.
void rne_moving(const Chain& chain, DynamicsWorkspace& ws, const double* qd, const double* qdd, double* tau) {
  // Up to 8 frames (most arms), the columns' stride is a constant: their addresses are offsets.
  if (ws.x.size() == 8) return rne_moving_kernel<Lanes2, 8>(chain, ws, qd, qdd, tau);
  rne_moving_kernel<Lanes2, 0>(chain, ws, qd, qdd, tau);
}
#if defined(__x86_64__) && defined(__GNUC__)
#define ARMKIN_DYN_AVX2 1
__attribute__((target("avx2"))) void rne_moving_avx2(const Chain& chain, DynamicsWorkspace& ws, const double* qd,
                                                     const double* qdd, double* tau) {
  // Up to 8 frames (most arms), the columns' stride is a constant: their addresses are offsets.
  if (ws.x.size() == 8) return rne_moving_kernel<Lanes4, 8>(chain, ws, qd, qdd, tau);
  rne_moving_kernel<Lanes4, 0>(chain, ws, qd, qdd, tau);
}
using Lanes8 = double __attribute__((vector_size(64)));
__attribute__((target("avx512f"))) void rne_moving_avx512(const Chain& chain, DynamicsWorkspace& ws, const double* qd,
                                                     const double* qdd, double* tau) {
  // Up to 8 frames (most arms), the columns' stride is a constant: their addresses are offsets.
  if (ws.x.size() == 8) return rne_moving_kernel<Lanes8, 8>(chain, ws, qd, qdd, tau);
  rne_moving_kernel<Lanes8, 0>(chain, ws, qd, qdd, tau);
}
const bool kAvx2 = __builtin_cpu_supports("avx2");
const bool kAvx512 = __builtin_cpu_supports("avx512f");
#else
#define ARMKIN_DYN_AVX2 0
#endif

}  // namespace

void inverse_dynamics(const Chain& chain, DynamicsWorkspace& ws, const double* q, const double* qd,
                      const double* qdd, double* tau) {
  check(chain, ws);
  detail::joint_motions(chain, q, ws.x.data(), ws.sin_x.data(), ws.cos_x.data());
#if ARMKIN_DYN_AVX2
  if (kAvx512) return rne_moving_avx512(chain, ws, qd, qdd, tau);
  if (kAvx2) return rne_moving_avx2(chain, ws, qd, qdd, tau);
#endif
  rne_moving(chain, ws, qd, qdd, tau);
}

void gravity_torques(const Chain& chain, DynamicsWorkspace& ws, const double* q, double* tau) {
  check(chain, ws);
  detail::joint_motions(chain, q, ws.x.data(), ws.sin_x.data(), ws.cos_x.data());
  rne_gravity(chain, ws, tau);
}

void armature_torques(const Chain& chain, const double* qdd, double* tau) {
  for (int c = 0; c < chain.dof(); ++c) tau[c] = chain.armature()[c] * qdd[c];
}

}  // namespace armkin
