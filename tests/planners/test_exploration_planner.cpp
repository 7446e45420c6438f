// The mission-facing planner: configuration by YAML and by OMPL parameters, a mission step on the
// benchmark map (a pure function of config and seed), planning ahead (and at once where a map update
// blocks the trajectory), recovery when nothing is worth visiting, and the oracle planner on the
// ground truth.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "benchmark_map.h"
#include "scx/core/error.h"
#include "scx/planners/exploration_planner.h"
#include "scx/planners/frontier_options.h"
#include "scx/planners/nbv_tree_options.h"
#include "scx/sim/depth_camera.h"

using scx::planners::ExplorationPlanner;
using scx::planners::ExplorationPlannerOptions;
using scx::planners::FrontierOptions;
using scx::planners::MapView;
using scx::planners::MotionKind;
using scx::planners::NbvTreeOptions;

namespace {

const scx::test::BenchmarkMap& bench() { return scx::test::sharedBenchmarkMap(); }

ExplorationPlannerOptions benchOptions() {
  ExplorationPlannerOptions o;
  o.bounds = bench().bounds;
  o.gain = scx::test::fittedGain(o.gain);
  return o;
}

// Continuous flight: 3 segments a motion, refined by `ceres`, planned 1 s before the end.
ExplorationPlannerOptions aheadOptions() {
  ExplorationPlannerOptions o = benchOptions();
  o.kindOptions<NbvTreeOptions>().path_segments = 3;
  o.trajectory.backend = "ceres";
  o.execution.replan = "ahead";
  o.execution.horizon = 1.0;
  return o;
}

MapView view(uint64_t revision = 1) {
  MapView v;
  v.map = bench().map.get();
  v.esdf = &bench().measured->esdf();
  v.ground_truth = &bench().truth;
  v.revision = revision;
  return v;
}

}  // namespace

TEST(ExplorationPlanner, ReadsEveryPartFromYaml) {
  ExplorationPlannerOptions o;
  o.read(scx::core::ConfigNode(YAML::Load(R"(
kind: frontier
bounds: {min: [0, 0, 0], max: [5, 6, 3]}
frontier: {ordering: tour, horizon: 2.0}
completions: ground_truth
tree: {extension_range: 2.0, neighbours: 20, sampling_attempts_per_second: 250, crop_segments: false,
       crop_margin: 0.2, execute_zero_utility: false}
gain: {kind: conf, yaw_sections: 8, yaw_window: 2, ray_casting: {mode: non_blocking, ray_spacing: 2}}
collision: {mode: optimistic, radius: 0.4, check: sphere}
trajectory: {backend: ceres, ceres: {clearance: 0.5}}
execution: {recovery_turns: 1, backtrack_depth: 4}
)"),
                               "planner"));
  EXPECT_EQ(o.kind, "frontier");
  EXPECT_EQ(o.completions, "ground_truth");
  EXPECT_FALSE(o.kindOptions<NbvTreeOptions>().crop_segments);
  EXPECT_EQ(o.kindOptions<NbvTreeOptions>().crop_margin, 0.2);
  EXPECT_FALSE(o.kindOptions<NbvTreeOptions>().execute_zero_utility);
  EXPECT_EQ(o.collision.check, "sphere");
  EXPECT_EQ(o.execution.backtrack_depth, 4);
  EXPECT_EQ(o.kindOptions<FrontierOptions>().ordering, "tour");
  EXPECT_EQ(o.kindOptions<FrontierOptions>().horizon, 2.0);
  EXPECT_EQ(o.bounds.max, Eigen::Vector3d(5, 6, 3));
  EXPECT_EQ(o.kindOptions<NbvTreeOptions>().neighbours, 20);
  EXPECT_EQ(o.kindOptions<NbvTreeOptions>().sampling_attempts_per_second, 250.0);
  EXPECT_EQ(o.gain.kind, "conf");
  EXPECT_EQ(o.gain.ray_casting.mode, "non_blocking");
  EXPECT_EQ(o.collision.radius, 0.4);
  EXPECT_EQ(o.trajectory.backend, "ceres");
  EXPECT_EQ(o.trajectory.ceres.clearance, 0.5);
  EXPECT_EQ(o.execution.recovery_turns, 1);
  o.gain.fitToCamera(scx::test::defaultCamera(), "planner.gain");
  o.validate("planner");
  try {
    ExplorationPlannerOptions bad;
    bad.read(scx::core::ConfigNode(YAML::Load("gain: {kind: sc_gian}"), "planner"));
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "planner.gain.kind: unknown value 'sc_gian'; expected one of exp, sc, hybrid, occ, conf");
  }
  EXPECT_THROW(ExplorationPlannerOptions().read(scx::core::ConfigNode(YAML::Load("tree: {neighbors: 3}"), "planner")),
               scx::Error);
}

