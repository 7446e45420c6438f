// Collision modes against a brute-force scan of the robot's sphere: conservative and optimistic
// differ exactly on predicted free space; the clearing radius, the planning bounds and the ESDF;
// Active3D's centre check; the first blocked point of a motion against its analytic place; a
// passed motion check that still passes (stillPasses) after map edits and robot moves is valid.
#include <cmath>

#include <gtest/gtest.h>

#include "room_map.h"
#include "scx/core/error.h"
#include "scx/core/rng.h"
#include "scx/planners/collision_checker.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::CollisionChecker;
using scx::planners::CollisionOptions;
using scx::planners::PlanningBounds;
using scx::planners::PlanningMap;

namespace {

constexpr double kVoxel = 0.08;

PlanningBounds bounds() {
  PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {3.0, 3.0, 2.0};
  return b;
}

CollisionOptions options(const std::string& mode, const std::string& check = "sphere") {
  CollisionOptions o;
  o.mode = mode;
  o.check = check;
  return o;
}

// The voxels whose centres lie within r of p, by scanning a box around it.
template <class F>
void forSphere(const Eigen::Vector3d& p, double r, F&& f) {
  const VoxelIndex lo = scx::core::voxelIndex(p - Eigen::Vector3d::Constant(r + kVoxel), kVoxel);
  const VoxelIndex hi = scx::core::voxelIndex(p + Eigen::Vector3d::Constant(r + kVoxel), kVoxel);
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x)
        if ((scx::core::voxelCenter({x, y, z}, kVoxel) - p).norm() <= r) f(VoxelIndex(x, y, z));
}

// A map of regions: measured free (x < 1), predicted free (1 <= x < 1.6), then measured free with
// scattered measured and predicted occupied and unknown voxels.
PlanningMap randomMap(scx::core::Rng& rng) {
  PlanningMap map(bounds(), kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    const double x = scx::core::voxelCenter(v, kVoxel).x();
    const double u = rng.uniform();
    if (x < 1.0)
      map.set(v, VoxelState::Free, Source::Measured, 0.0f);
    else if (x < 1.6)
      map.set(v, u < 0.002 ? VoxelState::Unknown : VoxelState::Free, Source::Predicted, 0.2f);
    else if (u < 0.004)
      map.set(v, VoxelState::Unknown, Source::None, 0.5f);
    else if (u < 0.006)
      map.set(v, VoxelState::Occupied, Source::Predicted, 0.8f);
    else if (u < 0.008)
      map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
    else if (u < 0.05)
      map.set(v, VoxelState::Free, Source::Predicted, 0.2f);
    else
      map.set(v, VoxelState::Free, Source::Measured, 0.0f);
  }
  return map;
}

}  // namespace

TEST(Collision, ModesDifferExactlyOnPredictedFreeSpace) {
  scx::core::Rng rng(1);
  const PlanningMap map = randomMap(rng);
  const CollisionChecker conservative(map, options("conservative"));
  const CollisionChecker optimistic(map, options("optimistic"));
  const Eigen::Vector3d robot(0.3, 0.3, 0.3);  // far away: no clearing
  // Per voxel: the traversal differs exactly on predicted free voxels.
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    const bool predicted_free = scx::planners::codeState(map.code(i)) == VoxelState::Free &&
                                scx::planners::codeSource(map.code(i)) == Source::Predicted;
    const bool far = (scx::core::voxelCenter(v, kVoxel) - robot).norm() > 1.0;
    if (far) {
      EXPECT_EQ(conservative.traversable(v, robot) != optimistic.traversable(v, robot), predicted_free);
    }
  }
  // Per position: each mode equals the brute-force scan of its sphere.
  int differ = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d p(rng.uniform(0.2, 2.8), rng.uniform(0.2, 2.8), rng.uniform(0.2, 1.8));
    bool cons = map.bounds().box().contains(p), opt = cons, only_predicted_free_blocks = true;
    forSphere(p, 0.35, [&](const VoxelIndex& v) {
      const bool c = conservative.traversable(v, robot), o = optimistic.traversable(v, robot);
      cons &= c;
      opt &= o;
      if (!c && o) return;  // a predicted free voxel
      only_predicted_free_blocks &= c;
    });
    CollisionChecker c2(map, options("conservative")), o2(map, options("optimistic"));
    c2.setRobotPosition(robot);
    o2.setRobotPosition(robot);
    EXPECT_EQ(c2.isValid(p), cons) << p.transpose();
    EXPECT_EQ(o2.isValid(p), opt) << p.transpose();
    // They differ exactly where predicted free voxels are all that blocks the conservative sphere.
    EXPECT_EQ(cons != opt, !cons && only_predicted_free_blocks);
    differ += cons != opt;
  }
  EXPECT_GT(differ, 10);
}

