// The ESDF against the exact distance field of the analytic test world, incremental updates against
// full rebuilds, gradients and sphere queries.
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "analytic_scene.h"
#include "scx/core/camera.h"
#include "scx/maps/tsdf_integrator.h"
#include "scx/maps/tsdf_layer.h"

using namespace scx;
using namespace scx::maps;

namespace {

constexpr double kVoxel = 0.08;

core::CameraIntrinsics camera() { return core::CameraIntrinsics::fromHorizontalFov(320, 240, M_PI / 2, 5.0); }

void expectSameLayer(const Layer<EsdfVoxel>& a, const Layer<EsdfVoxel>& b) {
  ASSERT_EQ(a.sortedBlockIndices(), b.sortedBlockIndices());
  for (const auto& [index, block] : a.blocks()) {
    const Block<EsdfVoxel>* other = b.block(index);
    for (int i = 0; i < kBlockVoxels; ++i) {
      const EsdfVoxel &x = block->voxel(i), &y = other->voxel(i);
      ASSERT_EQ(x.observed, y.observed) << index.transpose() << " voxel " << i;
      if (x.observed) {
        ASSERT_EQ(x.distance, y.distance) << index.transpose() << " voxel " << i;
      }
    }
  }
}

// Errors against the exact distance over the voxels where the ESDF can know it: observed free voxels
// (TSDF weight positive, exact distance positive and below the cap less a voxel) whose nearest point
// of the world's surface lies in an observed voxel (TSDF weight positive) that a return of some frame
// landed in, i.e. where that surface was measured. (A voxel crossed only by free-space rays has a
// positive weight as well, but no measurement of the surface in it.)
struct DistanceErrors {
  size_t compared = 0;
  size_t within_voxel = 0;
  double rmse = 0.0;
  double max = 0.0;
};

// The voxels that returns of the frames landed in.
class MeasuredSurface {
 public:
  void add(const core::DepthFrame& frame) {
    const core::CameraIntrinsics& k = frame.intrinsics;
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u)
        if (const float z = frame.at(u, v); z > 0.0f)
          voxels_.allocateVoxel(core::voxelIndex(frame.T_W_C * (k.pixelRay(u, v) * z), kVoxel)).weight = 1.0f;
  }
  bool contains(const Eigen::Vector3d& p) const {
    const TsdfVoxel* v = voxels_.voxel(core::voxelIndex(p, kVoxel));
    return v && v->weight > 0.0f;
  }

 private:
  Layer<TsdfVoxel> voxels_{kVoxel};
};

DistanceErrors esdfErrors(const Esdf& esdf, const Layer<TsdfVoxel>& tsdf, const test::AnalyticScene& scene,
                          const MeasuredSurface* measured) {
  DistanceErrors e;
  double sum2 = 0.0;
  for (const auto& [index, block] : esdf.layer().blocks())
    for (int i = 0; i < kBlockVoxels; ++i) {
      if (!block->voxel(i).observed) continue;
      const Eigen::Vector3d c = core::voxelCenter(block->firstVoxel() + Block<EsdfVoxel>::local(i), kVoxel);
      const double exact = scene.signedDistance(c);
      if (exact <= 0.0 || exact >= esdf.options().max_distance - kVoxel) continue;
      const Eigen::Vector3d surface_point = scene.closestSurfacePoint(c);
      const TsdfVoxel* surface = tsdf.voxel(core::voxelIndex(surface_point, kVoxel));
      if (!surface || surface->weight <= 0.0f || (measured && !measured->contains(surface_point))) continue;
      const double err = std::abs(block->voxel(i).distance - exact);
      e.max = std::max(e.max, err);
      sum2 += err * err;
      e.within_voxel += err < kVoxel;
      ++e.compared;
    }
  e.rmse = std::sqrt(sum2 / static_cast<double>(e.compared));
  std::printf("ESDF: %zu voxels compared, RMSE %.4f m, %.3f %% within one voxel, max error %.4f m (%.2f voxel)\n",
              e.compared, e.rmse, 100.0 * e.within_voxel / e.compared, e.max, e.max / kVoxel);
  return e;
}

}  // namespace