TEST(ExplorationPlanner, TheTreeIsConfigurableThroughItsOmplParameters) {
  ExplorationPlanner planner(benchOptions(), 1);
  planner.step(view(), {bench().world.start, 0.0, 0.0}, 0);
  scx::planners::ExplorationStrategy& tree = *planner.strategy();
  for (const char* name : {"extension_range", "min_node_distance", "neighbours", "neighbour_radius",
                           "sampling_attempts_per_second", "update_range", "crop_margin", "crop_min_length"})
    EXPECT_TRUE(tree.parameters().count(name)) << name;
  tree.setParameter("neighbours", "12");
  tree.setParameter("extension_range", "1.5");
  EXPECT_EQ(tree.parameters().at("neighbours"), "12");
  EXPECT_EQ(std::stod(tree.parameters().at("extension_range")), 1.5);
  // The sampling box: the tree grows into it.
  tree.setParameter("sampling_bounds_min", "10 3 0.5");
  tree.setParameter("sampling_bounds_max", "12 5 1.5");
  EXPECT_EQ(tree.parameters().at("sampling_bounds_max"), "12 5 1.5");
  tree.spend(300);
  const auto nodes = tree.data().candidates;
  ASSERT_GT(nodes.size(), 1u);
  // A node lies on the segment from its nearest node towards a sample in the box; the distance to a
  // box is convex, so no node lies farther from it than the root.
  const Eigen::AlignedBox3d box(Eigen::Vector3d(10, 3, 0.5), Eigen::Vector3d(12, 5, 1.5));
  double root_distance = -1.0;
  for (const auto& node : nodes)
    if (node.parent == -1) root_distance = box.exteriorDistance(node.position);
  ASSERT_GE(root_distance, 0.0);
  double nearest = root_distance;
  for (const auto& node : nodes) {
    EXPECT_LE(box.exteriorDistance(node.position), root_distance + 1e-9);
    nearest = std::min(nearest, box.exteriorDistance(node.position));
  }
  if (root_distance > 0.0) {
    EXPECT_LT(nearest, root_distance);  // the tree grows towards the box
  }
  EXPECT_THROW(tree.setParameter("sampling_bounds_max", "1 2"), scx::Error);
  EXPECT_THROW(tree.setParameter("neighbors", "3"), scx::Error);
}

TEST(ExplorationPlanner, SamplingBudgetIsACountPerSimulatedSecond) {
  ExplorationPlannerOptions o = benchOptions();
  o.kindOptions<NbvTreeOptions>().sampling_attempts_per_second = 25.0;
  ExplorationPlanner planner(o, 1);
  int total = 0;
  for (int i = 0; i < 100; ++i) total += planner.budget(0.07);
  EXPECT_EQ(total, 175);  // 25 / s over 7 s, fractions carried over
}

TEST(ExplorationPlanner, ACeresBackEndWithClearanceRefusesAMapWithoutEsdf) {
  ExplorationPlannerOptions o = benchOptions();
  o.trajectory.backend = "ceres";
  MapView no_esdf = view();
  no_esdf.esdf = nullptr;
  try {
    ExplorationPlanner(o, 1).step(no_esdf, {bench().world.start, 0.0, 0.0}, 10);
    FAIL() << "expected an error";
  } catch (const scx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("planner.trajectory.backend"), std::string::npos) << e.what();
  }
  o.trajectory.ceres.clearance_weight = 0.0;  // no clearance term: nothing is dropped
  EXPECT_NO_THROW(ExplorationPlanner(o, 1).step(no_esdf, {bench().world.start, 0.0, 0.0}, 10));
}

