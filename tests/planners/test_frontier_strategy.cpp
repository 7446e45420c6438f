// The frontier planner's parts against exact answers: the open ATSP solver against brute force, A*
// paths around a wall, frontier voxels and clusters against their definition (both definitions),
// incremental clustering against a rebuild, and greedy, tour and rate ordering.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "../../planners/src/atsp.h"
#include "../../planners/src/frontier_strategy.h"
#include "../../planners/src/grid_path.h"
#include "benchmark_map.h"
#include "scx/planners/exploration_planner.h"
#include "scx/planners/ompl_space.h"

using scx::core::Source;
using scx::core::VoxelState;
using scx::planners::FrontierStrategy;
using scx::planners::PlanningMap;

namespace {

constexpr double kVoxel = 0.1;
// Bounds on the open ATSP heuristic's gaps to the optimum, a little above those it reaches at seed 3
// (TheHeuristicStaysNearTheExactOptimum).
constexpr double kMeanGap = 0.005, kWorstGap = 0.05;

PlanningMap box(VoxelState state, Source source) {
  scx::planners::PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {6.0, 4.0, 2.4};
  PlanningMap map(b, kVoxel);
  for (size_t i = 0; i < map.size(); ++i) map.set(map.voxelAt(i), state, source, 0.5f);
  return map;
}

std::vector<std::vector<double>> randomMatrix(int n, scx::core::Rng& rng) {
  std::vector<std::vector<double>> c(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), 0.0));
  for (auto& row : c)
    for (double& v : row) v = rng.uniform(1.0, 10.0);
  return c;
}

// Everything a FrontierStrategy needs, on one map.
struct Rig {
  explicit Rig(const PlanningMap& m, const std::string& definition = "measured", const std::string& ordering = "greedy",
               const std::string& collision_mode = "conservative")
      : map(m), checker(map, collision(collision_mode)), rng(7) {
    options.bounds = map.bounds();
    options.collision = collision(collision_mode);
    options.kind = "frontier";
    options.kindOptions<scx::planners::FrontierOptions>().definition = definition;
    options.kindOptions<scx::planners::FrontierOptions>().ordering = ordering;
    options.gain = scx::test::fittedGain(options.gain);
    options.gain.ray_casting.ray_spacing = 1.0;
    gain = std::make_unique<scx::planners::GainEvaluator>(map, options.gain);
    si = scx::planners::makeSpaceInformation(map.bounds(), rng, checker);
    planner = std::make_unique<FrontierStrategy>(scx::planners::StrategyContext{
        options, options.kindOptions(), map, checker, *gain, rng, si, "planner.frontier"});
  }
  static scx::planners::CollisionOptions collision(const std::string& mode) {
    scx::planners::CollisionOptions o;
    o.mode = mode;
    o.radius = 0.3;
    o.clearing_radius = 0.5;
    o.motion_resolution = 0.1;
    return o;
  }

  const PlanningMap& map;
  scx::planners::ExplorationPlannerOptions options;
  scx::planners::CollisionChecker checker;
  scx::core::Rng rng;
  std::unique_ptr<scx::planners::GainEvaluator> gain;
  ompl::base::SpaceInformationPtr si;
  std::unique_ptr<FrontierStrategy> planner;
};

// Measured free; two unknown pockets in the free space, near and far, of `near` and `far` voxels a
// side; the walls of the box measured occupied.
PlanningMap twoPockets(int near = 4, int far = 4) {
  PlanningMap map = box(VoxelState::Unknown, Source::None);
  for (size_t i = 0; i < map.size(); ++i)
    if (map.voxelAt(i).x() < 60) map.set(map.voxelAt(i), VoxelState::Free, Source::Measured, 0.0f);
  const auto pocket = [&](int x0, int side) {
    for (int z = 12 - side / 2; z < 12 - side / 2 + side; ++z)
      for (int y = 20 - side / 2; y < 20 - side / 2 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) map.set({x, y, z}, VoxelState::Unknown, Source::None, 0.5f);
  };
  pocket(14, near);  // 1.6 m from the robot
  pocket(48, far);   // 5 m from the robot
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    if (v.x() == 0 || v.y() == 0 || v.z() == 0 || v.x() == 59 || v.y() == 39 || v.z() == 23)
      map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
  }
  return map;
}

