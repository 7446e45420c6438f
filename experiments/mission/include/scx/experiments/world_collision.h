#pragma once
// Ground-truth collision checking of the flown MAV against the world's geometry with FCL: the
// robot's body is a sphere (default radius 0.25 m, smaller than the planner's 0.35 m collision
// radius, as a real airframe is smaller than its safety margin).
#include <memory>

#include <Eigen/Core>

#include "scx/sim/world.h"

namespace scx::experiments {

class WorldCollision {
 public:
  explicit WorldCollision(const sim::World& world);
  ~WorldCollision();
  WorldCollision(const WorldCollision&) = delete;
  WorldCollision& operator=(const WorldCollision&) = delete;

  // Whether a sphere of `radius` at `center` touches any triangle of the world.
  bool collides(const Eigen::Vector3d& center, double radius) const;
  // Distance from `center` to the nearest triangle (0 when touching).
  double distance(const Eigen::Vector3d& center) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scx::experiments