TEST(ExplorationPlanner, StepsExploreAndArePureFunctionsOfTheSeed) {
  const Eigen::Vector3d start = bench().world.start;
  std::vector<std::vector<scx::dynamics::Waypoint>> paths[2];
  for (int run = 0; run < 2; ++run) {
    ExplorationPlanner planner(benchOptions(), 42);
    scx::planners::RobotState state{start, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      auto motion = planner.step(view(), state, 300);
      ASSERT_TRUE(motion.has_value());
      EXPECT_EQ(motion->kind, MotionKind::Explore);
      EXPECT_GT(motion->utility, 0.0);
      EXPECT_DOUBLE_EQ(motion->trajectory.startTime(), state.time);
      EXPECT_TRUE(motion->path.front().position.isApprox(state.position));
      // The executed node is the chosen candidate, and a valid place for the robot.
      const auto data = planner.strategy()->data();
      ASSERT_NE(data.chosen, -1);
      for (const auto& c : data.candidates)
        if (c.id == data.chosen) {
          EXPECT_TRUE(c.position.isApprox(motion->path.back().position));
        }
      EXPECT_TRUE(planner.collisionChecker()->isValid(motion->path.back().position));
      paths[run].push_back(motion->path);
      // Halfway along, the target is not reached: no new motion.
      const double mid = 0.5 * (motion->trajectory.startTime() + motion->trajectory.endTime());
      scx::planners::RobotState halfway{motion->trajectory.sample(mid).position, motion->trajectory.sample(mid).yaw,
                                        mid};
      EXPECT_FALSE(planner.step(view(), halfway, 50).has_value());
      const auto end = motion->trajectory.samples().back();
      state = {end.position, end.yaw, end.time};
    }
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (size_t i = 0; i < paths[0].size(); ++i)
    for (size_t j = 0; j < paths[0][i].size(); ++j) {
      EXPECT_EQ(paths[0][i][j].position, paths[1][i][j].position);
      EXPECT_EQ(paths[0][i][j].yaw, paths[1][i][j].yaw);
    }
}

TEST(ExplorationPlanner, PlanningAheadNeedsABackEndThatStartsMoving) {
  ExplorationPlannerOptions o = benchOptions();
  o.execution.replan = "ahead";  // with the default `ramp`, which brakes to rest first
  try {
    o.validate("planner");
    FAIL() << "expected an error";
  } catch (const scx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("planner.execution.replan: ", 0), 0u) << what;
    EXPECT_NE(what.find("planner.trajectory.backend 'ramp'"), std::string::npos) << what;
  }
  o.trajectory.backend = "ceres";
  EXPECT_NO_THROW(o.validate("planner"));
}

