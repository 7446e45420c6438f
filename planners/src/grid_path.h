#pragma once
// Paths through the planning map's free space for targets out of line of sight: A* over the cells of
// a grid of `resolution` spanning the planning bounds, 26-connected, Euclidean costs and heuristic.
// A cell is open when the robot's sphere at its centre is valid for the collision checker (in the
// scenario's collision mode), or else at one of the points a third of a cell from it horizontally
// (the cell's point is then that one: a passage narrower than a cell for the robot's centre is
// found). The cell path is then shortened greedily (each waypoint joined to the
// farthest later one a valid straight motion reaches), and every segment of the result is a valid
// motion (CollisionChecker::isMotionValid): a step between two cells open at their centres, taken
// unchecked, that fails there (a diagonal cutting a corner) is replaced by two checked steps through
// a cell beside both, or else barred and the search run again, up to kSearches searches, before there
// is no path. Each search also reports the box of
// every point whose collision check it read, so that a caller can tell whether a map change can have
// altered its answer.
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "scx/planners/collision_checker.h"
#include "scx/planners/planning_map.h"

namespace scx::planners {

class GridPathFinder {
 public:
  // A search also gives up once every path left would be longer than max_detour times the straight
  // distance (plus two cells): a goal that far round is not worth the search.
  GridPathFinder(const PlanningMap& map, const CollisionChecker& checker, double resolution, int max_expansions,
                 double max_detour = std::numeric_limits<double>::infinity());

  // From `from` to `to` (both included); nothing when `to` is not reached within max_expansions.
  // Open cells are cached until clear() (call it when the map or the robot moved) or forget().
  std::optional<std::vector<Eigen::Vector3d>> find(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  // The box of the points the last find() checked (cell centres and motion ends): its answer can only
  // change where the map changed within the collision radius of that box.
  const Eigen::AlignedBox3d& searched() const { return searched_; }
  void clear();
  // Forgets the cached cells whose centres lie in `region` (where the map changed, grown by the radius).
  void forget(const Eigen::AlignedBox3d& region);
  void configure(double resolution, int max_expansions, double max_detour = std::numeric_limits<double>::infinity());
  size_t expansions() const { return expansions_; }  // over all searches since construction

 private:
  bool open(int cell);
  bool motionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  Eigen::Vector3i coords(int cell) const;      // the cell's (x, y, z) in the grid
  int cellAt(const Eigen::Vector3i& c) const;  // the inverse of coords
  // visit(neighbour, offset) for each of the up to 26 cells around `cell` inside the grid
  template <typename Visit>
  void forEachNeighbour(int cell, Visit&& visit) const;
  Eigen::Vector3d centre(int cell) const;
  Eigen::Vector3d probe(int cell, int k) const;  // the k-th point tried in a cell, the centre first
  Eigen::Vector3d point(int cell) const;         // the cell's open point (its centre if not open)
  Eigen::Vector3d probeReach() const;            // how far the probes lie from the centre, per axis
  int cellOf(const Eigen::Vector3d& p) const;
  // The cells from the start's to the one the goal was joined from (empty: not reached).
  std::vector<int> search(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  // A cell beside both cells a and b (26-neighbourhood) joined to each by a valid motion, if any.
  std::optional<int> detour(int a, int b);
  // The indices of the points kept, each joined to the farthest later one a valid motion reaches.
  std::vector<size_t> shorten(const std::vector<Eigen::Vector3d>& path);

  const PlanningMap& map_;
  const CollisionChecker& checker_;
  double resolution_ = 0.0;
  int max_expansions_ = 0;
  double max_detour_ = 0.0;
  Eigen::Vector3i dims_;
  std::vector<int8_t> open_;               // -1 unknown, 0 blocked, k + 1 open at probe k
  static constexpr int kSearches = 4;      // per find(), with the steps barred so far
  std::set<std::pair<int, int>> untaken_;  // unchecked steps (from cell, to cell) found blocked
  // The search's state per cell, valid where stamp_ is the current search's number.
  std::vector<uint32_t> stamp_;
  std::vector<double> cost_;
  std::vector<int> parent_;
  uint32_t search_ = 0;
  size_t expansions_ = 0;
  Eigen::AlignedBox3d searched_;
};

}  // namespace scx::planners
