#include "armkin/kinematic_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/jacobian.hpp"

namespace armkin {


bool is_length(const Chain& chain, const KinematicParam& p) {
  switch (p.kind) {
    case ParamKind::kBaseTranslation:
    case ParamKind::kToolTranslation:
    case ParamKind::kBodyShift:
      return true;
    case ParamKind::kJointOffset:
      return p.index >= 0 && p.index < chain.dof() &&
             chain.joints()[chain.coord_joint()[p.index]].type == JointType::kSlide;
    default:
      return false;
  }
}

double& param_value(KinematicParams& values, const KinematicParam& p) {
  switch (p.kind) {
    case ParamKind::kJointOffset: return values.offset[p.index];
    case ParamKind::kBaseTranslation: return values.base.p[p.axis];
    case ParamKind::kBaseEuler: return values.base_euler[p.axis];
    case ParamKind::kToolTranslation: return values.tool.p[p.axis];
    case ParamKind::kToolEuler: return values.tool_euler[p.axis];
    case ParamKind::kBodyShift: return values.body_shift[p.index][p.axis];
    case ParamKind::kBodyEuler: return values.body_euler[p.index][p.axis];
    default: break;
  }
  throw InputError("parameter '" + p.name + "' is an incremental rotation, which has no value of its own");
}

std::vector<KinematicParam> joint_offset_params(const Chain& chain) {
  std::vector<KinematicParam> out;
  for (int c = 0; c < chain.dof(); ++c)
    out.push_back({ParamKind::kJointOffset, c, 0, chain.joints()[chain.coord_joint()[c]].name + " offset"});
  return out;
}

std::vector<KinematicParam> frame_params() {
  std::vector<KinematicParam> out;
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBaseTranslation, 0, a, std::string("base ") + axes[a]});
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBaseRotation, 0, a, std::string("base r") + axes[a]});
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kToolTranslation, 0, a, std::string("tool ") + axes[a]});
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kToolRotation, 0, a, std::string("tool r") + axes[a]});
  return out;
}

std::vector<KinematicParam> body_shift_params(const Chain& chain, int offset_index) {
  if (offset_index < 0 || offset_index >= chain.num_link_offsets() - 1)
    throw InputError("body offset index " + std::to_string(offset_index) + " is out of range 0.." +
                     std::to_string(chain.num_link_offsets() - 2));
  const std::string body = chain.link_offset(offset_index).name;
  std::vector<KinematicParam> out;
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBodyShift, offset_index, a, body + " " + axes[a]});
  return out;
}

KinematicParams KinematicParams::identity(const Chain& chain) {
  KinematicParams v;
  v.offset.assign(chain.dof(), 0.0);
  v.sign.assign(chain.dof(), 1);
  v.body_shift.assign(std::max(0, chain.num_link_offsets() - 1), Vec3{0, 0, 0});
  v.body_euler.assign(std::max(0, chain.num_link_offsets() - 1), Vec3{0, 0, 0});
  return v;
}

int rows_per_pose(ResidualRows rows) {
  switch (rows) {
    case ResidualRows::kPoseMatrix: return 12;
    case ResidualRows::kPoint: return 3;
    case ResidualRows::kPose: return 6;
  }
  return 12;
}

Mat3 euler_matrix(const Vec3& e) { return quat_to_matrix(euler_quat(e)); }

Quat euler_quat(const Vec3& e) {
  const Quat qx = axis_angle_quat(Vec3{1, 0, 0}, e[0]);
  const Quat qy = axis_angle_quat(Vec3{0, 1, 0}, e[1]);
  const Quat qz = axis_angle_quat(Vec3{0, 0, 1}, e[2]);
  return quat_multiply(quat_multiply(qx, qy), qz);
}

Vec3 base_pivot(const Chain& chain) {
  FkWorkspace ws(chain);
  std::vector<double> q(chain.dof(), 0.0);
  forward_kinematics(chain, q.data(), ws);
  return ws.anchor_W.empty() ? Vec3{0, 0, 0} : ws.anchor_W[0];  // the first joint: no joint moves it
}

