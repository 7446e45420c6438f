// Segment costs and the trajectory back-ends: the tree's costs are the closed-form trapezoid times
// of position and yaw; `ramp` brakes a moving robot and times segments by them; `ceres` starts at
// the robot's state (at rest or moving), turns a moving robot as soon as it can slow down for the
// turn, keeps within the limits (checked from the samples' own values and finite differences), faces
// each viewpoint when it passes it, ends at rest on the target, and falls back to `ramp` with the
// reason when its curve is not free or cannot keep the limits.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "../../planners/src/ceres_backend.h"
#include "../../planners/src/nbv_tree_search.h"
#include "../../planners/src/ramp_backend.h"
#include "benchmark_map.h"
#include "scx/core/rng.h"
#include "scx/planners/ompl_space.h"
#include "trajectory_checks.h"

using scx::core::Source;
using scx::core::VoxelState;
using scx::dynamics::TrajectoryPoint;
using scx::dynamics::Waypoint;
using scx::planners::PlanningMap;

namespace {

using scx::test::after;
using scx::test::atRest;
using scx::test::expectWithinLimits;
using scx::test::openMap;

constexpr double kVoxel = 0.08;

// Rest to rest over d with speed v and acceleration a.
double trapezoid(double d, double v, double a) { return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a); }

double closedForm(const Waypoint& from, const Waypoint& to, const scx::dynamics::RampLimits& l) {
  return std::max(
      trapezoid((to.position - from.position).norm(), l.v_max, l.a_max),
      trapezoid(std::abs(scx::dynamics::angleDifference(to.yaw, from.yaw)), l.yaw_rate_max, l.yaw_accel_max));
}

// The ceres back-end with the default options and limits, and a collision checker on an open map.
struct OpenCeres {
  OpenCeres() = default;
  OpenCeres(const OpenCeres&) = delete;  // the checker refers to this map
  PlanningMap map = openMap();
  scx::planners::CollisionChecker checker{map, scx::planners::CollisionOptions{}};
  scx::dynamics::RampLimits limits;
  scx::planners::CeresBackend ceres{scx::planners::CeresBackendOptions{}, limits};
};

}  // namespace

TEST(SegmentCost, TreeCostsAreTrapezoidTimesOfPositionAndYaw) {
  PlanningMap map = openMap(VoxelState::Unknown, Source::None);
  // Measured free half: gains differ, so yaws (and yaw-bound costs) vary.
  for (size_t i = 0; i < map.size(); ++i)
    if (map.voxelAt(i).x() < 30) map.set(map.voxelAt(i), VoxelState::Free, Source::Measured, 0.0f);
  const scx::planners::CollisionOptions collision{{}, "optimistic", 0.35, 10.0, 0.1};
  scx::planners::CollisionChecker checker(map, collision);
  checker.setRobotPosition({3, 3, 1.2});
  scx::planners::GainOptions gain_options;
  gain_options.ray_casting.range = 2.0;
  scx::planners::GainEvaluator gain(map, scx::test::fittedGain(gain_options));
  scx::core::Rng rng(5);
  auto si = scx::planners::makeSpaceInformation(map.bounds(), rng, checker);
  const scx::dynamics::RampLimits limits;
  scx::planners::NbvTreeSearch planner(si, checker, scx::planners::NbvTreeOptions{}, gain, limits, rng, "planner.tree");
  planner.setup();
  planner.reset({{3, 3, 1.2}, 0.0});
  planner.expand(300);
  const auto& tree = planner.tree();
  ASSERT_GT(tree.size(), 20u);
  int yaw_bound = 0;
  for (int id : tree.ids()) {
    if (id == tree.root()) continue;
    const auto& n = tree.node(id);
    const auto& p = tree.node(n.parent);
    const Waypoint from{p.position, p.yaw}, to{n.position, n.yaw};
    EXPECT_NEAR(n.cost, closedForm(from, to, limits), 1e-9);
    yaw_bound +=
        trapezoid(std::abs(scx::dynamics::angleDifference(to.yaw, from.yaw)), limits.yaw_rate_max,
                  limits.yaw_accel_max) > trapezoid((to.position - from.position).norm(), limits.v_max, limits.a_max);
  }
  EXPECT_GT(yaw_bound, 0);  // some segments are bound by their turn, not their length
}

