// The NBV planner's Active3D behaviours on hand-made maps: cropping an extension in front of a wall
// (at its analytic place), flying the best child even when no child is worth anything, the space's
// motion validator reporting the last valid check point before a wall, and the segment costs of
// both models (from rest, or from v_max along the segment before).
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "../../planners/src/nbv_tree_search.h"
#include "benchmark_map.h"
#include "scx/core/rng.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/gain.h"
#include "scx/planners/ompl_space.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::NbvTreeOptions;
using scx::planners::PlanningMap;

namespace {

constexpr double kVoxel = 0.08;

// Measured free over 6 x 3 x 2 m, with a wall of measured occupied voxels at x in [4.0, 4.08)
// (centres at 4.04) when `wall` is set; no ESDF, so that the sphere's voxels decide.
PlanningMap wallMap(bool wall) {
  scx::planners::PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {6.0, 3.0, 2.0};
  PlanningMap map(b, kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    const bool occupied = wall && v.x() == 50;
    map.set(v, occupied ? VoxelState::Occupied : VoxelState::Free, Source::Measured, occupied ? 1.0f : 0.0f);
  }
  return map;
}

struct Planner {
  Planner(const PlanningMap& map, const NbvTreeOptions& options)
      : checker(map, {{}, "conservative", 0.35, 1.0, 0.1}),
        gain(map, scx::test::fittedGain()),
        rng(3),
        si(scx::planners::makeSpaceInformation(map.bounds(), rng, checker)),
        nbv(si, checker, options, gain, limits, rng, "planner.tree") {
    nbv.setup();
  }
  // A tree planted at `start` after `attempts` sampling attempts.
  void grow(const Eigen::Vector3d& start, int attempts) {
    checker.setRobotPosition(start);
    nbv.reset({start, 0.0});
    nbv.expand(attempts);
  }
  scx::planners::CollisionChecker checker;
  scx::planners::GainEvaluator gain;
  scx::core::Rng rng;
  ompl::base::SpaceInformationPtr si;
  scx::dynamics::RampLimits limits;
  scx::planners::NbvTreeSearch nbv;
};

}  // namespace

TEST(NbvTreeSearch, CroppingCutsABlockedExtensionBackByTheMarginBeforeTheFirstBlockedPoint) {
  const PlanningMap map = wallMap(true);
  NbvTreeOptions o;
  Planner p(map, o);
  // On y = 1.48, z = 1.0 (voxel centres) the 0.35-m sphere is blocked from x = 3.69 on. From
  // x = 1.5 to 4.5, 30 check points 0.1 m apart: the first blocked one is x = 3.7, 2.2 m along.
  const Eigen::Vector3d from(1.5, 1.48, 1.0), to(4.5, 1.48, 1.0);
  const std::optional<Eigen::Vector3d> kept = p.nbv.cropped(from, to);
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(kept->isApprox(Eigen::Vector3d(1.5 + 2.2 - o.crop_margin, 1.48, 1.0), 1e-9)) << kept->transpose();
  // A free motion keeps its end; one that is blocked within crop_margin + crop_min_length is dropped.
  EXPECT_TRUE(p.nbv.cropped(from, {3.0, 1.48, 1.0})->isApprox(Eigen::Vector3d(3.0, 1.48, 1.0)));
  EXPECT_FALSE(p.nbv.cropped({3.0, 1.48, 1.0}, to).has_value());  // blocked 0.7 m along: 0.4 m would stay
  // Without cropping, the sampled extensions into the wall are dropped whole: fewer nodes come of
  // the same draws, none of them beyond the wall.
  o.crop_segments = false;
  Planner uncropped(map, o);
  Planner cropping(map, NbvTreeOptions{});
  for (Planner* q : {&uncropped, &cropping}) {
    q->grow(from, 100);
    for (int id : q->nbv.tree().ids()) EXPECT_LT(q->nbv.tree().node(id).position.x(), 3.69);
  }
  EXPECT_GT(cropping.nbv.tree().size(), uncropped.nbv.tree().size());
}

TEST(NbvTreeSearch, TheBestChildIsFlownAtZeroUtilityOnlyWhenAsked) {
  // Everything is measured: every gain, so every utility, is 0.
  const PlanningMap map = wallMap(false);
  for (const bool execute : {true, false}) {
    NbvTreeOptions o;
    o.execute_zero_utility = execute;
    Planner p(map, o);
    p.grow({1.5, 1.48, 1.0}, 200);
    const int root = p.nbv.tree().root();
    ASSERT_FALSE(p.nbv.tree().node(root).children.empty());
    const int best = p.nbv.advanceRoot();
    if (execute) {
      ASSERT_NE(best, -1);
      EXPECT_EQ(p.nbv.tree().node(best).utility, 0.0);
      EXPECT_EQ(p.nbv.tree().root(), best);
    } else {
      EXPECT_EQ(best, -1);
      EXPECT_EQ(p.nbv.tree().root(), root);
    }
  }
}