// The spread of voxel centres along their principal axis.
double principalSpread(const PlanningMap& map, const std::vector<uint32_t>& voxels) {
  std::vector<Eigen::Vector3d> p;
  for (uint32_t i : voxels) p.push_back(scx::core::voxelCenter(map.voxelAt(i), map.voxelSize()));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : p) mean += q / static_cast<double>(p.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& q : p) covariance += (q - mean) * (q - mean).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(2);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& q : p) {
    lo = std::min(lo, (q - mean).dot(axis));
    hi = std::max(hi, (q - mean).dot(axis));
  }
  return hi - lo;
}

}  // namespace

TEST(OpenAtsp, HeldKarpMatchesBruteForce) {
  scx::core::Rng rng(1);
  for (int n = 1; n <= 8; ++n)
    for (int trial = 0; trial < 5; ++trial) {
      const auto c = randomMatrix(n, rng);
      std::vector<int> perm(static_cast<size_t>(n));
      std::iota(perm.begin(), perm.end(), 0);
      double best = INFINITY;
      do best = std::min(best, scx::planners::tourCost(c, perm));
      while (std::next_permutation(perm.begin() + 1, perm.end()));
      const std::vector<int> order = scx::planners::solveOpenAtsp(c);
      ASSERT_EQ(order.size(), static_cast<size_t>(n));
      EXPECT_EQ(order.front(), 0);
      EXPECT_EQ(std::set<int>(order.begin(), order.end()).size(), static_cast<size_t>(n));
      EXPECT_NEAR(scx::planners::tourCost(c, order), best, 1e-9) << n;
    }
}

TEST(OpenAtsp, TheHeuristicVisitsEveryNodeNoWorseThanNearestNeighbour) {
  scx::core::Rng rng(2);
  const int n = scx::planners::kExactNodes + 7;
  const auto c = randomMatrix(n, rng);
  const std::vector<int> order = scx::planners::solveOpenAtsp(c);
  ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), static_cast<size_t>(n));
  EXPECT_EQ(order.front(), 0);
  // Nearest neighbour alone.
  std::vector<int> nn{0};
  std::vector<bool> used(static_cast<size_t>(n), false);
  used[0] = true;
  for (int k = 1; k < n; ++k) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[static_cast<size_t>(j)] &&
          (best == -1 || c[static_cast<size_t>(nn.back())][static_cast<size_t>(j)] <
                             c[static_cast<size_t>(nn.back())][static_cast<size_t>(best)]))
        best = j;
    used[static_cast<size_t>(best)] = true;
    nn.push_back(best);
  }
  EXPECT_LE(scx::planners::tourCost(c, order), scx::planners::tourCost(c, nn) + 1e-9);
}

// The heuristic against Held-Karp's optimum on random instances as large as the exact solver takes.
TEST(OpenAtsp, TheHeuristicStaysNearTheExactOptimum) {
  scx::core::Rng rng(3);
  double sum = 0.0, worst = 0.0;
  int instances = 0;
  for (int n = 4; n <= scx::planners::kExactNodes; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      const auto c = randomMatrix(n, rng);
      const double optimum = scx::planners::tourCost(c, scx::planners::exactOpenAtsp(c));
      const std::vector<int> order = scx::planners::heuristicOpenAtsp(c);
      ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), static_cast<size_t>(n));
      const double gap = scx::planners::tourCost(c, order) / optimum - 1.0;
      ASSERT_GE(gap, -1e-12);
      sum += gap;
      worst = std::max(worst, gap);
      ++instances;
    }
  std::printf("open ATSP heuristic: mean gap %.4f, worst %.4f over %d instances\n", sum / instances, worst, instances);
  EXPECT_LE(sum / instances, kMeanGap);
  EXPECT_LE(worst, kWorstGap);
}

