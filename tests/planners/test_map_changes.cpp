// The planning map's content revisions and change cells (map_changes.h): which edits count, where
// they count, and for which tracked transitions. (A refresh from the layers: test_planning_map.cpp.)
#include <gtest/gtest.h>

#include "room_map.h"
#include "scx/planners/map_changes.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::MapChanges;
using scx::planners::PlanningMap;
using scx::planners::voxelCode;

namespace {

// Codes 0 (unknown) and measured free in one class, everything else apart.
scx::planners::CodeTransitions unknownLikeFree() {
  std::array<uint8_t, scx::planners::kVoxelCodes> classes{};
  for (size_t c = 0; c < classes.size(); ++c) classes[c] = static_cast<uint8_t>(c);
  classes[voxelCode(VoxelState::Free, Source::Measured)] = voxelCode(VoxelState::Unknown, Source::None);
  return scx::planners::transitionsBetween(classes);
}

// Every change of code.
scx::planners::CodeTransitions allTransitions() {
  std::array<uint8_t, scx::planners::kVoxelCodes> classes{};
  for (size_t c = 0; c < classes.size(); ++c) classes[c] = static_cast<uint8_t>(c);
  return scx::planners::transitionsBetween(classes);
}

MapChanges::BlockCells cellOf(const PlanningMap& map, const VoxelIndex& v) {
  MapChanges::BlockCells b;
  b.block = static_cast<uint32_t>(map.changes().blockLinear(scx::core::blockIndex(v, scx::maps::kBlockSize)));
  const int cell = MapChanges::cellInBlock(v);
  b.cells[static_cast<size_t>(cell / 64)] |= uint64_t{1} << (cell % 64);
  return b;
}

}  // namespace

TEST(MapChanges, OnlyAnEditThatChangesAnAnswerCountsAndOnlyInItsCell) {
  PlanningMap map = scx::test::roomMap();
  const int codes = map.changes().track(unknownLikeFree());
  const MapChanges::Reads everything{codes, true, true};
  const uint64_t before = map.revision();
  const VoxelIndex v(40, 25, 15);  // measured free, far from the walls: no distance
  ASSERT_EQ(map.code(map.linear(v)), voxelCode(VoxelState::Free, Source::Measured));
  ASSERT_EQ(map.distance(map.linear(v)), PlanningMap::kNoDistance);
  map.set(v, VoxelState::Free, Source::Measured, 0.0f);
  EXPECT_EQ(map.revision(), before);
  // -0 is another answer bit for bit.
  map.set(v, VoxelState::Free, Source::Measured, -0.0f);
  EXPECT_EQ(map.revision(), before + 1);
  const MapChanges& changes = map.changes();
  EXPECT_TRUE(changes.changedSince(before, everything, {cellOf(map, v)}));
  EXPECT_TRUE(changes.changedSince(before, everything, v, v));
  EXPECT_FALSE(changes.changedSince(before + 1, everything, v, v));
  // The neighbouring cell of the same block, and a box around v that misses it.
  const VoxelIndex next = v + VoxelIndex(MapChanges::kCellSize, 0, 0);
  ASSERT_EQ(scx::core::blockIndex(next, 16), scx::core::blockIndex(v, 16));
  EXPECT_FALSE(changes.changedSince(before, everything, {cellOf(map, next)}));
  EXPECT_FALSE(changes.changedSince(before, everything, next, next + VoxelIndex(3, 3, 3)));
  // A probability change is no change to a reader of codes and distances alone.
  EXPECT_FALSE(changes.changedSince(before, {codes, false, true}, v, v));
}

TEST(MapChanges, ATrackedSetCountsItsTransitionsOnly) {
  PlanningMap map = scx::test::roomMap();
  const MapChanges::Reads codes{map.changes().track(unknownLikeFree()), false, false};
  const VoxelIndex corner(70, 45, 10);  // unknown
  ASSERT_EQ(map.code(map.linear(corner)), voxelCode(VoxelState::Unknown, Source::None));
  uint64_t before = map.revision();
  map.set(corner, VoxelState::Free, Source::Measured, 0.5f);
  EXPECT_EQ(map.revision(), before + 1);
  EXPECT_FALSE(map.changes().changedSince(before, codes, corner, corner));
  before = map.revision();
  map.set(corner, VoxelState::Occupied, Source::Measured, 0.5f);
  EXPECT_TRUE(map.changes().changedSince(before, codes, corner, corner));
  // A set tracked later counts every earlier code change as one of its own.
  const MapChanges::Reads late{map.changes().track(scx::planners::CodeTransitions{}), false, false};
  EXPECT_TRUE(map.changes().changedSince(0, late, corner, corner));
  EXPECT_FALSE(map.changes().changedSince(map.revision(), late, corner, corner));
}

TEST(MapChanges, AnEditAndItsUndoingAreRevisionsOfTheirOwn) {
  PlanningMap map = scx::test::roomMap();
  const MapChanges::Reads all{map.changes().track(allTransitions()), true, true};
  const VoxelIndex v(20, 20, 5);
  const uint64_t before = map.revision();
  map.set(v, VoxelState::Occupied, Source::Predicted, 0.9f);
  map.set(v, VoxelState::Free, Source::Measured, 0.0f);
  EXPECT_EQ(map.revision(), before + 2);
  EXPECT_TRUE(map.changes().changedSince(before + 1, all, v, v));
  EXPECT_FALSE(map.changes().changedSince(before + 2, all, v, v));
}
