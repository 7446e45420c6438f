#include <cmath>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/dynamics/mav_model.h"
#include "scx/dynamics/velocity_ramp.h"

using namespace scx::dynamics;

TEST(MavModel, HoversInPlaceWithoutAReference) {
  MavSimulator mav(MavOptions{});
  MavState s;
  s.position = {1, 2, 1.5};
  mav.reset(s);
  const auto states = mav.fly(Trajectory({TrajectoryPoint{0.0, s.position}}), 5.0);
  ASSERT_EQ(states.size(), 500u);
  EXPECT_DOUBLE_EQ(states.back().time, 5.0);
  EXPECT_LT((states.back().position - s.position).norm(), 1e-6);
}

TEST(MavModel, TracksARampTrajectoryClosely) {
  const RampLimits limits;
  const std::vector<Waypoint> path = {{{0, 0, 1}, 0.0}, {{4, 0, 1}, 0.0}, {{4, 3, 1.5}, M_PI / 2}};
  const Trajectory reference = rampTrajectory(path, limits);
  MavSimulator mav(MavOptions{});
  MavState s;
  s.position = path[0].position;
  mav.reset(s);
  const auto states = mav.fly(reference, reference.endTime() + 3.0);
  double worst = 0;
  for (const auto& st : states) worst = std::max(worst, (st.position - reference.sample(st.time).position).norm());
  EXPECT_LT(worst, 0.15);  // lag of the thrust and the PD loop at 1 m/s, 1 m/s^2
  EXPECT_LT((states.back().position - path[2].position).norm(), 0.01);
  EXPECT_NEAR(angleDifference(states.back().yaw, M_PI / 2), 0.0, 0.01);
  for (const auto& st : states) EXPECT_LE(st.thrust.norm(), MavOptions{}.max_thrust + 1e-6);
}

TEST(MavModel, ThrustLimitBoundsTheAccelerationOfAStep) {
  MavOptions options;
  options.max_thrust = 1.2 * kGravity;
  MavSimulator mav(options);
  mav.reset(MavState{});
  // A reference that jumps 10 m sideways: the MAV can only tilt so far.
  const auto states = mav.fly(Trajectory({TrajectoryPoint{0.0, Eigen::Vector3d(10, 0, 0)}}), 2.0);
  const double horizontal_max = std::sqrt(std::pow(1.2 * kGravity, 2) - kGravity * kGravity);
  for (size_t i = 1; i < states.size(); ++i) {
    const double accel = (states[i].velocity - states[i - 1].velocity).x() / (states[i].time - states[i - 1].time);
    EXPECT_LE(accel, horizontal_max + 1e-3);
  }
  EXPECT_GT(states.back().velocity.x(), 1.0);
}

TEST(MavModel, SameInputsGiveIdenticalStates) {
  const Trajectory reference = rampTrajectory({{{0, 0, 1}, 0.0}, {{2, 1, 1}, 1.0}}, RampLimits{});
  std::vector<MavState> runs[2];
  for (auto& run : runs) {
    MavSimulator mav(MavOptions{});
    MavState s;
    s.position = {0, 0, 1};
    mav.reset(s);
    run = mav.fly(reference, 4.0);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (size_t i = 0; i < runs[0].size(); ++i) EXPECT_EQ(runs[0][i].position, runs[1][i].position);
}

TEST(MavModel, InvalidOptionsAreRefused) {
  MavOptions options;
  options.max_thrust = 5.0;
  EXPECT_THROW(MavSimulator{options}, scx::Error);
}
