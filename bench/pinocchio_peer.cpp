// Pinocchio's side of pinocchio_peer.hpp: headers from the pin wheel's cmeel prefix, Eigen from
// Debian (the prefix holds none); linked to its libpinocchio_default only (no parser, so no
// second urdfdom in the process).
#include "pinocchio_peer.hpp"

#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <cmath>
#include <stdexcept>

namespace armkin::peer {

namespace {
pinocchio::SE3 se3(const Quat& q, const Vec3& p) {
  Eigen::Quaterniond e(q[0], q[1], q[2], q[3]);
  return pinocchio::SE3(e.normalized().toRotationMatrix(), Eigen::Vector3d(p[0], p[1], p[2]));
}

Eigen::Matrix3d matrix(const Mat3& R) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data()); }
Eigen::Vector3d vector(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
}  // namespace

struct PinocchioArm::Impl {
  pinocchio::Model model;
  pinocchio::Data data;
  pinocchio::FrameIndex frame = 0;
  Eigen::MatrixXd J;
  Eigen::VectorXd q, v, a;
};

PinocchioArm::PinocchioArm(const Chain& chain) : impl_(std::make_unique<Impl>()) {
  pinocchio::Model& m = impl_->model;
  pinocchio::JointIndex parent = 0;
  pinocchio::FrameIndex parent_frame = 0;
  // The current MuJoCo body frame in the last Pinocchio joint's frame (the world's at first).
  pinocchio::SE3 pending = pinocchio::SE3::Identity();
  for (const ChainBody& body : chain.bodies()) {
    pending = pending * se3(body.quat, body.pos);
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& cj = chain.joints()[j];
      if (cj.type != JointType::kHinge || cj.coord < 0 || cj.qpos0 != 0)
        throw std::invalid_argument("pinocchio peer: joint '" + cj.name + "' is not a moving hinge at qpos0 = 0");
      // The joint frame: at the anchor, with the body's axes; the hinge turns about cj.axis.
      const pinocchio::SE3 anchor(Eigen::Matrix3d::Identity(), Eigen::Vector3d(cj.pos[0], cj.pos[1], cj.pos[2]));
      pinocchio::JointModelRevoluteUnaligned jm(Eigen::Vector3d(cj.axis[0], cj.axis[1], cj.axis[2]));
      Eigen::VectorXd lo(1), hi(1), big(1);
      lo[0] = cj.limited ? cj.lower : -1e10;
      hi[0] = cj.limited ? cj.upper : 1e10;
      big[0] = 1e10;
      parent = m.addJoint(parent, jm, pending * anchor, cj.name, big, big, lo, hi);
      parent_frame = m.addJointFrame(parent);
      pending = anchor.inverse();
    }
  }
  const EndFrame& end = chain.end();
  impl_->frame = m.addFrame(
      pinocchio::Frame(end.name, parent, parent_frame, pending * se3(end.quat, end.pos), pinocchio::OP_FRAME));
  impl_->data = pinocchio::Data(m);
  impl_->J = Eigen::MatrixXd::Zero(6, m.nv);
  impl_->q = pinocchio::neutral(m);
  impl_->v = Eigen::VectorXd::Zero(m.nv);
  impl_->a = Eigen::VectorXd::Zero(m.nv);
  if (m.nq != chain.dof()) throw std::invalid_argument("pinocchio peer: nq differs from the chain's dof");
  if (!chain.has_inertia()) return;
  // Each load is given in armkin's joint frame J_k (z along the axis, its own twist), Pinocchio's
  // joint k + 1 has the body's axes: both placed in the world at q = 0, the load moved between them.
  pinocchio::forwardKinematics(m, impl_->data, impl_->q);
  pinocchio::SE3 X_WJ = pinocchio::SE3::Identity();
  for (size_t k = 0; k < chain.frames().size(); ++k) {
    const JointFrame& fr = chain.frames()[k];
    const double th = fr.motion_offset + fr.quarter_turns * (M_PI / 2);
    X_WJ = X_WJ * pinocchio::SE3(matrix(fr.F.R), vector(fr.F.p)) *
           pinocchio::SE3(Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero());
    const LinkInertia& L = chain.inertias()[k];
    const pinocchio::Inertia I_J(L.mass, vector(L.com), matrix(L.inertia));
    m.inertias[k + 1] = (impl_->data.oMi[k + 1].inverse() * X_WJ).act(I_J);
  }
  m.gravity.linear(vector(chain.gravity()));
}

