// Greedy shortcutting of explore paths (planner.execution.shortcut) around a wall: a waypoint is
// dropped exactly where a valid straight motion passes it by, and the kept ones keep their yaw.
#include <gtest/gtest.h>

#include "../../planners/src/path_shortcut.h"

using namespace scx::planners;
using scx::core::Source;
using scx::core::VoxelState;
using scx::dynamics::Waypoint;

namespace {

constexpr double kVoxel = 0.08;

// Measured free space over 4 x 4 x 2 m with a wall across x = 2 from y = 0 to y = 2.5.
PlanningMap walledMap() {
  PlanningMap map(PlanningBounds{{}, {0.0, 0.0, 0.0}, {4.0, 4.0, 2.0}}, kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    const Eigen::Vector3d c = scx::core::voxelCenter(v, kVoxel);
    const bool wall = std::abs(c.x() - 2.0) < 0.1 && c.y() < 2.5;
    map.set(v, wall ? VoxelState::Occupied : VoxelState::Free, Source::Measured, 0.0f);
  }
  return map;
}

CollisionOptions sphere() {
  CollisionOptions o;
  o.mode = "conservative";
  o.check = "sphere";
  return o;
}

Waypoint at(double x, double y, double yaw) { return {{x, y, 1.0}, yaw}; }

std::vector<Eigen::Vector2d> positions(const std::vector<Waypoint>& path) {
  std::vector<Eigen::Vector2d> out;
  for (const Waypoint& w : path) out.push_back(w.position.head<2>());
  return out;
}

}  // namespace

TEST(PathShortcut, DropsTheWaypointsAStraightMotionPassesBy) {
  const PlanningMap map = walledMap();
  const CollisionChecker checker(map, sphere());
  // In the open: only the ends stay, with their yaws.
  const auto open = shortcutPath({at(0.5, 3.5, 0.1), at(1.0, 3.0, 0.2), at(1.5, 3.5, 0.3)}, checker);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_DOUBLE_EQ(open[0].yaw, 0.1);
  EXPECT_DOUBLE_EQ(open[1].yaw, 0.3);
  // Around the wall's end: (1, 1) -> (3, 3) crosses the wall at y = 2, (1, 3) -> (3, 3) passes
  // 0.5 m beyond its end (more than the 0.35-m radius).
  const auto around = shortcutPath({at(1, 1, 0), at(1, 2, 0), at(1, 3, 0), at(3, 3, 0)}, checker);
  EXPECT_EQ(positions(around), (std::vector<Eigen::Vector2d>{{1, 1}, {1, 3}, {3, 3}}));
  // Through the gap and back: nothing can go.
  const std::vector<Waypoint> hairpin = {at(1, 1, 0), at(1, 3, 0), at(3, 3, 0), at(3, 1, 0)};
  EXPECT_EQ(positions(shortcutPath(hairpin, checker)), positions(hairpin));
}

TEST(PathShortcut, ShortPathsComeBackAsTheyAre) {
  const PlanningMap map = walledMap();
  const CollisionChecker checker(map, sphere());
  EXPECT_TRUE(shortcutPath({}, checker).empty());
  const std::vector<Waypoint> two = {at(1, 1, 0), at(3, 1, 0)};  // blocked, but not the shortcut's to judge
  EXPECT_EQ(positions(shortcutPath(two, checker)), positions(two));
}