namespace {

constexpr double kPi = std::numbers::pi;

bool is_zero(const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

bool any_body_param(const KinematicParams& v) {
  for (const auto& s : v.body_shift)
    if (!is_zero(s)) return true;
  for (const auto& e : v.body_euler)
    if (!is_zero(e)) return true;
  return false;
}

// X_base from its incremental part and its Euler turn about the pivot c (in the chain's world):
// p_obs = base.R (E (x - c) + c) + base.p.
Transform effective_base_at(const KinematicParams& v, const Vec3& c) {
  if (is_zero(v.base_euler)) return v.base;
  const Mat3 E = euler_matrix(v.base_euler);
  Transform out;
  out.R = mat_multiply(v.base.R, E);
  out.p = v.base.apply(sub(c, rotate(E, c)));
  return out;
}

// The angular velocities (in the frame before the turn) of the three Euler angles of e.
std::array<Vec3, 3> euler_axes(const Vec3& e) {
  const Mat3 Rx = quat_to_matrix(axis_angle_quat(Vec3{1, 0, 0}, e[0]));
  const Mat3 Rxy = mat_multiply(Rx, quat_to_matrix(axis_angle_quat(Vec3{0, 1, 0}, e[1])));
  return {Vec3{1, 0, 0}, Vec3{Rx[1], Rx[4], Rx[7]}, Vec3{Rxy[2], Rxy[5], Rxy[8]}};
}

}  // namespace

Transform effective_base(const Chain& chain, const KinematicParams& values) {
  return effective_base_at(values, base_pivot(chain));
}

Transform effective_tool(const KinematicParams& values) {
  Transform t = values.tool;
  if (!is_zero(values.tool_euler)) t.R = mat_multiply(t.R, euler_matrix(values.tool_euler));
  return t;
}

Chain with_body_params(const Chain& chain, const KinematicParams& v) {
  std::vector<LinkOffset> offsets;
  for (int i = 0; i < chain.num_link_offsets(); ++i) offsets.push_back(chain.link_offset(i));
  const int n = std::max(0, chain.num_link_offsets() - 1);
  for (int i = 0; i < n; ++i) {
    const bool shift = i < static_cast<int>(v.body_shift.size()) && !is_zero(v.body_shift[i]);
    const bool turn = i < static_cast<int>(v.body_euler.size()) && !is_zero(v.body_euler[i]);
    if (shift) offsets[i].pos = add(offsets[i].pos, v.body_shift[i]);
    if (turn) offsets[i].quat = quat_multiply(offsets[i].quat, euler_quat(v.body_euler[i]));
  }
  return with_link_offsets(chain, offsets);
}

namespace {

Mat3 skew_times(const Vec3& w, const Mat3& R) {  // [w]x R, column by column
  Mat3 out;
  for (int c = 0; c < 3; ++c) {
    const Vec3 col{R[c], R[3 + c], R[6 + c]};
    const Vec3 x = cross(w, col);
    out[c] = x[0];
    out[3 + c] = x[1];
    out[6 + c] = x[2];
  }
  return out;
}

Mat3 project_to_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
  return out;
}

Eigen::Matrix3d to_eigen(const Mat3& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = R[3 * r + c];
  return M;
}

bool uses_bodies(const std::vector<KinematicParam>& params) {
  return std::any_of(params.begin(), params.end(), [](const KinematicParam& p) {
    return p.kind == ParamKind::kBodyShift || p.kind == ParamKind::kBodyEuler;
  });
}

// Residuals and their Jacobian for one parameter state over a subset of the observations.
class Evaluator {
 public:
  Evaluator(const Chain& chain, const std::vector<KinematicParam>& params, const PoseObservations& obs,
            std::vector<int> poses, const FitOptions& options)
      : chain_(chain), params_(params), obs_(obs), poses_(std::move(poses)), w_(options.rotation_weight_m),
        mode_(options.rows), per_(rows_per_pose(options.rows)), pivot_(base_pivot(chain)), bodies_(uses_bodies(params)),
        work_(chain), ws_(chain), qa_(chain.dof()), jacp_(3 * chain.dof()), jacr_(3 * chain.dof()) {}

  int rows() const { return per_ * static_cast<int>(poses_.size()); }
  int params() const { return static_cast<int>(params_.size()); }
  const std::vector<KinematicParam>& param_list() const { return params_; }

