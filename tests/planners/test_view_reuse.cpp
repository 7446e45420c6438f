// Reusing a cast (GainEvaluator::cast, reuse): the cells a cast lists hold everything it read, and
// reuse() says a cast holds only where a fresh one gives the same sums bit for bit, after random
// edits of the room, for gains that read codes, blocking and probabilities; a cast worth nothing
// holds where its finest rays stop earlier, not where its coarse rays do or an obstacle opens.
#include <algorithm>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "benchmark_map.h"
#include "room_map.h"
#include "scx/planners/gain.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::GainEvaluator;
using scx::planners::MapChanges;
using scx::planners::PlanningMap;
using scx::planners::ViewCast;

namespace {

const std::vector<std::pair<std::string, std::string>> kGains{
    {"hybrid", "blocking"}, {"sc", "non_blocking"}, {"conf", "blocking"}, {"exp", "non_blocking"}};

// Sensor positions in the room and in the closet.
const std::vector<Eigen::Vector3d> kPositions{{3.0, 1.0, 1.2}, {5.2, 2.9, 0.6}, {1.0, 0.5, 1.2}, {2.6, 3.5, 2.0}};

bool listed(const ViewCast& cast, const PlanningMap& map, const VoxelIndex& v) {
  const size_t block = map.changes().blockLinear(scx::core::blockIndex(v, scx::maps::kBlockSize));
  const int cell = MapChanges::cellInBlock(v);
  for (const MapChanges::BlockCells& b : cast.cells.all)
    if (b.block == block) return (b.cells[static_cast<size_t>(cell / 64)] >> (cell % 64)) & 1u;
  return false;
}

}  // namespace

TEST(ViewReuse, EditsOutsideTheCellsACastListsChangeNothingOfIt) {
  for (const auto& [kind, mode] : kGains) {
    PlanningMap map = scx::test::roomMap();
    GainEvaluator gain(map, scx::test::fittedGain(kind, mode));
    scx::core::Rng rng(7);
    for (const Eigen::Vector3d& p : kPositions) {
      ViewCast before;
      gain.cast(p, before);
      int edited = 0;
      for (int k = 0; k < 3000; ++k) {
        const VoxelIndex v = map.voxelAt(static_cast<size_t>(rng.uniformInt(0, static_cast<int>(map.size()) - 1)));
        if (listed(before, map, v)) continue;
        scx::test::setRandomly(map, v, rng);
        ++edited;
      }
      ViewCast after;
      gain.cast(p, after);
      EXPECT_GT(edited, 100) << kind;
      EXPECT_EQ(after.sums, before.sums) << kind << " at " << p.transpose();
    }
  }
}

TEST(ViewReuse, AReusedCastIsWhatAFreshCastGives) {
  for (const auto& [kind, mode] : kGains) {
    PlanningMap map = scx::test::roomMap();
    GainEvaluator gain(map, scx::test::fittedGain(kind, mode));
    GainEvaluator fresh(map, scx::test::fittedGain(kind, mode));
    scx::core::Rng rng(11);
    std::vector<ViewCast> casts(kPositions.size());
    for (size_t i = 0; i < kPositions.size(); ++i) gain.cast(kPositions[i], casts[i]);
    int reused = 0, recast = 0;
    for (int round = 0; round < 12; ++round) {
      scx::test::editRandomly(map, rng, round % 3 == 0 ? 0 : 2);
      for (size_t i = 0; i < kPositions.size(); ++i) {
        ViewCast now;
        fresh.cast(kPositions[i], now);
        if (gain.reuse(casts[i], kPositions[i])) {
          ++reused;
          EXPECT_EQ(casts[i].sums, now.sums) << kind << " round " << round << " at " << kPositions[i].transpose();
          EXPECT_EQ(casts[i].revision, map.revision());
        } else {
          ++recast;
          gain.cast(kPositions[i], casts[i]);
        }
      }
    }
    EXPECT_GT(reused, 0) << kind;
    EXPECT_GT(recast, 0) << kind;
  }
}

