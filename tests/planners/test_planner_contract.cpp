// The contract every registered planner kind must pass, written once and run over the registry (as
// OMPL's PlannerTest does for its planners): a new kind is covered without editing this file.
//   - the same (map, state, seed, budget) gives the same result
//   - never a path in collision under conservative checking (or the kind's only mode)
//   - no target once a closed room is fully measured
//   - the budget is respected (the strategy spends at most what it is given, in its own unit)
//   - a target is reachable by the trajectory back-end (the trajectory ends there, every sample valid)
//   - its parameters are listed (every key of its options section), each can be set to its own
//     value, and a bad value is refused by name without changing anything
// Each kind runs with the first settings of gain, ray casting and collision mode its registry entry
// accepts, conservative first.
#include <cmath>

#include <gtest/gtest.h>

#include "benchmark_map.h"
#include "scx/core/error.h"
#include "scx/planners/exploration_planner.h"

using scx::planners::ExplorationPlanner;
using scx::planners::ExplorationPlannerOptions;
using scx::planners::MapView;
using scx::planners::MotionKind;

namespace {

const scx::test::BenchmarkMap& bench() { return scx::test::sharedBenchmarkMap(); }

MapView benchView(uint64_t revision = 1) {
  MapView v;
  v.map = bench().map.get();
  v.esdf = &bench().measured->esdf();
  v.ground_truth = &bench().truth;
  v.revision = revision;
  return v;
}

ExplorationPlannerOptions contractOptions(const std::string& kind, const scx::planners::PlanningBounds& bounds) {
  for (const char* collision : {"conservative", "optimistic"})
    for (const std::string& gain : scx::planners::gainKinds())
      for (const std::string& rays : scx::planners::rayCastingModes()) {
        ExplorationPlannerOptions o;
        o.kind = kind;
        o.bounds = bounds;
        o.gain.kind = gain;
        o.gain.ray_casting.mode = rays;
        o.collision.mode = collision;
        o.gain = scx::test::fittedGain(o.gain);
        try {
          o.validate("planner");
          return o;
        } catch (const scx::Error&) {
        }
      }
  ADD_FAILURE() << kind << " accepts no combination of gain, ray casting and collision mode";
  return {};
}

class PlannerContract : public testing::TestWithParam<std::string> {
 protected:
  ExplorationPlannerOptions options() const { return contractOptions(GetParam(), bench().bounds); }
};

// A closed room of 4 x 3 x 2.4 m whose every voxel is measured: free inside, occupied walls, floor,
// ceiling and everything beyond them.
class MeasuredRoom final : public scx::maps::MeasuredLayer {
 public:
  static constexpr double kVoxel = 0.1;
  std::string kind() const override { return "room"; }
  double voxelSize() const override { return kVoxel; }
  void integrate(const scx::core::DepthFrame&) override {}
  scx::core::VoxelState state(const scx::core::VoxelIndex& v) const override {
    return inside(v) ? scx::core::VoxelState::Free : scx::core::VoxelState::Occupied;
  }
  void save(const std::string&) const override {}
  static bool inside(const scx::core::VoxelIndex& v) {
    return v.x() >= 1 && v.x() <= 40 && v.y() >= 1 && v.y() <= 30 && v.z() >= 1 && v.z() <= 24;
  }
};

}  // namespace

TEST_P(PlannerContract, SameResultForTheSameMapStateSeedAndBudget) {
  const auto run = [&] {
    ExplorationPlanner planner(options(), 42);
    std::vector<Eigen::Vector3d> targets;
    scx::planners::RobotState state{bench().world.start, 0.3, 0.0};
    for (int k = 0; k < 3; ++k) {
      auto motion = planner.step(benchView(), state, planner.budget(2.0));
      EXPECT_TRUE(motion.has_value());
      if (!motion) break;
      for (const auto& w : motion->path) targets.push_back(w.position);
      const auto end = motion->trajectory.samples().back();
      state = {end.position, end.yaw, end.time};
    }
    return std::make_pair(targets, planner.strategy()->data().candidates.size());
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.first.size(), b.first.size());
  for (size_t i = 0; i < a.first.size(); ++i) EXPECT_EQ(a.first[i], b.first[i]) << i;
  EXPECT_EQ(a.second, b.second);
}

TEST_P(PlannerContract, NeverAPathInCollision) {
  ExplorationPlanner planner(options(), 3);
  scx::planners::RobotState state{bench().world.start, 0.0, 0.0};
  const double radius = planner.options().collision.radius;
  int explored = 0;
  for (int k = 0; k < 8; ++k) {
    auto motion = planner.step(benchView(), state, planner.budget(2.0));
    ASSERT_TRUE(motion.has_value());  // teleported to the end, the robot has always reached its target
    explored += motion->kind == MotionKind::Explore;
    const auto* checker = planner.collisionChecker();
    for (size_t i = 1; i < motion->path.size(); ++i)
      EXPECT_TRUE(checker->isMotionValid(motion->path[i - 1].position, motion->path[i].position))
          << GetParam() << " step " << k << " segment " << i;
    // Against the true geometry: no occupied voxel centre within the radius less a voxel.
    for (const auto& s : motion->trajectory.samples()) {
      const scx::core::VoxelIndex c = scx::core::voxelIndex(s.position, 0.08);
      for (int dz = -4; dz <= 4; ++dz)
        for (int dy = -4; dy <= 4; ++dy)
          for (int dx = -4; dx <= 4; ++dx) {
            const scx::core::VoxelIndex g = c + scx::core::VoxelIndex(dx, dy, dz);
            if (bench().truth.occupied(g)) {
              EXPECT_GT((scx::core::voxelCenter(g, 0.08) - s.position).norm(), radius - 0.08) << GetParam();
            }
          }
    }
    const auto end = motion->trajectory.samples().back();
    state = {end.position, end.yaw, end.time};
  }
  EXPECT_GE(explored, 1) << GetParam();
}