// With path_segments k, a motion flies up to k segments of the tree's best branch, each valid, and
// the root has advanced to its end; planning ahead, the next motion starts from the trajectory's
// state at the step's time, continuous in position and velocity, and goes on along the tree.
TEST(ExplorationPlanner, PlansBranchesAheadFromTheMovingState) {
  const ExplorationPlannerOptions o = aheadOptions();
  ExplorationPlanner planner(o, 7);
  scx::planners::RobotState state{bench().world.start, 0.0, 0.0};
  auto motion = planner.step(view(), state, 2000);
  ASSERT_TRUE(motion.has_value());
  size_t longest = 0;
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(motion->kind, MotionKind::Explore);
    const auto& path = motion->path;
    ASSERT_GE(path.size(), 2u);
    ASSERT_LE(path.size(), 4u);
    longest = std::max(longest, path.size());
    for (size_t i = 1; i < path.size(); ++i)
      EXPECT_TRUE(planner.collisionChecker()->isMotionValid(path[i - 1].position, path[i].position));
    const auto data = planner.strategy()->data();
    for (const auto& c : data.candidates)
      if (c.id == data.chosen) {
        EXPECT_TRUE(c.position.isApprox(path.back().position));
      }
    const auto& trajectory = motion->trajectory;
    // Before the horizon nothing is planned; at it, the next motion starts on this trajectory.
    const double early = trajectory.endTime() - o.execution.horizon - 0.3;
    if (early > trajectory.startTime()) {
      const auto at = trajectory.sample(early);
      EXPECT_FALSE(planner.step(view(), {at.position, at.yaw, early}, 100).has_value());
    }
    const double t = std::max(trajectory.startTime(), trajectory.endTime() - o.execution.horizon);
    const auto at = trajectory.sample(t);
    auto next = planner.step(view(), {at.position, at.yaw, t}, 500);
    ASSERT_TRUE(next.has_value()) << "motion " << k;
    const auto& first = next->trajectory.samples().front();
    EXPECT_DOUBLE_EQ(first.time, t);
    EXPECT_TRUE(first.position.isApprox(at.position, 1e-12));
    EXPECT_TRUE(first.velocity.isApprox(at.velocity, 1e-12));
    EXPECT_TRUE(next->path.front().position.isApprox(at.position, 1e-12));
    motion = next;
  }
  EXPECT_GT(longest, 2u) << "some motion flew more than one segment";
}

// Flying ahead, a trajectory that a map update blocks is replaced at once, from the robot's state on
// it: an obstacle appears on the trajectory 1.5 s ahead, well before the horizon.
TEST(ExplorationPlanner, FlyingAheadReplansAtOnceWhereTheMapBlocksTheTrajectory) {
  scx::test::BenchmarkMap b = scx::test::makeBenchmarkMap();  // its own: the test adds to its map
  const ExplorationPlannerOptions o = aheadOptions();
  ExplorationPlanner planner(o, 7);
  MapView v;
  v.map = b.map.get();
  v.esdf = &b.measured->esdf();
  v.revision = 1;
  const auto motion = planner.step(v, {b.world.start, 0.0, 0.0}, 2000);
  ASSERT_TRUE(motion.has_value());
  const scx::dynamics::Trajectory& flown = motion->trajectory;
  const double t = flown.startTime() + 0.5;
  ASSERT_GT(flown.endTime() - t, 1.5 + o.execution.horizon);
  const scx::dynamics::TrajectoryPoint at = flown.sample(t);
  const Eigen::Vector3d obstacle = flown.sample(t + 1.5).position;
  EXPECT_FALSE(planner.step(v, {at.position, at.yaw, t}, 100).has_value());  // the map has not changed

  // The camera, at the robot and facing the obstacle, sees it.
  scx::sim::World world = b.world;
  world.boxes.push_back({obstacle - Eigen::Vector3d::Constant(0.25), obstacle + Eigen::Vector3d::Constant(0.25)});
  const scx::sim::RayScene scene(world);
  const scx::sim::DepthCamera camera(scene, scx::sim::DepthCameraOptions{});
  const Eigen::Vector3d towards = obstacle - at.position;
  b.measured->integrate(camera.render(scx::core::cameraPose(at.position, std::atan2(towards.y(), towards.x())), 10.0));
  v.revision = 2;
  const auto next = planner.step(v, {at.position, at.yaw, t}, 100);
  ASSERT_TRUE(next.has_value());
  const scx::planners::CollisionChecker& checker = *planner.collisionChecker();
  EXPECT_FALSE(checker.isTrajectoryValid(flown.after(t).samples()));  // the old one is blocked now
  const auto& first = next->trajectory.samples().front();
  EXPECT_DOUBLE_EQ(first.time, t);
  EXPECT_TRUE(first.position.isApprox(at.position, 1e-12));
  EXPECT_TRUE(first.velocity.isApprox(at.velocity, 1e-12));
  EXPECT_TRUE(next->trajectory_backend == scx::planners::kBraking ||
              checker.isTrajectoryValid(next->trajectory.samples()))
      << next->trajectory_backend;
}

