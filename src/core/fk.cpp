#include "armkin/fk.hpp"

#include <cassert>

namespace armkin {

template <class T>
FkWorkspaceT<T>::FkWorkspaceT(const Chain& chain)
    : p_WB(chain.bodies.size()),
      q_WB(chain.bodies.size()),
      R_WB(chain.bodies.size()),
      axis_W(chain.joints.size()),
      anchor_W(chain.joints.size()) {}

template <class T>
void forward_kinematics(const Chain& chain, const T* q, FkWorkspaceT<T>& ws) {
  assert(ws.p_WB.size() == chain.bodies.size() && ws.axis_W.size() == chain.joints.size());
  const int nbody = static_cast<int>(chain.bodies.size());
  for (int b = 0; b < nbody; ++b) {
    const ChainBody& body = chain.bodies[b];
    Vec3T<T> p;
    QuatT<T> quat;
    // mj_kinematics: the fixed offset, rotated by the parent's xmat; composed with body_quat.
    if (b > 0) {
      p = add(rotate(ws.R_WB[b - 1], body.pos), ws.p_WB[b - 1]);
      quat = quat_multiply(ws.q_WB[b - 1], body.quat);
    } else {  // the parent is the world
      p = to_scalar<T>(body.pos);
      quat = to_scalar<T>(body.quat);
    }
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& jnt = chain.joints[j];
      // mj_kinematics: xaxis and xanchor from the orientation accumulated so far.
      ws.axis_W[j] = quat_rotate(quat, jnt.axis);
      ws.anchor_W[j] = add(quat_rotate(quat, jnt.pos), p);
      // A held joint sits at qpos0, where MuJoCo's (qpos - qpos0) is exactly zero.
      const T angle = jnt.coord >= 0 ? q[jnt.coord] - jnt.qpos0 : T(0);
      if (jnt.type == JointType::kSlide) {
        for (int k = 0; k < 3; ++k) p[k] += ws.axis_W[j][k] * angle;  // mju_addToScl3
      } else {
        quat = quat_multiply(quat, axis_angle_quat(jnt.axis, angle));
        // The rotation is about the anchor, not the body origin: move the origin back.
        p = sub(ws.anchor_W[j], quat_rotate(quat, jnt.pos));
      }
    }
    quat_normalize(quat);  // once per body, as mj_kinematics does
    ws.q_WB[b] = quat;
    ws.p_WB[b] = p;
    ws.R_WB[b] = quat_to_matrix(quat);
  }
  // The end frame is placed from its body's frame (mj_local2Global).
  const int last = nbody - 1;
  if (chain.end.kind == EndKind::kSite) {
    ws.p_WE = add(rotate(ws.R_WB[last], chain.end.pos), ws.p_WB[last]);
    ws.R_WE = quat_to_matrix(quat_multiply(ws.q_WB[last], chain.end.quat));
  } else {
    ws.p_WE = ws.p_WB[last];
    ws.R_WE = ws.R_WB[last];
  }
}

template struct FkWorkspaceT<double>;
template struct FkWorkspaceT<std::complex<double>>;
template void forward_kinematics<double>(const Chain&, const double*, FkWorkspace&);
template void forward_kinematics<std::complex<double>>(const Chain&, const std::complex<double>*,
                                                       FkWorkspaceC&);

}  // namespace armkin
