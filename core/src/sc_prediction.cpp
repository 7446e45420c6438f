#include "scx/core/sc_prediction.h"

#include <cmath>

#include "scx/core/config.h"
#include "scx/core/pose.h"

namespace scx::core {

const std::vector<std::string>& ScVolumeOptions::placements() {
  static const std::vector<std::string> names{"ahead", "points_min"};
  return names;
}

VoxelIndex ScVolumeOptions::origin(const DepthFrame& frame) const {
  if (placement == "ahead") return origin(frame.T_W_C);
  // The release's: the minimum corner of the returns in the world frame. A frame without any return
  // places the volume at the camera.
  Eigen::Vector2d lo = frame.T_W_C.translation().head<2>();
  bool any = false;
  const CameraIntrinsics& k = frame.intrinsics;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float d = frame.at(u, v);
      if (!(d > 0.0f)) continue;
      const Eigen::Vector2d p = (frame.T_W_C * (k.pixelRay(u, v) * d)).head<2>();
      lo = any ? lo.cwiseMin(p) : p;
      any = true;
    }
  return {static_cast<int>(std::lround(lo.x() / voxel_size)), static_cast<int>(std::lround(lo.y() / voxel_size)),
          static_cast<int>(std::lround(z_min / voxel_size))};
}

VoxelIndex ScVolumeOptions::origin(const Eigen::Isometry3d& T_W_C) const {
  require(placement == "ahead", "predictor.volume.placement",
          "'" + placement + "' places the volume from the depth image, which is not at hand here");
  const double heading = cameraHeading(T_W_C);
  const Eigen::Vector3d c = T_W_C.translation();
  const double centre_x = c.x() + ahead * std::cos(heading);
  const double centre_y = c.y() + ahead * std::sin(heading);
  // Snap the minimum corner to the map grid (nearest voxel boundary).
  return {static_cast<int>(std::lround(centre_x / voxel_size - 0.5 * dims.x())),
          static_cast<int>(std::lround(centre_y / voxel_size - 0.5 * dims.y())),
          static_cast<int>(std::lround(z_min / voxel_size))};
}

void ScVolumeOptions::check(const std::string& path) const {
  require((dims.array() > 0).all() && (dims.array() <= 512).all(), path + ".dims", "must be in 1..512");
  require(std::isfinite(voxel_size) && voxel_size > 0, path, "the voxel size must be positive");
}

ScPrediction ScPrediction::empty(const ScVolumeOptions& options, const DepthFrame& frame) {
  ScPrediction p;
  p.time = frame.time;
  p.T_W_C = frame.T_W_C;
  p.voxel_size = options.voxel_size;
  p.origin = options.origin(frame);
  p.dims = options.dims;
  p.probs.assign(p.voxelCount() * kNumClasses, 0.0f);
  p.valid.assign(p.voxelCount(), 0);
  return p;
}

VoxelIndex ScPrediction::voxelAt(size_t linear) const {
  const int x = static_cast<int>(linear % dims.x());
  const int y = static_cast<int>((linear / dims.x()) % dims.y());
  const int z = static_cast<int>(linear / (static_cast<size_t>(dims.x()) * dims.y()));
  return origin + VoxelIndex(x, y, z);
}

int ScPrediction::argmax(size_t linear) const {
  const float* p = classProbs(linear);
  int best = 0;
  for (int c = 1; c < kNumClasses; ++c)
    if (p[c] > p[best]) best = c;
  return best;
}

}  // namespace scx::core