TEST(ViewReuse, ACastWorthNothingHoldsWhereItsFinestRaysNowStopEarlier) {
  PlanningMap map = scx::test::roomMap();
  GainEvaluator gain(map, scx::test::fittedGain("sc", "non_blocking"));
  // In the closet nothing is predicted: the sums are 0.
  const Eigen::Vector3d p(1.0, 0.5, 1.2);
  ViewCast cast;
  gain.cast(p, cast);
  for (double s : cast.sums) ASSERT_EQ(s, 0.0);
  // A measured obstacle across the closet 2.9 m ahead (beyond the coarse rays' 2.5 m): the rays
  // that read its cells now stop there, and nothing behind it is worth anything either way.
  for (int z = 2; z < 28; ++z)
    for (int x = 2; x < 23; ++x) map.set({x, 42, z}, VoxelState::Occupied, Source::Measured, 1.0f);
  EXPECT_TRUE(gain.reuse(cast, p));
  // Predicted voxels in view are worth something: the cast no longer holds.
  for (int z = 12; z < 16; ++z)
    for (int y = 28; y < 32; ++y)
      for (int x = 10; x < 14; ++x) map.set({x, y, z}, VoxelState::Free, Source::Predicted, 0.3f);
  EXPECT_FALSE(gain.reuse(cast, p));
  ViewCast now;
  gain.cast(p, now);
  EXPECT_GT(*std::max_element(now.sums.begin(), now.sums.end()), 0.0);
}

TEST(ViewReuse, ACastWorthNothingDoesNotHoldWhereACoarseRayNowStopsEarlier) {
  PlanningMap map = scx::test::roomMap();
  GainEvaluator gain(map, scx::test::fittedGain("sc", "non_blocking"));
  // From the closet's p, the coarse rays of 1.25-2.5 m run 9 deg apart in azimuth (40 of them, the
  // default camera's range and ray spacing), the horizontal ones along 90 and 99 deg among them.
  // A predicted voxel 2 m away at 94.5 deg lies between the two, and the finer rays start at 2.5 m:
  // no ray reads it, and the sums are 0.
  const Eigen::Vector3d p(1.0, 0.5, 1.2);
  const double az = 94.5 * M_PI / 180.0;
  const VoxelIndex hidden =
      scx::core::voxelIndex(p + 2.0 * Eigen::Vector3d(std::cos(az), std::sin(az), 0.0), scx::test::kRoomVoxel);
  map.set(hidden, VoxelState::Free, Source::Predicted, 0.3f);
  ViewCast cast;
  gain.cast(p, cast);
  for (double s : cast.sums) ASSERT_EQ(s, 0.0);
  // A measured voxel on the 90-deg ray 1.5 m away stops it there: its four finer rays start there,
  // the one at 94.5 deg through the predicted voxel.
  map.set(scx::core::voxelIndex(p + Eigen::Vector3d(0.0, 1.5, 0.0), scx::test::kRoomVoxel), VoxelState::Occupied,
          Source::Measured, 1.0f);
  ViewCast now;
  gain.cast(p, now);
  ASSERT_GT(*std::max_element(now.sums.begin(), now.sums.end()), 0.0);
  EXPECT_FALSE(gain.reuse(cast, p));
}

TEST(ViewReuse, ACastWorthNothingDoesNotHoldWhereAnObstacleOpens) {
  PlanningMap map = scx::test::roomMap();
  GainEvaluator gain(map, scx::test::fittedGain("sc", "non_blocking"));
  // Across the closet 2 m ahead of p, a measured slab 0.48 m thick; predicted voxels behind it.
  const Eigen::Vector3d p(1.0, 0.5, 1.2);
  scx::test::fill(map, {2, 32, 2}, {22, 37, 27}, VoxelState::Occupied, Source::Measured, 1.0f);
  scx::test::fill(map, {2, 39, 2}, {22, 46, 27}, VoxelState::Free, Source::Predicted, 0.3f);
  ViewCast cast;
  gain.cast(p, cast);
  for (double s : cast.sums) ASSERT_EQ(s, 0.0);
  // A hole through the slab in front of p: measured free, worth nothing itself.
  scx::test::fill(map, {9, 32, 12}, {15, 37, 18}, VoxelState::Free, Source::Measured, 0.0f);
  ViewCast now;
  gain.cast(p, now);
  ASSERT_GT(*std::max_element(now.sums.begin(), now.sums.end()), 0.0);
  EXPECT_FALSE(gain.reuse(cast, p));
}