TEST_P(PlannerContract, NothingIsWorthVisitingOnceAClosedRoomIsFullyMeasured) {
  MeasuredRoom room;
  const scx::maps::HierarchicalMap map(scx::maps::MapVariant::Measured, 0.1, &room, nullptr);
  scx::core::GroundTruthGrid truth(MeasuredRoom::kVoxel, {-2, -2, -2}, {46, 36, 30});
  for (size_t i = 0; i < truth.size(); ++i)
    if (!MeasuredRoom::inside(truth.voxelAt(i))) truth.setLabel(truth.voxelAt(i), 1);
  const Eigen::Vector3d start(2.0, 1.5, 1.2);
  truth.computeObservable(start);
  scx::planners::PlanningBounds bounds;
  bounds.min = Eigen::Vector3d(0, 0, 0);
  bounds.max = Eigen::Vector3d(4.2, 3.2, 2.6);
  ExplorationPlanner planner(contractOptions(GetParam(), bounds), 1);
  MapView view;
  view.map = &map;
  view.ground_truth = &truth;
  view.revision = 1;
  scx::planners::RobotState state{start, 0.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    auto motion = planner.step(view, state, planner.budget(5.0));
    ASSERT_TRUE(motion.has_value());
    // Recovery, or (the NBV tree flying its best child as Active3D does) a target worth nothing.
    if (motion->kind == MotionKind::Explore) {
      EXPECT_EQ(motion->gain, 0.0) << GetParam() << " step " << k;
      EXPECT_EQ(motion->utility, 0.0) << GetParam() << " step " << k;
    }
    const auto end = motion->trajectory.samples().back();
    state = {end.position, end.yaw, end.time};
  }
}

TEST_P(PlannerContract, TheBudgetIsRespected) {
  ExplorationPlanner planner(options(), 9);
  // The grant is the rate of the kind's unit, fractions carried over.
  int granted = 0;
  for (int i = 0; i < 50; ++i) granted += planner.budget(0.1);
  EXPECT_NEAR(granted, 5.0 * planner.entry().budget_rate(planner.options().kindOptions()), 1.0);
  scx::planners::RobotState state{bench().world.start, 0.0, 0.0};
  size_t before = 0;
  for (int budget : {0, 7, 30, 1}) {
    planner.step(benchView(), state, budget);
    const size_t spent = planner.strategy()->spent();
    EXPECT_LE(spent - before, static_cast<size_t>(budget)) << GetParam();
    before = spent;
    state.time += 0.2;
  }
}

TEST_P(PlannerContract, ATargetIsReachableByTheTrajectoryBackend) {
  ExplorationPlanner planner(options(), 11);
  scx::planners::RobotState state{bench().world.start, 0.0, 0.0};
  int explored = 0;
  for (int k = 0; k < 6; ++k) {
    auto motion = planner.step(benchView(), state, planner.budget(2.0));
    ASSERT_TRUE(motion.has_value());
    explored += motion->kind == MotionKind::Explore;
    const auto& samples = motion->trajectory.samples();
    ASSERT_FALSE(samples.empty());
    EXPECT_LT((samples.back().position - motion->path.back().position).norm(), 1e-6) << GetParam();
    EXPECT_LT(std::abs(scx::dynamics::angleDifference(samples.back().yaw, motion->path.back().yaw)), 1e-6);
    for (const auto& s : samples) EXPECT_TRUE(planner.collisionChecker()->isValid(s.position)) << GetParam();
    state = {samples.back().position, samples.back().yaw, samples.back().time};
  }
  EXPECT_GE(explored, 1) << GetParam();
}

TEST_P(PlannerContract, ParametersAreListedSetAndRefusedByName) {
  ExplorationPlanner planner(options(), 5);
  planner.step(benchView(), {bench().world.start, 0.0, 0.0}, 0);
  auto& strategy = *planner.strategy();
  const auto listed = strategy.parameters();
  ASSERT_FALSE(listed.empty()) << GetParam();
  // Every key of the kind's options section is a parameter.
  const std::string section = std::string(scx::planners::plannerSection(GetParam())) + ".";
  for (const auto& info : scx::core::describeOptions(options())) {
    if (info.key.rfind(section, 0) != 0) continue;
    EXPECT_TRUE(listed.count(info.key.substr(section.size()))) << GetParam() << " does not list " << info.key;
  }
  for (const auto& [name, value] : listed) {
    EXPECT_NO_THROW(strategy.setParameter(name, value)) << GetParam() << " " << name << "=" << value;
    try {
      strategy.setParameter(name, ".nan");
      ADD_FAILURE() << GetParam() << " accepted " << name << "=.nan";
    } catch (const scx::Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_EQ(strategy.parameters(), listed) << GetParam() << ": a refused " << name << " changed the parameters";
  }
  EXPECT_THROW(strategy.setParameter("no_such_parameter", "1"), scx::Error);
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerContract, testing::ValuesIn(scx::planners::plannerKinds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
