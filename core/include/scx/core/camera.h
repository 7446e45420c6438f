#pragma once
// Pinhole intrinsics of the depth camera (optical frame: x right, y down, z forward).
#include <string>

#include <Eigen/Core>

#include "scx/core/shared_defaults.h"

namespace scx::core {

struct CameraIntrinsics {
  int width = 160;
  int height = 120;
  double fx = 80.0;
  double fy = 80.0;
  double cx = 80.0;
  double cy = 60.0;
  double max_range = kSensorRange;  // [m] along the ray

  // Square pixels, principal point at the image centre, horizontal field of view in radians.
  static CameraIntrinsics fromHorizontalFov(int width, int height, double hfov_rad, double max_range);
  double verticalFov() const;
  double horizontalFov() const;
  // Unnormalised ray direction through the centre of pixel (u, v), with z = 1: a hit at parameter t
  // has depth (z) t.
  Eigen::Vector3d pixelRay(int u, int v) const { return {(u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1.0}; }
  // Throws scx::Error naming `context` and the offending field.
  void validate(const std::string& context) const;
};

}  // namespace scx::core