TEST(Collision, UnknownSpaceIsFreeWithinTheClearingRadius) {
  PlanningMap map(bounds(), kVoxel);  // all unknown
  for (const std::string mode : {"conservative", "optimistic"}) {
    CollisionChecker checker(map, options(mode));
    checker.setRobotPosition({1.5, 1.5, 1.0});
    EXPECT_TRUE(checker.isValid({1.5, 1.5, 1.0}));
    EXPECT_TRUE(checker.isValid({1.8, 1.5, 1.0}));   // sphere reaches 0.65 m from the robot
    EXPECT_FALSE(checker.isValid({2.2, 1.5, 1.0}));  // reaches 1.05 m: outside the clearing sphere
    EXPECT_TRUE(checker.isMotionValid({1.5, 1.5, 1.0}, {1.5, 1.8, 1.2}));
    EXPECT_FALSE(checker.isMotionValid({1.5, 1.5, 1.0}, {1.5, 2.5, 1.0}));
  }
}

TEST(Collision, EverythingOutsideTheBoundsIsBlocked) {
  PlanningMap map(bounds(), kVoxel);
  for (size_t i = 0; i < map.size(); ++i) map.set(map.voxelAt(i), VoxelState::Free, Source::Measured, 0.0f);
  const CollisionChecker checker(map, options("optimistic"));
  EXPECT_TRUE(checker.isValid({1.5, 1.5, 1.0}));
  EXPECT_FALSE(checker.isValid({3.5, 1.5, 1.0}));  // centre outside
  EXPECT_FALSE(checker.isValid({2.8, 1.5, 1.0}));  // sphere pokes out
  EXPECT_FALSE(checker.isValid({1.5, 1.5, 0.2}));  // through the floor of the bounds
  EXPECT_TRUE(checker.isValid({2.6, 1.5, 1.0}));
  EXPECT_FALSE(checker.isMotionValid({1.5, 1.5, 1.0}, {3.5, 1.5, 1.0}));
}

TEST(Collision, EsdfSurfacesWithinTheRadiusBlock) {
  PlanningMap map(bounds(), kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    // Measured free everywhere; the ESDF says a surface lies at x = 2.0.
    const VoxelIndex v = map.voxelAt(i);
    const double d = std::abs(scx::core::voxelCenter(v, kVoxel).x() - 2.0);
    map.set(v, VoxelState::Free, Source::Measured, 0.0f, static_cast<float>(d));
  }
  const CollisionChecker checker(map, options("conservative"));
  EXPECT_TRUE(checker.isValid({1.5, 1.5, 1.0}));
  EXPECT_TRUE(checker.isValid({1.6, 1.5, 1.0}));
  EXPECT_FALSE(checker.isValid({1.7, 1.5, 1.0}));  // 0.3 m from the surface
}

TEST(Collision, OptionsNameTheirField) {
  CollisionOptions o;
  o.mode = "careful";
  try {
    o.validate("planner.collision");
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "planner.collision.mode: unknown value 'careful'; expected one of conservative, optimistic");
  }
  o = CollisionOptions{};
  o.radius = -1.0;
  EXPECT_THROW(o.validate("planner.collision"), scx::Error);
  o = CollisionOptions{};
  o.check = "corners";
  try {
    o.validate("planner.collision");
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "planner.collision.check: unknown value 'corners'; expected one of centre, sphere");
  }
}

