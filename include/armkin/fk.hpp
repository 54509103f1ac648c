// Forward kinematics over a chain: one pass from the world to the end frame.
//
// The kernel is templated on the scalar (double, or std::complex<double> for complex-step
// derivatives); it is the only FK in armkin. For double it performs mj_kinematics' operations in
// mj_kinematics' order, so its results agree with MuJoCo's to the last bit or within rounding.
#pragma once

#include <complex>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

// Workspace for FK: sized for one chain in the constructor, never reallocated afterwards.
// Frames are in the world (W) frame; B is a chain body, E the end frame.
template <class T>
struct FkWorkspaceT {
  explicit FkWorkspaceT(const Chain& chain);

  std::vector<Vec3T<T>> p_WB;      // (bodies) body origin in W, m           (mjData.xpos)
  std::vector<QuatT<T>> q_WB;      // (bodies) body orientation in W         (mjData.xquat)
  std::vector<Mat3T<T>> R_WB;      // (bodies) body rotation matrix in W     (mjData.xmat)
  std::vector<Vec3T<T>> axis_W;    // (joints) joint axis in W               (mjData.xaxis)
  std::vector<Vec3T<T>> anchor_W;  // (joints) joint anchor in W, m          (mjData.xanchor)
  Vec3T<T> p_WE{};                 // end frame origin in W, m               (site_xpos)
  Mat3T<T> R_WE{};                 // end frame rotation in W                (site_xmat)
};
using FkWorkspace = FkWorkspaceT<double>;
using FkWorkspaceC = FkWorkspaceT<std::complex<double>>;

// Fills ws from the chain coordinates q (chain.dof() values, rad or m). ws must have been made
// for this chain; its sizes are checked only in debug builds, since this is the hot path.
template <class T>
void forward_kinematics(const Chain& chain, const T* q, FkWorkspaceT<T>& ws);

// The same kernel, writing only the end frame (ws.p_WE, ws.R_WE): the body frames, axes and
// anchors are left as they were. Its end frame is bit-identical to forward_kinematics'.
template <class T>
void forward_kinematics_end(const Chain& chain, const T* q, FkWorkspaceT<T>& ws);

// End frames of two poses q_a and q_b (dof values each) in one pass of the same kernel on
// two-lane SIMD values: each lane performs exactly the scalar operations, so both results are
// bit-identical to forward_kinematics_end's. Writes p_WE (2 x 3, pose a first) and, unless null,
// R_WE (2 x 9). ws is used only for chains of more than 32 coordinates. For batch throughput.
void forward_kinematics_end_x2(const Chain& chain, const double* q_a, const double* q_b,
                               FkWorkspace& ws, double* p_WE, double* R_WE);

extern template struct FkWorkspaceT<double>;
extern template struct FkWorkspaceT<std::complex<double>>;
extern template void forward_kinematics<double>(const Chain&, const double*, FkWorkspace&);
extern template void forward_kinematics<std::complex<double>>(const Chain&,
                                                              const std::complex<double>*,
                                                              FkWorkspaceC&);
extern template void forward_kinematics_end<double>(const Chain&, const double*, FkWorkspace&);
extern template void forward_kinematics_end<std::complex<double>>(const Chain&,
                                                                  const std::complex<double>*,
                                                                  FkWorkspaceC&);

}  // namespace armkin
