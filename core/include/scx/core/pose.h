#pragma once
// Poses (T_W_X: frame X expressed in the world frame W, z up) and the MAV's camera mounting.
#include <Eigen/Geometry>

namespace scx::core {

// Pose of a MAV body (x forward, y left, z up) at position p with yaw about z.
Eigen::Isometry3d bodyPose(const Eigen::Vector3d& p, double yaw);
// Camera optical frame (x right, y down, z forward) of a body looking along its x axis, pitched
// down by `pitch` radians (positive looks down).
Eigen::Isometry3d cameraPose(const Eigen::Vector3d& p, double yaw, double pitch = 0.0);
// Yaw of the camera's optical axis projected on the horizontal plane.
double cameraHeading(const Eigen::Isometry3d& T_W_C);

}  // namespace scx::core
