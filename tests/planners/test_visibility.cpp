// Visible sets (eq:ray_casting) against a per-voxel line-of-sight test, blocking against
// non-blocking ray casting, the five gains against brute-force sums over the visible set, and yaw
// optimisation (eq:yaw_optimization).
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "benchmark_map.h"
#include "scx/core/rng.h"
#include "scx/dynamics/trajectory.h"
#include "scx/planners/gain.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::planners::GainEvaluator;
using scx::planners::GainOptions;
using scx::planners::PlanningBounds;
using scx::planners::PlanningMap;
using scx::planners::VisibleVoxel;

namespace {

constexpr double kVoxel = 0.08;

PlanningBounds handBounds() {
  PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {4.0, 4.0, 2.4};
  return b;
}

// Hand-made maps are seen within 1 m: their walls (0.77 m ahead) at less than 45 deg incidence, where
// a voxel's centre is in sight exactly when the face it turns to the sensor is.
constexpr double kRange = 1.0;

GainOptions denseOptions(const std::string& kind, const std::string& mode) {
  GainOptions o;
  o.kind = kind;
  o.ray_casting.mode = mode;
  o.ray_casting.range = kRange;
  o.ray_casting.ray_spacing = 0.5;  // rays denser than voxels: every voxel in view is reached
  return scx::test::fittedGain(o);
}

bool blocks(const PlanningMap& map, size_t i, bool predicted_blocks) {
  const auto c = map.code(i);
  return scx::planners::codeState(c) == VoxelState::Occupied &&
         (scx::planners::codeSource(c) != Source::Predicted || predicted_blocks);
}

// In view: within range and vertical FoV (the sensor model of ray_caster.h).
bool inView(const Eigen::Vector3d& d, double range, double vfov_deg) {
  const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y()));
  return d.norm() <= range && std::abs(elevation) <= 0.5 * vfov_deg * M_PI / 180.0;
}

// Line of sight from o to the centre of voxel `target`: no blocking voxel strictly before it along
// the segment (a voxel walk of its own).
bool lineOfSight(const PlanningMap& map, const Eigen::Vector3d& o, const VoxelIndex& target, bool predicted_blocks) {
  const Eigen::Vector3d c = scx::core::voxelCenter(target, kVoxel);
  const Eigen::Vector3d d = c - o;
  VoxelIndex v = map.index(o);
  double t_max[3], t_delta[3];
  int step[3];
  for (int i = 0; i < 3; ++i) {
    step[i] = d[i] > 0 ? 1 : -1;
    if (d[i] == 0.0) {
      t_max[i] = t_delta[i] = INFINITY;
      continue;
    }
    const double boundary = (v[i] + (d[i] > 0 ? 1 : 0)) * kVoxel;
    t_max[i] = (boundary - o[i]) / d[i];
    t_delta[i] = kVoxel / std::abs(d[i]);
  }
  while (v != target) {
    if (!map.contains(v)) return false;
    if (blocks(map, map.linear(v), predicted_blocks)) return false;
    const int axis = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[axis] > 1.0) break;  // reached the target's voxel's centre
    v[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
  return true;
}

std::set<size_t> bruteForceVisible(const PlanningMap& map, const Eigen::Vector3d& o, double range, double vfov_deg,
                                   bool predicted_blocks) {
  std::set<size_t> out;
  for (size_t i = 0; i < map.size(); ++i) {
    const VoxelIndex v = map.voxelAt(i);
    if (!inView(scx::core::voxelCenter(v, kVoxel) - o, range, vfov_deg)) continue;
    if (lineOfSight(map, o, v, predicted_blocks)) out.insert(i);
  }
  return out;
}

// The voxels of one set missing from the other, for failure messages.
std::string difference(const PlanningMap& map, const std::set<size_t>& a, const std::set<size_t>& b) {
  std::string out;
  for (size_t i : a)
    if (!b.count(i))
      out += " (" + std::to_string(map.voxelAt(i).x()) + "," + std::to_string(map.voxelAt(i).y()) + "," +
             std::to_string(map.voxelAt(i).z()) + ")";
  return out;
}

std::set<size_t> indices(const std::vector<VisibleVoxel>& visible) {
  std::set<size_t> out;
  for (const auto& v : visible) out.insert(v.index);
  return out;
}

void fill(PlanningMap& map, VoxelState state, Source source) {
  for (size_t i = 0; i < map.size(); ++i) map.set(map.voxelAt(i), state, source, 0.5f);
}

// A plane of voxels at x index ix across the whole map.
void wall(PlanningMap& map, int ix, VoxelState state, Source source) {
  for (size_t i = 0; i < map.size(); ++i)
    if (map.voxelAt(i).x() == ix) map.set(map.voxelAt(i), state, source, 0.9f);
}

const Eigen::Vector3d kOrigin(1.23, 2.01, 1.17);

}  // namespace

