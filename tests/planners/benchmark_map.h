#pragma once
// The benchmark map of the planner's tests and benchmarks: the default world (generateWorld with
// default options, seed 0) half explored. The camera looks around at the start (8 yaws) and at two
// more places, integrated into a TSDF layer; the SC layer holds ground-truth "predictions" within
// 4 m of those places for the voxels the sensor has not observed (occupied log-odds +2, free -2), so
// that every voxel class of the gains occurs.
#include <memory>
#include <string>
#include <vector>

#include "scx/core/ground_truth_grid.h"
#include "scx/core/pose.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/tsdf_layer.h"
#include "scx/planners/gain.h"
#include "scx/planners/planning_map.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_generator.h"

namespace scx::test {

struct BenchmarkMap {
  sim::World world;
  core::GroundTruthGrid truth;
  std::unique_ptr<maps::TsdfLayer> measured;
  std::unique_ptr<maps::ScLayer> sc;
  std::unique_ptr<maps::HierarchicalMap> map;
  planners::PlanningBounds bounds;
  std::vector<Eigen::Vector3d> viewpoints;  // where the camera looked from
};

// The default camera (sim::DepthCameraOptions) as the planner's sensor limits, as a scenario fits them.
inline planners::CameraLimits defaultCamera() {
  const core::CameraIntrinsics k = sim::DepthCameraOptions{}.intrinsics();
  return {k.max_range, k.verticalFov() * 180.0 / M_PI, k.horizontalFov() * 180.0 / M_PI};
}
inline planners::GainOptions fittedGain(planners::GainOptions o = {}) {
  o.fitToCamera(defaultCamera(), "planner.gain");
  return o;
}
// A gain of this kind and ray-casting mode, fitted to the default camera.
inline planners::GainOptions fittedGain(const std::string& kind, const std::string& mode) {
  planners::GainOptions o;
  o.kind = kind;
  o.ray_casting.mode = mode;
  return fittedGain(o);
}

inline BenchmarkMap makeBenchmarkMap() {
  constexpr double kVoxel = 0.08;
  BenchmarkMap b;
  b.world = sim::generateWorld(sim::GeneratorOptions{});
  b.truth = sim::buildGroundTruth(b.world, kVoxel);
  const Eigen::AlignedBox3d box = b.world.bounds();
  b.bounds.min = box.min();
  b.bounds.max = box.max();
  b.measured = std::make_unique<maps::TsdfLayer>(kVoxel, maps::TsdfLayerOptions{});
  const sim::RayScene scene(b.world);
  const sim::DepthCamera camera(scene, sim::DepthCameraOptions{});
  const Eigen::Vector3d start = b.world.start;
  for (const Eigen::Vector3d& offset :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1.0, 0.5, 0), Eigen::Vector3d(0.5, -1.0, 0)}) {
    const core::VoxelIndex v = core::voxelIndex(start + offset, kVoxel);
    if (b.truth.contains(v) && !b.truth.occupied(v) && b.truth.observable(v)) b.viewpoints.push_back(start + offset);
  }
  double time = 0.0;
  for (const Eigen::Vector3d& p : b.viewpoints) {
    for (int k = 0; k < 8; ++k) b.measured->integrate(camera.render(core::cameraPose(p, k * M_PI / 4.0), time += 0.1));
  }
  b.sc = std::make_unique<maps::ScLayer>(kVoxel);
  for (size_t i = 0; i < b.truth.size(); ++i) {
    const core::VoxelIndex v = b.truth.voxelAt(i);
    if (b.measured->state(v) != core::VoxelState::Unknown) continue;
    const Eigen::Vector3d c = core::voxelCenter(v, kVoxel);
    bool near = false;
    for (const Eigen::Vector3d& p : b.viewpoints) near |= (c - p).norm() < 4.0;
    if (!near) continue;
    maps::ScVoxel& s = b.sc->allocateVoxel(v);
    s.log_odds = b.truth.occupied(v) ? 2.0f : -2.0f;
    s.predictions = 1;
  }
  b.map = std::make_unique<maps::HierarchicalMap>(maps::MapVariant::Confidence, 0.1, b.measured.get(), b.sc.get());
  return b;
}

// One benchmark map per test process, for suites whose tests only read it.
inline const BenchmarkMap& sharedBenchmarkMap() {
  static const BenchmarkMap map = makeBenchmarkMap();
  return map;
}

}  // namespace scx::test
