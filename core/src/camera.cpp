#include "scx/core/camera.h"

#include <cmath>

#include "scx/core/config.h"

namespace scx::core {

CameraIntrinsics CameraIntrinsics::fromHorizontalFov(int width, int height, double hfov_rad, double max_range) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.max_range = max_range;
  return k;
}

double CameraIntrinsics::horizontalFov() const { return 2.0 * std::atan(0.5 * width / fx); }
double CameraIntrinsics::verticalFov() const { return 2.0 * std::atan(0.5 * height / fy); }

void CameraIntrinsics::validate(const std::string& context) const {
  require(width > 0 && width <= 8192, context + ".width", "image size must be in 1..8192");
  require(height > 0 && height <= 8192, context + ".height", "image size must be in 1..8192");
  require(std::isfinite(fx) && fx > 0 && std::isfinite(fy) && fy > 0, context + ".fx",
          "focal lengths must be positive");
  require(std::isfinite(cx) && std::isfinite(cy), context + ".cx", "principal point must be finite");
  require(std::isfinite(max_range) && max_range > 0, context + ".max_range", "must be positive");
}

}  // namespace scx::core
