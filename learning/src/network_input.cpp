#include "scx/learning/network_input.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"

namespace scx::learning {
namespace {

// Largest z-depth the sensor measures through pixel (u, v): its range is along the ray.
double maxDepthOfPixel(const core::CameraIntrinsics& k, int u, int v) { return k.max_range / k.pixelRay(u, v).norm(); }

}  // namespace

std::vector<int64_t> pixelToVoxel(const core::DepthFrame& frame, const core::ScVolumeOptions& volume) {
  const auto& k = frame.intrinsics;
  const core::VoxelIndex origin = volume.origin(frame);
  const auto spare = static_cast<int64_t>(volume.voxelCount());
  std::vector<int64_t> out(static_cast<size_t>(k.width) * k.height, spare);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float d = frame.at(u, v);
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p_W = frame.T_W_C * (k.pixelRay(u, v) * static_cast<double>(d));
      const core::VoxelIndex l = core::voxelIndex(p_W, volume.voxel_size) - origin;
      if ((l.array() < 0).any() || (l.array() >= volume.dims.array()).any()) continue;
      out[static_cast<size_t>(v) * k.width + u] =
          l.x() + static_cast<int64_t>(volume.dims.x()) * (l.y() + static_cast<int64_t>(volume.dims.y()) * l.z());
    }
  return out;
}

NetworkInput makeNetworkInput(const core::DepthFrame& frame, const core::ScVolumeOptions& volume, double depth_scale) {
  const auto& k = frame.intrinsics;
  NetworkInput in;
  in.depth.resize(frame.depth.size());
  for (size_t i = 0; i < frame.depth.size(); ++i) in.depth[i] = static_cast<float>(frame.depth[i] / depth_scale);
  in.pixel_voxel = pixelToVoxel(frame, volume);

  const size_t n = volume.voxelCount();
  in.view.assign(n, ViewClass::OutsideFrustum);
  in.channels.assign(NetworkInput::kVolumeChannels * n, 0.0f);
  for (int64_t i : in.pixel_voxel)
    if (i < static_cast<int64_t>(n)) in.view[static_cast<size_t>(i)] = ViewClass::ObservedSurface;

  const core::VoxelIndex origin = volume.origin(frame);
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  const double truncation = kTsdfTruncationVoxels * volume.voxel_size;
  float* tsdf = in.channels.data();
  float* visibility = in.channels.data() + n;
  size_t i = 0;
  for (int z = 0; z < volume.dims.z(); ++z)
    for (int y = 0; y < volume.dims.y(); ++y)
      for (int x = 0; x < volume.dims.x(); ++x, ++i) {
        const Eigen::Vector3d p_C = T_C_W * core::voxelCenter(origin + core::VoxelIndex(x, y, z), volume.voxel_size);
        if (p_C.z() <= 0.0) continue;
        const double fu = k.fx * p_C.x() / p_C.z() + k.cx, fv = k.fy * p_C.y() / p_C.z() + k.cy;
        if (fu < 0.0 || fv < 0.0 || fu >= k.width || fv >= k.height) continue;
        const int u = static_cast<int>(fu), v = static_cast<int>(fv);
        const float d = frame.at(u, v);
        // No return: free up to the range along the ray.
        const double measured = d > 0.0f ? d : maxDepthOfPixel(k, u, v);
        const double delta = measured - p_C.z();  // > 0: in front of the surface (seen free)
        if (std::abs(delta) < truncation) {
          const double magnitude = 1.0 - std::abs(delta) / truncation;
          tsdf[i] = static_cast<float>(delta >= 0.0 ? magnitude : -magnitude);
        }
        if (in.view[i] == ViewClass::ObservedSurface) continue;
        const bool seen_free = delta > 0.0 && p_C.z() < maxDepthOfPixel(k, u, v);
        in.view[i] = seen_free ? ViewClass::ObservedFree : ViewClass::Occluded;
        visibility[i] = seen_free ? 1.0f : -1.0f;
      }
  return in;
}

std::vector<float> positionAwareWeights(const std::vector<uint8_t>& labels, const Eigen::Vector3i& dims) {
  const size_t n = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  if (labels.size() != n) throw Error("positionAwareWeights: labels do not match the volume's dims");
  std::vector<float> w(n, 1.0f);
  const int sx = 1, sy = dims.x(), sz = dims.x() * dims.y();
  size_t i = 0;
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x, ++i) {
        int differing = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              if ((dx | dy | dz) == 0) continue;
              const int xx = x + dx, yy = y + dy, zz = z + dz;
              if (xx < 0 || yy < 0 || zz < 0 || xx >= dims.x() || yy >= dims.y() || zz >= dims.z()) continue;
              differing += labels[i + dx * sx + dy * sy + dz * sz] != labels[i];
            }
        w[i] = 1.0f + 0.5f * static_cast<float>(differing) / 26.0f;
      }
  return w;
}

core::ScPrediction predictionFromClassPlanes(const std::vector<float>& planes, const core::ScVolumeOptions& volume,
                                             const core::DepthFrame& frame, const std::vector<uint8_t>& valid) {
  core::ScPrediction p = core::ScPrediction::empty(volume, frame);
  const size_t n = p.voxelCount();
  if (planes.size() != n * core::kNumClasses) throw Error("predictionFromClassPlanes: planes do not match the volume");
  if (!valid.empty() && valid.size() != n)
    throw Error("predictionFromClassPlanes: valid mask does not match the volume");
  for (size_t i = 0; i < n; ++i) {
    if (!valid.empty() && !valid[i]) continue;
    p.valid[i] = 1;
    float* c = p.classProbs(i);
    for (int k = 0; k < core::kNumClasses; ++k) c[k] = planes[k * n + i];
  }
  return p;
}

}  // namespace scx::learning
