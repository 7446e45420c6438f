#include <array>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "scx/experiments/viewer_record.h"
#include "scx/maps/hierarchical_map.h"

using namespace scx;
using experiments::ScEvent;
using experiments::ViewerRecord;
using experiments::ViewerRecorder;

namespace {

// A measured layer that observed exactly the voxels in `observed`.
class SetLayer final : public maps::MeasuredLayer {
 public:
  std::string kind() const override { return "set"; }
  double voxelSize() const override { return 1.0; }
  void integrate(const core::DepthFrame&) override {}
  core::VoxelState state(const core::VoxelIndex& v) const override {
    return observed.count({v.x(), v.y(), v.z()}) ? core::VoxelState::Free : core::VoxelState::Unknown;
  }
  void save(const std::string&) const override {}
  std::set<std::array<int, 3>> observed;
};

void predict(maps::ScLayer& sc, const core::VoxelIndex& v, float log_odds) {
  maps::ScVoxel& voxel = sc.allocateVoxel(v);
  voxel.log_odds = log_odds;
  voxel.predictions = 1;
  sc.block(core::blockIndex(v, maps::kBlockSize))->updated = true;
}

bool sameEvent(const ScEvent& e, uint32_t voxel, uint8_t state, uint8_t label) {
  return e.voxel == voxel && e.state == state && e.label == label;
}

}  // namespace

TEST(ViewerRecord, EncodesOccupancyAndConfidenceLevel) {
  maps::ScVoxel v;
  EXPECT_EQ(experiments::encodeScState(v), 0);  // never predicted
  v.predictions = 1;
  v.log_odds = 0.0f;  // p = 0.5: occupied (the split of sc_voxels.ply), confidence 0
  EXPECT_EQ(experiments::encodeScState(v), 0x80 | 1);
  // Exactly the hierarchical map's cut-off at tau_c = 0.8 (level 16 of 20) and just below it.
  maps::ScLayer sc(1.0);
  v.log_odds = maps::HierarchicalMap(maps::MapVariant::ScLayerOnly, 0.8, nullptr, &sc).occupiedLogOdds();
  EXPECT_EQ(experiments::encodeScState(v), 0x80 | 17);
  v.log_odds = std::nextafter(v.log_odds, 0.0f);
  EXPECT_EQ(experiments::encodeScState(v), 0x80 | 16);
  // Free at tau_c = 0.6: level 12.
  v.log_odds = maps::HierarchicalMap(maps::MapVariant::ScLayerOnly, 0.6, nullptr, &sc).freeLogOdds();
  EXPECT_EQ(experiments::encodeScState(v), 13);
  v.log_odds = 1e6f;  // no finite log-odds reaches tau_c = 1: the top level is 19
  EXPECT_EQ(experiments::encodeScState(v), 0x80 | experiments::kScConfidenceLevels);
}

TEST(ViewerRecord, SamplesOnTheGridAndLogsOnlyChanges) {
  const Eigen::AlignedBox3d world(Eigen::Vector3d(-50, -50, -50), Eigen::Vector3d(50, 50, 50));
  ViewerRecorder recorder(1.0, /*sample_period=*/1.0, /*camera_range=*/2.0, world);
  SetLayer measured;
  maps::ScLayer sc(1.0);
  maps::Layer<uint8_t> labels(1.0);
  const Eigen::Vector3d camera(0.5, 0.5, 0.5);

  predict(sc, {1, 0, 0}, 1.0f);
  predict(sc, {2, 0, 0}, -1.0f);
  labels.allocateVoxel({1, 0, 0}) = 3;
  measured.observed.insert({0, 0, 0});
  recorder.sensed(0.0, camera, measured, sc, labels);  // sample 0
  EXPECT_FALSE(sc.block({0, 0, 0})->updated);          // the recorder consumed the flag

  predict(sc, {2, 0, 0}, 2.0f);  // free -> occupied, but not sampled at 0.5
  measured.observed.insert({1, 0, 0});
  recorder.sensed(0.5, camera, measured, sc, labels);
  predict(sc, {1, 0, 0}, 1.0f);                        // unchanged state: no event
  recorder.sensed(1.0, camera, measured, sc, labels);  // sample 1
  measured.observed.insert({40, 0, 0});  // in a block beyond camera_range + margin of every camera position
  predict(sc, {3, 0, 0}, 0.5f);
  recorder.sensed(1.5, camera, measured, sc, labels);
  recorder.finish(measured, sc, labels);  // sample 2, at the last frame

  const ViewerRecord& r = recorder.record();
  ASSERT_EQ(r.sample_times, (std::vector<double>{0.0, 1.0, 1.5}));
  ASSERT_EQ(r.events_per_sample, (std::vector<uint32_t>{2, 1, 1}));
  ASSERT_EQ(r.sc_voxels.size(), 3u);
  EXPECT_EQ(r.sc_voxels[0], core::VoxelIndex(1, 0, 0));
  EXPECT_EQ(r.sc_voxels[2], core::VoxelIndex(3, 0, 0));
  const uint8_t l1 = experiments::encodeScState(*sc.voxel({1, 0, 0}));
  const uint8_t l2 = experiments::encodeScState(*sc.voxel({2, 0, 0}));
  const uint8_t l3 = experiments::encodeScState(*sc.voxel({3, 0, 0}));
  maps::ScVoxel free_voxel;
  free_voxel.predictions = 1;
  free_voxel.log_odds = -1.0f;
  EXPECT_TRUE(sameEvent(r.events[0], 0, l1, 3));
  EXPECT_TRUE(sameEvent(r.events[1], 1, experiments::encodeScState(free_voxel), 0));
  EXPECT_TRUE(sameEvent(r.events[2], 1, l2, 0));
  EXPECT_TRUE(sameEvent(r.events[3], 2, l3, 0));
  EXPECT_EQ(r.firstObservedSample({0, 0, 0}), 0u);
  EXPECT_EQ(r.firstObservedSample({1, 0, 0}), 1u);
  EXPECT_EQ(r.firstObservedSample({40, 0, 0}), ViewerRecord::kNever);
  EXPECT_EQ(r.firstObservedSample({5, 5, 5}), ViewerRecord::kNever);
}

TEST(ViewerRecord, FinishAfterASampledFrameAddsNoSample) {
  const Eigen::AlignedBox3d world(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  ViewerRecorder recorder(1.0, 1.0, 1.0, world);
  SetLayer measured;
  maps::ScLayer sc(1.0);
  maps::Layer<uint8_t> labels(1.0);
  recorder.sensed(0.0, Eigen::Vector3d::Zero(), measured, sc, labels);
  recorder.sensed(1.0, Eigen::Vector3d::Zero(), measured, sc, labels);
  recorder.finish(measured, sc, labels);
  EXPECT_EQ(recorder.record().sample_times, (std::vector<double>{0.0, 1.0}));
}