TEST(ViewReuse, ACastWorthNothingHoldsAsLongAsTheRaysNearTheChangesAddNothing) {
  // Predicted voxels behind a measured slab across the closet, and random obstacles in front of it
  // and holes through it: the sums are 0 until some ray gets through.
  for (const auto& [kind, mode] : {std::pair<std::string, std::string>{"sc", "non_blocking"}, {"hybrid", "blocking"}}) {
    PlanningMap map = scx::test::roomMap();
    GainEvaluator gain(map, scx::test::fittedGain(kind, mode));
    GainEvaluator fresh(map, scx::test::fittedGain(kind, mode));
    const Eigen::Vector3d p(1.0, 0.5, 1.2);
    scx::test::fill(map, {2, 32, 2}, {22, 37, 27}, VoxelState::Occupied, Source::Measured, 1.0f);
    scx::test::fill(map, {2, 39, 2}, {22, 46, 27}, VoxelState::Free, Source::Predicted, 0.3f);
    scx::core::Rng rng(23);
    ViewCast cast;
    gain.cast(p, cast);
    int reused_nothing = 0, recast = 0;
    VoxelIndex hole(2, 32, 2);
    for (int round = 0; round < 60; ++round) {
      // An obstacle in front of the slab; the last hole through it closed, sometimes another opened.
      const VoxelIndex obstacle(rng.uniformInt(2, 20), rng.uniformInt(10, 29), rng.uniformInt(2, 25));
      scx::test::fill(map, obstacle, obstacle + VoxelIndex(2, 2, 2), VoxelState::Occupied, Source::Measured, 1.0f);
      scx::test::fill(map, hole, hole + VoxelIndex(2, 5, 2), VoxelState::Occupied, Source::Measured, 1.0f);
      hole = VoxelIndex(rng.uniformInt(2, 20), 32, rng.uniformInt(2, 25));
      if (rng.bernoulli(0.3))
        scx::test::fill(map, hole, hole + VoxelIndex(2, 5, 2), VoxelState::Free, Source::Measured, 0.0f);
      ViewCast now;
      fresh.cast(p, now);
      const bool nothing = std::all_of(cast.sums.begin(), cast.sums.end(), [](double s) { return s == 0.0; });
      if (gain.reuse(cast, p)) {
        reused_nothing += nothing;
        EXPECT_EQ(cast.sums, now.sums) << kind << " round " << round;
      } else {
        ++recast;
        gain.cast(p, cast);
      }
    }
    EXPECT_GT(reused_nothing, 5) << kind;
    EXPECT_GT(recast, 2) << kind;
  }
}

TEST(ViewReuse, AConfidenceGainReadsProbabilities) {
  PlanningMap map = scx::test::roomMap();
  GainEvaluator gain(map, scx::test::fittedGain("conf", "blocking"));
  const Eigen::Vector3d p = kPositions[0];
  ViewCast cast;
  gain.cast(p, cast);
  // The table's predicted free voxels, more certain now: the same codes.
  for (size_t i = 0; i < map.size(); ++i)
    if (map.code(i) == scx::planners::voxelCode(VoxelState::Free, Source::Predicted) && map.probability(i) == 0.3f)
      map.set(map.voxelAt(i), VoxelState::Free, Source::Predicted, 0.1f);
  ViewCast now;
  gain.cast(p, now);
  ASSERT_NE(now.sums, cast.sums);
  EXPECT_FALSE(gain.reuse(cast, p));
}

TEST(ViewReuse, ChoosingFromACastIsEvaluating) {
  const PlanningMap map = scx::test::roomMap();
  GainEvaluator gain(map, scx::test::fittedGain());
  const Eigen::Vector3d p = kPositions[0];
  for (double travel : {0.0, 1.0, -2.5}) {
    ViewCast cast;
    gain.cast(p, cast);
    const scx::planners::ViewGain chosen = gain.choose(cast, travel);
    const scx::planners::ViewGain evaluated = gain.evaluate(p, travel);
    EXPECT_EQ(chosen.gain, evaluated.gain);
    EXPECT_EQ(chosen.yaw, evaluated.yaw);
    EXPECT_EQ(chosen.first_section, evaluated.first_section);
  }
}