TEST(ExplorationPlanner, TheStartUpTurnLooksAroundInPlaceBeforeTheFirstPlan) {
  ExplorationPlannerOptions o = benchOptions();
  o.execution.startup_turn = 2.0 * M_PI;
  ExplorationPlanner planner(o, 3);
  const Eigen::Vector3d start = bench().world.start;
  auto turn = planner.step(view(), {start, 0.3, 0.0}, 50);
  ASSERT_TRUE(turn.has_value());
  EXPECT_EQ(turn->kind, MotionKind::Turn);
  ASSERT_EQ(turn->path.size(), 5u);  // four quarter turns
  for (size_t k = 0; k < turn->path.size(); ++k) {
    EXPECT_TRUE(turn->path[k].position.isApprox(start));
    EXPECT_NEAR(scx::dynamics::angleDifference(turn->path[k].yaw, 0.3 + 0.5 * M_PI * k), 0.0, 1e-9) << k;
  }
  for (const auto& s : turn->trajectory.samples()) EXPECT_LT((s.position - start).norm(), 1e-9);
  const auto end = turn->trajectory.samples().back();
  EXPECT_GT(end.time, 0.0);
  auto next = planner.step(view(), {end.position, end.yaw, end.time}, 200);  // then it plans as without
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->kind, MotionKind::Explore);
  // Without the turn, the first step plans at once.
  ExplorationPlanner direct(benchOptions(), 3);
  EXPECT_EQ(direct.step(view(), {start, 0.3, 0.0}, 50)->kind, MotionKind::Explore);
}

TEST(ExplorationPlanner, RecoversByTurningThenBacktracking) {
  // One step on the map with predictions, then the same measurements without any: the `sc` gain
  // finds nothing worth visiting any more.
  ExplorationPlannerOptions o = benchOptions();
  o.gain.kind = "sc";
  o.kindOptions<NbvTreeOptions>().execute_zero_utility = false;  // scx's earlier recovery
  o.execution.recovery_turns = 2;
  o.execution.map_update_radius = 100.0;
  o.kindOptions<NbvTreeOptions>().update_range = 100.0;
  ExplorationPlanner planner(o, 3);
  const Eigen::Vector3d start = bench().world.start;
  scx::planners::RobotState state{start, 0.0, 0.0};
  auto first = planner.step(view(), state, 300);
  ASSERT_TRUE(first.has_value());
  ASSERT_EQ(first->kind, MotionKind::Explore);
  const scx::maps::HierarchicalMap measured_only(scx::maps::MapVariant::Measured, 0.0, bench().measured.get(), nullptr);
  MapView without = view(2);
  without.map = &measured_only;
  std::vector<MotionKind> kinds;
  std::vector<double> yaws;
  auto motion = first;
  for (int k = 0; k < 3; ++k) {
    const auto end = motion->trajectory.samples().back();
    state = {end.position, end.yaw, end.time};
    motion = planner.step(without, state, 100);
    ASSERT_TRUE(motion.has_value());
    kinds.push_back(motion->kind);
    yaws.push_back(motion->path.back().yaw);
  }
  EXPECT_EQ(kinds, (std::vector<MotionKind>{MotionKind::Turn, MotionKind::Turn, MotionKind::Backtrack}));
  EXPECT_NEAR(scx::dynamics::angleDifference(yaws[1], yaws[0]), 0.5 * M_PI, 1e-9);  // quarter turns
  EXPECT_TRUE(motion->path.back().position.isApprox(start));                        // back where the last segment began
}