  // Sum of squared residuals; with J, also the Jacobian (rows() x params).
  double evaluate(const KinematicParams& v, Eigen::MatrixXd* J, Eigen::VectorXd* r) {
    const bool shifted = bodies_ || any_body_param(v);
    if (shifted) work_ = with_body_params(chain_, v);
    const Chain& chain = shifted ? work_ : chain_;
    const int n = chain.dof(), m = static_cast<int>(params_.size());
    const FkKernel kernel = bodies_ ? FkKernel::kMujoco : FkKernel::kFast;  // kMujoco fills p_WB, R_WB
    const Transform Xb = effective_base_at(v, pivot_);
    const Vec3 pivot_obs = v.base.apply(pivot_);  // the base Euler turn's pivot, observed
    const Transform Xt = effective_tool(v);
    const auto base_axes = euler_axes(v.base_euler);
    const auto tool_axes = euler_axes(v.tool_euler);
    if (J) J->resize(rows(), m);
    if (r) r->resize(rows());
    double cost = 0;
    for (size_t k = 0; k < poses_.size(); ++k) {
      const int pose = poses_[k];
      const double* q = obs_.q.data() + static_cast<size_t>(pose) * n;
      for (int c = 0; c < n; ++c) qa_[c] = v.sign[c] * q[c] + v.offset[c];
      forward_kinematics(chain, qa_.data(), ws_, kernel);
      const Vec3 t_E = rotate(ws_.R_WE, Xt.p);  // tool offset, chain world
      const Mat3 R_pre_tool = mat_multiply(mat_multiply(Xb.R, ws_.R_WE), v.tool.R);
      const Mat3 R_pred = mat_multiply(mat_multiply(Xb.R, ws_.R_WE), Xt.R);
      const Vec3 p_pred = Xb.apply(add(ws_.p_WE, t_E));
      double res[12];
      for (int i = 0; i < 3; ++i) res[i] = p_pred[i] - obs_.p_WE[pose][i];
      if (mode_ == ResidualRows::kPoseMatrix) {
        for (int i = 0; i < 9; ++i) res[3 + i] = w_ * (R_pred[i] - obs_.R_WE[pose][i]);
      } else if (mode_ == ResidualRows::kPose) {
        const Vec3 e = rotvec_from_matrix(mat_multiply(R_pred, transpose(obs_.R_WE[pose])));
        for (int i = 0; i < 3; ++i) res[3 + i] = w_ * e[i];
      }
      for (int i = 0; i < per_; ++i) cost += res[i] * res[i];
      if (r)
        for (int i = 0; i < per_; ++i) (*r)(per_ * k + i) = res[i];
      if (!J) continue;
      jacobian(chain, ws_, jacp_.data(), jacr_.data());  // armkin's analytic Jacobian at p_WE
      for (int col = 0; col < m; ++col) {
        const KinematicParam& p = params_[col];
        Vec3 dp{0, 0, 0}, w{0, 0, 0};  // the tool point's velocity and the tool frame's, observed world
        Vec3 e{0, 0, 0};
        e[p.axis] = 1;
        switch (p.kind) {
          case ParamKind::kJointOffset: {
            const Vec3 lin{jacp_[p.index], jacp_[n + p.index], jacp_[2 * n + p.index]};
            const Vec3 ang{jacr_[p.index], jacr_[n + p.index], jacr_[2 * n + p.index]};
            dp = rotate(Xb.R, add(lin, cross(ang, t_E)));  // moved from p_WE to the tool point
            w = rotate(Xb.R, ang);
            break;
          }
          case ParamKind::kBaseTranslation: dp = e; break;
          case ParamKind::kBaseRotation:
            dp = cross(e, sub(p_pred, v.base.p));
            w = e;
            break;
          case ParamKind::kToolTranslation: dp = rotate(Xb.R, rotate(ws_.R_WE, e)); break;
          case ParamKind::kToolRotation: w = rotate(R_pred, e); break;
          case ParamKind::kBodyShift: {
            const int b = chain.first_moving_body() + p.index;
            const Mat3 R_parent = b == 0 ? Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1} : ws_.R_WB[b - 1];
            dp = rotate(Xb.R, rotate(R_parent, e));
            break;
          }
          case ParamKind::kBaseEuler:
            w = rotate(v.base.R, base_axes[p.axis]);
            dp = cross(w, sub(p_pred, pivot_obs));
            break;
          case ParamKind::kToolEuler: w = rotate(R_pre_tool, tool_axes[p.axis]); break;
          case ParamKind::kBodyEuler: {
            const int b = chain.first_moving_body() + p.index;
            const Vec3 turn = p.index < static_cast<int>(v.body_euler.size()) ? v.body_euler[p.index] : Vec3{0, 0, 0};
            // The body's frame before its own turn and its joints: parent * nominal offset; the
            // turn's pivot is the body's origin there.
            const Mat3 R_P = b == 0 ? Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1} : ws_.R_WB[b - 1];
            const Vec3 p_P = b == 0 ? Vec3{0, 0, 0} : ws_.p_WB[b - 1];
            const Mat3 R_pre = mat_multiply(R_P, quat_to_matrix(chain_.bodies()[b].quat));
            const Vec3 origin = add(p_P, rotate(R_P, chain.bodies()[b].pos));
            w = rotate(Xb.R, rotate(R_pre, euler_axes(turn)[p.axis]));
            dp = cross(w, sub(p_pred, Xb.apply(origin)));
            break;
          }
        }
        for (int i = 0; i < 3; ++i) (*J)(per_ * k + i, col) = dp[i];
        if (mode_ == ResidualRows::kPoseMatrix) {
          const Mat3 dR = skew_times(w, R_pred);
          for (int i = 0; i < 9; ++i) (*J)(per_ * k + 3 + i, col) = w_ * dR[i];
        } else if (mode_ == ResidualRows::kPose) {
          for (int i = 0; i < 3; ++i) (*J)(per_ * k + 3 + i, col) = w_ * w[i];  // exact where the residual is 0
        }
      }
    }
    return cost;
  }

  // The state moved by step (one entry per parameter).
  KinematicParams retract(const KinematicParams& v, const Eigen::VectorXd& step) const {
    KinematicParams out = v;
    Vec3 base_rot{0, 0, 0}, tool_rot{0, 0, 0};
    for (size_t i = 0; i < params_.size(); ++i) {
      const KinematicParam& p = params_[i];
      const double d = step(static_cast<int>(i));
      switch (p.kind) {
        case ParamKind::kBaseRotation: base_rot[p.axis] += d; break;
        case ParamKind::kToolRotation: tool_rot[p.axis] += d; break;
        default: param_value(out, p) += d; break;
      }
    }
    out.base.R = mat_multiply(matrix_from_rotvec(base_rot), out.base.R);
    out.tool.R = mat_multiply(out.tool.R, matrix_from_rotvec(tool_rot));
    return out;
  }

 private:
  const Chain& chain_;
  const std::vector<KinematicParam>& params_;
  const PoseObservations& obs_;
  std::vector<int> poses_;
  double w_;
  ResidualRows mode_;
  int per_;
  Vec3 pivot_;
  bool bodies_;
  Chain work_;
  FkWorkspace ws_;
  std::vector<double> qa_, jacp_, jacr_;
};