TEST(GridPath, GoesAroundAWallThroughItsGapOnly) {
  PlanningMap map = box(VoxelState::Free, Source::Measured);
  // A wall at x = 3 m with a gap at y in [3, 3.8) m.
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    if (v.x() >= 29 && v.x() <= 31 && v.y() < 30) map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
  }
  scx::planners::CollisionChecker checker(map, Rig::collision("conservative"));
  const Eigen::Vector3d from(1.0, 1.0, 1.2), to(5.0, 1.0, 1.2);
  checker.setRobotPosition(from);
  scx::planners::GridPathFinder finder(map, checker, 0.2, 100000);
  const auto path = finder.find(from, to);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), from);
  EXPECT_EQ(path->back(), to);
  double length = 0.0;
  bool through_gap = false;
  for (size_t k = 1; k < path->size(); ++k) {
    EXPECT_TRUE(checker.isMotionValid((*path)[k - 1], (*path)[k]));
    length += ((*path)[k] - (*path)[k - 1]).norm();
    through_gap |= (*path)[k].y() > 3.0;
  }
  EXPECT_TRUE(through_gap);
  EXPECT_GT(length, 2.0 * std::hypot(2.0, 2.3) - 0.1);  // at least to the gap and back down
  // Closed: no path.
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    if (v.x() >= 29 && v.x() <= 31) map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
  }
  scx::planners::GridPathFinder closed(map, checker, 0.2, 100000);
  EXPECT_FALSE(closed.find(from, to).has_value());
}

TEST(GridPath, FindsADoorNarrowerForTheRobotsCentreThanACell) {
  // A wall at x = 3 m with a gap of 6 voxels (y in [1.9, 2.5) m): the 0.3-m robot's centre passes
  // only for y in (2.15, 2.25), a band between the 0.2-m grid's cell centres (2.1 and 2.3).
  PlanningMap map = box(VoxelState::Free, Source::Measured);
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    if (v.x() >= 29 && v.x() <= 31 && (v.y() < 19 || v.y() > 24))
      map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
  }
  scx::planners::CollisionChecker checker(map, Rig::collision("conservative"));
  const Eigen::Vector3d from(1.0, 0.8, 1.2), to(5.0, 0.8, 1.2);
  checker.setRobotPosition(from);
  for (double x : {2.9, 3.1})
    for (double y : {2.1, 2.3}) ASSERT_FALSE(checker.isValid({x, y, 1.2})) << "no cell centre in the door is open";
  ASSERT_TRUE(checker.isValid({3.1, 2.2, 1.2}));
  scx::planners::GridPathFinder finder(map, checker, 0.2, 100000);
  const auto path = finder.find(from, to);
  ASSERT_TRUE(path.has_value());
  bool through_door = false;
  for (size_t k = 1; k < path->size(); ++k) {
    EXPECT_TRUE(checker.isMotionValid((*path)[k - 1], (*path)[k]));
    through_door |= (*path)[k].y() > 2.15 && (*path)[k].y() < 2.25;
  }
  EXPECT_TRUE(through_door);
}

