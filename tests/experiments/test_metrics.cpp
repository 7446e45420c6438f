#include <cmath>

#include <gtest/gtest.h>

#include "scx/experiments/metrics.h"

using namespace scx;
using core::Source;
using core::VoxelState;

namespace {

// A 10-voxel line, all observable: voxels 0..5 free, 6..9 occupied.
core::GroundTruthGrid lineWorld() {
  core::GroundTruthGrid g(1.0, core::VoxelIndex(0, 0, 0), Eigen::Vector3i(10, 1, 1));
  for (int x = 6; x < 10; ++x) g.setLabel({x, 0, 0}, 3);
  // The start at voxel 0: free 0..5 are 6-connected, and 6 is 26-adjacent; 7..9 are not observable.
  g.computeObservable(Eigen::Vector3d(0.5, 0.5, 0.5));
  return g;
}

}  // namespace

TEST(Metrics, HandMadeMapHasKnownAnswers) {
  const auto g = lineWorld();
  ASSERT_EQ(g.observableCount(), 7u);  // 0..6
  // Map: 0,1 measured free (right); 2 measured occupied (wrong); 3 predicted free (right);
  // 4 predicted occupied (wrong); 5 unknown; 6 predicted occupied (right).
  auto query = [](const core::VoxelIndex& v) {
    switch (v.x()) {
      case 0:
      case 1:
        return maps::MapAnswer{VoxelState::Free, Source::Measured, 0.f};
      case 2:
        return maps::MapAnswer{VoxelState::Occupied, Source::Measured, 1.f};
      case 3:
        return maps::MapAnswer{VoxelState::Free, Source::Predicted, 0.2f};
      case 4:
        return maps::MapAnswer{VoxelState::Occupied, Source::Predicted, 0.8f};
      case 6:
        return maps::MapAnswer{VoxelState::Occupied, Source::Predicted, 0.9f};
      default:
        return maps::MapAnswer{};
    }
  };
  // The sensor observed 0..2, which a view layered on the measured layer answers as measured.
  const auto sensed = [](const core::VoxelIndex& v) { return v.x() <= 2; };
  const auto s = experiments::evaluateMap(g, query, sensed, 30.0);
  EXPECT_EQ(s.time, 30.0);
  EXPECT_DOUBLE_EQ(s.all.E, 6.0 / 7);
  EXPECT_DOUBLE_EQ(s.all.C, 4.0 / 7);
  EXPECT_DOUBLE_EQ(s.all.M, 3.0 / 7);
  EXPECT_DOUBLE_EQ(s.all.P, 4.0 / 6);
  EXPECT_DOUBLE_EQ(s.all.P_f, 3.0 / 3);  // map free: 0, 1, 3 - all truly free
  EXPECT_DOUBLE_EQ(s.all.P_o, 1.0 / 3);  // map occupied: 2, 4, 6 - only 6 truly occupied
  EXPECT_DOUBLE_EQ(s.all.R_f, 3.0 / 5);  // truly free and known: 0..4
  EXPECT_DOUBLE_EQ(s.all.R_o, 1.0 / 1);  // truly occupied and known: 6
  // Unobserved by the sensor: 3, 4, 5, 6.
  EXPECT_DOUBLE_EQ(s.unobserved.E, 3.0 / 4);
  EXPECT_DOUBLE_EQ(s.unobserved.C, 2.0 / 4);
  EXPECT_DOUBLE_EQ(s.unobserved.M, 0.0);
  EXPECT_DOUBLE_EQ(s.unobserved.P_o, 1.0 / 2);
}

// The SC-layer view answers every voxel from its predictions: M still counts what the sensor
// observed (the paper's measured volume), and the unobserved subset leaves those voxels out.
TEST(Metrics, MeasuredVolumeIsWhatTheSensorObservedWhateverTheView) {
  const auto g = lineWorld();
  const auto predicted_only = [](const core::VoxelIndex& v) {
    return maps::MapAnswer{v.x() < 6 ? VoxelState::Free : VoxelState::Occupied, Source::Predicted, 0.5f};
  };
  const auto s = experiments::evaluateMap(
      g, predicted_only, [](const core::VoxelIndex& v) { return v.x() <= 3; }, 0);
  EXPECT_DOUBLE_EQ(s.all.M, 4.0 / 7);
  EXPECT_DOUBLE_EQ(s.all.C, 7.0 / 7);
  EXPECT_DOUBLE_EQ(s.unobserved.E, 3.0 / 3);  // 4, 5, 6
  EXPECT_DOUBLE_EQ(s.unobserved.M, 0.0);
}

TEST(Metrics, EmptyMapHasNaNPrecision) {
  const auto s = experiments::evaluateMap(
      lineWorld(), [](const core::VoxelIndex&) { return maps::MapAnswer{}; },
      [](const core::VoxelIndex&) { return false; }, 0);
  EXPECT_DOUBLE_EQ(s.all.E, 0.0);
  EXPECT_TRUE(std::isnan(s.all.P));
  EXPECT_TRUE(std::isnan(s.all.R_o));
}

TEST(Metrics, TimeToReachAndExpectedPerformance) {
  const std::vector<double> t = {0, 30, 60, 90};
  const std::vector<double> c = {0.0, 0.4, 0.6, 0.9};
  EXPECT_EQ(experiments::timeToReach(t, c, 0.5), 60.0);
  EXPECT_EQ(experiments::timeToReach(t, c, 0.9), 90.0);
  EXPECT_FALSE(experiments::timeToReach(t, c, 0.95).has_value());
  // Trapezoids: (0.2 + 0.5 + 0.75) * 30 / 90.
  EXPECT_DOUBLE_EQ(experiments::expectedPerformance(t, c), (0.2 + 0.5 + 0.75) * 30.0 / 90.0);
  EXPECT_DOUBLE_EQ(experiments::expectedPerformance({0, 10}, {0.5, 0.5}), 0.5);
}

// Every 5 s: M grows 0.2 points per 5 s, then stands still from 40 to 110 s, then grows again. The
// disjoint windows of 30 s from 40 s (40-70, 70-100) are stalls; 100-130 is not (it grows 0.8 points
// from 110 s). A window must end by `until`: with until 95 s only the first counts.
TEST(Metrics, StallsAreDisjointWindowsOfLittleGrowthBeforeTheEnd) {
  std::vector<double> t, m;
  for (int k = 0; k <= 36; ++k) {
    t.push_back(5.0 * k);
    const double s = 5.0 * k;
    m.push_back(s <= 40 ? 0.0004 * s : s <= 110 ? 0.016 : 0.016 + 0.0016 * (s - 110));
  }
  EXPECT_EQ(experiments::stallCount(t, m, 180.0), 2);
  EXPECT_EQ(experiments::stallCount(t, m, 95.0), 1);
  EXPECT_EQ(experiments::stallCount(t, m, 60.0), 0);
  // Growth just under 0.1 point over 30 s is a stall, just over it is not.
  EXPECT_EQ(experiments::stallCount({0, 30}, {0.5, 0.5 + 0.00099}, 30.0), 1);
  EXPECT_EQ(experiments::stallCount({0, 30}, {0.5, 0.5 + 0.00101}, 30.0), 0);
}