TEST(ExplorationPlanner, Active3dFliesZeroUtilityChildrenAndBacktracksAlongABoundedStack) {
  // As above: one step with predictions, then none, so that every node of the `sc` gain is worth 0.
  ExplorationPlannerOptions o = benchOptions();
  o.gain.kind = "sc";
  o.execution.map_update_radius = 100.0;
  o.kindOptions<NbvTreeOptions>().update_range = 100.0;
  o.kindOptions<NbvTreeOptions>().path_segments = 2;
  const scx::maps::HierarchicalMap measured_only(scx::maps::MapVariant::Measured, 0.0, bench().measured.get(), nullptr);
  MapView without = view(2);
  without.map = &measured_only;
  const Eigen::Vector3d start = bench().world.start;
  const auto after_first = [&](ExplorationPlanner& planner) {
    auto first = planner.step(view(), {start, 0.0, 0.0}, 300);
    EXPECT_TRUE(first.has_value() && first->kind == MotionKind::Explore && first->path.size() == 3);
    return first;
  };
  {  // The defaults (the release's): the best child is flown at utility 0.
    ExplorationPlanner planner(o, 3);
    const auto first = after_first(planner);
    const auto end = first->trajectory.samples().back();
    const auto next = planner.step(without, {end.position, end.yaw, end.time}, 100);
    ASSERT_TRUE(next.has_value());
    EXPECT_EQ(next->kind, MotionKind::Explore);
    EXPECT_EQ(next->utility, 0.0);
  }
  // Recovering at once, without turns, from a stack of one waypoint: the branch's first two
  // segments were flown, so the stack holds the node between them; then it is empty, and the robot turns.
  o.kindOptions<NbvTreeOptions>().execute_zero_utility = false;
  o.execution.backtrack_depth = 1;
  ExplorationPlanner planner(o, 3);
  auto motion = after_first(planner);
  const Eigen::Vector3d middle = motion->path[1].position;
  std::vector<MotionKind> kinds;
  for (int k = 0; k < 2; ++k) {
    const auto end = motion->trajectory.samples().back();
    motion = planner.step(without, {end.position, end.yaw, end.time}, 100);
    ASSERT_TRUE(motion.has_value());
    kinds.push_back(motion->kind);
    if (k == 0) {
      EXPECT_TRUE(motion->path.back().position.isApprox(middle));
    }
  }
  EXPECT_EQ(kinds, (std::vector<MotionKind>{MotionKind::Backtrack, MotionKind::Turn}));
}

TEST(ExplorationPlanner, TheNbvTreeCanPlanOnTheGroundTruthAsItsCompletions) {
  // The release's oracle map under any gain: the snapshot is the oracle kind's.
  ExplorationPlannerOptions o = benchOptions();
  o.completions = "ground_truth";
  ExplorationPlanner planner(o, 5);
  ASSERT_TRUE(planner.plansOnGroundTruth());
  ASSERT_TRUE(planner.step(view(), {bench().world.start, 0.0, 0.0}, 300).has_value());
  const auto* map = planner.planningMap();
  size_t predicted = 0;
  for (size_t i = 0; i < map->size(); i += 97) {
    const auto v = map->voxelAt(i);
    EXPECT_EQ(scx::planners::codeState(map->code(i)) == scx::core::VoxelState::Occupied, bench().truth.occupied(v));
    if (bench().map->query(v).source != scx::core::Source::Measured && bench().truth.observable(v)) {
      EXPECT_EQ(scx::planners::codeSource(map->code(i)), scx::core::Source::Predicted);
      ++predicted;
    }
  }
  EXPECT_GT(predicted, 100u);
  MapView no_truth = view();
  no_truth.ground_truth = nullptr;
  try {
    ExplorationPlanner(o, 5).step(no_truth, {bench().world.start, 0.0, 0.0}, 0);
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()), "planner.completions: 'ground_truth' needs the ground truth in the map view");
  }
  EXPECT_FALSE(ExplorationPlanner(benchOptions(), 5).plansOnGroundTruth());
}

