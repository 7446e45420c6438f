// The oracle predictor: the ground truth inside the volume, masked outside the grid; an SC layer
// written by it, or fed its predictions through `none`, `probabilistic` or `counting`, equals the
// ground truth.
#include <unordered_set>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/pose.h"
#include "scx/learning/oracle_predictor.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/maps/hierarchical_map.h"

using scx::core::VoxelIndex;
using scx::core::VoxelState;

namespace {

// A 4 x 3.2 m room (at 0.08 m) with a floor slab, two walls, a sofa and a furniture block; the grid
// is smaller than a prediction volume, so part of every prediction falls outside it.
scx::core::GroundTruthGrid handMadeGroundTruth() {
  scx::core::GroundTruthGrid gt(0.08, VoxelIndex(-5, -20, -1), Eigen::Vector3i(50, 40, 32));
  for (size_t i = 0; i < gt.size(); ++i) {
    const VoxelIndex v = gt.voxelAt(i);
    uint8_t label = 0;
    if (v.z() == -1) label = 2;                                                           // floor
    if (v.x() == 44 || v.y() == 19) label = 3;                                            // walls
    if (v.x() >= 20 && v.x() < 30 && v.y() >= -5 && v.y() < 5 && v.z() < 6) label = 7;    // sofa
    if (v.x() >= 35 && v.x() < 40 && v.y() >= 8 && v.y() < 12 && v.z() < 20) label = 10;  // furniture
    gt.setLabel(v, label);
  }
  return gt;
}

std::vector<scx::core::DepthFrame> frames() {
  std::vector<scx::core::DepthFrame> out;
  const std::vector<std::pair<Eigen::Vector3d, double>> poses = {
      {{0.2, 0.0, 1.2}, 0.0}, {{1.0, 0.5, 1.0}, 0.6}, {{1.5, -0.8, 1.3}, -0.4}, {{2.5, 0.0, 1.1}, 2.8}};
  for (size_t k = 0; k < poses.size(); ++k) {
    scx::core::DepthFrame f;
    f.time = static_cast<double>(k);
    f.T_W_C = scx::core::cameraPose(poses[k].first, poses[k].second);
    out.push_back(f);
  }
  return out;
}

scx::maps::FusionStrategy strategy(const std::string& kind) {
  scx::maps::FusionOptions o;
  o.kind = kind;
  return scx::maps::FusionStrategy(o);
}

}  // namespace

TEST(OraclePredictor, PredictsTheGroundTruthInsideTheGrid) {
  const auto gt = handMadeGroundTruth();
  scx::learning::OraclePredictor oracle(gt, scx::core::ScVolumeOptions{});
  EXPECT_EQ(oracle.kind(), "oracle");
  EXPECT_TRUE(oracle.bypassesFusion());
  for (const auto& frame : frames()) {
    const auto p = oracle.predict(frame);
    EXPECT_EQ(p.origin, scx::core::ScVolumeOptions{}.origin(frame));
    EXPECT_EQ(p.time, frame.time);
    size_t valid = 0;
    for (size_t i = 0; i < p.voxelCount(); ++i) {
      const VoxelIndex v = p.voxelAt(i);
      ASSERT_EQ(p.valid[i] != 0, gt.contains(v));
      if (!p.valid[i]) continue;
      ++valid;
      EXPECT_EQ(p.argmax(i), gt.label(v));
      EXPECT_EQ(p.classProbs(i)[gt.label(v)], 1.0f);
      EXPECT_EQ(p.occupancy(i), gt.occupied(v) ? 1.0f : 0.0f);
    }
    EXPECT_GT(valid, 0u);
    EXPECT_LT(valid, p.voxelCount());  // part of the volume is outside the grid
  }
}

TEST(OraclePredictor, LayerEqualsTheGroundTruth) {
  const auto gt = handMadeGroundTruth();
  scx::learning::OraclePredictor oracle(gt, scx::core::ScVolumeOptions{});
  for (const std::string mode : {"bypass", "none", "probabilistic", "counting"}) {
    const auto fusion = strategy(mode == "bypass" ? "occupancy" : mode);
    scx::maps::ScLayer layer(0.08);
    std::unordered_set<VoxelIndex, scx::core::IndexHash> covered;
    for (const auto& frame : frames()) {
      const auto p = oracle.predict(frame);
      if (mode == "bypass")
        fusion.writeAtClampBounds(p, layer);
      else
        fusion.fuse(p, layer);
      for (size_t i = 0; i < p.voxelCount(); ++i)
        if (p.valid[i]) covered.insert(p.voxelAt(i));
    }
    const scx::maps::HierarchicalMap map(scx::maps::MapVariant::ScLayerOnly, 0.0, nullptr, &layer);
    size_t checked = 0;
    for (size_t i = 0; i < gt.size(); ++i) {
      const VoxelIndex v = gt.voxelAt(i);
      const auto answer = map.query(v);
      if (!covered.count(v)) {
        EXPECT_EQ(answer.source, scx::core::Source::None) << mode;
        continue;
      }
      ++checked;
      ASSERT_EQ(answer.state, gt.occupied(v) ? VoxelState::Occupied : VoxelState::Free) << mode;
      EXPECT_EQ(layer.voxel(v)->log_odds, gt.occupied(v) ? fusion.maxLogOdds() : fusion.minLogOdds()) << mode;
    }
    EXPECT_GT(checked, gt.size() / 2) << mode;
  }
}

TEST(OraclePredictor, RefusesAnotherVoxelSize) {
  const auto gt = handMadeGroundTruth();
  scx::core::ScVolumeOptions volume;
  volume.voxel_size = 0.1;
  EXPECT_THROW(scx::learning::OraclePredictor(gt, volume), scx::Error);
}
