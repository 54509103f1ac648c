// armkin chain -> KDL chain.
#include "kdl/kdl_chain.hpp"

#include <algorithm>

#include "armkin/random.hpp"

namespace armkin::kdl {

namespace {
KDL::Frame offset_frame(const Vec3& pos, const Quat& q) {
  // KDL's quaternion order is (x, y, z, w).
  return KDL::Frame(KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]), to_kdl(pos));
}
}  // namespace

KdlChain to_kdl(const Chain& chain) {
  KdlChain k;
  const int n = chain.dof();
  k.kdl_index.assign(n, -1);
  int next = 0;
  for (const ChainBody& body : chain.bodies()) {
    k.chain.addSegment(KDL::Segment(body.name, KDL::Joint(KDL::Joint::Fixed), offset_frame(body.pos, body.quat)));
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& jnt = chain.joints()[j];
      if (jnt.coord < 0) continue;  // held at qpos0: no motion
      const auto type = jnt.type == JointType::kSlide ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
      // A hinge turns about its anchor: move to the anchor, turn, move back (fixed frames,
      // rather than KDL's joint origin, whose meaning differs between KDL releases).
      const bool anchored = type == KDL::Joint::RotAxis && (jnt.pos[0] != 0 || jnt.pos[1] != 0 || jnt.pos[2] != 0);
      const KDL::Vector anchor = to_kdl(jnt.pos);
      if (anchored)
        k.chain.addSegment(KDL::Segment(jnt.name + "/anchor", KDL::Joint(KDL::Joint::Fixed), KDL::Frame(anchor)));
      k.chain.addSegment(KDL::Segment(
          jnt.name, KDL::Joint(jnt.name, KDL::Vector::Zero(), to_kdl(jnt.axis), type),
          anchored ? KDL::Frame(-anchor) : KDL::Frame::Identity()));
      k.kdl_index[jnt.coord] = next++;
      k.qpos0.push_back(jnt.qpos0);
    }
  }
  k.chain.addSegment(KDL::Segment(chain.end().name, KDL::Joint(KDL::Joint::Fixed),
                                  offset_frame(chain.end().pos, chain.end().quat)));
  k.q_min.resize(n);
  k.q_max.resize(n);
  for (int c = 0; c < n; ++c) {
    const Range r = limit_range(chain, c);
    const int i = k.kdl_index[c];
    k.q_min(i) = std::max(r.lower, -1e10) - k.qpos0[i];
    k.q_max(i) = std::min(r.upper, 1e10) - k.qpos0[i];
  }
  return k;
}

void to_kdl_q(const KdlChain& k, const double* q, KDL::JntArray& out) {
  for (size_t c = 0; c < k.kdl_index.size(); ++c) {
    const int i = k.kdl_index[c];
    out(i) = q[c] - k.qpos0[i];
  }
}

void from_kdl_q(const KdlChain& k, const KDL::JntArray& in, double* q) {
  for (size_t c = 0; c < k.kdl_index.size(); ++c) {
    const int i = k.kdl_index[c];
    q[c] = in(i) + k.qpos0[i];
  }
}

}  // namespace armkin::kdl
