#pragma once
// One depth image with its pose and intrinsics: the input of mapping and scene completion.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/camera.h"

namespace scx::core {

struct DepthFrame {
  double time = 0.0;  // [s] simulated
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  CameraIntrinsics intrinsics;
  std::vector<float> depth;     // row-major, z-depth [m]; 0 = no return (nothing in range)
  std::vector<uint8_t> labels;  // semantic class per pixel (0 where no return); may be empty

  float at(int u, int v) const { return depth[static_cast<size_t>(v) * intrinsics.width + u]; }
  // Throws scx::Error when sizes disagree or a depth is NaN, negative or infinite.
  void validate(const std::string& context) const;
};

}  // namespace scx::core
