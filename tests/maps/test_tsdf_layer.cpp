// The TSDF layer's classification, queries and options, and the registration tables.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scx/core/error.h"
#include "scx/maps/measured_layer_registry.h"
#include "test_util.h"
#include "wall_room.h"

using namespace scx;
using namespace scx::maps;
using scx::test::wallFrame;

namespace {
constexpr double kVoxel = scx::test::kWallRoomVoxel;
core::VoxelIndex at(double x) { return scx::test::wallRoomVoxel(x); }
}  // namespace

using scx::test::errorOf;

TEST(TsdfLayer, ClassificationRule) {
  EXPECT_EQ(classifyTsdf({0.0f, 0.0f}, kVoxel), core::VoxelState::Unknown);
  EXPECT_EQ(classifyTsdf({-0.2f, 0.0f}, kVoxel), core::VoxelState::Unknown);
  EXPECT_EQ(classifyTsdf({0.04f, 1.0f}, kVoxel), core::VoxelState::Occupied);
  EXPECT_EQ(classifyTsdf({-0.2f, 0.5f}, kVoxel), core::VoxelState::Occupied);  // behind the surface
  EXPECT_EQ(classifyTsdf({0.0799f, 1.0f}, kVoxel), core::VoxelState::Occupied);
  EXPECT_EQ(classifyTsdf({0.08f, 1.0f}, kVoxel), core::VoxelState::Free);  // not below one voxel
  EXPECT_EQ(classifyTsdf({0.24f, 1.0f}, kVoxel), core::VoxelState::Free);
}

TEST(TsdfLayer, HeadOnWall) {
  TsdfLayerOptions options;
  options.integrator.weighting = "depth";
  TsdfLayer layer(kVoxel, options);
  layer.integrate(wallFrame(2.0));
  double d;
  ASSERT_TRUE(layer.distanceAt(at(5.95), d));  // centre 5.96: 0.02 m in front of the wall
  // Exact up to the cosine of the pixel's ray standing in for that of the voxel's centre.
  EXPECT_NEAR(d, 0.02, 2e-4);
  EXPECT_EQ(layer.state(at(5.95)), core::VoxelState::Occupied);
  ASSERT_TRUE(layer.distanceAt(at(5.85), d));  // centre 5.88
  EXPECT_NEAR(d, 0.10, 2e-4);
  EXPECT_EQ(layer.stateAt(Eigen::Vector3d(5.85, 2.5, 1.5)), core::VoxelState::Free);
  ASSERT_TRUE(layer.distance(Eigen::Vector3d(4.0, 2.5, 1.5), d));
  EXPECT_FLOAT_EQ(d, 0.24f);                  // carved: the truncation distance
  ASSERT_TRUE(layer.distanceAt(at(6.1), d));  // centre 6.12: 0.14 m behind the wall
  EXPECT_NEAR(d, -0.14, 2e-4);
  EXPECT_EQ(layer.state(at(6.1)), core::VoxelState::Occupied);
  EXPECT_EQ(layer.state(at(6.3)), core::VoxelState::Unknown);  // beyond the truncation
  EXPECT_FALSE(layer.distanceAt(at(6.3), d));
  // Depth weights: 1 / z^2 of the measured depth.
  EXPECT_FLOAT_EQ(layer.tsdf().voxel(at(5.85))->weight, 1.0f / (3.98f * 3.98f));
  EXPECT_EQ(layer.kind(), "tsdf");
}

TEST(TsdfLayer, ConstantWeightsWithoutCarving) {
  TsdfLayerOptions options;
  options.integrator.weighting = "constant";
  options.integrator.carve_free_space = false;
  TsdfLayer layer(kVoxel, options);
  layer.integrate(wallFrame(2.0));
  layer.integrate(wallFrame(2.0));
  EXPECT_FLOAT_EQ(layer.tsdf().voxel(at(5.85))->weight, 2.0f);
  EXPECT_EQ(layer.state(at(4.0)), core::VoxelState::Unknown);   // no free space outside the band
  EXPECT_EQ(layer.state(at(5.73)), core::VoxelState::Unknown);  // centre 5.72: 0.26 m in front
  EXPECT_EQ(layer.state(at(5.81)), core::VoxelState::Free);     // centre 5.80: 0.18 m in front
}