TEST(Collision, TheCentreCheckReadsOnlyTheEsdfDistanceOfAMeasuredCentre) {
  // Measured free, with the ESDF's surface at x = 2.0, a slab of unknown voxels at x in [1.36, 1.44)
  // and one predicted occupied voxel next to the first position.
  PlanningMap map(bounds(), kVoxel);
  const VoxelIndex predicted = scx::core::voxelIndex({1.22, 1.3, 1.02}, kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    const double x = scx::core::voxelCenter(v, kVoxel).x();
    if (x > 1.36 && x < 1.44)
      map.set(v, VoxelState::Unknown, Source::None, 0.5f);
    else if (v == predicted)
      map.set(v, VoxelState::Occupied, Source::Predicted, 0.9f);
    else
      map.set(v, VoxelState::Free, Source::Measured, 0.0f, static_cast<float>(std::abs(x - 2.0)));
  }
  const Eigen::Vector3d robot(0.3, 0.3, 0.3);  // the positions below lie outside its clearing radius
  for (const std::string mode : {"conservative", "optimistic"}) {
    CollisionChecker centre(map, options(mode, "centre")), sphere(map, options(mode, "sphere"));
    centre.setRobotPosition(robot);
    sphere.setRobotPosition(robot);
    // Centre voxel x in [1.2, 1.28), ESDF 0.76 m: the unknown slab and the predicted occupied
    // voxel, both about 0.18 m away, are in the sphere, and only the sphere check sees them.
    EXPECT_TRUE(centre.isValid({1.22, 1.5, 1.02})) << mode;
    EXPECT_FALSE(sphere.isValid({1.22, 1.5, 1.02})) << mode;
    EXPECT_FALSE(sphere.isValid({1.22, 1.9, 1.02})) << mode;  // the unknown slab alone
    // The ESDF: centre voxel x in [1.6, 1.68) at 0.36 m passes, [1.68, 1.76) at 0.28 m does not.
    EXPECT_TRUE(centre.isValid({1.61, 1.5, 1.0})) << mode;
    EXPECT_FALSE(centre.isValid({1.7, 1.5, 1.0})) << mode;
    // An unknown centre is checked as a sphere.
    EXPECT_EQ(centre.isValid({1.4, 1.5, 1.0}), sphere.isValid({1.4, 1.5, 1.0})) << mode;
    EXPECT_FALSE(centre.isValid({1.4, 1.5, 1.0})) << mode;
  }
  // Without an ESDF distance a measured centre is checked as a sphere too.
  PlanningMap no_esdf(bounds(), kVoxel);
  for (size_t i = 0; i < no_esdf.size(); ++i) {
    const VoxelIndex v = no_esdf.voxelAt(i);
    const bool slab = scx::core::voxelCenter(v, kVoxel).x() > 1.36 && scx::core::voxelCenter(v, kVoxel).x() < 1.44;
    no_esdf.set(v, slab ? VoxelState::Unknown : VoxelState::Free, slab ? Source::None : Source::Measured, 0.0f);
  }
  CollisionChecker centre(no_esdf, options("conservative", "centre"));
  centre.setRobotPosition(robot);
  EXPECT_FALSE(centre.isValid({1.22, 1.5, 1.02}));
}