TEST(NbvTreeSearch, TheSpacesMotionValidatorReportsTheLastValidCheckPoint) {
  // The wall above: from x = 1.5 to 4.5, check point 22 of 30 (x = 3.7) is the first blocked one.
  const PlanningMap map = wallMap(true);
  Planner p(map, NbvTreeOptions{});
  ompl::base::ScopedState<> from(p.si), to(p.si), last(p.si);
  scx::planners::setState(from.get(), {1.5, 1.48, 1.0}, 0.0);
  scx::planners::setState(to.get(), {4.5, 1.48, 1.0}, 0.0);
  std::pair<ompl::base::State*, double> last_valid{last.get(), -1.0};
  EXPECT_FALSE(p.si->getMotionValidator()->checkMotion(from.get(), to.get(), last_valid));
  EXPECT_DOUBLE_EQ(last_valid.second, 21.0 / 30.0);
  EXPECT_NEAR(scx::planners::statePosition(last.get()).x(), 1.5 + 3.0 * 21.0 / 30.0, 1e-9);
  // Blocked at the start: the start is the last valid state.
  scx::planners::setState(from.get(), {3.8, 1.48, 1.0}, 0.0);
  EXPECT_FALSE(p.si->getMotionValidator()->checkMotion(from.get(), to.get(), last_valid));
  EXPECT_EQ(last_valid.second, 0.0);
  scx::planners::setState(to.get(), {3.0, 1.48, 1.0}, 0.0);
  scx::planners::setState(from.get(), {1.5, 1.48, 1.0}, 0.0);
  EXPECT_TRUE(p.si->getMotionValidator()->checkMotion(from.get(), to.get(), last_valid));
}

TEST(NbvTreeSearch, SegmentCostsAreFlightTimesFromRestOrFromTheSegmentBefore) {
  // Going on at v_max costs less than turning, and turning back most (1.5 m, yaw unchanged):
  // 1 s cruising and 1 s braking; the 2.5-s ramp, the velocity across braked meanwhile; 1 s
  // braking (0.5 m beyond), then the 2-m ramp back.
  const scx::dynamics::RampLimits limits;
  const auto from = [](const Eigen::Vector3d& v) {
    scx::dynamics::TrajectoryPoint at = scx::dynamics::TrajectoryPoint::atRest(0.0, Eigen::Vector3d::Zero(), 0.0);
    at.velocity = v;
    return at;
  };
  const scx::dynamics::Waypoint ahead{{1.5, 0.0, 0.0}, 0.0};
  EXPECT_NEAR(scx::dynamics::segmentTime(from({1, 0, 0}), ahead, limits), 2.0, 1e-12);
  EXPECT_NEAR(scx::dynamics::segmentTime(from({0, 1, 0}), ahead, limits), 2.5, 1e-12);
  EXPECT_NEAR(scx::dynamics::segmentTime(from({-1, 0, 0}), ahead, limits), 3.0 + 1.0, 1e-12);

  // Every segment of a grown tree costs its time from rest (ramp), or (continuous) from v_max along
  // its parent's segment, from rest for the root's.
  const PlanningMap map = wallMap(false);
  for (const char* model : {"ramp", "continuous"}) {
    NbvTreeOptions o;
    o.segment_cost = model;
    Planner p(map, o);
    const Eigen::Vector3d start(1.5, 1.48, 1.0);
    p.grow(start, 300);
    p.nbv.refresh(start);
    const auto& tree = p.nbv.tree();
    int grandchildren = 0;
    for (int id : tree.ids()) {
      if (id == tree.root()) continue;
      const scx::planners::TreeNode& n = tree.node(id);
      const scx::planners::TreeNode& parent = tree.node(n.parent);
      const scx::dynamics::Waypoint to{n.position, n.yaw};
      double expected = scx::dynamics::segmentTime({parent.position, parent.yaw}, to, limits);
      if (std::string(model) == "continuous" && n.parent != tree.root()) {
        scx::dynamics::TrajectoryPoint at =
            from((parent.position - tree.node(parent.parent).position).normalized() * limits.v_max);
        at.position = parent.position;
        at.yaw = parent.yaw;
        expected = scx::dynamics::segmentTime(at, to, limits);
        ++grandchildren;
      }
      EXPECT_DOUBLE_EQ(n.cost, expected) << model << " node " << id;
    }
    if (std::string(model) == "continuous") {
      EXPECT_GT(grandchildren, 10);
    }
  }
}