// The distance transform alone, as voxblox tests its ESDF: from the exact TSDF of the world (every
// voxel of the room and the truncation band behind its surfaces observed). The sites' sub-voxel
// surface points keep convex edges and corners within half a voxel (distances between voxel centres
// alone err by 0.87 voxel there).
TEST(Esdf, FromTheExactTsdfWithinHalfAVoxelOfTheExactDistance) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  const double truncation = 3 * kVoxel;
  Layer<TsdfVoxel> tsdf(kVoxel);
  const core::VoxelIndex lo = core::voxelIndex(scene.room.min(), kVoxel) - core::VoxelIndex::Constant(4);
  const core::VoxelIndex hi = core::voxelIndex(scene.room.max(), kVoxel) + core::VoxelIndex::Constant(4);
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const core::VoxelIndex g(x, y, z);
        const double d = scene.signedDistance(core::voxelCenter(g, kVoxel));
        if (d < -truncation) continue;
        TsdfVoxel& v = tsdf.allocateVoxel(g);
        v.distance = static_cast<float>(std::min(d, truncation));
        v.weight = 1.0f;
      }
  for (auto& kv : tsdf.blocks()) kv.second->updated = true;
  Esdf esdf(kVoxel, EsdfOptions());
  esdf.update(tsdf);
  const DistanceErrors e = esdfErrors(esdf, tsdf, scene, nullptr);  // every surface is known exactly
  EXPECT_GT(e.compared, 150000u);
  EXPECT_LT(e.rmse, 0.05 * kVoxel);
  EXPECT_LT(e.max, 0.5 * kVoxel);
}

// Integrated frames: the TSDF's own errors carry into the distances, the largest near box A's
// corners, where every view sees past the corner and carves the voxels beside it (0.95 voxels with
// the bound on the returns in their footprints, 1.02 without; see projective_integrator.cpp).
TEST(Esdf, FromIntegratedFramesWithinOneVoxelWhereObserved) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  TsdfLayer layer(kVoxel, TsdfLayerOptions());
  MeasuredSurface measured;
  for (const auto& pose : test::surveyPoses()) {
    const core::DepthFrame frame = scene.render(pose, camera());
    layer.integrate(frame);
    measured.add(frame);
  }
  const DistanceErrors e = esdfErrors(layer.esdf(), layer.tsdf(), scene, &measured);
  EXPECT_GT(e.compared, 140000u);
  EXPECT_LT(e.rmse, 0.2 * kVoxel);
  EXPECT_EQ(e.within_voxel, e.compared);
  EXPECT_LT(e.max, kVoxel);
}

TEST(Esdf, IncrementalUpdateEqualsFullRebuild) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  TsdfLayer layer(kVoxel, TsdfLayerOptions());
  // After every further frame (updated incrementally inside integrate()), bit for bit.
  for (const auto& pose : test::surveyPoses()) {
    layer.integrate(scene.render(pose, camera()));
    Esdf rebuilt(kVoxel, EsdfOptions());
    rebuilt.rebuild(layer.tsdf());
    expectSameLayer(layer.esdf().layer(), rebuilt.layer());
  }
}

// Once the room is mapped the grid box stays, and updates redo only what changed: frames seen again
// (surface points move, sites flicker) and hand edits that make sites appear and vanish, surfaces
// flip sign and voxels fall unobserved, in a few blocks at a time. A short max_distance (0.6 m, 8
// voxels), so that the room holds many voxels whose nearest site lies near the update's margins.
TEST(Esdf, LocalChangesUpdateAsARebuildWould) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  EsdfOptions options;
  options.max_distance = 0.6;
  const std::unique_ptr<TsdfIntegrator> integrator = makeTsdfIntegrator(TsdfIntegratorOptions());
  Layer<TsdfVoxel> tsdf(kVoxel);
  Esdf esdf(kVoxel, options);
  const std::vector<Eigen::Isometry3d> poses = test::surveyPoses();
  for (const auto& pose : poses) integrator->integrate(scene.render(pose, camera()), tsdf);
  esdf.update(tsdf);
  const std::vector<core::BlockIndex> blocks = tsdf.sortedBlockIndices();
  std::mt19937 rng(7);
  for (int round = 0; round < 6; ++round) {
    if (round % 2 == 0) {
      integrator->integrate(scene.render(poses[static_cast<size_t>(round) * 5 % poses.size()], camera()), tsdf);
    } else {
      for (int k = 0; k < 3; ++k) {
        Block<TsdfVoxel>& block = *tsdf.block(blocks[rng() % blocks.size()]);
        for (int i = 0; i < 300; ++i) {
          TsdfVoxel& t = block.voxel(static_cast<int>(rng() % kBlockVoxels));
          t.weight = rng() % 4 == 0 ? 0.0f : 1.0f;
          t.distance = std::uniform_real_distribution<float>(-2.0f, 3.0f)(rng) * static_cast<float>(kVoxel);
        }
        block.updated = true;
      }
    }
    esdf.update(tsdf);
    Esdf rebuilt(kVoxel, options);
    rebuilt.rebuild(tsdf);
    expectSameLayer(esdf.layer(), rebuilt.layer());
  }
}

