#include <cmath>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/dynamics/velocity_ramp.h"

using namespace scx::dynamics;

TEST(VelocityRamp, ClosedFormTrapezoidAndTriangle) {
  // Trapezoid: 1 s up to 1 m/s (0.5 m), cruise, 1 s down (0.5 m).
  EXPECT_DOUBLE_EQ(rampTime(2.0, 1.0, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(rampTime(1.0, 1.0, 1.0), 2.0);  // exactly reaches v_max
  // Triangle: 0.5 m = 2 * (a t^2 / 2) with t = sqrt(0.25) = 0.5 s each way.
  EXPECT_DOUBLE_EQ(rampTime(0.5, 1.0, 1.0), 2.0 * std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(rampTime(0.0, 1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(rampTime(10.0, 2.0, 0.5), 10.0 / 2.0 + 2.0 / 0.5);
}

TEST(VelocityRamp, ProfileStateIntegratesToTheDistance) {
  double s, v, a;
  rampState(1.5, 2.0, 1.0, 1.0, s, v, a);  // mid-cruise
  EXPECT_DOUBLE_EQ(s, 1.0);
  EXPECT_DOUBLE_EQ(v, 1.0);
  rampState(3.0, 2.0, 1.0, 1.0, s, v, a);
  EXPECT_DOUBLE_EQ(s, 2.0);
  EXPECT_DOUBLE_EQ(v, 0.0);
  rampState(0.5, 2.0, 1.0, 1.0, s, v, a);
  EXPECT_DOUBLE_EQ(s, 0.125);
  EXPECT_DOUBLE_EQ(a, 1.0);
}

TEST(RampProfile, FromRestIsTheClosedFormRamp) {
  for (double d : {0.3, 1.0, 2.0, -1.7}) {
    const RampProfile profile(d, 0.0, 1.0, 1.0);
    EXPECT_NEAR(profile.duration(), rampTime(std::abs(d), 1.0, 1.0), 1e-12);
    for (double t = 0.0; t <= profile.duration(); t += 0.1) {
      double s, v, a, s0, v0, a0;
      profile.state(t, s, v, a);
      rampState(t, std::abs(d), 1.0, 1.0, s0, v0, a0);
      EXPECT_NEAR(s, std::copysign(s0, d), 1e-12);
      EXPECT_NEAR(v, std::copysign(v0, d), 1e-12);
    }
  }
}

// Hand-computed profiles from a moving start, v_max = a_max = 1.
TEST(RampProfile, FromAMovingStart) {
  struct Case {
    double distance, v0, duration;
  };
  const Case cases[] = {
      {2.0, 1.0, 1.5 + 1.0},          // cruise 1.5 m at v_max, brake 0.5 m in 1 s
      {2.0, 0.5, 0.5 + 1.125 + 1.0},  // speed up 0.375 m in 0.5 s, cruise 1.125 m, brake 0.5 m
      {0.5, 0.5, (std::sqrt(0.625) - 0.5) + std::sqrt(0.625)},  // triangle: peak sqrt(a d + v0^2 / 2)
      {1.0, -1.0, 1.0 + 0.5 + 2.0},                             // brake 1 s (0.5 m away), then 1.5 m from rest
      {0.2, 1.0, 1.0 + 2.0 * std::sqrt(0.3)},                   // cannot stop: brake (0.5 m), come back 0.3 m
      {1.0, 2.0, 2.0 + 2.0 * 1.0},                              // above v_max: brake from 2 m/s (2 m), back 1 m
  };
  for (const Case& c : cases) {
    const RampProfile profile(c.distance, c.v0, 1.0, 1.0);
    EXPECT_NEAR(profile.duration(), c.duration, 1e-12) << c.distance << " " << c.v0;
    double s, v, a;
    profile.state(0.0, s, v, a);
    EXPECT_DOUBLE_EQ(s, 0.0);
    EXPECT_DOUBLE_EQ(v, c.v0);
    profile.state(profile.duration() + 1.0, s, v, a);
    EXPECT_NEAR(s, c.distance, 1e-12);
    EXPECT_EQ(v, 0.0);
    // Velocity is the integral of acceleration: finite differences stay within a_max.
    double prev_v = c.v0;
    for (double t = 0.01; t <= profile.duration(); t += 0.01) {
      profile.state(t, s, v, a);
      EXPECT_LE(std::abs(v - prev_v), 0.01 + 1e-12);
      EXPECT_LE(std::abs(a), 1.0);
      EXPECT_LE(std::abs(v), std::max(1.0, std::abs(c.v0)) + 1e-12);
      prev_v = v;
    }
  }
}

TEST(VelocityRamp, SegmentTimeIsTheSlowerOfTranslationAndYaw) {
  RampLimits limits;  // 1 m/s, 1 m/s^2, 90 deg/s, 90 deg/s^2
  const Waypoint a{{0, 0, 1}, 0.0};
  EXPECT_DOUBLE_EQ(segmentTime(a, {{2, 0, 1}, 0.0}, limits), 3.0);
  // A half turn in place: pi rad at pi/2 rad/s, pi/2 rad/s^2 -> pi / (pi/2) + 1 = 3 s.
  EXPECT_NEAR(segmentTime(a, {{0, 0, 1}, M_PI}, limits), 3.0, 1e-12);
  // 0.5 m with a quarter turn: max(sqrt(2), 2 sqrt((pi/2) / (pi/2)) = 2).
  EXPECT_NEAR(segmentTime(a, {{0.5, 0, 1}, M_PI / 2}, limits), 2.0, 1e-12);
  // Yaw takes the short way round: 350 deg is -10 deg.
  EXPECT_NEAR(segmentTime(a, {{0, 0, 1}, 350 * M_PI / 180}, limits),
              rampTime(10 * M_PI / 180, limits.yaw_rate_max, limits.yaw_accel_max), 1e-12);
}

TEST(VelocityRamp, SegmentTimeFromAMovingStateCountsTheVelocity) {
  RampLimits limits;  // 1 m/s, 1 m/s^2, 90 deg/s, 90 deg/s^2
  const Waypoint a{{0, 0, 1}, 0.0};
  const auto moving = [&](const Eigen::Vector3d& v) {
    scx::dynamics::TrajectoryPoint p = scx::dynamics::TrajectoryPoint::atRest(0.0, a.position, a.yaw);
    p.velocity = v;
    return p;
  };
  const Waypoint ahead{{3, 0, 1}, 0.0};
  EXPECT_DOUBLE_EQ(segmentTime(moving(Eigen::Vector3d::Zero()), ahead, limits), segmentTime(a, ahead, limits));
  // At cruise speed towards it: 2.5 m at 1 m/s, then 1 s braking over 0.5 m.
  EXPECT_NEAR(segmentTime(moving({1, 0, 0}), ahead, limits), 3.5, 1e-12);
  // Flying away: 1 s to brake (0.5 m), then 3.5 m from rest: 2.5 + 1 s.
  EXPECT_NEAR(segmentTime(moving({-1, 0, 0}), ahead, limits), 1.0 + rampTime(3.5, 1.0, 1.0), 1e-12);
  // Across it: the sideways speed takes 1 s to brake; the ramp along (4 s) is longer.
  EXPECT_NEAR(segmentTime(moving({0, 1, 0}), ahead, limits), 4.0, 1e-12);
  EXPECT_NEAR(segmentTime(moving({0, 1, 0}), {{0.1, 0, 1}, 0.0}, limits), 1.0, 1e-12);
}

TEST(VelocityRamp, SampledTrajectoryRespectsLimitsAndEndsAtTheWaypoints) {
  RampLimits limits;
  const std::vector<Waypoint> path = {{{0, 0, 1}, 0.0}, {{3, 0, 1}, 1.0}, {{3, 0.4, 1.5}, -2.5}};
  const Trajectory t = rampTrajectory(path, limits, 10.0);
  const double expected = segmentTime(path[0], path[1], limits) + segmentTime(path[1], path[2], limits);
  EXPECT_NEAR(t.duration(), expected, 1e-12);
  EXPECT_DOUBLE_EQ(t.startTime(), 10.0);
  EXPECT_TRUE(t.sample(1e9).position.isApprox(path[2].position));
  EXPECT_NEAR(angleDifference(t.sample(1e9).yaw, -2.5), 0.0, 1e-12);
  for (const auto& p : t.samples()) {
    EXPECT_LE(p.velocity.norm(), limits.v_max + 1e-12);
    EXPECT_LE(p.acceleration.norm(), limits.a_max + 1e-12);
    EXPECT_LE(std::abs(p.yaw_rate), limits.yaw_rate_max + 1e-12);
  }
  // The first segment ends exactly at its waypoint, at rest.
  const double t1 = 10.0 + segmentTime(path[0], path[1], limits);
  EXPECT_TRUE(t.sample(t1).position.isApprox(path[1].position, 1e-12));
  EXPECT_NEAR(t.sample(t1).velocity.norm(), 0.0, 1e-12);
}

TEST(VelocityRamp, TheRestOfATrajectoryStartsAtItsSampleAndKeepsTheLaterSamples) {
  const std::vector<Waypoint> path = {{{0, 0, 1}, 0.0}, {{3, 0, 1}, 1.0}};
  const Trajectory t = rampTrajectory(path, RampLimits{}, 10.0);
  const double mid = 0.5 * (t.startTime() + t.endTime()) + 1e-3;  // between two samples
  const Trajectory rest = t.after(mid);
  EXPECT_DOUBLE_EQ(rest.startTime(), mid);
  EXPECT_DOUBLE_EQ(rest.endTime(), t.endTime());
  EXPECT_TRUE(rest.samples().front().position.isApprox(t.sample(mid).position, 1e-12));
  EXPECT_TRUE(rest.samples().front().velocity.isApprox(t.sample(mid).velocity, 1e-12));
  size_t later = 0;
  for (const auto& p : t.samples()) later += p.time > mid;
  EXPECT_EQ(rest.samples().size(), later + 1);
  EXPECT_EQ(t.after(t.startTime() - 1.0).samples().size(), t.samples().size() + 1);  // at rest before the start
  const Trajectory end = t.after(t.endTime() + 1.0);                                 // the end point, at rest
  ASSERT_EQ(end.samples().size(), 1u);
  EXPECT_TRUE(end.samples().front().position.isApprox(path[1].position));
  EXPECT_TRUE(Trajectory().after(0.0).empty());
}

TEST(VelocityRamp, OptionsAreValidated) {
  RampLimits limits;
  limits.read(scx::core::ConfigNode(YAML::Load("v_max: 2\nyaw_rate_deg: 45"), "planner.ramp"));
  EXPECT_DOUBLE_EQ(limits.v_max, 2.0);
  EXPECT_NEAR(limits.yaw_rate_max, M_PI / 4, 1e-12);
  limits.a_max = 0.0;
  EXPECT_THROW(limits.validate("planner.ramp"), scx::Error);
}