TEST(GridPath, BarsADiagonalStepThatCutsACornerAndGoesRoundIt) {
  // An occupied voxel beside the diagonal between the 0.2-m grid's cell centres A and B (one cell
  // apart along x, y and z): both centres are free for the robot, the straight step between them is
  // not. The straight path from before A to beyond B runs along that diagonal, its cell chain takes
  // the step A-B unchecked, and the path's final check finds it blocked.
  const Eigen::Vector3d a(2.1, 2.1, 1.1), b(2.3, 2.3, 1.3), along = (b - a) * 2.0;
  const scx::planners::CollisionOptions collision = Rig::collision("conservative");
  std::optional<PlanningMap> map;
  for (int vx = 17; vx <= 27 && !map; ++vx)
    for (int vy = 17; vy <= 27 && !map; ++vy)
      for (int vz = 7; vz <= 17 && !map; ++vz) {
        PlanningMap m = box(VoxelState::Free, Source::Measured);
        m.set({vx, vy, vz}, VoxelState::Occupied, Source::Measured, 1.0f);
        const scx::planners::CollisionChecker c(m, collision);
        if (c.isValid(a) && c.isValid(b) && !c.isMotionValid(a, b) && c.isMotionValid(a - along, a) &&
            c.isMotionValid(b, b + along))
          map = std::move(m);
      }
  ASSERT_TRUE(map.has_value()) << "no voxel gives a blocked step between free centres";
  scx::planners::CollisionChecker checker(*map, collision);
  checker.setRobotPosition(Eigen::Vector3d::Constant(1e9));
  scx::planners::GridPathFinder finder(*map, checker, 0.2, 100000);
  const auto path = finder.find(a - along, b + along);
  ASSERT_TRUE(path.has_value());
  for (size_t k = 1; k < path->size(); ++k) EXPECT_TRUE(checker.isMotionValid((*path)[k - 1], (*path)[k])) << k;
}

TEST(Frontier, ARebuildWhoseComponentLeavesASmallPartKeepsTheClustersItMade) {
  // The unknown block's faces are one frontier component, split into parts of at most 0.3 m, some of
  // them below min_cluster_size: those parts keep no cluster, and seeds inside them, met after the
  // component was built, must not flood it anew (that released the clusters just made).
  PlanningMap map = box(VoxelState::Free, Source::Measured);
  for (int z = 8; z < 16; ++z)
    for (int y = 10; y < 30; ++y)
      for (int x = 20; x < 45; ++x) map.set({x, y, z}, VoxelState::Unknown, Source::None, 0.5f);
  Rig rig(map);
  rig.planner->setParameter("max_cluster_extent", "0.3");
  rig.planner->setParameter("min_cluster_size", "12");
  ASSERT_NO_THROW(rig.planner->mapChanged({1.0, 1.0, 1.2}, INFINITY));
  size_t clustered = 0, frontier = 0;
  for (size_t i = 0; i < map.size(); ++i) frontier += rig.planner->frontier(i);
  for (const auto& [id, c] : rig.planner->clusters()) {
    EXPECT_GE(c.voxels.size(), 12u);
    for (uint32_t i : c.voxels) EXPECT_TRUE(rig.planner->frontier(i));
    clustered += c.voxels.size();
  }
  EXPECT_GT(clustered, 0u);
  EXPECT_LT(clustered, frontier);  // some parts were too small to keep
}

TEST(Frontier, VoxelsAndClustersFollowTheirDefinition) {
  // Measured free for x < 3 m, predicted free for 3 <= x < 3.5 m, unknown beyond.
  PlanningMap map = box(VoxelState::Unknown, Source::None);
  for (size_t i = 0; i < map.size(); ++i) {
    const auto v = map.voxelAt(i);
    if (v.x() < 30)
      map.set(v, VoxelState::Free, Source::Measured, 0.0f);
    else if (v.x() < 35)
      map.set(v, VoxelState::Free, Source::Predicted, 0.1f);
  }
  for (const std::string definition : {"measured", "predicted"}) {
    Rig rig(map, definition);
    rig.planner->mapChanged({0, 0, 0}, INFINITY);
    size_t frontier = 0;
    for (size_t i = 0; i < map.size(); ++i) {
      const bool expected = definition == "measured" && map.voxelAt(i).x() == 29;
      EXPECT_EQ(rig.planner->frontier(i), expected) << definition << " at " << map.voxelAt(i).transpose();
      frontier += expected;
    }
    size_t clustered = 0;
    for (const auto& [id, c] : rig.planner->clusters()) {
      clustered += c.voxels.size();
      EXPECT_LE(principalSpread(map, c.voxels),
                rig.options.kindOptions<scx::planners::FrontierOptions>().max_cluster_extent + 1e-9);
    }
    EXPECT_EQ(clustered, frontier) << definition;  // every cluster is larger than min_cluster_size here
  }
}

