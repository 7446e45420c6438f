#pragma once
// Checks of timed trajectories shared by the trajectory back-end tests.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "scx/dynamics/trajectory.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/planning_map.h"

namespace scx::test {

using core::Source;
using core::VoxelState;
using dynamics::TrajectoryPoint;
using dynamics::Waypoint;

inline TrajectoryPoint atRest(const Waypoint& w, double time) {
  return TrajectoryPoint::atRest(time, w.position, w.yaw);
}

// The path after its first waypoint (the start).
inline std::vector<Waypoint> after(const std::vector<Waypoint>& path) { return {path.begin() + 1, path.end()}; }

// The limits from the samples alone: speeds, and accelerations as finite differences.
inline void expectWithinLimits(const std::vector<TrajectoryPoint>& s, const scx::dynamics::RampLimits& l) {
  for (size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].time - s[i - 1].time;
    ASSERT_GT(dt, 0.0);
    EXPECT_LE(s[i].velocity.norm(), l.v_max + 1e-9);
    EXPECT_LE((s[i].velocity - s[i - 1].velocity).norm(), l.a_max * dt + 1e-6) << i;
    EXPECT_LE(s[i - 1].acceleration.norm(), l.a_max + 1e-9) << i;
    EXPECT_LE((s[i].position - s[i - 1].position).norm() / dt, l.v_max + 1e-9);
    EXPECT_LE(std::abs(s[i].yaw_rate), l.yaw_rate_max + 1e-9);
    EXPECT_LE(std::abs(s[i].yaw_rate - s[i - 1].yaw_rate), l.yaw_accel_max * dt + 1e-6) << i;
  }
}

inline scx::planners::PlanningMap openMap(VoxelState state = VoxelState::Free, Source source = Source::Measured) {
  scx::planners::PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {6.0, 6.0, 2.4};
  scx::planners::PlanningMap map(b, 0.08);
  for (size_t i = 0; i < map.size(); ++i) map.set(map.voxelAt(i), state, source, 0.5f);
  return map;
}

}  // namespace scx::test