struct Run {
  KinematicParams values;
  double cost = 0;
  int iterations = 0;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling; null directions are held by the damping.
Run levenberg_marquardt(Evaluator& ev, const KinematicParams& start, int max_iterations) {
  Run run{start, ev.evaluate(start, nullptr, nullptr), 0};
  Eigen::MatrixXd J;
  Eigen::VectorXd r;
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    run.iterations = it + 1;
    ev.evaluate(run.values, &J, &r);
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    const double max_diag = A.diagonal().maxCoeff();
    if (!(max_diag > 0)) break;
    bool accepted = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd H = A;
      for (int i = 0; i < H.rows(); ++i) H(i, i) += lambda * std::max(A(i, i), 1e-12 * max_diag);
      const Eigen::VectorXd step = H.ldlt().solve(-g);
      const KinematicParams next = ev.retract(run.values, step);
      const double cost = ev.evaluate(next, nullptr, nullptr);
      if (std::isfinite(cost) && cost < run.cost) {
        const double gain = run.cost - cost;
        run.values = next;
        const double old = run.cost;
        run.cost = cost;
        lambda = std::max(lambda / 5, 1e-12);
        accepted = true;
        if (gain <= 1e-15 * old || cost == 0) return run;
        break;
      }
      lambda *= 8;
    }
    if (!accepted) break;
  }
  return run;
}