TEST(ExplorationPlanner, OraclePlansOnTheGroundTruth) {
  ExplorationPlannerOptions o = benchOptions();
  o.kind = "oracle";
  // The kind changes no other setting: it refuses those it cannot plan with, naming both keys.
  try {
    ExplorationPlanner refused(o, 5);
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "planner.kind: 'oracle' needs planner.gain.kind: sc (the observable voxels not yet "
              "measured), not 'hybrid'");
  }
  o.gain.kind = "sc";
  o.collision.mode = "conservative";
  EXPECT_THROW(ExplorationPlanner(o, 5), scx::Error);
  o.collision.mode = "optimistic";
  ExplorationPlanner planner(o, 5);
  auto motion = planner.step(view(), {bench().world.start, 0.0, 0.0}, 300);
  ASSERT_TRUE(motion.has_value());
  EXPECT_EQ(motion->kind, MotionKind::Explore);
  // The oracle's map: true occupancy; measured voxels are the hierarchical map's.
  const auto* map = planner.planningMap();
  size_t checked = 0;
  for (size_t i = 0; i < map->size(); i += 97) {
    const auto v = map->voxelAt(i);
    const bool measured = bench().map->query(v).source == scx::core::Source::Measured;
    const auto source = scx::planners::codeSource(map->code(i));
    if (measured) {
      EXPECT_EQ(source, scx::core::Source::Measured);
    } else if (bench().truth.observable(v)) {
      EXPECT_EQ(source, scx::core::Source::Predicted);
    }
    EXPECT_EQ(scx::planners::codeState(map->code(i)) == scx::core::VoxelState::Occupied, bench().truth.occupied(v));
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  MapView no_truth = view();
  no_truth.ground_truth = nullptr;
  EXPECT_THROW(ExplorationPlanner(o, 5).step(no_truth, {bench().world.start, 0.0, 0.0}, 0), scx::Error);
}

TEST(ExplorationPlanner, ExploresTheDefaultWorldWithoutTouchingIt) {
  // A small mission loop: render, integrate, plan, fly (the trajectory's samples, teleporting).
  const auto& b = bench();
  const scx::sim::RayScene scene(b.world);
  const scx::sim::DepthCamera camera(scene, scx::sim::DepthCameraOptions{});
  scx::maps::TsdfLayer measured(0.08, scx::maps::TsdfLayerOptions{});
  scx::maps::ScLayer sc(0.08);
  const scx::maps::HierarchicalMap map(scx::maps::MapVariant::Confidence, 0.1, &measured, &sc);
  MapView v;
  v.map = &map;
  v.esdf = &measured.esdf();
  ExplorationPlanner planner(benchOptions(), 7);
  scx::planners::RobotState state{b.world.start, 0.0, 0.0};
  const auto observed = [&] {
    size_t n = 0;
    for (const auto& [index, block] : measured.tsdf().blocks())
      for (int i = 0; i < scx::maps::kBlockVoxels; ++i) n += block->voxel(i).weight > 0.0f;
    return n;
  };
  int explored = 0;
  size_t first = 0;
  double closest = INFINITY;
  for (int k = 0; k < 12; ++k) {
    measured.integrate(camera.render(scx::core::cameraPose(state.position, state.yaw), state.time));
    if (k == 0) first = observed();
    ++v.revision;
    auto motion = planner.step(v, state, 150);
    ASSERT_TRUE(motion.has_value());  // teleporting to the end: every step reaches its target
    explored += motion->kind == MotionKind::Explore;
    for (const auto& s : motion->trajectory.samples()) {
      // Distance to the true geometry, from the ground-truth voxels around the sample.
      const scx::core::VoxelIndex c = scx::core::voxelIndex(s.position, 0.08);
      for (int dz = -8; dz <= 8; ++dz)
        for (int dy = -8; dy <= 8; ++dy)
          for (int dx = -8; dx <= 8; ++dx) {
            const scx::core::VoxelIndex g = c + scx::core::VoxelIndex(dx, dy, dz);
            if (b.truth.occupied(g)) closest = std::min(closest, (scx::core::voxelCenter(g, 0.08) - s.position).norm());
          }
    }
    const auto end = motion->trajectory.samples().back();
    state = {end.position, end.yaw, end.time};
  }
  RecordProperty("explore_motions", explored);
  RecordProperty("observed_growth", std::to_string(static_cast<double>(observed()) / static_cast<double>(first)));
  RecordProperty("closest_to_geometry_m", std::to_string(closest));
  EXPECT_GE(explored, 6);
  EXPECT_GT(observed(), 2 * first);
  EXPECT_GT(closest, 0.25);  // the 0.35 m sphere, less the half diagonal of a voxel and TSDF error
}
