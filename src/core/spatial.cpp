#include "armkin/spatial.hpp"

#include <Eigen/Geometry>

namespace armkin {

Vec3 rotvec_from_matrix(const Mat3& R) {
  // Eigen goes through the quaternion (Shepperd's choice of the largest component), which keeps
  // the log well conditioned near both 0 and pi.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> M(R.data());
  const Eigen::AngleAxisd aa{Eigen::Quaterniond(M)};
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  return {w[0], w[1], w[2]};
}

Mat3 matrix_from_rotvec(const Vec3& w) {
  const double angle = norm(w);
  if (angle == 0) return Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const Vec3 u{w[0] / angle, w[1] / angle, w[2] / angle};
  // Not AngleAxisd::toRotationMatrix: its bits move a model-diff figure (a tool offset's -0.00 mm).
  return quat_to_matrix(axis_angle_quat(u, angle));
}

double rotation_angle(const Mat3& R_a, const Mat3& R_b) {
  return norm(rotvec_from_matrix(mat_multiply(transpose(R_a), R_b)));
}

}  // namespace armkin
