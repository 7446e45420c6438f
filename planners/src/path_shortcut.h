#pragma once
// Greedy shortcutting of a waypoint path (planner.execution.shortcut): a tree's branch turns at
// almost every node, and each turn slows a continuous trajectory down.
#include <vector>

#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"

namespace scx::planners {

// The waypoints of `path` a robot flying straight between them needs: from each kept waypoint, the
// farthest later one that a valid straight motion reaches. The first and last are always kept, and
// each kept waypoint keeps its yaw; a path of fewer than three waypoints comes back as it is.
std::vector<dynamics::Waypoint> shortcutPath(const std::vector<dynamics::Waypoint>& path,
                                             const CollisionChecker& checker);

}  // namespace scx::planners
