// The NBV tree's refresh reuses a node's cast and segment check while nothing they read changed
// (nbv_tree_search.h): a change no node's rays or spheres reach leaves the tree unevaluated, one in a
// node's view re-evaluates it, the robot's clearing sphere re-checks the segments it reaches; and
// after random map edits, robot moves, expansions and root moves every refresh leaves the tree as
// refreshing every node within update_range from scratch does (same nodes pruned, gains and yaws
// bit for bit).
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "../../planners/src/nbv_tree_search.h"
#include "benchmark_map.h"
#include "room_map.h"
#include "scx/core/rng.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/gain.h"
#include "scx/planners/ompl_space.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::CollisionOptions;
using scx::planners::GainOptions;
using scx::planners::NbvTreeOptions;
using scx::planners::PlanningMap;
using scx::planners::TreeNode;

namespace {

CollisionOptions collisionOptions(const std::string& mode, const std::string& check) {
  CollisionOptions o;
  o.mode = mode;
  o.check = check;
  return o;
}

// A planner on the map, and a checker and a gain evaluator of the same options for the reference.
struct Rig {
  Rig(const PlanningMap& map, const GainOptions& g, const CollisionOptions& c, const NbvTreeOptions& o)
      : checker(map, c),
        gain(map, g),
        reference_checker(map, c),
        reference_gain(map, g),
        rng(3),
        si(scx::planners::makeSpaceInformation(map.bounds(), rng, checker)),
        nbv(si, checker, o, gain, limits, rng, "planner.tree") {
    nbv.setup();
  }
  void moveRobot(const Eigen::Vector3d& p) {
    checker.setRobotPosition(p);
    reference_checker.setRobotPosition(p);
  }
  unsigned motionChecks() const {
    return si->getMotionValidator()->getValidMotionCount() + si->getMotionValidator()->getInvalidMotionCount();
  }
  scx::planners::CollisionChecker checker;
  scx::planners::GainEvaluator gain;
  scx::planners::CollisionChecker reference_checker;
  scx::planners::GainEvaluator reference_gain;
  scx::core::Rng rng;
  ompl::base::SpaceInformationPtr si;
  scx::dynamics::RampLimits limits;
  scx::planners::NbvTreeSearch nbv;
};

// Refreshes the rig's tree at `robot` and expects it to be what refreshing every node within
// update_range from scratch makes of it: parents before children, a node whose segment is not valid
// goes with its subtree, every other gets the yaw-optimised gain with ties facing from its parent.
// Returns the rays the refresh cast and those the reference cast.
std::pair<size_t, size_t> refreshAndCompare(Rig& rig, const Eigen::Vector3d& robot, const std::string& what) {
  const scx::planners::NbvTree& tree = rig.nbv.tree();
  std::map<int, TreeNode> before;
  for (int id : tree.ids()) before[id] = tree.node(id);
  const double range = rig.nbv.options().update_range;
  std::set<int> removed;
  std::map<int, scx::planners::ViewGain> views;
  const size_t reference_rays = rig.reference_gain.rayCaster().raysCast();
  std::vector<int> order{tree.root()};
  for (size_t i = 0; i < order.size(); ++i) {
    const int id = order[i];
    const TreeNode& n = before.at(id);
    if (id != tree.root() && (n.position - robot).norm() <= range) {
      const TreeNode& parent = before.at(n.parent);
      if (!rig.reference_checker.isMotionValid(parent.position, n.position)) {
        removed.insert(id);
        continue;
      }
      const Eigen::Vector3d d = n.position - parent.position;
      views[id] = rig.reference_gain.evaluate(n.position, std::atan2(d.y(), d.x()));
    }
    order.insert(order.end(), n.children.begin(), n.children.end());
  }
  std::set<int> expected_alive(order.begin(), order.end());
  for (int id : removed) expected_alive.erase(id);

  const size_t rays = rig.gain.rayCaster().raysCast();
  rig.nbv.refresh(robot);
  const std::vector<int> ids = tree.ids();
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()), expected_alive) << what;
  for (int id : ids) {
    if (!before.count(id)) continue;
    const auto view = views.find(id);
    const double gain = view != views.end() ? view->second.gain : before.at(id).gain;
    const double yaw = view != views.end() ? view->second.yaw : before.at(id).yaw;
    EXPECT_EQ(tree.node(id).gain, gain) << what << " node " << id;
    EXPECT_EQ(tree.node(id).yaw, yaw) << what << " node " << id;
  }
  return {rig.gain.rayCaster().raysCast() - rays, rig.reference_gain.rayCaster().raysCast() - reference_rays};
}

}  // namespace

