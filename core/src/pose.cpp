#include "scx/core/pose.h"

#include <cmath>

namespace scx::core {

Eigen::Isometry3d bodyPose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

Eigen::Isometry3d cameraPose(const Eigen::Vector3d& p, double yaw, double pitch) {
  // Columns: the optical frame's axes in the body frame (x_C = -y_B, y_C = -z_B, z_C = x_B).
  Eigen::Matrix3d R_B_C;
  R_B_C << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d R_pitch = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d T = bodyPose(p, yaw);
  T.linear() = T.linear() * R_pitch * R_B_C;
  return T;
}

double cameraHeading(const Eigen::Isometry3d& T_W_C) {
  const Eigen::Vector3d z = T_W_C.linear().col(2);
  return std::atan2(z.y(), z.x());
}

}  // namespace scx::core
