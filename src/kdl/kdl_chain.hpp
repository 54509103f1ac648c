// An armkin chain as an Orocos KDL chain, for side-by-side comparisons (ik --compare-kdl, the
// benchmarks). Only available when armkin was built with KDL (ARMKIN_HAVE_KDL, target
// armkin_kdl); the installed package does not carry it.
#pragma once

#ifdef ARMKIN_HAVE_KDL

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/spatial.hpp"

namespace armkin::kdl {

// The same kinematics as KDL segments: every chain body is a fixed segment with its body_pos /
// body_quat offset; each chain coordinate's joint is a RotAxis / TransAxis segment (a hinge
// between fixed moves to and back from its anchor jnt_pos); joints held at qpos0 are left out;
// the end frame's site offset comes last. KDL's joint value is MuJoCo's q - qpos0 (KDL's own
// joint offset is not relied on), and KDL numbers its joints in chain order, which may differ
// from the coordinates' order (ChainSpec::joints): to_kdl_q / from_kdl_q do both conversions.
struct KdlChain {
  KDL::Chain chain;
  std::vector<int> kdl_index;  // (dof) KDL joint index of chain coordinate c
  std::vector<double> qpos0;   // (dof) KDL order: the reference subtracted from q
  KDL::JntArray q_min, q_max;  // KDL values: limit_range - qpos0 (+-1e10 for an unlimited joint)
};

KdlChain to_kdl(const Chain& chain);

// Chain coordinates <-> KDL joint values (sizes must match; no allocation).
void to_kdl_q(const KdlChain& k, const double* q, KDL::JntArray& out);
void from_kdl_q(const KdlChain& k, const KDL::JntArray& in, double* q);

inline KDL::Vector to_kdl(const Vec3& v) { return KDL::Vector(v[0], v[1], v[2]); }
inline KDL::Rotation to_kdl(const Mat3& R) {
  return KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
}

}  // namespace armkin::kdl

#endif  // ARMKIN_HAVE_KDL
