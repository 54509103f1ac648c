// Forward kinematics over a chain: one pass from the world to the end frame.
//
// Two kernels, one API. Both are templated on the scalar (double, or std::complex<double> for
// complex-step derivatives), and everything in armkin (Jacobian, IK, batch, the experiments)
// reaches them through the functions below.
// - FkKernel::kMujoco performs mj_kinematics' own operations in mj_kinematics' order, quaternions
//   and all, so that its double results equal MuJoCo 2.2.2's bit for bit. It is the proof that
//   armkin's arithmetic is MuJoCo's.
// - FkKernel::kFast (the default) runs the chain's joint-frame form (Chain::frames): fixed
//   rotations precomputed at extraction, each joint a turn about its own frame's z axis, rotation
//   matrices throughout, armkin's own vectorised sin/cos. Its results agree with MuJoCo's to
//   rounding (a few 1e-16 m, tested against MuJoCo on random and trap chains), at a fraction of
//   the cost.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/simd.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

enum class FkKernel {
  kFast,    // joint-frame form: agrees with MuJoCo to rounding
  kMujoco,  // mj_kinematics' operations in its order: bit-identical to MuJoCo 2.2.2
};
const char* to_string(FkKernel k);  // "fast" or "mujoco"
// "fast" or "mujoco"; throws InputError naming both.
FkKernel parse_fk_kernel(const std::string& name);

// What an FK call did. kWrongWorkspace: ws was made for a chain of another shape, or an array the
// call writes no longer has its size (checked on every call, in every build); nothing was computed
// and p_WE and R_WE are NaN.
enum class FkStatus { kOk, kWrongWorkspace };

// Workspace for FK: sized for one chain in the constructor, never reallocated afterwards.
// Frames are in the world (W) frame; B is a chain body, E the end frame. Every slot starts as NaN
// (Drake's habit), so a slot read before any kernel wrote it shows at once.
template <class T>
struct FkWorkspaceT {
  explicit FkWorkspaceT(const Chain& chain);
  // Whether ws was made for a chain of chain's shape (its bodies and joints): one comparison.
  bool made_for(const Chain& chain) const { return chain_shape_ == chain.shape(); }
  // made_for, and every array still has the size of one.
  bool fits(const Chain& chain) const {
    return made_for(chain) && p_WB.size() == chain.bodies().size() && q_WB.size() == chain.bodies().size() &&
           R_WB.size() == chain.bodies().size() && axis_W.size() == chain.joints().size() &&
           anchor_W.size() == chain.joints().size();
  }

  std::vector<Vec3T<T>> p_WB;      // (bodies) body origin in W, m           (mjData.xpos)
  std::vector<QuatT<T>> q_WB;      // (bodies) body orientation in W         (mjData.xquat)
  std::vector<Mat3T<T>> R_WB;      // (bodies) body rotation matrix in W     (mjData.xmat)
  std::vector<Vec3T<T>> axis_W;    // (joints) joint axis in W               (mjData.xaxis)
  std::vector<Vec3T<T>> anchor_W;  // (joints) joint anchor in W, m          (mjData.xanchor)
  Vec3T<T> p_WE{};                 // end frame origin in W, m               (site_xpos)
  Mat3T<T> R_WE{};                 // end frame rotation in W                (site_xmat)
  bool body_frames_written = false;  // the last forward_kinematics was kMujoco's

 private:
  uint64_t chain_shape_;  // Chain::shape() of the chain it was made for
};
using FkWorkspace = FkWorkspaceT<double>;
using FkWorkspaceC = FkWorkspaceT<std::complex<double>>;

// Fills ws from the chain coordinates q (chain.dof() values, rad or m): the end frame, and every
// joint's axis and anchor (what the Jacobian needs). The body frames p_WB, q_WB and R_WB are
// MuJoCo's body frames and only the kMujoco kernel writes them; kFast sets them to NaN (once,
// when the previous call had written them), so that no stale frame is read as current.
// ws must have been made for this chain (checked: kWrongWorkspace otherwise).
template <class T>
FkStatus forward_kinematics(const Chain& chain, const T* q, FkWorkspaceT<T>& ws,
                            FkKernel kernel = FkKernel::kFast);

