// The contract every registered trajectory back-end must pass, written once and run over the
// registry: a new back-end (its files and one line in planners/src/registry.cpp) is covered without
// editing this file. On an open, measured map:
//   - the trajectory starts at the robot's state (time, position, velocity), at rest or moving
//   - it ends at rest at the target, facing the target's yaw, having passed every check of the
//     collision checker, within the dynamic limits (from the samples alone)
//   - it is a pure function of its inputs (planned twice: the same samples)
#include <gtest/gtest.h>

#include "scx/planners/collision_checker.h"
#include "scx/planners/trajectory_backend.h"
#include "trajectory_checks.h"

using scx::dynamics::TrajectoryPoint;
using scx::dynamics::Waypoint;

namespace {

class TrajectoryBackendContract : public testing::TestWithParam<std::string> {
 protected:
  TrajectoryBackendContract() {
    scx::planners::TrajectoryOptions o;
    o.backend = GetParam();
    backend = scx::planners::makeTrajectoryBackend(o, limits);
  }

  // Plans from `start` through two waypoints and checks what every back-end promises.
  void expectContract(const TrajectoryPoint& start) {
    const std::vector<Waypoint> path{{{3.0, 1.6, 1.0}, 1.0}, {{4.2, 3.5, 1.3}, -2.0}};
    const scx::planners::TimedPath timed = backend->plan(start, path, {&checker, nullptr});
    EXPECT_EQ(timed.backend, GetParam()) << toString(timed.fallback);
    const auto& s = timed.trajectory.samples();
    ASSERT_GE(s.size(), 2u);
    EXPECT_DOUBLE_EQ(s.front().time, start.time);
    EXPECT_TRUE(s.front().position.isApprox(start.position, 1e-9)) << GetParam();
    EXPECT_LT((s.front().velocity - start.velocity).norm(), 1e-9) << GetParam();
    EXPECT_LT((s.back().position - path.back().position).norm(), 1e-6) << GetParam();
    EXPECT_EQ(s.back().velocity.norm(), 0.0) << GetParam();
    EXPECT_NEAR(scx::dynamics::angleDifference(s.back().yaw, path.back().yaw), 0.0, 1e-9) << GetParam();
    scx::test::expectWithinLimits(s, limits);
    for (const auto& sample : s) EXPECT_TRUE(checker.isValid(sample.position)) << GetParam();
    const auto again = backend->plan(start, path, {&checker, nullptr}).trajectory.samples();
    ASSERT_EQ(again.size(), s.size()) << GetParam();
    for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(again[i].position, s[i].position) << GetParam() << " sample " << i;
  }

  scx::planners::PlanningMap map = scx::test::openMap();
  scx::planners::CollisionChecker checker{map, scx::planners::CollisionOptions{}};
  scx::dynamics::RampLimits limits;
  std::unique_ptr<scx::planners::TrajectoryBackend> backend;
};

}  // namespace

TEST_P(TrajectoryBackendContract, FromRestToRestAtTheTarget) {
  EXPECT_EQ(backend->name(), GetParam());
  expectContract(TrajectoryPoint::atRest(5.0, {1.0, 1.0, 1.0}, 0.0));
}

TEST_P(TrajectoryBackendContract, FromAMovingStateToRestAtTheTarget) {
  TrajectoryPoint moving = TrajectoryPoint::atRest(5.0, {1.0, 1.0, 1.0}, 0.0);
  moving.velocity = {0.6, 0.2, 0.0};
  expectContract(moving);
}

INSTANTIATE_TEST_SUITE_P(Registry, TrajectoryBackendContract, testing::ValuesIn(scx::planners::trajectoryBackends()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