TEST(RampBackend, TimesEachSegmentByItsTrapezoid) {
  const scx::dynamics::RampLimits limits;
  const scx::planners::RampBackend ramp(limits);
  const std::vector<Waypoint> path{{{1, 1, 1}, 0.0}, {{3, 1.5, 1}, 1.0}, {{3.2, 1.6, 1}, -2.5}};
  const auto timed = ramp.plan(atRest(path[0], 10.0), after(path), {});
  EXPECT_EQ(timed.backend, "ramp");
  EXPECT_DOUBLE_EQ(timed.trajectory.startTime(), 10.0);
  EXPECT_NEAR(timed.trajectory.duration(), closedForm(path[0], path[1], limits) + closedForm(path[1], path[2], limits),
              1e-9);
  EXPECT_TRUE(timed.trajectory.samples().back().position.isApprox(path.back().position));
}

TEST(CeresBackend, StaysWithinTheDynamicLimits) {
  const OpenCeres o;
  scx::core::Rng rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    // A random zig-zag of 2 to 4 segments.
    std::vector<Waypoint> path;
    const int n = rng.uniformInt(3, 5);
    for (int i = 0; i < n; ++i)
      path.push_back({{rng.uniform(1, 5), rng.uniform(1, 5), rng.uniform(0.8, 1.6)}, rng.uniform(-M_PI, M_PI)});
    const auto timed = o.ceres.plan(atRest(path[0], 2.0), after(path), {&o.checker, nullptr});
    ASSERT_EQ(timed.backend, "ceres") << toString(timed.fallback) << " trial " << trial;
    const auto& s = timed.trajectory.samples();
    EXPECT_DOUBLE_EQ(s.front().time, 2.0);
    EXPECT_TRUE(s.front().position.isApprox(path.front().position, 1e-9));
    EXPECT_TRUE(s.back().position.isApprox(path.back().position, 1e-9));
    EXPECT_EQ(s.front().velocity.norm(), 0.0);
    EXPECT_EQ(s.back().velocity.norm(), 0.0);
    EXPECT_NEAR(scx::dynamics::angleDifference(s.back().yaw, path.back().yaw), 0.0, 1e-9);
    for (const auto& sample : s) EXPECT_LE(sample.acceleration.norm(), o.limits.a_max + 1e-9);
    expectWithinLimits(s, o.limits);
  }
}

TEST(CeresBackend, FliesFromAMovingStateThroughItsViewpointsWithoutStopping) {
  const OpenCeres o;
  const scx::planners::RampBackend ramp(o.limits);
  TrajectoryPoint start;
  start.time = 7.0;
  start.position = {1.0, 1.0, 1.2};
  start.velocity = {0.8, 0.3, 0.0};
  start.yaw = 0.3;
  start.yaw_rate = 0.5;
  const std::vector<Waypoint> views{{{2.4, 1.6, 1.2}, 0.8}, {{3.6, 2.8, 1.3}, 1.6}, {{4.4, 4.4, 1.2}, 1.2}};
  const auto timed = o.ceres.plan(start, views, {&o.checker, nullptr});
  ASSERT_EQ(timed.backend, "ceres");
  ASSERT_EQ(timed.fallback, scx::planners::Fallback::None);
  const auto& s = timed.trajectory.samples();
  // Continuous with the state it starts from.
  EXPECT_EQ(s.front().time, start.time);
  EXPECT_EQ(s.front().position, start.position);
  EXPECT_EQ(s.front().velocity, start.velocity);
  EXPECT_EQ(s.front().yaw, start.yaw);
  EXPECT_EQ(s.front().yaw_rate, start.yaw_rate);
  expectWithinLimits(s, o.limits);
  EXPECT_TRUE(s.back().position.isApprox(views.back().position, 1e-9));
  EXPECT_EQ(s.back().velocity.norm(), 0.0);
  // Near each viewpoint the camera faces it, and the robot does not stop there.
  for (size_t v = 0; v + 1 < views.size(); ++v) {
    size_t nearest = 0;
    for (size_t i = 0; i < s.size(); ++i)
      if ((s[i].position - views[v].position).norm() < (s[nearest].position - views[v].position).norm()) nearest = i;
    EXPECT_LT((s[nearest].position - views[v].position).norm(), 0.15) << v;
    EXPECT_NEAR(scx::dynamics::angleDifference(s[nearest].yaw, views[v].yaw), 0.0, 1e-9) << v;
    EXPECT_GT(s[nearest].velocity.norm(), 0.3) << v;
  }
  EXPECT_NEAR(scx::dynamics::angleDifference(s.back().yaw, views.back().yaw), 0.0, 1e-9);
  // Faster than braking and stopping at every viewpoint.
  EXPECT_LT(timed.trajectory.duration(), ramp.plan(start, views, {}).trajectory.duration() - 1.0);
}

