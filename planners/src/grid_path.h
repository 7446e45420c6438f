#pragma once
// Paths through the planning map's free space for targets out of line of sight: A* over the cells of
// a grid of `resolution` spanning the planning bounds, 26-connected, Euclidean costs and heuristic.
// A cell is open when the robot's sphere at its centre is valid for the collision checker (in the
// scenario's collision mode). The cell path is then shortened greedily (each waypoint joined to the
// farthest later one a valid straight motion reaches), and every segment of the result is a valid
// motion (CollisionChecker::isMotionValid), or there is no path.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "scx/planners/collision_checker.h"
#include "scx/planners/planning_map.h"

namespace scx::planners {

class GridPathFinder {
 public:
  GridPathFinder(const PlanningMap& map, const CollisionChecker& checker, double resolution, int max_expansions);

  // From `from` to `to` (both included); nothing when `to` is not reached within max_expansions.
  // Open cells are cached until clear() (call it when the map or the robot moved).
  std::optional<std::vector<Eigen::Vector3d>> find(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  void clear();
  void configure(double resolution, int max_expansions);
  size_t expansions() const { return expansions_; }  // over all searches since construction

 private:
  bool open(int cell);
  Eigen::Vector3d centre(int cell) const;
  int cellOf(const Eigen::Vector3d& p) const;
  std::vector<Eigen::Vector3d> shorten(const std::vector<Eigen::Vector3d>& path) const;

  const PlanningMap& map_;
  const CollisionChecker& checker_;
  double resolution_ = 0.0;
  int max_expansions_ = 0;
  Eigen::Vector3i dims_;
  std::vector<int8_t> open_;  // -1 unknown, 0 blocked, 1 open
  size_t expansions_ = 0;
};

}  // namespace scx::planners