// The same kernel, writing only the end frame (ws.p_WE, ws.R_WE); everything else in ws is left
// as it was. Its end frame is bit-identical to forward_kinematics' with the same kernel.
template <class T>
FkStatus forward_kinematics_end(const Chain& chain, const T* q, FkWorkspaceT<T>& ws,
                                FkKernel kernel = FkKernel::kFast);

// The fast kernel's end frames of `count` poses, computed across poses: four at a time in AVX2
// registers (eight with AVX-512F, two in the baseline build), one vector per coordinate. q: (count x dof), row by row.
// p_WE: (count x 3), m. R_WE: (count x 9), row-major, or null to skip the rotations. Within
// 5e-16 m (1e-15 per rotation entry) of forward_kinematics_end(chain, q + dof * i, ws) for every
// pose i, and within 1e-15 m of mj_kinematics on the SO-101 (tested): the AVX2 + FMA and AVX-512F
// builds fuse multiplies and adds and use a minimax sine; the baseline build gives its bits. One
// thread, no allocation; batch_fk spreads it over threads.
// lowest_z (count), or null: the lowest world z reached by the arm's moving geoms (chain.geoms
// with a joint frame: box, sphere, capsule, cylinder and ellipsoid exactly, other types by their
// bounding sphere), +inf when there are none; throws InputError for chains of more than 32
// coordinates.
void forward_kinematics_end_many(const Chain& chain, const double* q, int count, double* p_WE,
                                 double* R_WE, double* lowest_z = nullptr);

// forward_kinematics_end_many with the poses in columns (structure of arrays): coordinate c of
// pose i is q[c * stride + i] (stride >= count), and the end points go to x_WE, y_WE and z_WE
// (count each). The same results to the bit (the same arithmetic; only the loads and stores
// differ), without the transposes between rows and lanes: the layout of bulk sampling (the
// workspace). R_WE and lowest_z as above.
void forward_kinematics_end_columns(const Chain& chain, const double* q, size_t stride, int count,
                                    double* x_WE, double* y_WE, double* z_WE, double* R_WE = nullptr,
                                    double* lowest_z = nullptr);

namespace detail {
// The fast kernel's double builds, for the test that they agree bit for bit: forward_kinematics
// picks AVX2 at run time when the CPU has it, else the baseline (SSE2) build.
// forward_kinematics_end_many also has an AVX-512F build (kAvx512), chosen first when the CPU has
// it; the single-pose kernel has none.
// FkSimd, fk_many_simd and fk_simd_available: armkin/simd.hpp.
// forward_kinematics(chain, q, ws, FkKernel::kFast) with the given build; throws InputError when
// the CPU lacks it.
void forward_kinematics_simd(const Chain& chain, const double* q, FkWorkspace& ws, FkSimd simd);
// forward_kinematics_end_many with the given build (same contract).
void forward_kinematics_end_many_simd(const Chain& chain, const double* q, int count, double* p_WE,
                                      double* R_WE, FkSimd simd, double* lowest_z = nullptr);
void forward_kinematics_end_columns_simd(const Chain& chain, const double* q, size_t stride, int count,
                                         double* x_WE, double* y_WE, double* z_WE, double* R_WE, FkSimd simd,
                                         double* lowest_z = nullptr);
}  // namespace detail

extern template struct FkWorkspaceT<double>;
extern template struct FkWorkspaceT<std::complex<double>>;
extern template FkStatus forward_kinematics<double>(const Chain&, const double*, FkWorkspace&,
                                                   FkKernel);
extern template FkStatus forward_kinematics<std::complex<double>>(const Chain&,
                                                              const std::complex<double>*,
                                                              FkWorkspaceC&, FkKernel);
extern template FkStatus forward_kinematics_end<double>(const Chain&, const double*, FkWorkspace&,
                                                       FkKernel);
extern template FkStatus forward_kinematics_end<std::complex<double>>(const Chain&,
                                                                  const std::complex<double>*,
                                                                  FkWorkspaceC&, FkKernel);

}  // namespace armkin
