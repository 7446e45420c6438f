#include "scx/planners/ompl_space.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

namespace scx::planners {
namespace ob = ompl::base;

Eigen::Vector3d statePosition(const ob::State* state) {
  const auto* r = state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
  return {r->values[0], r->values[1], r->values[2]};
}

double stateYaw(const ob::State* state) {
  return state->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
}

void setState(ob::State* state, const Eigen::Vector3d& position, double yaw) {
  auto* r = state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
  for (int i = 0; i < 3; ++i) r->values[i] = position[i];
  state->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value = std::remainder(yaw, 2.0 * M_PI);
}

RngStateSampler::RngStateSampler(const ob::StateSpace* space, const PlanningBounds& bounds, core::Rng& rng)
    : ob::StateSampler(space), bounds_(bounds), rng_(rng) {}

void RngStateSampler::sampleUniform(ob::State* state) {
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = rng_.uniform(bounds_.min[i], bounds_.max[i]);
  setState(state, p, rng_.uniform(-M_PI, M_PI));
}

void RngStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  Eigen::Vector3d p = statePosition(near);
  for (int i = 0; i < 3; ++i)
    p[i] = std::clamp(p[i] + rng_.uniform(-distance, distance), bounds_.min[i], bounds_.max[i]);
  setState(state, p, stateYaw(near) + rng_.uniform(-distance, distance));
}

void RngStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stddev) {
  Eigen::Vector3d p = statePosition(mean);
  for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i] + stddev * rng_.normal(), bounds_.min[i], bounds_.max[i]);
  setState(state, p, stateYaw(mean) + stddev * rng_.normal());
}

bool MapMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool valid = checker_.isMotionValid(statePosition(s1), statePosition(s2));
  if (!valid)
    invalid_++;
  else
    valid_++;
  return valid;
}

bool MapMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                     std::pair<ob::State*, double>& last_valid) const {
  const Eigen::Vector3d a = statePosition(s1), b = statePosition(s2);
  const std::optional<int> blocked = checker_.firstBlockedCheck(a, b);
  if (!blocked) {
    valid_++;
    return true;
  }
  // The check point before the blocked one (the start itself when that is blocked).
  const double last = *blocked == 0 ? 0.0 : static_cast<double>(*blocked - 1) / checker_.motionSteps((b - a).norm());
  if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last, last_valid.first);
  last_valid.second = last;
  invalid_++;
  return false;
}

ob::SpaceInformationPtr makeSpaceInformation(const PlanningBounds& bounds, core::Rng& rng,
                                             const CollisionChecker& checker) {
  auto position = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int i = 0; i < 3; ++i) {
    b.setLow(static_cast<unsigned>(i), bounds.min[i]);
    b.setHigh(static_cast<unsigned>(i), bounds.max[i]);
  }
  position->setBounds(b);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(position, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.0);  // distances are positional
  space->setStateSamplerAllocator([bounds, &rng](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<RngStateSampler>(s, bounds, rng);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<MapValidityChecker>(si, checker));
  si->setMotionValidator(std::make_shared<MapMotionValidator>(si, checker));
  si->setup();
  return si;
}

}  // namespace scx::planners
