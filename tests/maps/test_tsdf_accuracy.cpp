// The TSDF against the exact signed distance of an analytic world of boxes and spheres, integrated
// from exact depth images of several poses (tests/maps/analytic_scene.h).
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "analytic_scene.h"
#include "scx/core/camera.h"
#include "scx/maps/tsdf_integrator.h"

using namespace scx;
using namespace scx::maps;

namespace {

constexpr double kVoxel = 0.08;

struct Errors {
  double rmse = 0.0;
  double max = 0.0;
  size_t count = 0;
};

Layer<TsdfVoxel> integrateSurvey(const TsdfIntegratorOptions& options) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  const auto k = core::CameraIntrinsics::fromHorizontalFov(320, 240, M_PI / 2, 5.0);
  Layer<TsdfVoxel> layer(kVoxel);
  auto integrator = makeTsdfIntegrator(options);
  for (const auto& pose : test::surveyPoses()) integrator->integrate(scene.render(pose, k), layer);
  return layer;
}

// Over the observed voxels whose exact signed distance lies inside the truncation band.
Errors bandErrors(const Layer<TsdfVoxel>& layer, double truncation) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  Errors e;
  double sum2 = 0.0;
  for (const auto& [index, block] : layer.blocks())
    for (int i = 0; i < kBlockVoxels; ++i) {
      const TsdfVoxel& v = block->voxel(i);
      if (v.weight <= 0.0f) continue;
      const Eigen::Vector3d c = core::voxelCenter(block->firstVoxel() + Block<TsdfVoxel>::local(i), kVoxel);
      const double exact = scene.signedDistance(c);
      if (std::abs(exact) >= truncation) continue;
      const double err = std::abs(v.distance - exact);
      sum2 += err * err;
      e.max = std::max(e.max, err);
      ++e.count;
    }
  e.rmse = std::sqrt(sum2 / static_cast<double>(e.count));
  return e;
}

void expectAccurate(const std::string& kind, double max_error_in_truncations) {
  TsdfIntegratorOptions options;
  options.kind = kind;
  const Layer<TsdfVoxel> layer = integrateSurvey(options);
  const double truncation = options.truncation_voxels * kVoxel;
  const Errors e = bandErrors(layer, truncation);
  std::printf("%s: %zu voxels in the band, RMSE %.4f m (%.3f voxel), max %.4f m (%.3f voxel)\n", kind.c_str(), e.count,
              e.rmse, e.rmse / kVoxel, e.max, e.max / kVoxel);
  EXPECT_GT(e.count, 90000u);  // the band of every face (~1e5 voxels) is covered
  EXPECT_LT(e.rmse, 0.5 * kVoxel);
  EXPECT_LT(e.max, max_error_in_truncations * truncation);
}

}  // namespace

TEST(TsdfAccuracy, ProjectiveWithinHalfVoxelRmseAndTruncationMax) { expectAccurate("projective", 1.0); }

// A ray-cast integrator visits every voxel a ray clips; rays grazing a face (box B's top, seen
// edge-on from the high poses) would carve the voxels just inside it but for the occlusion check.
TEST(TsdfAccuracy, MergedWithinHalfVoxelRmseAndTruncationMax) { expectAccurate("merged", 1.0); }

TEST(TsdfAccuracy, ProjectiveThreadsGiveTheSameLayer) {
  TsdfIntegratorOptions one, two;
  two.threads = 2;
  const Layer<TsdfVoxel> a = integrateSurvey(one), b = integrateSurvey(two);
  ASSERT_EQ(a.sortedBlockIndices(), b.sortedBlockIndices());
  for (const auto& [index, block] : a.blocks())
    EXPECT_EQ(0, std::memcmp(&block->voxel(0), &b.block(index)->voxel(0), sizeof(TsdfVoxel) * kBlockVoxels));
}

TEST(TsdfAccuracy, ProjectiveAllocatesOnlyUpdatedBlocks) {
  const Layer<TsdfVoxel> layer = integrateSurvey(TsdfIntegratorOptions());
  for (const auto& [index, block] : layer.blocks()) {
    bool observed = false;
    for (int i = 0; i < kBlockVoxels && !observed; ++i) observed = block->voxel(i).weight > 0.0f;
    EXPECT_TRUE(observed) << index.transpose();
  }
}
