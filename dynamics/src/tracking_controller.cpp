#include "scx/dynamics/tracking_controller.h"

#include <algorithm>
#include <cmath>

namespace scx::dynamics {

ControlCommand TrackingController::command(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double yaw,
                                           const TrajectoryPoint& reference) const {
  const Eigen::Vector3d desired_accel = reference.acceleration + gains_.position * (reference.position - position) +
                                        gains_.velocity * (reference.velocity - velocity);
  Eigen::Vector3d thrust = desired_accel + drag_ * velocity + Eigen::Vector3d(0, 0, kGravity);
  // Saturation keeps the vertical part first (altitude is safety-critical), then limits the norm.
  thrust.z() = std::clamp(thrust.z(), min_thrust_z_, max_thrust_);
  const double horizontal = thrust.head<2>().norm();
  const double horizontal_max = std::sqrt(std::max(0.0, max_thrust_ * max_thrust_ - thrust.z() * thrust.z()));
  if (horizontal > horizontal_max) thrust.head<2>() *= horizontal_max / horizontal;
  const double yaw_rate = std::clamp(reference.yaw_rate + gains_.yaw * angleDifference(reference.yaw, yaw),
                                     -gains_.max_yaw_rate, gains_.max_yaw_rate);
  return {thrust, yaw_rate};
}

}  // namespace scx::dynamics