TEST(CeresBackend, AMovingRobotTurnsAsSoonAsItCanSlowDownForIt) {
  // At 1 m/s along +x towards a target 2.5 m to its left, 0.5 m ahead: the curve leaves the line of
  // the velocity within the braking distance (0.5 m) and a control spacing (0.3 m), sooner than the
  // longest straight stretch tried (the braking distance and two spacings more) would let it.
  const OpenCeres o;
  TrajectoryPoint start;
  start.position = {1.5, 1.5, 1.2};
  start.velocity = {1.0, 0.0, 0.0};
  const auto timed = o.ceres.plan(start, {{{2.0, 4.0, 1.2}, M_PI / 2}}, {&o.checker, nullptr});
  ASSERT_EQ(timed.fallback, scx::planners::Fallback::None);
  const auto& s = timed.trajectory.samples();
  expectWithinLimits(s, o.limits);
  const auto bent = std::find_if(s.begin(), s.end(),
                                 [&](const TrajectoryPoint& p) { return p.position.y() > start.position.y() + 0.05; });
  ASSERT_NE(bent, s.end());
  EXPECT_LT(bent->position.x() - start.position.x(), 0.8);
  EXPECT_TRUE(s.back().position.isApprox(Eigen::Vector3d(2.0, 4.0, 1.2), 1e-9));
}

