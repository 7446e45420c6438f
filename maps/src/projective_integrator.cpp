// The projective TSDF integrator: every voxel of every block that meets the view frustum is projected
// into the image once, so the work is proportional to the voxels in the frustum and does not grow
// with the image resolution. Blocks are independent, which is what makes the threads option exact:
// the result does not depend on the number of threads.
#include <cmath>
#include <thread>

#include <Eigen/Geometry>

#include "tsdf_integration.h"

namespace scx::maps::internal {
namespace {

constexpr float kHalfDiagonal = 0.866f;  // of a voxel, in voxels: its footprint's radius

class ProjectiveIntegrator final : public TsdfIntegrator {
 public:
  explicit ProjectiveIntegrator(const TsdfIntegratorOptions& options) : options_(options) {}

  void integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) override;

 private:
  // What one frame's voxel loop needs, in the camera frame and in float.
  struct View {
    Eigen::Matrix3f R_C_W;
    Eigen::Vector3f t_C_W;
    float fx, fy, cx, cy;
    int width, height;
  };
  // One thread's share of the candidate blocks; new blocks are kept until the map can take them.
  struct Worker {
    std::unique_ptr<Block<TsdfVoxel>> spare;
    std::vector<std::unique_ptr<Block<TsdfVoxel>>> created;
  };

  void collectCandidates(const core::DepthFrame& frame, const Layer<TsdfVoxel>& layer);
  // Not const: they estimate normals of image_ on first use (all are estimated before several
  // threads run them).
  float surfaceDistance(const Eigen::Vector3f& p, float ray_sdf, uint32_t pixel, const View& view,
                        const TsdfUpdate& update);
  bool occluded(const core::BlockIndex& index, const View& view, const TsdfUpdate& update, double block_size) const;
  bool integrateBlock(Block<TsdfVoxel>& block, const View& view, const TsdfUpdate& update, double voxel_size);
  // Changed blocks are stamped with `revision` (one per frame: the workers share it).
  void runWorker(size_t first, size_t stride, const View& view, const TsdfUpdate& update, uint64_t revision,
                 Layer<TsdfVoxel>& layer, Worker& worker);