TEST(Frontier, IncrementalClustersCoverTheSameVoxelsAsARebuild) {
  const scx::test::BenchmarkMap& bench = scx::test::sharedBenchmarkMap();
  PlanningMap map(bench.bounds, 0.08);
  map.updateFromMap(*bench.map, &bench.measured->esdf(), bench.world.start);
  Rig incremental(map);
  incremental.planner->mapChanged(bench.world.start, INFINITY);
  // Nothing changed: rebuilding a region must give back the same frontier voxels in clusters.
  incremental.planner->mapChanged(bench.world.start + Eigen::Vector3d(0.5, 0.3, 0.0), 2.0);
  Rig whole(map);
  whole.planner->mapChanged(bench.world.start, INFINITY);
  const auto voxels = [](const FrontierStrategy& p) {
    std::set<uint32_t> out;
    for (const auto& [id, c] : p.clusters()) out.insert(c.voxels.begin(), c.voxels.end());
    return out;
  };
  const auto a = voxels(*incremental.planner), b = voxels(*whole.planner);
  EXPECT_GT(b.size(), 100u);
  // A region's rebuild may split a cluster at the region's edge differently, never lose voxels.
  EXPECT_EQ(a, b);
}

TEST(Frontier, GreedyGoesToTheCheapestViewpointAndTheTourStartsItsOrder) {
  const PlanningMap map = twoPockets();
  for (const std::string ordering : {"greedy", "tour"}) {
    Rig rig(map, "measured", ordering);
    const Eigen::Vector3d robot(0.5, 2.0, 1.2);
    rig.checker.setRobotPosition(robot);
    rig.planner->mapChanged(robot, INFINITY);
    ASSERT_GE(rig.planner->clusters().size(), 2u);
    rig.planner->spend(100000);
    const auto target = rig.planner->next(scx::dynamics::TrajectoryPoint::atRest(0.0, robot, 0.0));
    ASSERT_TRUE(target.has_value()) << ordering;
    const auto data = rig.planner->data();
    ASSERT_NE(data.chosen, -1);
    const auto& chosen = rig.planner->clusters().at(data.chosen);
    EXPECT_LT(chosen.centroid.x(), 2.5) << ordering << ": the near pocket first";
    double cheapest = INFINITY;
    for (const auto& c : data.candidates)
      if (c.cost > 0) cheapest = std::min(cheapest, c.cost);
    if (ordering == "greedy") {
      EXPECT_NEAR(target->cost, cheapest, 1e-9);
    } else {
      ASSERT_FALSE(data.tour.empty());
      EXPECT_EQ(data.tour.front(), data.chosen);
      EXPECT_EQ(std::set<int>(data.tour.begin(), data.tour.end()).size(), data.tour.size());
    }
    for (size_t k = 1; k < target->path.size(); ++k)
      EXPECT_TRUE(rig.checker.isMotionValid(target->path[k - 1].position, target->path[k].position));
  }
}

// `rate` starts the tour where the viewpoint sees most frontier per second of the way there: past a
// small pocket beside the robot, to a large one further on, which the tour leaves for later.
TEST(Frontier, TheRateRuleStartsAtTheMostFrontierPerSecondWhereTheTourStartsNearest) {
  const PlanningMap map = twoPockets(2, 10);
  for (const std::string ordering : {"tour", "rate"}) {
    Rig rig(map, "measured", ordering);
    const Eigen::Vector3d robot(0.5, 2.0, 1.2);
    rig.checker.setRobotPosition(robot);
    rig.planner->mapChanged(robot, INFINITY);
    rig.planner->spend(100000);
    ASSERT_TRUE(rig.planner->next(scx::dynamics::TrajectoryPoint::atRest(0.0, robot, 0.0)).has_value()) << ordering;
    const auto data = rig.planner->data();
    ASSERT_FALSE(data.tour.empty());
    EXPECT_EQ(data.tour.front(), data.chosen);
    const auto best = std::max_element(data.candidates.begin(), data.candidates.end(),
                                       [](const auto& a, const auto& b) { return a.utility < b.utility; });
    if (ordering == "rate") {
      EXPECT_EQ(data.chosen, best->cluster);
    }
    const double x = rig.planner->clusters().at(data.chosen).centroid.x();
    EXPECT_EQ(x < 2.5, ordering == "tour") << ordering << " goes to the pocket at x = " << x;
  }
}