std::vector<int> pose_subset(int n, int count) {
  std::vector<int> out;
  if (count <= 0 || count >= n) {
    for (int i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (int i = 0; i < count; ++i) out.push_back(static_cast<int>(static_cast<long long>(i) * n / count));
  return out;
}

bool has_kind(const std::vector<KinematicParam>& params, ParamKind kind) {
  return std::any_of(params.begin(), params.end(), [&](const KinematicParam& p) { return p.kind == kind; });
}

// The line of a chain coordinate's joint: anchor and axis in the chain's world (at q) and its
// index in chain order.
int chain_order_extreme(const Chain& chain, bool first) {
  int best = -1;
  for (int c = 0; c < chain.dof(); ++c)
    if (best < 0 || (first ? chain.coord_joint()[c] < chain.coord_joint()[best] : chain.coord_joint()[c] > chain.coord_joint()[best]))
      best = c;
  return best;
}

Transform turn_about_line(const Vec3& c, const Vec3& u, double angle) {
  Transform t;
  t.R = quat_to_matrix(axis_angle_quat(u, angle));
  t.p = sub(c, rotate(t.R, c));
  return t;
}

// Twist angle of R about the unit axis u (swing-twist split of its quaternion), in (-pi, pi].
double twist_angle(const Mat3& R, const Vec3& u) {
  const Vec3 w = rotvec_from_matrix(R);
  const double angle = norm(w);
  if (angle == 0) return 0;
  const double half = angle / 2;
  const double qw = std::cos(half);
  const double proj = (w[0] * u[0] + w[1] * u[1] + w[2] * u[2]) / angle * std::sin(half);
  double tau = 2 * std::atan2(proj, qw);
  if (tau > kPi) tau -= 2 * kPi;
  if (tau <= -kPi) tau += 2 * kPi;
  return tau;
}

// The exact symmetries of the model: a turn of the base about the first joint's line is the same
// motion as that joint's zero, and a turn of the tool about the last joint's line is the same as
// the last joint's zero. Moves the twist of base and tool about those lines into the offsets, so
// that each combined value is reported once, in the joint.
void canonicalize(const Chain& chain, const std::vector<KinematicParam>& params, KinematicParams& v) {
  auto fitted_offset = [&](int c) {
    return std::any_of(params.begin(), params.end(),
                       [&](const KinematicParam& p) { return p.kind == ParamKind::kJointOffset && p.index == c; });
  };
  const Chain work = with_body_params(chain, v);
  FkWorkspace ws(work);
  std::vector<double> qa(work.dof());
  for (int c = 0; c < work.dof(); ++c) qa[c] = v.offset[c];
  if (has_kind(params, ParamKind::kBaseRotation)) {
    const int c = chain_order_extreme(work, true);
    const int j = work.coord_joint()[c];
    if (fitted_offset(c) && work.joints()[j].type == JointType::kHinge) {
      forward_kinematics(work, qa.data(), ws);
      const Vec3 u = ws.axis_W[j], anchor = ws.anchor_W[j];
      const double tau = twist_angle(v.base.R, u);
      v.base = compose(v.base, turn_about_line(anchor, u, -tau));
      v.offset[c] += tau;
      qa[c] = v.offset[c];
    }
  }
  if (has_kind(params, ParamKind::kToolRotation)) {
    const int c = chain_order_extreme(work, false);
    const int j = work.coord_joint()[c];
    if (fitted_offset(c) && work.joints()[j].type == JointType::kHinge) {
      forward_kinematics(work, qa.data(), ws);
      const Mat3 Rt = transpose(ws.R_WE);
      const Vec3 u = rotate(Rt, ws.axis_W[j]);
      const Vec3 anchor = rotate(Rt, sub(ws.anchor_W[j], ws.p_WE));
      // Twist of the tool about u on the left: R_t = R_u(tau) R_swing.
      const double tau = twist_angle(v.tool.R, u);
      v.tool = compose(turn_about_line(anchor, u, -tau), v.tool);
      v.offset[c] += tau;
    }
  }
}

}  // namespace

void predict_pose(const Chain& chain, const KinematicParams& v, const double* q, Vec3& p_WE, Mat3& R_WE) {
  const Chain work = any_body_param(v) ? with_body_params(chain, v) : chain;
  FkWorkspace ws(work);
  std::vector<double> qa(work.dof());
  for (int c = 0; c < work.dof(); ++c) qa[c] = v.sign[c] * q[c] + v.offset[c];
  forward_kinematics(work, qa.data(), ws);
  const Transform base = effective_base_at(v, is_zero(v.base_euler) ? Vec3{0, 0, 0} : base_pivot(chain));
  const Transform X = compose(compose(base, Transform{ws.R_WE, ws.p_WE}), effective_tool(v));
  p_WE = X.p;
  R_WE = X.R;
}

namespace {
// align_frames for the free sides only.
KinematicParams align_free_frames(const Chain& chain, const KinematicParams& v, const PoseObservations& obs,
                                  int max_poses, bool base_free, bool tool_free) {
  KinematicParams out = v;
  if (!base_free && !tool_free) return out;
  const std::vector<int> poses = pose_subset(obs.size(), max_poses);
  const Chain work = any_body_param(v) ? with_body_params(chain, v) : chain;
  FkWorkspace ws(work);
  std::vector<double> qa(work.dof());
  std::vector<Transform> fk;
  for (int k : poses) {
    const double* q = obs.q.data() + static_cast<size_t>(k) * work.dof();
    for (int c = 0; c < work.dof(); ++c) qa[c] = v.sign[c] * q[c] + v.offset[c];
    forward_kinematics(work, qa.data(), ws);
    fk.push_back({ws.R_WE, ws.p_WE});
  }
  // Rotations: R_obs = R_b R_E R_t, alternating Procrustes from both identities.
  if (base_free) out.base.R = Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (tool_free) out.tool.R = Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int it = 0; it < 30; ++it) {
    if (base_free) {
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for (size_t i = 0; i < poses.size(); ++i)
        M += to_eigen(obs.R_WE[poses[i]]) * to_eigen(mat_multiply(fk[i].R, out.tool.R)).transpose();
      out.base.R = project_to_rotation(M);
    }
    if (tool_free) {
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for (size_t i = 0; i < poses.size(); ++i)
        M += to_eigen(mat_multiply(out.base.R, fk[i].R)).transpose() * to_eigen(obs.R_WE[poses[i]]);
      out.tool.R = project_to_rotation(M);
    }
    if (!(base_free && tool_free)) break;  // one side alone is solved in closed form
  }
  // Translations: p_obs = R_b p_E + R_b R_E p_t + p_b, linear in (p_b, p_t).
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (size_t i = 0; i < poses.size(); ++i) {
    Eigen::Matrix<double, 3, 6> row = Eigen::Matrix<double, 3, 6>::Zero();
    if (base_free) row.leftCols<3>() = Eigen::Matrix3d::Identity();
    if (tool_free) row.rightCols<3>() = to_eigen(mat_multiply(out.base.R, fk[i].R));
    Vec3 rhs = sub(obs.p_WE[poses[i]], rotate(out.base.R, fk[i].p));
    if (!base_free) rhs = sub(rhs, out.base.p);
    if (!tool_free) rhs = sub(rhs, rotate(mat_multiply(out.base.R, fk[i].R), out.tool.p));
    const Eigen::Vector3d e(rhs[0], rhs[1], rhs[2]);
    A += row.transpose() * row;
    b += row.transpose() * e;
  }
  for (int i = 0; i < 6; ++i) A(i, i) += 1e-15;
  const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
  if (base_free) out.base.p = {x(0), x(1), x(2)};
  if (tool_free) out.tool.p = {x(3), x(4), x(5)};
  return out;
}
}  // namespace

