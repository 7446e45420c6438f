#pragma once
// The OMPL problem the NBV tree lives in: states in R^3 x SO(2) (position and yaw) within the
// planning bounds, a uniform sampler drawing from the run's core::Rng (OMPL's own RNG is seeded from
// the clock), and a state validity checker and motion validator backed by the CollisionChecker.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>

#include <Eigen/Core>

#include "scx/core/rng.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/planning_map.h"

namespace scx::planners {

// The space information for the bounds, with the sampler on `rng` and the map-backed checkers
// (both must outlive it).
ompl::base::SpaceInformationPtr makeSpaceInformation(const PlanningBounds& bounds, core::Rng& rng,
                                                     const CollisionChecker& checker);

Eigen::Vector3d statePosition(const ompl::base::State* state);
double stateYaw(const ompl::base::State* state);
void setState(ompl::base::State* state, const Eigen::Vector3d& position, double yaw);

class RngStateSampler : public ompl::base::StateSampler {
 public:
  RngStateSampler(const ompl::base::StateSpace* space, const PlanningBounds& bounds, core::Rng& rng);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stddev) override;
  // The box uniform samples are drawn from (the planning bounds unless narrowed).
  void setBounds(const PlanningBounds& bounds) { bounds_ = bounds; }
  const PlanningBounds& bounds() const { return bounds_; }

 private:
  PlanningBounds bounds_;
  core::Rng& rng_;
};

class MapValidityChecker : public ompl::base::StateValidityChecker {
 public:
  MapValidityChecker(const ompl::base::SpaceInformationPtr& si, const CollisionChecker& checker)
      : ompl::base::StateValidityChecker(si), checker_(checker) {}
  bool isValid(const ompl::base::State* state) const override { return checker_.isValid(statePosition(state)); }

 private:
  const CollisionChecker& checker_;
};

class MapMotionValidator : public ompl::base::MotionValidator {
 public:
  MapMotionValidator(const ompl::base::SpaceInformationPtr& si, const CollisionChecker& checker)
      : ompl::base::MotionValidator(si), checker_(checker) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const CollisionChecker& checker_;
};

}  // namespace scx::planners