// Along every leg the camera faces the way it flies, but within the distance a turn takes at full
// speed of the leg's ends: where the path enters unseen space (optimistic planning), it is in view.
TEST(Frontier, TheCameraFacesTheWayOnlyWhereThePathEntersUnseenSpace) {
  // Measured free but for a band of predicted free space at 3 <= x < 4 m (traversable when optimistic).
  PlanningMap map = box(VoxelState::Free, Source::Measured);
  for (size_t i = 0; i < map.size(); ++i)
    if (map.voxelAt(i).x() >= 30 && map.voxelAt(i).x() < 40)
      map.set(map.voxelAt(i), VoxelState::Free, Source::Predicted, 0.1f);
  Rig rig(map, "measured", "tour", "optimistic");
  const double z = 1.2, start_yaw = 2.5, view_yaw = 1.0;
  rig.checker.setRobotPosition({1.0, 1.0, z});
  // Two legs through measured space (the second ending where an unseen leg begins), two into the band.
  const std::vector<Eigen::Vector3d> points{{1.0, 1.0, z}, {2.5, 1.0, z}, {2.5, 2.5, z}, {3.5, 2.5, z}, {3.5, 3.5, z}};
  const auto path = rig.planner->waypoints(points, start_yaw, {{4, view_yaw}});
  const scx::dynamics::RampLimits& limits = rig.options.limits;
  const auto at = [&](const Eigen::Vector3d& p) {
    const auto it =
        std::find_if(path.begin(), path.end(), [&](const auto& w) { return (w.position - p).norm() < 1e-12; });
    EXPECT_NE(it, path.end());
    return *it;
  };
  EXPECT_EQ(path.front().yaw, start_yaw);
  // Through measured space no key but where the next leg enters the band: facing it from there.
  const auto plain = at(points[1]);
  EXPECT_FALSE(plain.view || plain.aim);
  const auto before_band = at(points[2]);
  EXPECT_TRUE(before_band.aim);
  EXPECT_NEAR(before_band.yaw, 0.0, 1e-12);
  // In the band every point is a key facing its leg, but where the camera turns to the next heading
  // or the view within the distance the turn (on its ramp) takes at full speed.
  for (size_t k = 1; k < path.size(); ++k) {
    if (path[k].position.x() < 3.0 - 0.3) continue;  // the sphere keeps out of the band
    EXPECT_TRUE(path[k].aim || k + 1 == path.size());
    const Eigen::Vector3d d = path[k].position - path[k - 1].position;
    const double heading = std::atan2(d.y(), d.x());
    const double turn =
        limits.v_max * scx::dynamics::RampProfile(scx::dynamics::angleDifference(path[k].yaw, path[k - 1].yaw), 0.0,
                                                  limits.yaw_rate_max, limits.yaw_accel_max)
                           .duration();
    if (std::abs(scx::dynamics::angleDifference(path[k - 1].yaw, heading)) > 1e-9 ||
        std::abs(scx::dynamics::angleDifference(path[k].yaw, heading)) > 1e-9) {
      EXPECT_LE(d.norm(), turn + 1e-9) << "a stretch not facing its heading is a turn";
    }
  }
  EXPECT_TRUE(path.back().view);
  EXPECT_EQ(path.back().yaw, view_yaw);
  // All in measured space: the view is the only key, and every other point faces it.
  const auto measured = rig.planner->waypoints({points[0], points[1], points[2]}, start_yaw, {{2, view_yaw}});
  for (size_t k = 1; k < measured.size(); ++k) {
    EXPECT_FALSE(measured[k].aim);
    EXPECT_EQ(measured[k].view, k + 1 == measured.size());
    EXPECT_EQ(measured[k].yaw, view_yaw);
  }
}