TEST(Visibility, EmptyMapSeesEveryVoxelInView) {
  PlanningMap map(handBounds(), kVoxel);
  GainEvaluator gain(map, denseOptions("exp", "blocking"));
  std::vector<VisibleVoxel> visible;
  gain.evaluate(kOrigin, 0.0, visible);
  EXPECT_EQ(indices(visible), bruteForceVisible(map, kOrigin, kRange, 73.7, true));
  EXPECT_EQ(indices(visible).size(), visible.size());  // each voxel once
  for (const auto& v : visible) EXPECT_EQ(v.weight, 1.0f);
}

TEST(Visibility, MeasuredWallHidesWhatIsBehindIt) {
  PlanningMap map(handBounds(), kVoxel);
  fill(map, VoxelState::Free, Source::Measured);
  wall(map, 25, VoxelState::Occupied, Source::Measured);  // x in [2.0, 2.08)
  GainEvaluator gain(map, denseOptions("exp", "non_blocking"));
  std::vector<VisibleVoxel> visible;
  gain.evaluate(kOrigin, 0.0, visible);
  const std::set<size_t> expected = bruteForceVisible(map, kOrigin, kRange, 73.7, false);
  EXPECT_EQ(indices(visible), expected) << "cast only:" << difference(map, indices(visible), expected)
                                        << "\nline of sight only:" << difference(map, expected, indices(visible));
  size_t on_wall = 0;
  for (size_t i : expected) {
    EXPECT_LE(map.voxelAt(i).x(), 25);
    on_wall += map.voxelAt(i).x() == 25;
  }
  EXPECT_GT(on_wall, 100u);
}

TEST(Visibility, BlockingAndNonBlockingDifferExactlyBehindPredictedOccupiedVoxels) {
  PlanningMap map(handBounds(), kVoxel);
  fill(map, VoxelState::Unknown, Source::None);
  wall(map, 25, VoxelState::Occupied, Source::Predicted);  // x in [2.0, 2.08)
  std::vector<VisibleVoxel> blocking, non_blocking;
  GainEvaluator(map, denseOptions("exp", "blocking")).evaluate(kOrigin, 0.0, blocking);
  GainEvaluator(map, denseOptions("exp", "non_blocking")).evaluate(kOrigin, 0.0, non_blocking);
  const std::set<size_t> b = indices(blocking), n = indices(non_blocking);
  EXPECT_EQ(b, bruteForceVisible(map, kOrigin, kRange, 73.7, true));
  EXPECT_EQ(n, bruteForceVisible(map, kOrigin, kRange, 73.7, false));
  EXPECT_TRUE(std::includes(n.begin(), n.end(), b.begin(), b.end()));
  // The difference: exactly the voxels whose line of sight crosses a predicted occupied voxel.
  size_t hidden = 0;
  for (size_t i : n) {
    const bool crosses = !lineOfSight(map, kOrigin, map.voxelAt(i), true);
    EXPECT_EQ(b.count(i) == 0, crosses) << map.voxelAt(i).transpose();
    hidden += crosses;
  }
  EXPECT_GT(hidden, 100u);
  EXPECT_GT(n.size(), b.size());
}