namespace {

void check_observations(const Chain& chain, const PoseObservations& obs) {
  if (obs.size() == 0) throw InputError("the fit needs at least one observed pose");
  if (obs.dof != chain.dof() || obs.q.size() != static_cast<size_t>(obs.size()) * chain.dof() ||
      obs.R_WE.size() != obs.p_WE.size())
    throw InputError("the observations have " + std::to_string(obs.dof) + " coordinates per pose; the chain has " +
                     std::to_string(chain.dof()));
}

// A tall Jacobian's columns divided by their norms (a zero column keeps scale 1), then the SVD of
// its triangular factor: the same singular values and right vectors as J's, at m x m cost.
struct ScaledSvd {
  Eigen::VectorXd scale, sv;
  Eigen::MatrixXd V;
};
ScaledSvd scaled_svd(Eigen::MatrixXd J) {
  const int m = static_cast<int>(J.cols());
  ScaledSvd out;
  out.scale.resize(m);
  for (int c = 0; c < m; ++c) {
    const double s = J.col(c).norm();
    out.scale(c) = s > 0 ? s : 1;
    J.col(c) /= out.scale(c);
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
  if (J.rows() >= m) {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
    R = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  } else {
    R.topRows(J.rows()) = J;  // fewer rows than columns: the SVD of J itself, padded
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullV);
  out.sv = svd.singularValues();
  out.V = svd.matrixV();
  return out;
}

// What a fit's result reports of its identifiability (the held parameters aside: only
// hold_unidentifiable holds any).
void report_identifiability(const Identifiability& id, FitResult& result) {
  result.rank = id.rank;
  result.singular_values = id.singular_values;
  result.condition = id.condition;
  result.unidentifiable = id.unidentifiable;
}

// Rank, singular values, condition and the null directions (largest component 1) at values.
Identifiability analyze(Evaluator& ev, const KinematicParams& values, double tolerance) {
  Eigen::MatrixXd J;
  ev.evaluate(values, &J, nullptr);
  const int m = ev.params();
  const ScaledSvd s = scaled_svd(J);
  Identifiability id;
  id.singular_values.assign(s.sv.data(), s.sv.data() + s.sv.size());
  const double tol = tolerance * (m > 0 ? s.sv(0) : 0);
  for (int i = 0; i < m; ++i) {
    if (s.sv(i) > tol) {
      ++id.rank;
      continue;
    }
    const Eigen::VectorXd v = s.V.col(i);
    const double top = v.cwiseAbs().maxCoeff();
    NullGroup g;
    for (int c = 0; c < m; ++c)
      if (std::abs(v(c)) > 0.05 * top) {
        g.params.push_back(c);
        g.weights.push_back(v(c) / top);
      }
    id.unidentifiable.push_back(g);
  }
  id.condition = id.rank > 0 ? s.sv(0) / s.sv(id.rank - 1) : 0;
  return id;
}

// Chooses one parameter to hold per null direction (the last in list order that is independent
// of those already chosen) and rewrites the null directions in the reduced form of NullGroup.
void reduce(Identifiability& id, Evaluator& ev, const KinematicParams& values) {
  const int m = ev.params(), k = m - id.rank;
  id.unidentifiable.clear();
  id.held.clear();
  if (k <= 0) return;
  Eigen::MatrixXd J;
  ev.evaluate(values, &J, nullptr);
  const ScaledSvd s = scaled_svd(J);
  const Eigen::MatrixXd N = s.V.rightCols(k);  // scaled null basis, m x k
  // Greedy pivoting on N's rows (Gram-Schmidt), by tiers: a body's parameters first, then the
  // tool's, the base's, and a joint's zero last, so that the joints carry what the frames cannot
  // tell apart from them; within a tier, the row with the largest remainder, the last in list
  // order among ties (identical columns). A remainder under 0.1 (a poorly separated choice)
  // is taken only when no tier offers better.
  auto tier = [&](int c) {
    switch (ev.param_list()[c].kind) {
      case ParamKind::kBodyShift:
      case ParamKind::kBodyEuler: return 3;
      case ParamKind::kToolTranslation:
      case ParamKind::kToolRotation:
      case ParamKind::kToolEuler: return 2;
      case ParamKind::kJointOffset: return 0;
      default: return 1;
    }
  };
  std::vector<Eigen::VectorXd> basis;
  std::vector<int> held;
  auto remainder = [&](int c) {
    Eigen::VectorXd r = N.row(c).transpose();
    for (const auto& b : basis) r -= b.dot(r) * b;
    return r;
  };
  while (static_cast<int>(held.size()) < k) {
    int best = -1;
    for (const double floor : {0.1, 1e-3}) {
      for (int t = 3; t >= 0 && best < 0; --t) {
        double best_norm = floor;
        for (int c = m - 1; c >= 0; --c) {
          if (tier(c) != t || std::find(held.begin(), held.end(), c) != held.end()) continue;
          const double r = remainder(c).norm();
          if (r > best_norm * (1 + 1e-3)) {
            best = c;
            best_norm = r;
          }
        }
      }
      if (best >= 0) break;
    }
    if (best < 0) break;
    const Eigen::VectorXd r = remainder(best);
    basis.push_back(r / r.norm());
    held.push_back(best);
  }
  std::sort(held.begin(), held.end());
  const int h = static_cast<int>(held.size());
  Eigen::MatrixXd NH(h, k);
  for (int i = 0; i < h; ++i) NH.row(i) = N.row(held[i]);
  // Reduced scaled basis: one column per held parameter, 1 there and 0 at the other held ones.
  const Eigen::MatrixXd Nr = N * NH.completeOrthogonalDecomposition().pseudoInverse();
  for (int i = 0; i < h; ++i) {
    NullGroup g;
    g.held = held[i];
    g.params.push_back(held[i]);
    g.weights.push_back(1.0);
    for (int c = 0; c < m; ++c) {
      if (std::find(held.begin(), held.end(), c) != held.end()) continue;
      if (std::abs(Nr(c, i)) < 1e-6) continue;
      g.params.push_back(c);
      g.weights.push_back(Nr(c, i) * s.scale(held[i]) / s.scale(c));  // back to parameter units
    }
    id.unidentifiable.push_back(g);
  }
  id.held = held;
}

// The fit restricted to the identifiable subspace (FitOptions::hold_unidentifiable).
FitResult fit_identifiable(const Chain& chain, const std::vector<KinematicParam>& params, const PoseObservations& obs,
                           const KinematicParams& start, const FitOptions& options) {
  const std::vector<int> all = pose_subset(obs.size(), 0);
  Evaluator full(chain, params, obs, all, options);
  Identifiability id = analyze(full, start, options.rank_tolerance);
  reduce(id, full, start);
  std::vector<KinematicParam> free;
  std::vector<int> free_index;
  for (int c = 0; c < static_cast<int>(params.size()); ++c)
    if (std::find(id.held.begin(), id.held.end(), c) == id.held.end()) {
      free.push_back(params[c]);
      free_index.push_back(c);
    }
  FitResult result;
  result.starts = 1;
  result.values = start;
  report_identifiability(id, result);
  result.held = id.held;
  result.standard_error.assign(params.size(), std::numeric_limits<double>::quiet_NaN());
  Evaluator ev(chain, free, obs, all, options);
  result.residual_rows = ev.rows();
  if (free.empty()) {
    result.cost = ev.evaluate(start, nullptr, nullptr);
    return result;
  }
  const Run run = levenberg_marquardt(ev, start, options.max_iterations);
  result.values = run.values;
  result.cost = run.cost;
  result.iterations = run.iterations;
  // Standard errors: sigma^2 (J^T J)^-1 over the fitted parameters, at the result.
  const int f = static_cast<int>(free.size());
  const int dof = ev.rows() - f;
  result.sigma = dof > 0 ? std::sqrt(run.cost / dof) : std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd J;
  ev.evaluate(run.values, &J, nullptr);
  const ScaledSvd s = scaled_svd(J);
  const double tol = options.rank_tolerance * s.sv(0);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(f);
  bool full_rank = true;
  for (int i = 0; i < f; ++i) {
    if (!(s.sv(i) > tol)) {
      full_rank = false;
      break;
    }
    var += s.V.col(i).cwiseAbs2() / (s.sv(i) * s.sv(i));
  }
  if (dof > 0 && full_rank)
    for (int j = 0; j < f; ++j) result.standard_error[free_index[j]] = result.sigma * std::sqrt(var(j)) / s.scale(j);
  return result;
}

}  // namespace

KinematicParams align_frames(const Chain& chain, const KinematicParams& values, const PoseObservations& obs,
                             int max_poses) {
  return align_free_frames(chain, values, obs, max_poses, true, true);
}

FitResult fit_kinematic_params(const Chain& chain, const std::vector<KinematicParam>& params,
                               const PoseObservations& obs, const std::vector<KinematicParams>& starts,
                               const FitOptions& options) {
  check_observations(chain, obs);
  if (starts.empty()) throw InputError("the fit needs at least one start");
  if (options.hold_unidentifiable) return fit_identifiable(chain, params, obs, starts.front(), options);
  const bool base_free = has_kind(params, ParamKind::kBaseRotation) && has_kind(params, ParamKind::kBaseTranslation);
  const bool tool_free = has_kind(params, ParamKind::kToolRotation) && has_kind(params, ParamKind::kToolTranslation);
  const bool joints = has_kind(params, ParamKind::kJointOffset);

  Evaluator screen(chain, params, obs, pose_subset(obs.size(), options.screening_poses), options);
  FitResult result;
  Run best;
  best.cost = std::numeric_limits<double>::infinity();
  auto try_start = [&](KinematicParams start) {
    ++result.starts;
    Run run = levenberg_marquardt(screen, start, options.max_iterations);
    if (run.cost < best.cost) {
      best = run;
      return true;
    }
    return false;
  };
  for (const auto& s : starts) {
    try_start(s);
    if (options.search_starts && (base_free || tool_free))
      try_start(align_free_frames(chain, s, obs, options.screening_poses, base_free, tool_free));
  }
  // Quarter turns and sign flips of one joint at a time, from the best so far: a wrong zero by a
  // quarter turn, or a reversed axis, is a separate basin that damping alone does not leave.
  if (options.search_starts && joints) {
    for (int pass = 0; pass < 2; ++pass) {
      bool improved = false;
      for (const auto& p : params) {
        if (p.kind != ParamKind::kJointOffset) continue;
        for (int variant = 0; variant < 4; ++variant) {
          KinematicParams s = best.values;
          if (variant < 3)
            s.offset[p.index] += (variant + 1) * kPi / 2;
          else
            s.sign[p.index] = -s.sign[p.index];
          if (base_free || tool_free) s = align_free_frames(chain, s, obs, options.screening_poses, base_free, tool_free);
          const double before = best.cost;
          if (try_start(s) && best.cost < before * (1 - 1e-6)) improved = true;
        }
      }
      if (!improved) break;
    }
  }
  // Polish on every pose.
  Evaluator full(chain, params, obs, pose_subset(obs.size(), 0), options);
  Run polished = levenberg_marquardt(full, best.values, options.max_iterations);
  if (joints) {
    for (int c = 0; c < chain.dof(); ++c) polished.values.offset[c] = std::remainder(polished.values.offset[c], 2 * kPi);
    canonicalize(chain, params, polished.values);
    polished.cost = full.evaluate(polished.values, nullptr, nullptr);
  }
  result.values = polished.values;
  result.cost = polished.cost;
  result.iterations = polished.iterations;

  report_identifiability(analyze(full, result.values, options.rank_tolerance), result);
  return result;
}

double fit_residuals(const Chain& chain, const std::vector<KinematicParam>& params, const PoseObservations& obs,
                     const KinematicParams& values, const FitOptions& options, std::vector<double>* residuals,
                     std::vector<double>* jacobian) {
  check_observations(chain, obs);
  Evaluator ev(chain, params, obs, pose_subset(obs.size(), 0), options);
  Eigen::MatrixXd J;
  Eigen::VectorXd r;
  const double cost = ev.evaluate(values, jacobian ? &J : nullptr, &r);
  if (residuals) residuals->assign(r.data(), r.data() + r.size());
  if (jacobian) {
    jacobian->resize(static_cast<size_t>(J.rows()) * J.cols());
    for (int i = 0; i < J.rows(); ++i)
      for (int c = 0; c < J.cols(); ++c) (*jacobian)[static_cast<size_t>(i) * J.cols() + c] = J(i, c);
  }
  return cost;
}

Identifiability identifiability(const Chain& chain, const std::vector<KinematicParam>& params,
                                const PoseObservations& obs, const KinematicParams& values,
                                const FitOptions& options) {
  check_observations(chain, obs);
  Evaluator ev(chain, params, obs, pose_subset(obs.size(), 0), options);
  Identifiability id = analyze(ev, values, options.rank_tolerance);
  reduce(id, ev, values);
  return id;
}

}  // namespace armkin