TEST(Frontier, AVoxelInViewAtMaxLooksStepsStopsBeingFrontier) {
  const PlanningMap map = twoPockets();
  Rig rig(map);
  rig.planner->setParameter("max_visits", "255");  // looks alone
  const int looks = std::stoi(rig.planner->parameters().at("max_looks"));
  const Eigen::Vector3d robot(0.5, 2.0, 1.2);  // facing the near pocket, 0.85 m from its face
  rig.checker.setRobotPosition(robot);
  rig.planner->mapChanged(robot, INFINITY);
  rig.planner->spend(100000);
  // The near pocket's face towards the robot (in view and in line of sight), and the far pocket's
  // voxels beside it (beyond look_range).
  std::vector<size_t> face, far;
  for (int z = 10; z < 14; ++z)
    for (int y = 18; y < 22; ++y) {
      face.push_back(map.linear({13, y, z}));
      far.push_back(map.linear({47, y, z}));
    }
  const auto frontier = [&](const std::vector<size_t>& voxels) {
    return std::count_if(voxels.begin(), voxels.end(), [&](size_t i) { return rig.planner->frontier(i); });
  };
  ASSERT_EQ(frontier(face), 16);
  ASSERT_EQ(frontier(far), 16);
  for (int step = 1; step <= looks; ++step) {
    rig.planner->next(scx::dynamics::TrajectoryPoint::atRest(step, robot, 0.0));
    EXPECT_EQ(frontier(face), step < looks ? 16 : 0) << "after " << step << " looks";
    EXPECT_EQ(frontier(far), 16);
  }
  for (const auto& [id, c] : rig.planner->clusters())
    for (size_t i : face) EXPECT_FALSE(std::binary_search(c.voxels.begin(), c.voxels.end(), static_cast<uint32_t>(i)));
}

TEST(Frontier, ViewpointsKeepTheirClearanceFromUnknownSpace) {
  const PlanningMap map = twoPockets();
  std::vector<Eigen::Vector3d> unknown;
  for (size_t i = 0; i < map.size(); ++i)
    if (scx::planners::codeState(map.code(i)) == VoxelState::Unknown)
      unknown.push_back(scx::core::voxelCenter(map.voxelAt(i), map.voxelSize()));
  // The clusters' viewpoints, each with its least distance to an unknown voxel's centre.
  const auto viewpoints = [&](double clearance) {
    Rig rig(map);
    rig.planner->setParameter("viewpoint_clearance", std::to_string(clearance));
    const Eigen::Vector3d robot(0.5, 2.0, 1.2);
    rig.checker.setRobotPosition(robot);
    rig.planner->mapChanged(robot, INFINITY);
    rig.planner->spend(100000);
    std::vector<double> least;
    for (const auto& [id, c] : rig.planner->clusters())
      for (const auto& v : c.viewpoints) {
        least.push_back(INFINITY);
        for (const auto& u : unknown) least.back() = std::min(least.back(), (v.position - u).norm());
      }
    return least;
  };
  // A clearance wider than the nearest viewpoint's without it moves every viewpoint out of it.
  const std::vector<double> unchecked = viewpoints(0.0);
  ASSERT_FALSE(unchecked.empty());
  const double nearest = *std::min_element(unchecked.begin(), unchecked.end());
  const double clearance = nearest + 0.2;
  const std::vector<double> checked = viewpoints(clearance);
  ASSERT_FALSE(checked.empty());
  for (double d : checked) EXPECT_GT(d, clearance);
}