PinocchioArm::~PinocchioArm() = default;

std::string PinocchioArm::version() { return PINOCCHIO_VERSION; }

int PinocchioArm::dof() const { return impl_->model.nq; }

void PinocchioArm::fk(const double* q, double* p_WE, double* R_WE) {
  Impl& s = *impl_;
  s.q = Eigen::Map<const Eigen::VectorXd>(q, s.model.nq);
  pinocchio::forwardKinematics(s.model, s.data, s.q);
  const pinocchio::SE3& M = pinocchio::updateFramePlacement(s.model, s.data, s.frame);
  for (int r = 0; r < 3; ++r) {
    p_WE[r] = M.translation()[r];
    for (int c = 0; c < 3; ++c) R_WE[3 * r + c] = M.rotation()(r, c);
  }
}

void PinocchioArm::jacobian(const double* q, double* jac) {
  Impl& s = *impl_;
  s.q = Eigen::Map<const Eigen::VectorXd>(q, s.model.nq);
  s.J.setZero();
  pinocchio::computeFrameJacobian(s.model, s.data, s.q, s.frame, pinocchio::LOCAL_WORLD_ALIGNED, s.J);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jac, 6, s.model.nv) = s.J;
}

bool PinocchioArm::ik(const double* target, double tol, int max_iterations, double* q) {
  Impl& s = *impl_;
  const Eigen::Vector3d t(target[0], target[1], target[2]);
  constexpr double kDamp = 1e-6;
  s.q = Eigen::Map<const Eigen::VectorXd>(q, s.model.nq);
  bool converged = false;
  for (int it = 0; it < max_iterations; ++it) {
    pinocchio::forwardKinematics(s.model, s.data, s.q);
    const Eigen::Vector3d err = pinocchio::updateFramePlacement(s.model, s.data, s.frame).translation() - t;
    if (err.norm() <= tol) {
      converged = true;
      break;
    }
    s.J.setZero();
    pinocchio::computeFrameJacobian(s.model, s.data, s.q, s.frame, pinocchio::LOCAL_WORLD_ALIGNED, s.J);
    const auto Jp = s.J.topRows<3>();
    Eigen::Matrix3d JJt = Jp * Jp.transpose();
    JJt.diagonal().array() += kDamp;
    s.v.noalias() = -Jp.transpose() * JJt.ldlt().solve(err);
    s.q = pinocchio::integrate(s.model, s.q, s.v)
              .cwiseMax(s.model.lowerPositionLimit)
              .cwiseMin(s.model.upperPositionLimit);
  }
  Eigen::Map<Eigen::VectorXd>(q, s.model.nq) = s.q;
  return converged;
}

void PinocchioArm::rne(const double* q, const double* v, const double* a, double* tau) {
  Impl& s = *impl_;
  s.q = Eigen::Map<const Eigen::VectorXd>(q, s.model.nq);
  s.v = Eigen::Map<const Eigen::VectorXd>(v, s.model.nv);
  s.a = Eigen::Map<const Eigen::VectorXd>(a, s.model.nv);
  Eigen::Map<Eigen::VectorXd>(tau, s.model.nv) = pinocchio::rnea(s.model, s.data, s.q, s.v, s.a);
}

void PinocchioArm::gravity(const double* q, double* tau) {
  Impl& s = *impl_;
  s.q = Eigen::Map<const Eigen::VectorXd>(q, s.model.nq);
  Eigen::Map<Eigen::VectorXd>(tau, s.model.nv) = pinocchio::computeGeneralizedGravity(s.model, s.data, s.q);
}

}  // namespace armkin::peer