TEST(Collision, BlockedAtIsTheFirstBlockedCheckPointOfTheMotion) {
  // Measured free with a wall of measured occupied voxels at x in [2.4, 2.48) (centres at 2.44). On
  // the line y = 1.48, z = 1.0 (voxel centres) a sphere of 0.35 m is blocked from x = 2.09 on.
  PlanningMap map(bounds(), kVoxel);
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    map.set(v, v.x() == 30 ? VoxelState::Occupied : VoxelState::Free, Source::Measured, v.x() == 30 ? 1.0f : 0.0f);
  }
  const CollisionChecker checker(map, options("conservative"));
  const Eigen::Vector3d a(0.5, 1.48, 1.0), b(2.9, 1.48, 1.0);
  // 24 steps of 0.1 m from x = 0.5: the first check point at x >= 2.09 is x = 2.1, 1.6 m along.
  ASSERT_EQ(checker.motionSteps((b - a).norm()), 24);
  const auto blocked = checker.blockedAt(a, b);
  ASSERT_TRUE(blocked.has_value());
  EXPECT_NEAR(*blocked, 1.6, 1e-9);
  EXPECT_FALSE(checker.blockedAt(a, {2.05, 1.48, 1.0}).has_value());
  EXPECT_EQ(checker.isMotionValid(a, {2.05, 1.48, 1.0}), true);
  const auto at_start = checker.blockedAt({2.2, 1.48, 1.0}, a);
  ASSERT_TRUE(at_start.has_value());
  EXPECT_EQ(*at_start, 0.0);
}

TEST(Collision, AMotionThatStillPassesIsValid) {
  scx::core::Rng rng(5);
  PlanningMap map = scx::test::roomMap();
  for (const std::string check : {"centre", "sphere"}) {
    for (const std::string mode : {"conservative", "optimistic"}) {
      CollisionChecker checker(map, options(mode, check));
      // In the room and in the closet (where the conservative sphere finds no predicted voxels).
      const auto point = [&] {
        return Eigen::Vector3d(rng.bernoulli(0.5) ? rng.uniform(0.5, 1.6) : rng.uniform(2.6, 5.5),
                               rng.uniform(0.5, 3.5), rng.uniform(0.5, 1.9));
      };
      struct Kept {
        Eigen::Vector3d a, b;
        scx::planners::MotionCheck check;
      };
      std::vector<Kept> kept;
      int still = 0, not_still = 0;
      for (int round = 0; round < 30; ++round) {
        // The robot stays, moves a little, or far; the map changes in a few places or not at all.
        if (round % 3 != 0)
          checker.setRobotPosition(round % 3 == 1 ? checker.robotPosition() + Eigen::Vector3d(0.05, 0, 0) : point());
        if (round % 2 == 0) scx::test::editRandomly(map, rng, 3);
        for (Kept& k : kept) {
          if (!checker.stillPasses(k.check, k.a, k.b)) {
            ++not_still;
            continue;
          }
          ++still;
          EXPECT_TRUE(checker.isMotionValid(k.a, k.b)) << mode << " " << check << " round " << round;
          // Other ends are another motion.
          EXPECT_FALSE(checker.stillPasses(k.check, k.b, k.a));
        }
        for (int m = 0; m < 20; ++m) {
          const Eigen::Vector3d a = point(), b = a + Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-1, 1),
                                                                     rng.uniform(-0.3, 0.3));
          if (checker.isMotionValid(a, b)) kept.push_back({a, b, checker.passed(a, b)});
        }
      }
      EXPECT_GT(still, 20) << mode << " " << check;
      EXPECT_GT(not_still, 20) << mode << " " << check;
    }
  }
  // A distance alone changing: the ESDF now puts a surface on the way.
  PlanningMap room = scx::test::roomMap();
  CollisionChecker checker(room, options("optimistic", "centre"));
  const Eigen::Vector3d a(3.0, 1.0, 1.2), b(3.0, 2.0, 1.2);
  ASSERT_TRUE(checker.isMotionValid(a, b));
  const scx::planners::MotionCheck passed = checker.passed(a, b);
  room.set(room.index({3.0, 1.5, 1.2}), VoxelState::Free, Source::Measured, 0.0f, 0.0f);
  EXPECT_FALSE(checker.isMotionValid(a, b));
  EXPECT_FALSE(checker.stillPasses(passed, a, b));
}