TEST(Visibility, GainsEqualBruteForceSumsOverTheVisibleSet) {
  PlanningMap map(handBounds(), kVoxel);
  scx::core::Rng rng(7);
  // Every voxel class the gains tell apart; nothing blocks in non_blocking mode.
  const std::pair<VoxelState, Source> classes[] = {{VoxelState::Free, Source::Measured},
                                                   {VoxelState::Free, Source::Predicted},
                                                   {VoxelState::Occupied, Source::Predicted},
                                                   {VoxelState::Unknown, Source::Predicted},
                                                   {VoxelState::Unknown, Source::None}};
  for (size_t i = 0; i < map.size(); ++i) {
    const auto& c = classes[rng.uniformInt(0, 4)];
    map.set(map.voxelAt(i), c.first, c.second, static_cast<float>(rng.uniform()));
  }
  for (const std::string kind : {"exp", "sc", "hybrid", "occ", "conf"}) {
    GainEvaluator gain(map, denseOptions(kind, "non_blocking"));
    std::vector<VisibleVoxel> visible;
    const scx::planners::ViewGain view = gain.evaluate(kOrigin, 0.3, visible);
    EXPECT_EQ(indices(visible), bruteForceVisible(map, kOrigin, kRange, 73.7, false)) << kind;
    // The paper's I(v), by hand.
    const auto value = [&](size_t i) {
      const VoxelState s = scx::planners::codeState(map.code(i));
      const Source src = scx::planners::codeSource(map.code(i));
      const bool in_s = src == Source::Measured;
      const bool in_p = src == Source::Predicted && s != VoxelState::Unknown;
      const double p = map.probability(i);
      if (kind == "exp") return in_s ? 0.0 : 1.0;
      if (kind == "sc") return in_p ? 1.0 : 0.0;
      if (kind == "hybrid") return in_p ? 2.0 : (in_s ? 0.0 : 1.0);
      if (kind == "occ") return in_p && s == VoxelState::Occupied ? 1.0 : 0.0;
      return in_p ? std::abs(0.5 - p) : 0.0;
    };
    std::vector<double> sections(12, 0.0);
    for (const auto& v : visible) {
      const Eigen::Vector3d d = scx::core::voxelCenter(map.voxelAt(v.index), kVoxel) - kOrigin;
      double az = std::atan2(d.y(), d.x());
      if (az < 0) az += 2 * M_PI;
      const int section = static_cast<int>(az / (M_PI / 6));
      EXPECT_EQ(v.section, section);
      sections[static_cast<size_t>(section)] += value(v.index);
    }
    double best = -1.0;
    for (int first = 0; first < 12; ++first)
      best = std::max(best, sections[static_cast<size_t>(first)] + sections[static_cast<size_t>((first + 1) % 12)] +
                                sections[static_cast<size_t>((first + 2) % 12)]);
    EXPECT_NEAR(view.gain, best, 1e-9 * best) << kind;
    const double window = sections[static_cast<size_t>(view.first_section)] +
                          sections[static_cast<size_t>((view.first_section + 1) % 12)] +
                          sections[static_cast<size_t>((view.first_section + 2) % 12)];
    EXPECT_NEAR(window, best, 1e-9 * best) << kind;
    EXPECT_NEAR(view.yaw, gain.windowYaw(view.first_section), 1e-12);
  }
}

TEST(Visibility, EqualWindowsFaceTheDirectionOfTravel) {
  PlanningMap map(handBounds(), kVoxel);
  fill(map, VoxelState::Free, Source::Measured);  // no gain anywhere: every window ties
  GainEvaluator gain(map, denseOptions("exp", "blocking"));
  for (double travel : {1.0, -2.0, 3.0}) {
    const scx::planners::ViewGain view = gain.evaluate(kOrigin, travel);
    EXPECT_EQ(view.gain, 0.0);
    for (int first = 0; first < 12; ++first)
      EXPECT_LE(std::abs(scx::dynamics::angleDifference(view.yaw, travel)),
                std::abs(scx::dynamics::angleDifference(gain.windowYaw(first), travel)) + 1e-12);
  }
}

TEST(Visibility, IterativeCastingEstimatesTheVisibleCountOnTheBenchmarkMap) {
  const scx::test::BenchmarkMap bench = scx::test::makeBenchmarkMap();
  PlanningMap map(bench.bounds, kVoxel);
  map.updateFromMap(*bench.map, &bench.measured->esdf(), bench.world.start);
  GainOptions options;  // the defaults fitted to the default camera: 5 m range, rays at most 5 voxels apart
  options.kind = "exp";
  options = scx::test::fittedGain(options);
  GainEvaluator gain(map, options);
  for (const Eigen::Vector3d& o : bench.viewpoints) {
    std::vector<VisibleVoxel> visible;
    gain.evaluate(o, 0.0, visible);
    double estimate = 0.0;
    for (const auto& v : visible) estimate += v.weight;
    const double truth = static_cast<double>(
        bruteForceVisible(map, o, options.ray_casting.range, options.ray_casting.vertical_fov_deg, true).size());
    RecordProperty("estimate_over_truth_" + std::to_string(&o - bench.viewpoints.data()),
                   std::to_string(estimate / truth));
    EXPECT_NEAR(estimate / truth, 1.0, 0.05) << "at " << o.transpose() << ": " << estimate << " vs " << truth;
  }
}
