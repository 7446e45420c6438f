// voxblox's merged-ray integrator: the points of a frame that fall into one voxel are merged into
// their mean, and one ray per merged point is walked from the camera (or from the start of the
// truncation band without carving) to the end of the band, updating each voxel it passes with the
// merged weight. Rays without a return within the range carve free space (TsdfUpdate::carveRange).
// No ray carves a voxel whose centre its frame sees behind a surface (occluded()).
#include <algorithm>
#include <cstdint>

#include <Eigen/Geometry>

#include "scx/core/voxel_walk.h"
#include "tsdf_integration.h"

namespace scx::maps::internal {
namespace {

class MergedIntegrator final : public TsdfIntegrator {
 public:
  explicit MergedIntegrator(const TsdfIntegratorOptions& options) : options_(options) {}

  void integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) override;

 private:
  struct Point {
    uint64_t key;  // voxel of the point, with the carving flag in the top bit
    uint32_t pixel;
  };
  struct Merged {
    Eigen::Vector3d point;
    double weight;
    double scale;
    bool carve;
  };

  bool occluded(const Eigen::Vector3d& center, const core::DepthFrame& frame, const Eigen::Isometry3d& T_C_W) const;
  // Changed blocks are stamped with `revision` (one per frame).
  void castRay(const core::DepthFrame& frame, const Eigen::Isometry3d& T_C_W, const Merged& m, const TsdfUpdate& update,
               uint64_t revision, Layer<TsdfVoxel>& layer) const;

  TsdfIntegratorOptions options_;
  PixelImage image_;
  std::vector<Point> points_;
  std::vector<Eigen::Vector3d> world_points_;
};

uint64_t packVoxel(const core::VoxelIndex& v) {
  constexpr int64_t kOffset = 1 << 20;  // 21 bits per axis: +-1M voxels
  const auto c = [&](int i) { return static_cast<uint64_t>(v[i] + kOffset) & 0x1FFFFF; };
  return c(0) | (c(1) << 21) | (c(2) << 42);
}

// Whether the frame sees a surface in front of the voxel centre `center` (world frame) at the pixel
// the centre projects to. A ray passing through a voxel off its centre (above a face seen edge-on)
// says nothing about the centre, so it must not carve a centre its frame sees occluded.
bool MergedIntegrator::occluded(const Eigen::Vector3d& center, const core::DepthFrame& frame,
                                const Eigen::Isometry3d& T_C_W) const {
  const Eigen::Vector3d c = T_C_W * center;
  if (c.z() <= 0.0) return false;
  const core::CameraIntrinsics& k = frame.intrinsics;
  const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
  if (!(u >= 0.0 && v >= 0.0 && u < k.width && v < k.height)) return false;
  const float depth = image_.depth(static_cast<uint32_t>(v) * k.width + static_cast<uint32_t>(u));
  return depth > 0.0f && c.z() > depth;
}

void MergedIntegrator::castRay(const core::DepthFrame& frame, const Eigen::Isometry3d& T_C_W, const Merged& m,
                               const TsdfUpdate& update, uint64_t revision, Layer<TsdfVoxel>& layer) const {
  const Eigen::Vector3d origin = frame.T_W_C.translation();
  const double length = (m.point - origin).norm();
  if (length <= 0.0) return;
  const Eigen::Vector3d dir = (m.point - origin) / length;
  // The band reaches the truncation behind the point along the ray, and in front of it as far as
  // the corrected distance stays within the truncation.
  double t_start = 0.0, t_end = length;
  if (!m.carve) {
    t_end = length + update.truncation;
    if (!update.carve) t_start = std::max(0.0, length - update.truncation / m.scale);
  }
  const double v = layer.voxelSize();
  const float weight = static_cast<float>(m.weight);
  const float scale = static_cast<float>(m.scale);
  Block<TsdfVoxel>* block = nullptr;
  core::walkVoxels(origin + dir * t_start, origin + dir * t_end, v, [&](const core::VoxelIndex& voxel) {
    const Eigen::Vector3d center = core::voxelCenter(voxel, v);
    const float ray_sdf = m.carve ? update.truncation : static_cast<float>(length - (center - origin).dot(dir));
    if (ray_sdf > 0.0f && occluded(center, frame, T_C_W)) return;
    const core::BlockIndex b = core::blockIndex(voxel, kBlockSize);
    if (!block || block->index() != b) block = &layer.allocateBlock(b);
    if (update.apply(block->voxelAt(voxel), ray_sdf, m.carve ? ray_sdf : ray_sdf * scale, weight))
      block->markUpdated(revision);
  });
}

void MergedIntegrator::integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) {
  image_.prepare(frame, options_.max_range, options_.normal_correction);
  const core::CameraIntrinsics& k = frame.intrinsics;
  const double v = layer.voxelSize();
  const TsdfUpdate update(options_, v);
  points_.clear();
  world_points_.resize(frame.depth.size());
  for (int row = 0; row < k.height; ++row)
    for (int u = 0; u < k.width; ++u) {
      const uint32_t i = static_cast<uint32_t>(row * k.width + u);
      const float depth = image_.depth(i);
      const Eigen::Vector3d ray = k.pixelRay(u, row);
      const bool carve = depth == 0.0f;
      if (carve && !update.carve) continue;
      const Eigen::Vector3d p_C =
          carve ? Eigen::Vector3d(ray.normalized() * update.carveRange()) : Eigen::Vector3d(ray * depth);
      world_points_[i] = frame.T_W_C * p_C;
      points_.push_back({packVoxel(core::voxelIndex(world_points_[i], v)) | (uint64_t(carve) << 63), i});
    }
  std::sort(points_.begin(), points_.end(),
            [](const Point& a, const Point& b) { return a.key != b.key ? a.key < b.key : a.pixel < b.pixel; });
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  const float carve_weight = update.measurementWeight(update.max_range);
  const uint64_t revision = nextBlockRevision();
  for (size_t begin = 0; begin < points_.size();) {
    size_t end = begin;
    Merged m{Eigen::Vector3d::Zero(), 0.0, 0.0, (points_[begin].key >> 63) != 0};
    for (; end < points_.size() && points_[end].key == points_[begin].key; ++end) {
      const uint32_t pixel = points_[end].pixel;
      m.point += world_points_[pixel];
      m.weight += m.carve ? carve_weight : update.measurementWeight(image_.depth(pixel));
      m.scale += image_.incidenceScale(pixel);
    }
    const double n = static_cast<double>(end - begin);
    m.point /= n;
    m.scale /= n;
    castRay(frame, T_C_W, m, update, revision, layer);
    begin = end;
  }
}

}  // namespace

std::unique_ptr<TsdfIntegrator> makeMergedIntegrator(const TsdfIntegratorOptions& options) {
  return std::make_unique<MergedIntegrator>(options);
}

}  // namespace scx::maps::internal