// After a map update the clusters are those a rebuild from scratch finds, the clusters the update did
// not change keep their viewpoints, and every cached cost is what a path search on the new map gives.
TEST(Frontier, AnUpdateLeavesTheStateAFromScratchComputationHas) {
  const scx::test::BenchmarkMap& bench = scx::test::sharedBenchmarkMap();
  PlanningMap map(bench.bounds, 0.08);
  map.updateFromMap(*bench.map, &bench.measured->esdf(), bench.world.start);
  Rig incremental(map);
  FrontierStrategy& planner = *incremental.planner;
  planner.mapChanged(bench.world.start, INFINITY);
  planner.spend(1000000);
  std::vector<int> ready;
  for (const auto& [id, c] : planner.clusters())
    if (planner.ready(c) && !c.viewpoints.empty()) ready.push_back(id);
  ASSERT_GE(ready.size(), 4u);
  for (int a : ready)
    for (int b : ready)
      if (a != b) planner.pairCost(a, b);
  const auto before = planner.clusters();
  const size_t cached = planner.pairCosts().size();

  // The update: a measured wall and free space appear within 1 m of a cluster's centroid.
  const Eigen::Vector3d centre = planner.clusters().at(ready.front()).centroid;
  const double radius = 1.0;
  for (size_t i = 0; i < map.size(); ++i) {
    const Eigen::Vector3d p = scx::core::voxelCenter(map.voxelAt(i), map.voxelSize());
    if ((p - centre).norm() > radius) continue;
    const bool wall = std::abs(p.x() - centre.x()) < 0.1;
    map.set(map.voxelAt(i), wall ? VoxelState::Occupied : VoxelState::Free, Source::Measured, wall ? 1.0f : 0.0f,
            wall ? 0.0f : 1.0f);
  }
  planner.mapChanged(centre, radius);
  planner.spend(1000000);
  Rig scratch(map);
  scratch.planner->mapChanged(bench.world.start, INFINITY);
  const auto sets = [](const FrontierStrategy& p) {
    std::set<std::vector<uint32_t>> out;
    for (const auto& [id, c] : p.clusters()) out.insert(c.voxels);
    return out;
  };
  EXPECT_EQ(sets(planner), sets(*scratch.planner));

  // Unchanged clusters (the same voxels) keep their id and viewpoints; the others are new.
  int kept = 0;
  for (const auto& [id, c] : planner.clusters()) {
    const auto old = before.find(id);
    if (old == before.end()) continue;
    ++kept;
    EXPECT_EQ(old->second.voxels, c.voxels);
    ASSERT_EQ(old->second.viewpoints.size(), c.viewpoints.size());
    for (size_t k = 0; k < c.viewpoints.size(); ++k)
      EXPECT_EQ(old->second.viewpoints[k].position, c.viewpoints[k].position);
  }
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, static_cast<int>(before.size()));

  // Every cached cost is a fresh search's on the new map; some survived the update, some did not.
  scx::planners::CollisionChecker far(map, incremental.options.collision);
  far.setRobotPosition(Eigen::Vector3d::Constant(1e9));
  scx::planners::GridPathFinder fresh(
      map, far, incremental.options.kindOptions<scx::planners::FrontierOptions>().tour_path_resolution,
      incremental.options.kindOptions<scx::planners::FrontierOptions>().max_path_cells);
  const scx::dynamics::RampLimits& l = incremental.options.limits;
  size_t compared = 0;
  for (const auto& [key, cost] : planner.pairCosts()) {
    const auto& a = planner.targetViewpoints(planner.clusters().at(key.first)).front();
    const auto& b = planner.targetViewpoints(planner.clusters().at(key.second)).front();
    const auto path = fresh.find(a.position, b.position);
    ASSERT_TRUE(path.has_value() || cost.cost >= 1e6);
    if (!path) continue;
    double length = 0.0;
    for (size_t k = 1; k < path->size(); ++k) length += ((*path)[k] - (*path)[k - 1]).norm();
    EXPECT_NEAR(cost.cost,
                std::max(length / l.v_max, std::abs(scx::dynamics::angleDifference(b.yaw, a.yaw)) / l.yaw_rate_max),
                1e-9);
    ++compared;
  }
  EXPECT_GT(compared, 0u);
  EXPECT_LT(planner.pairCosts().size(), cached);
}