TEST(Esdf, GradientPointsAwayFromTheNearestSurface) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  TsdfLayer layer(kVoxel, TsdfLayerOptions());
  for (const auto& pose : test::surveyPoses()) layer.integrate(scene.render(pose, camera()));
  // 0.5 m in front of the wall x = 6 and 0.5 m beside box A's face x = 2.98.
  Eigen::Vector3d g;
  ASSERT_TRUE(layer.esdf().gradient(Eigen::Vector3d(5.5, 1.2, 2.3), g));
  EXPECT_NEAR(g.x(), -1.0, 0.1);
  EXPECT_NEAR(g.y(), 0.0, 0.1);
  ASSERT_TRUE(layer.esdf().gradient(Eigen::Vector3d(3.48, 2.0, 0.9), g));
  EXPECT_NEAR(g.x(), 1.0, 0.1);
  double d;
  ASSERT_TRUE(layer.esdf().distance(Eigen::Vector3d(3.48, 2.0, 0.9), d));
  EXPECT_NEAR(d, scene.signedDistance(core::voxelCenter(core::voxelIndex({3.48, 2.0, 0.9}, kVoxel), kVoxel)), kVoxel);
  EXPECT_FALSE(layer.esdf().distance(Eigen::Vector3d(2.5, 2.0, 0.9), d));  // deep inside box A
}

TEST(Esdf, SphereQueriesInBothModes) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  TsdfLayerOptions options;
  TsdfLayer layer(kVoxel, options);
  // One view from the middle along +x: the space behind the camera stays unknown.
  const Eigen::Isometry3d pose = core::cameraPose(Eigen::Vector3d(3.4, 2.9, 1.6), 0.0);
  layer.integrate(scene.render(pose, camera()));
  const double r = options.esdf.sphere_radius;
  EXPECT_DOUBLE_EQ(r, 0.35);
  const Eigen::Vector3d open(5.1, 2.5, 1.9);       // seen, 0.7 m and more from every surface
  const Eigen::Vector3d near_wall(5.8, 2.5, 1.6);  // 0.2 m in front of the wall x = 6
  const Eigen::Vector3d behind(2.0, 2.9, 2.3);     // behind the camera: never seen
  // Seen and 0.42 m from box B, but its bottom leaves the view (below z = 0.85 at x = 4.4).
  const Eigen::Vector3d edge(4.4, 2.6, 1.0);
  for (bool unknown_blocks : {true, false}) {
    EXPECT_TRUE(layer.esdf().isSphereFree(open, r, unknown_blocks));
    EXPECT_FALSE(layer.esdf().isSphereFree(near_wall, r, unknown_blocks));
    EXPECT_EQ(layer.esdf().isSphereFree(behind, r, unknown_blocks), !unknown_blocks);
  }
  EXPECT_FALSE(layer.esdf().isSphereFree(edge, r, true));
  EXPECT_TRUE(layer.esdf().isSphereFree(edge, r, false));
  // The defaults are the conservative 0.35 m sphere, and the layer answers through its ESDF.
  EXPECT_FALSE(layer.esdf().isSphereFree(edge));
  EXPECT_EQ(layer.isSphereFree(edge, r, false), layer.esdf().isSphereFree(edge, r, false));
}