TEST(RampBackend, BrakesAMovingRobotBeforeItsSegments) {
  const scx::dynamics::RampLimits limits;
  const scx::planners::RampBackend ramp(limits);
  TrajectoryPoint start;
  start.position = {1, 1, 1};
  start.velocity = {0.6, -0.8, 0.0};  // 1 m/s: 1 s and 0.5 m to stop
  start.yaw_rate = -0.4;
  const std::vector<Waypoint> target{{{3, 1, 1}, 1.0}};
  const auto timed = ramp.plan(start, target, {});
  const auto& s = timed.trajectory.samples();
  EXPECT_EQ(s.front().velocity, start.velocity);
  expectWithinLimits(s, limits);
  const TrajectoryPoint stop = timed.trajectory.sample(1.0);
  EXPECT_TRUE(stop.position.isApprox(start.position + 0.5 * start.velocity, 1e-9));
  EXPECT_NEAR(stop.velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(timed.trajectory.duration(), 1.0 + closedForm({stop.position, stop.yaw}, target.front(), limits), 1e-9);
  EXPECT_TRUE(s.back().position.isApprox(target.front().position));
}

TEST(CeresBackend, AMovingRobotThatCannotStopBeforeTheTargetFallsBackForItsLimits) {
  const OpenCeres o;
  TrajectoryPoint start;
  start.position = {2, 2, 1.2};
  start.velocity = {1.0, 0.0, 0.0};  // needs 0.5 m to stop; the target is 0.1 m ahead
  const auto timed = o.ceres.plan(start, {{{2.1, 2, 1.2}, 0.0}}, {&o.checker, nullptr});
  EXPECT_EQ(timed.backend, "ramp");
  EXPECT_EQ(timed.fallback, scx::planners::Fallback::Limits);
  EXPECT_EQ(timed.trajectory.samples().front().velocity, start.velocity);
  expectWithinLimits(timed.trajectory.samples(), o.limits);
}

TEST(CeresBackend, FallsBackToRampWhenTheCurveIsBlocked) {
  PlanningMap map = openMap();
  // A post inside a right-angled corner, 0.36 m from both straight segments (just clear of the
  // 0.35 m sphere) but close enough to the corner that the smoothed curve, cutting it, hits it.
  const Eigen::Vector2d post(2.68, 2.36);
  for (size_t i = 0; i < map.size(); ++i)
    if ((scx::core::voxelCenter(map.voxelAt(i), kVoxel).head<2>() - post).norm() < 0.01)
      map.set(map.voxelAt(i), VoxelState::Occupied, Source::Measured, 1.0f);
  scx::planners::CollisionChecker checker(map, scx::planners::CollisionOptions{});
  scx::planners::CeresBackendOptions options;
  options.control_spacing = 0.5;
  const scx::planners::CeresBackend ceres(options, scx::dynamics::RampLimits{});
  // The corner is a pass-through point (not a viewpoint the curve is pulled to).
  const std::vector<Waypoint> corner{{{1.0, 2.0, 1.2}, 0.0}, {{3.04, 2.0, 1.2}, 0.0, false}, {{3.04, 4.5, 1.2}, 0.0}};
  ASSERT_TRUE(checker.isMotionValid(corner[0].position, corner[1].position));
  ASSERT_TRUE(checker.isMotionValid(corner[1].position, corner[2].position));
  const auto unchecked = ceres.plan(atRest(corner[0], 0.0), after(corner), {nullptr, nullptr});
  ASSERT_EQ(unchecked.backend, "ceres");
  double closest = INFINITY;
  for (const auto& s : unchecked.trajectory.samples())
    closest = std::min(closest, (s.position.head<2>() - post).norm());
  ASSERT_LT(closest, 0.3);  // the curve cuts the corner into the post's reach
  const auto checked = ceres.plan(atRest(corner[0], 0.0), after(corner), {&checker, nullptr});
  EXPECT_EQ(checked.backend, "ramp");
  EXPECT_EQ(checked.fallback, scx::planners::Fallback::Collision);
  EXPECT_NEAR(checked.trajectory.duration(),
              scx::planners::RampBackend({}).plan(atRest(corner[0], 0.0), after(corner), {}).trajectory.duration(),
              1e-12);
}

TEST(CeresBackend, ClearanceFromTheEsdfPushesCurvesAwayFromSurfaces) {
  const scx::test::BenchmarkMap bench = scx::test::makeBenchmarkMap();
  const scx::maps::Esdf& esdf = bench.measured->esdf();
  PlanningMap map(bench.bounds, kVoxel);
  map.updateFromMap(*bench.map, &esdf, bench.world.start);
  scx::planners::CollisionChecker checker(map, scx::planners::CollisionOptions{});
  checker.setRobotPosition(bench.world.start);
  const scx::planners::CeresBackend ceres(scx::planners::CeresBackendOptions{}, scx::dynamics::RampLimits{});
  // Over the free control points (the tripled ends stay where the path starts and ends).
  const auto min_distance = [&](const std::vector<Eigen::Vector3d>& points) {
    double m = INFINITY, d;
    for (size_t i = 3; i + 3 < points.size(); ++i)
      if (esdf.distance(points[i], d)) m = std::min(m, d);
    return m;
  };
  scx::core::Rng rng(13);
  int segments = 0, improved = 0, timed = 0;
  for (int k = 0; k < 2000 && segments < 15; ++k) {
    const Eigen::Vector3d a =
        bench.world.start + Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.4, 0.4));
    const Eigen::Vector3d b = a + Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), 0.0);
    if (!checker.isMotionValid(a, b)) continue;
    const std::vector<Waypoint> path{{a, 0.0}, {b, 1.0}};
    const auto plain = ceres.refine(atRest(path[0], 0.0), after(path), nullptr, 0);
    const double before = min_distance(plain);
    if (!(before < 0.6)) continue;  // only segments that pass close to a surface
    ++segments;
    const auto refined = ceres.refine(atRest(path[0], 0.0), after(path), &esdf, 0);
    improved += min_distance(refined) > before + 0.01;
    const auto t = ceres.plan(atRest(path[0], 0.0), after(path), {&checker, &esdf});
    timed += t.backend == "ceres";
    for (const auto& s : t.trajectory.samples()) EXPECT_TRUE(checker.isValid(s.position));
  }
  ASSERT_GE(segments, 5);
  EXPECT_GE(improved, segments * 2 / 3);
  EXPECT_GT(timed, 0);
}
