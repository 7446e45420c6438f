// The planning map's refresh skips the blocks it refreshed whole from layer blocks whose revisions
// have not changed since: after every refresh, each voxel within the sphere must hold what a refresh
// of a fresh snapshot writes there, whatever changed in the layers and wherever the sphere moved.
// A refresh's content revision counts only the answers it changes.
#include <gtest/gtest.h>

#include "scx/core/pose.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/tsdf_layer.h"
#include "scx/planners/planning_map.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_generator.h"

namespace scx::planners {
namespace {

constexpr double kVoxel = 0.08;
constexpr double kRadius = 2.5;  // [m] so that spheres cut through blocks

// A generated world, its camera, an empty hierarchical map (TSDF and SC layers) and the planning bounds.
struct MappedWorld {
  const sim::World world = sim::generateWorld(sim::GeneratorOptions{});
  const sim::RayScene scene{world};
  const sim::DepthCamera camera{scene, sim::DepthCameraOptions{}};
  maps::TsdfLayer measured{kVoxel, maps::TsdfLayerOptions{}};
  maps::ScLayer sc{kVoxel};
  const maps::HierarchicalMap map{maps::MapVariant::Confidence, 0.1, &measured, &sc};
  const PlanningBounds bounds{{}, world.bounds().min(), world.bounds().max()};
};

// The voxels within the sphere where the two snapshots differ.
int differences(const PlanningMap& kept, const PlanningMap& fresh, const Eigen::Vector3d& center) {
  int count = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    if ((core::voxelCenter(kept.voxelAt(i), kVoxel) - center).squaredNorm() > kRadius * kRadius) continue;
    count += kept.code(i) != fresh.code(i) || kept.probability(i) != fresh.probability(i) ||
             kept.distance(i) != fresh.distance(i);
  }
  return count;
}

TEST(PlanningMap, ARefreshThatSkipsUnchangedBlocksWritesWhatAFullRefreshWrites) {
  MappedWorld w;
  PlanningMap kept(w.bounds, kVoxel);

  double time = 0.0;
  Eigen::Vector3d center = w.world.start;
  for (int step = 0; step < 8; ++step) {
    // Odd steps change nothing but the sphere's place: most blocks are skipped there.
    if (step % 2 == 0) {
      w.measured.integrate(w.camera.render(core::cameraPose(center, step * M_PI / 3.0), time += 0.2));
      // Predictions ahead: new SC blocks, and existing voxels rewritten through the layer.
      for (int k = 0; k < 40; ++k) {
        const Eigen::Vector3d p = center + Eigen::Vector3d(1.5 + 0.05 * k, 0.04 * k - 0.8, 0.03 * k - 0.6);
        maps::ScVoxel& v = w.sc.allocateVoxel(core::voxelIndex(p, kVoxel));
        v.log_odds = (k + step) % 3 == 0 ? 2.0f : -2.0f;
        v.predictions = 1;
      }
    }
    kept.updateFromMap(w.map, &w.measured.esdf(), center, kRadius);
    PlanningMap fresh(w.bounds, kVoxel);
    fresh.updateFromMap(w.map, &w.measured.esdf(), center, kRadius);
    EXPECT_EQ(differences(kept, fresh, center), 0) << "step " << step;
    // A hand edit of the snapshot is undone by the next refresh.
    kept.set(core::voxelIndex(center, kVoxel), core::VoxelState::Occupied, core::Source::Measured, 1.0f);
    center += Eigen::Vector3d(0.45, 0.3, 0.0);
  }
}

TEST(PlanningMap, ARefreshCountsTheAnswersItChangesOnly) {
  MappedWorld w;
  const core::GroundTruthGrid truth = sim::buildGroundTruth(w.world, kVoxel);
  PlanningMap snapshot(w.bounds, kVoxel);
  const MapChanges::Reads codes{
      snapshot.changes().track(transitionsBetween({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15})), false,
      false};
  snapshot.updateFromGroundTruth(truth, w.map, w.world.start, kRadius);
  const uint64_t first = snapshot.revision();
  EXPECT_GT(first, 0u);
  // The ground truth keeps no revisions: every voxel is rewritten, with the answers it holds.
  snapshot.updateFromGroundTruth(truth, w.map, w.world.start, kRadius);
  EXPECT_EQ(snapshot.revision(), first);
  // A frame measures voxels in front of the camera (source Measured), none behind it.
  w.measured.integrate(w.camera.render(core::cameraPose(w.world.start, 0.0), 0.1));
  snapshot.updateFromGroundTruth(truth, w.map, w.world.start, kRadius);
  EXPECT_EQ(snapshot.revision(), first + 1);
  const core::VoxelIndex ahead = core::voxelIndex(w.world.start + Eigen::Vector3d(1.5, 0.0, 0.0), kVoxel);
  const core::VoxelIndex behind = core::voxelIndex(w.world.start - Eigen::Vector3d(1.5, 0.0, 0.0), kVoxel);
  const core::VoxelIndex half = core::VoxelIndex::Constant(8);
  EXPECT_TRUE(snapshot.changes().changedSince(first, codes, ahead - half, ahead + half));
  EXPECT_FALSE(snapshot.changes().changedSince(first, codes, behind - half, behind + half));
}

}  // namespace
}  // namespace scx::planners