TEST(NbvRefresh, OnlyTheNodesWhoseViewOrSegmentChangedAreEvaluatedAgain) {
  PlanningMap map = scx::test::roomMap();
  // Seeing 2 m far, the nodes (x > 3.6) see nothing of the closet.
  GainOptions g;
  g.ray_casting.range = 2.0;
  Rig rig(map, scx::test::fittedGain(g), collisionOptions("optimistic", "centre"), NbvTreeOptions{});
  rig.nbv.params().setParam("sampling_bounds_min", "3.6 0.4 0.4");
  rig.nbv.params().setParam("sampling_bounds_max", "5.6 3.6 2.0");
  const Eigen::Vector3d robot(4.0, 2.0, 1.2);
  rig.moveRobot(robot);
  rig.nbv.reset({robot, 0.0});
  rig.nbv.expand(600);
  ASSERT_GT(rig.nbv.tree().size(), 10u);
  const auto& caster = rig.gain.rayCaster();
  const auto unevaluated = [&](const std::string& what) {
    const size_t rays = caster.raysCast();
    const unsigned checks = rig.motionChecks();
    refreshAndCompare(rig, robot, what);
    EXPECT_EQ(caster.raysCast(), rays) << what;
    EXPECT_EQ(rig.motionChecks(), checks) << what;
  };
  // Nothing changed since the nodes were added.
  unevaluated("unchanged");
  // In the closet, out of sight: anything goes there.
  scx::core::Rng edits(2);
  for (int k = 0; k < 2000; ++k)
    scx::test::setRandomly(map, {edits.uniformInt(2, 21), edits.uniformInt(2, 47), edits.uniformInt(2, 27)}, edits);
  unevaluated("closet edited");

  // Predicted voxels in a corner of the room: the nodes that see them are cast again, and only they.
  scx::test::fill(map, {68, 4, 8}, {71, 7, 11}, VoxelState::Free, Source::Predicted, 0.3f);
  const auto [rays, reference] = refreshAndCompare(rig, robot, "corner");
  EXPECT_GT(rays, 0u);
  EXPECT_LT(rays, reference);

  // The robot's clearing sphere: in the unknown corner unknown space is free near the robot only,
  // so the segments it reached then or reaches now are checked again, and no others.
  const unsigned checks = rig.motionChecks();
  refreshAndCompare(rig, robot, "again");
  EXPECT_EQ(rig.motionChecks(), checks);
  rig.moveRobot({5.4, 3.4, 1.2});
  refreshAndCompare(rig, robot, "robot in the unknown corner");
  EXPECT_GT(rig.motionChecks(), checks);
  EXPECT_LT(rig.motionChecks() - checks, rig.nbv.tree().size());
}

TEST(NbvRefresh, ARefreshReusingWhatItCanIsARefreshFromScratch) {
  struct Case {
    const char* gain;
    const char* ray_casting;
    const char* collision;
    const char* check;
    double update_range;
  };
  for (const Case& c : {Case{"hybrid", "blocking", "optimistic", "centre", 10.0},
                        Case{"sc", "non_blocking", "optimistic", "sphere", 3.0},
                        Case{"conf", "blocking", "conservative", "centre", 4.0},
                        Case{"exp", "blocking", "conservative", "sphere", 10.0},
                        // Worth something on the table's top only: most views tie, and face from the parent.
                        Case{"occ", "blocking", "optimistic", "centre", 10.0}}) {
    const std::string what = std::string(c.gain) + "/" + c.ray_casting + "/" + c.collision + "/" + c.check;
    PlanningMap map = scx::test::roomMap();
    NbvTreeOptions o;
    o.update_range = c.update_range;
    Rig rig(map, scx::test::fittedGain(c.gain, c.ray_casting), collisionOptions(c.collision, c.check), o);
    scx::core::Rng rng(17);
    const auto freePoint = [&] {
      for (;;) {
        const Eigen::Vector3d p(rng.uniform(0.4, 5.6), rng.uniform(0.4, 3.6), rng.uniform(0.4, 2.0));
        if (rig.checker.isValid(p)) return p;
      }
    };
    Eigen::Vector3d robot(3.0, 2.0, 1.2);
    rig.moveRobot(robot);
    rig.nbv.reset({robot, 0.0});
    size_t rays = 0, reference_rays = 0;
    for (int round = 0; round < 10; ++round) {
      rig.nbv.expand(60);
      // Map edits (none in some rounds), a robot that stays, moves a little or elsewhere.
      if (round % 4 != 3) scx::test::editRandomly(map, rng, 1 + round % 3);
      if (round % 3 == 1) robot += Eigen::Vector3d(0.3, -0.2, 0.0);
      if (round % 3 == 2) robot = freePoint();
      rig.moveRobot(robot);
      const auto [refreshed, reference] = refreshAndCompare(rig, robot, what + " round " + std::to_string(round));
      rays += refreshed;
      reference_rays += reference;
      // The root moves, from a moving state on the way to a child or to the best child.
      if (round % 2 == 0 && !rig.nbv.tree().node(rig.nbv.tree().root()).children.empty()) {
        const TreeNode& root = rig.nbv.tree().node(rig.nbv.tree().root());
        const TreeNode& child = rig.nbv.tree().node(root.children.front());
        scx::dynamics::TrajectoryPoint at =
            scx::dynamics::TrajectoryPoint::atRest(0.0, 0.5 * (root.position + child.position), root.yaw);
        at.velocity = (child.position - root.position).normalized() * 0.5;
        rig.nbv.rootAt(at);
      }
      rig.nbv.advanceRoot();
    }
    // Casts were reused, and not all of them.
    EXPECT_GT(rays, 0u) << what;
    EXPECT_LT(rays, reference_rays) << what;
  }
}