TEST(TsdfLayer, RaysWithoutReturnCarveUpToTheRangeLessTheTruncation) {
  for (const std::string kind : {"projective", "merged"}) {
    TsdfLayerOptions options;
    options.integrator.kind = kind;
    TsdfLayer layer(kVoxel, options);
    const core::DepthFrame frame = wallFrame(0.3);  // the wall is 5.68 m away: beyond the range
    EXPECT_EQ(frame.at(80, 60), 0.0f);
    layer.integrate(frame);
    EXPECT_EQ(layer.state(at(4.9)), core::VoxelState::Free) << kind;     // 4.6 m
    EXPECT_EQ(layer.state(at(5.2)), core::VoxelState::Unknown) << kind;  // 4.9 m: within 0.24 of 5 m
  }
}

TEST(TsdfLayer, FramesOfTheWrongSizeAreRefused) {
  core::DepthFrame frame = wallFrame(2.0);
  frame.depth.pop_back();
  for (const auto& kind : measuredLayerKinds()) {
    MeasuredLayerOptions options;
    options.kind = kind;
    EXPECT_NE(errorOf([&] { makeMeasuredLayer(options)->integrate(frame); }).find("depth image of 19199 pixels"),
              std::string::npos)
        << kind;
  }
}

TEST(Registry, KindsAndConstruction) {
  EXPECT_EQ(measuredLayerKinds(), (std::vector<std::string>{"tsdf", "octomap"}));
  EXPECT_EQ(tsdfIntegratorKinds(), (std::vector<std::string>{"projective", "merged"}));
  for (const auto& kind : measuredLayerKinds()) {
    MeasuredLayerOptions options;
    options.kind = kind;
    const auto layer = makeMeasuredLayer(options);
    EXPECT_EQ(layer->kind(), kind);
    EXPECT_DOUBLE_EQ(layer->voxelSize(), 0.08);
  }
}

TEST(Registry, OptionsFromYaml) {
  MeasuredLayerOptions options;
  options.read(core::ConfigNode(YAML::Load("kind: octomap\nvoxel_size: 0.1\noctomap: {prob_hit: 0.8}\n"
                                           "tsdf: {integrator: {kind: merged, truncation_voxels: 4}, "
                                           "esdf: {max_distance: 1.5}}"),
                                "measured"));
  EXPECT_EQ(options.kind, "octomap");
  EXPECT_DOUBLE_EQ(options.voxel_size, 0.1);
  EXPECT_DOUBLE_EQ(options.octomap.prob_hit, 0.8);
  EXPECT_EQ(options.tsdf.integrator.kind, "merged");
  EXPECT_DOUBLE_EQ(options.tsdf.integrator.truncation_voxels, 4.0);
  EXPECT_DOUBLE_EQ(options.tsdf.esdf.max_distance, 1.5);
  EXPECT_EQ(options.tsdf.integrator.threads, 1);

  const auto parse = [](const std::string& yaml) {
    return errorOf([&] {
      MeasuredLayerOptions o;
      o.read(core::ConfigNode(YAML::Load(yaml), "measured"));
      o.validate("measured");
    });
  };
  EXPECT_EQ(parse("kind: voxblox"), "measured.kind: unknown value 'voxblox'; expected one of tsdf, octomap");
  EXPECT_EQ(parse("tsdf: {integrator: {kind: fast}}"),
            "measured.tsdf.integrator.kind: unknown value 'fast'; expected one of projective, merged");
  EXPECT_EQ(parse("tsdf: {integrator: {truncation: 3}}"), "measured.tsdf.integrator.truncation: unknown key");
  EXPECT_EQ(parse("tsdf: {integrator: {kind: merged, threads: 2}}"),
            "measured.tsdf.integrator.threads: only the projective integrator runs on several threads");
  EXPECT_EQ(parse("tsdf: {esdf: {sphere_radius: 3}}"),
            "measured.tsdf.esdf.sphere_radius: must be positive and below max_distance");
  EXPECT_EQ(parse("kind: octomap\noctomap: {prob_miss: 0.6}"),
            "measured.octomap.prob_miss: must be in (0, 0.5), got 0.6");
  EXPECT_EQ(parse("octomap: {prob_miss: 0.6}"), "");  // the octomap section is not in use with a tsdf layer
  EXPECT_EQ(parse("voxel_size: 0"), "measured.voxel_size: must be positive, got 0");
}

// The row query that fusion uses answers as observed() does, voxel by voxel, across block borders,
// unallocated blocks and negative indices.
TEST(TsdfLayer, ObservedRowEqualsObservedPerVoxel) {
  TsdfLayer layer(kVoxel, TsdfLayerOptions());
  layer.integrate(wallFrame(2.0));
  scx::test::expectObservedRowEqualsObserved(layer);
}