  TsdfIntegratorOptions options_;
  PixelImage image_;
  std::vector<core::BlockIndex> candidates_;
  std::vector<Worker> workers_;
};

void ProjectiveIntegrator::collectCandidates(const core::DepthFrame& frame, const Layer<TsdfVoxel>& layer) {
  const core::CameraIntrinsics& k = frame.intrinsics;
  const double range = options_.max_range;
  // Side planes of the frustum through the optical centre, inward unit normals.
  const double xl = -k.cx / k.fx, xr = (k.width - k.cx) / k.fx;
  const double yt = -k.cy / k.fy, yb = (k.height - k.cy) / k.fy;
  const Eigen::Vector3d planes[4] = {Eigen::Vector3d(1, 0, -xl).normalized(), Eigen::Vector3d(-1, 0, xr).normalized(),
                                     Eigen::Vector3d(0, 1, -yt).normalized(), Eigen::Vector3d(0, -1, yb).normalized()};
  // The pyramid cut at z = range holds every point of the frustum within the range.
  Eigen::AlignedBox3d box;
  box.extend(frame.T_W_C.translation());
  for (double x : {xl, xr})
    for (double y : {yt, yb}) box.extend(frame.T_W_C * (Eigen::Vector3d(x, y, 1.0) * range));
  const double bs = layer.blockSize();
  const core::BlockIndex lo = core::voxelIndex(box.min(), bs), hi = core::voxelIndex(box.max(), bs);
  const double radius = 0.5 * std::sqrt(3.0) * bs;
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  candidates_.clear();
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3d c = T_C_W * ((Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * bs);
        if (c.z() < -radius || c.norm() > range + radius) continue;
        bool inside = true;
        for (const auto& n : planes) inside &= n.dot(c) >= -radius;
        if (inside) candidates_.emplace_back(x, y, z);
      }
}

// The distance from p (camera frame, `ray_sdf` in front of the point measured at `pixel` along its
// ray) to the surface: to the tangent plane at the measured point, which is exact for planes but
// under-estimates it on convex surfaces seen at an angle, where the foot of the perpendicular lies
// far from the point. So the plane is checked where that foot projects: the surface measured there
// gives the distance to its own tangent plane (near the nearest surface point, so nearly exact), and
// no estimate exceeds the distance to a measured point (a point of the surface).
float ProjectiveIntegrator::surfaceDistance(const Eigen::Vector3f& p, float ray_sdf, uint32_t pixel, const View& view,
                                            const TsdfUpdate& update) {
  if (ray_sdf <= 0.0f) return ray_sdf * image_.incidenceScale(pixel);
  // Beyond this even the smallest trusted cosine leaves the voxel outside the band.
  if (ray_sdf * kMinIncidenceCosine >= update.truncation) return ray_sdf;
  const SurfaceNormal* normal = image_.normal(pixel);
  if (!normal) return ray_sdf;
  const Eigen::Vector3f measured = image_.point(pixel);
  const float plane = normal->n.dot(p - measured);
  const float upper = (p - measured).norm();
  if (plane >= update.truncation) return plane;
  const Eigen::Vector3f foot = p - normal->n * plane;
  if (foot.z() <= 0.0f) return upper;
  const float uf = view.fx * foot.x() / foot.z() + view.cx, vf = view.fy * foot.y() / foot.z() + view.cy;
  if (!(uf >= 0.0f && vf >= 0.0f && uf < view.width && vf < view.height)) return upper;
  const uint32_t q = static_cast<uint32_t>(vf) * view.width + static_cast<uint32_t>(uf);
  if (image_.depth(q) == 0.0f) return upper;
  const Eigen::Vector3f at_foot = image_.point(q);
  const float to_foot = (p - at_foot).norm();
  if ((at_foot - foot).norm() > update.truncation) return std::min(upper, to_foot);
  const SurfaceNormal* there = image_.normal(q);
  const float refined = there ? std::max(plane, there->n.dot(p - at_foot)) : plane;
  return std::min({refined, upper, to_foot});
}

// Whether the whole block lies more than the truncation behind every return in its footprint, so
// that the voxel loop would skip each of its voxels: the candidates beyond the walls, often half of
// them, cost neither a pass over their voxels nor the clearing of a new block.
bool ProjectiveIntegrator::occluded(const core::BlockIndex& index, const View& view, const TsdfUpdate& update,
                                    double block_size) const {
  const Eigen::Vector3f c =
      view.R_C_W * ((index.cast<float>() + Eigen::Vector3f::Constant(0.5f)) * static_cast<float>(block_size)) +
      view.t_C_W;
  const float radius = kHalfDiagonal * static_cast<float>(block_size);
  const float near = c.z() - radius;
  if (near <= 0.0f) return false;
  // A point of the sphere projects at most f R |c| / (c_z (c_z - R)) from the centre's projection.
  const float spread = radius * c.norm() / (c.z() * near);
  const float u = view.fx * c.x() / c.z() + view.cx, v = view.fy * c.y() / c.z() + view.cy;
  return near > image_.farthestDepthIn(u, v, std::max(view.fx, view.fy) * spread) + update.truncation;
}

bool ProjectiveIntegrator::integrateBlock(Block<TsdfVoxel>& block, const View& view, const TsdfUpdate& update,
                                          double voxel_size) {
  const float v = static_cast<float>(voxel_size);
  const Eigen::Vector3f first = core::voxelCenter(block.firstVoxel(), voxel_size).cast<float>();
  const Eigen::Vector3f p0 = view.R_C_W * first + view.t_C_W;
  const Eigen::Vector3f dx = view.R_C_W.col(0) * v, dy = view.R_C_W.col(1) * v, dz = view.R_C_W.col(2) * v;
  const float range2 = update.max_range * update.max_range;
  const float carve_weight = update.measurementWeight(update.max_range);
  const float carve_range2 = update.carveRange() * update.carveRange();
  bool touched = false;
  int linear = 0;
  for (int z = 0; z < kBlockSize; ++z) {
    for (int y = 0; y < kBlockSize; ++y) {
      Eigen::Vector3f p = p0 + dy * static_cast<float>(y) + dz * static_cast<float>(z);
      for (int x = 0; x < kBlockSize; ++x, ++linear, p += dx) {
        if (p.z() <= 0.0f) continue;
        const float inv_z = 1.0f / p.z();
        const float uf = view.fx * p.x() * inv_z + view.cx;
        const float vf = view.fy * p.y() * inv_z + view.cy;
        if (!(uf >= 0.0f && vf >= 0.0f && uf < view.width && vf < view.height)) continue;
        const float r2 = p.squaredNorm();
        if (r2 > range2) continue;
        const uint32_t pixel = static_cast<uint32_t>(vf) * view.width + static_cast<uint32_t>(uf);
        TsdfVoxel& voxel = block.voxel(linear);
        const float r = std::sqrt(r2);
        // A voxel within a pixel of a silhouette may be sampled by a ray passing the object; where a
        // pixel around holds a surface more than the truncation nearer, that surface is trusted in
        // front of it (the voxel is not carved), but behind it the voxel is inside the object or free
        // space past its edge, which this view cannot tell (taken as inside, free voxels beside box
        // B's edges fell below zero: 1.08 voxels of ESDF error).
        const uint32_t measured = image_.nearestDepthAround(pixel) < image_.returnDepth(pixel) - update.truncation
                                      ? image_.nearestAround(pixel)
                                      : pixel;
        // A ray passing an object more than a pixel from its silhouette carves the voxel at the
        // truncation distance though the object may come within a fraction of a voxel (beside convex
        // corners, which every view sees past). Any return is a point of the surface, so a positive
        // distance is bounded by the distance to the nearest returns in the voxel's footprint (in
        // the analytic test world: TSDF band RMSE 0.36 -> 0.29 voxel, ESDF max error 1.02 -> 0.95).
        const auto bounded = [&](float sdf) {
          if (sdf <= 0.5f * v) return sdf;
          const float radius = kHalfDiagonal * v * view.fx * inv_z;
          return std::min(sdf, image_.distanceToNearestReturns(p, uf, vf, radius, p.z() + v));
        };
        if (image_.depth(measured) == 0.0f) {
          if (update.carve && r2 <= carve_range2)
            touched |= update.apply(voxel, update.truncation, bounded(update.truncation), carve_weight);
          continue;
        }
        // Distance along the ray through the voxel centre.
        const float z = image_.depth(measured);
        const float ray_sdf = (z - p.z()) * r * inv_z;
        if (ray_sdf < -update.truncation || (ray_sdf < 0.0f && measured != pixel)) continue;
        touched |= update.apply(voxel, ray_sdf, bounded(surfaceDistance(p, ray_sdf, measured, view, update)),
                                update.measurementWeight(z));
      }
    }
  }
  return touched;
}

void ProjectiveIntegrator::runWorker(size_t first, size_t stride, const View& view, const TsdfUpdate& update,
                                     uint64_t revision, Layer<TsdfVoxel>& layer, Worker& worker) {
  for (size_t i = first; i < candidates_.size(); i += stride) {
    const core::BlockIndex& index = candidates_[i];
    if (occluded(index, view, update, layer.blockSize())) continue;
    if (Block<TsdfVoxel>* block = layer.block(index)) {
      if (integrateBlock(*block, view, update, layer.voxelSize())) block->markUpdated(revision);
      continue;
    }
    // A block is allocated only when one of its voxels is updated; an untouched one is reused.
    if (!worker.spare)
      worker.spare = std::make_unique<Block<TsdfVoxel>>(index);
    else
      worker.spare->reset(index);
    if (integrateBlock(*worker.spare, view, update, layer.voxelSize())) {
      worker.spare->updated = true;
      worker.created.push_back(std::move(worker.spare));
    }
  }
}

void ProjectiveIntegrator::integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) {
  image_.prepare(frame, options_.max_range, options_.normal_correction);
  image_.prepareNeighbourhoods();
  collectCandidates(frame, layer);
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  const core::CameraIntrinsics& k = frame.intrinsics;
  const View view{T_C_W.linear().cast<float>(),
                  T_C_W.translation().cast<float>(),
                  static_cast<float>(k.fx),
                  static_cast<float>(k.fy),
                  static_cast<float>(k.cx),
                  static_cast<float>(k.cy),
                  k.width,
                  k.height};
  const TsdfUpdate update(options_, layer.voxelSize());
  const size_t threads = static_cast<size_t>(options_.threads);
  const uint64_t revision = nextBlockRevision();
  workers_.resize(threads);
  if (threads == 1) {
    runWorker(0, 1, view, update, revision, layer, workers_[0]);
  } else {
    // The map and the image are only read while the workers run (existing blocks are disjoint
    // between them).
    image_.estimateAllNormals(options_.threads);
    std::vector<std::thread> pool;
    for (size_t t = 0; t < threads; ++t)
      pool.emplace_back([&, t] { runWorker(t, threads, view, update, revision, layer, workers_[t]); });
    for (auto& th : pool) th.join();
  }
  for (auto& worker : workers_) {
    for (auto& block : worker.created) layer.insertBlock(std::move(block));
    worker.created.clear();
  }
}

}  // namespace

std::unique_ptr<TsdfIntegrator> makeProjectiveIntegrator(const TsdfIntegratorOptions& options) {
  return std::make_unique<ProjectiveIntegrator>(options);
}

}  // namespace scx::maps::internal
