#pragma once
// The flown clearance of a mission: for every state the dynamics output (the states the collision
// check sees), the distance from the body's centre to the nearest point of an occupied
// ground-truth voxel, taken as its cube [index, index + 1) x voxel_size, not its centre. Distances
// beyond kClearanceReach are not searched and count as kClearanceReach.
//
// summary.json's `clearance`: min_m (the least) and min_time_s (when, the first time), p01_m (the 1st percentile, nearest rank) and
// below_radius_s (the time spent closer than the planner's collision radius: each interval between
// two states counts when the later state is closer).
#include <vector>

#include <Eigen/Core>

#include "scx/core/ground_truth_grid.h"

namespace scx::experiments {

inline constexpr double kClearanceReach = 2.0;  // [m]

// The distance from p to the nearest occupied voxel's cube of `truth` (0 inside one), at most `reach`.
double groundTruthClearance(const core::GroundTruthGrid& truth, const Eigen::Vector3d& p,
                            double reach = kClearanceReach);

class FlownClearance {
 public:
  explicit FlownClearance(double radius) : radius_(radius) {}
  void add(double time, double clearance);

  bool empty() const { return values_.empty(); }
  double min() const;
  double minTime() const { return min_time_; }
  double percentile01() const;
  double belowRadiusSeconds() const { return below_radius_s_; }

 private:
  double radius_;
  std::vector<double> values_;
  double last_time_ = 0.0;
  double min_ = kClearanceReach, min_time_ = 0.0;
  double below_radius_s_ = 0.0;
};

}  // namespace scx::experiments
