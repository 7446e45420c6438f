#pragma once
// Collision checking of the robot's sphere on the planning map (Sec. IV-E), one mode chosen by name:
//   conservative  only measured free space is traversable (the robot stays as safe as without SC)
//   optimistic    space predicted free is traversable too
// In both modes a voxel is blocked when it is occupied (measured or predicted), when it lies outside
// the planning bounds, or when the ESDF of the measured layer puts a surface within the radius
// (distance(o) + |c_o - p| < radius, as Esdf::isSphereFree); unknown space within the clearing
// radius of the robot counts as free, since the camera never sees the sphere around itself.
// The sphere is the set of voxels whose centres lie within the collision radius of the position.
//
// How much of the sphere is looked at (`check`):
//   centre  Active3D's and the release's (the default; the paper does not say): where the position's
//           own voxel is measured and has an ESDF distance, the position is free when that distance
//           exceeds the radius, and nothing else of the sphere is looked at (unknown voxels in it
//           pass); elsewhere, and on layers without an ESDF, as `sphere`
//   sphere  every voxel of the sphere by the rules above (scx's earlier default: in the conservative
//           mode the whole sphere must be measured free outside the clearing radius)
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"
#include "scx/dynamics/trajectory.h"
#include "scx/planners/planning_map.h"
#include "scx/planners/registry.h"

namespace scx::planners {

struct CollisionOptions : core::Options<CollisionOptions> {
  std::string mode = "conservative";
  double radius = core::kCollisionRadius;
  double clearing_radius = 1.0;  // Active3D's
  double motion_resolution = 0.1;
  std::string check = "centre";

  static const std::vector<std::string>& checks();
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("mode", mode, collisionModes(), "what the robot may fly through");
    v.number("radius", radius, Range::positive(), "m", "the robot's sphere");
    v.number("clearing_radius", clearing_radius, Range::nonNegative(), "m", "around the robot, unknown counts as free");
    v.number("motion_resolution", motion_resolution, Range::positive(), "m",
             "spacing of the sphere checks along a motion");
    v.choice("check", check, checks(), "how much of the sphere is looked at");
  }
};

// A motion found valid, kept so that the check need not run again while nothing it read changed.
struct MotionCheck {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();  // the clearing sphere's centre then
  uint64_t revision = 0;                            // the planning map's then
};

// What a voxel code means for the robot in a mode.
enum class Traversal : uint8_t { Free, Blocked, FreeIfCleared };

class CollisionChecker {
 public:
  CollisionChecker(const PlanningMap& map, const CollisionOptions& options);

  const CollisionOptions& options() const { return options_; }
  double voxelSize() const { return map_.voxelSize(); }
  // Whether the voxel may lie in the robot's sphere while the robot is at `robot`.
  bool traversable(const core::VoxelIndex& v, const Eigen::Vector3d& robot) const;

  // The robot's current position, the centre of the clearing sphere.
  void setRobotPosition(const Eigen::Vector3d& robot) { robot_ = robot; }
  const Eigen::Vector3d& robotPosition() const { return robot_; }

  bool isValid(const Eigen::Vector3d& p) const;
  // Every sphere along the straight motion, at motion_resolution and at both ends.
  bool isMotionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // The check points of a motion of `length`: motionSteps(length) + 1, evenly spaced, both ends included.
  int motionSteps(double length) const;
  // Every sphere at the samples and between them, at most half a voxel apart.
  bool isTrajectoryValid(const std::vector<dynamics::TrajectoryPoint>& samples) const;
  // The index (0 at `a`) of the first check point of the motion a -> b that is not valid, walking
  // from `a`; nothing when every one is valid.
  std::optional<int> firstBlockedCheck(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // The distance from `a` of that check point.
  std::optional<double> blockedAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  // The record of a check of a -> b that isMotionValid has just passed.
  MotionCheck passed(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return {a, b, robot_, map_.revision()};
  }
  // Whether isMotionValid(a, b) now passes as `check` did: the same ends, no voxel's traversal (or,
  // for the centre check, whether it is measured) nor distance changed since in the cells its
  // spheres read, and the robot where it was or its clearing sphere far from those voxels, then and
  // now.
  bool stillPasses(const MotionCheck& check, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  // The steps - 1 evenly spaced points strictly between a and b.
  bool isBetweenValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int steps) const;

  const PlanningMap& map_;
  CollisionOptions options_;
  Traversal table_[kVoxelCodes];
  bool centre_check_;
  MapChanges::Reads reads_;  // what a check reads: each code's traversal (and for the centre check
                             // whether it is measured), and distances
  Eigen::Vector3d robot_ = Eigen::Vector3d::Zero();
};

}  // namespace scx::planners
