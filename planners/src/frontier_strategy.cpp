#include "frontier_strategy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_set>

#include <Eigen/Eigenvalues>

#include "atsp.h"
#include "scx/core/error.h"
#include "scx/core/voxel_sphere.h"
#include "scx/core/voxel_walk.h"
#include "scx/maps/layer.h"
#include "scx/planners/exploration_planner.h"

namespace scx::planners {
namespace {

using core::Source;
using core::VoxelState;

// A leg no path was found for: the tour puts it last.
constexpr double kNoPathCost = 1e6;
// A code no voxel has (codes use 4 bits): every voxel counts as changed at the first update.
constexpr VoxelCode kNeverSeen = 0xFF;
constexpr uint64_t kNeverLooked = std::numeric_limits<uint64_t>::max();

std::array<uint8_t, kVoxelCodes> everyCodeItsOwnClass() {
  std::array<uint8_t, kVoxelCodes> classes{};
  for (size_t c = 0; c < classes.size(); ++c) classes[c] = static_cast<uint8_t>(c);
  return classes;
}
// Where the tour checker's clearing sphere lies: nowhere near the bounds.
const Eigen::Vector3d kNowhere = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());

double heading(const Eigen::Vector3d& d, double otherwise) {
  return d.head<2>().norm() > 1e-9 ? std::atan2(d.y(), d.x()) : otherwise;
}

}  // namespace

FrontierStrategy::FrontierStrategy(const StrategyContext& c)
    : options_(c.options),
      section_(c.section),
      o_(c.kind_options.as<FrontierOptions>()),
      map_(c.map),
      checker_(c.checker),
      tour_checker_(c.map, c.checker.options()),
      predicted_is_known_(o_.definition == "predicted"),
      caster_(c.map, c.options.gain.ray_casting, c.options.gain.yaw_sections),
      window_(c.options.gain.yaw_window),
      paths_(c.map, c.checker, o_.path_resolution, o_.max_path_cells),
      tour_paths_(c.map, tour_checker_, o_.tour_path_resolution, o_.max_path_cells, o_.max_detour),
      frontier_(c.map.size(), 0),
      label_(c.map.size(), -1),
      visits_(c.map.size(), 0),
      looks_(c.map.size(), 0),
      seen_code_(c.map.size(), kNeverSeen),
      seen_distance_(c.map.size(), std::numeric_limits<float>::quiet_NaN()),
      all_changes_{c.map.changes().track(transitionsBetween(everyCodeItsOwnClass())), false, true},
      block_seen_(c.map.changes().blockCount(), kNeverLooked) {
  o_.validate(section_);
  tour_checker_.setRobotPosition(kNowhere);
}

bool FrontierStrategy::isFrontier(size_t i) const {
  const VoxelCode c = map_.code(i);
  if (codeState(c) != VoxelState::Free || codeSource(c) != Source::Measured) return false;
  if (visits_[i] >= o_.max_visits || looks_[i] >= o_.max_looks) return false;
  const core::VoxelIndex v = map_.voxelAt(i);
  for (int axis = 0; axis < 3; ++axis)
    for (int step : {-1, 1}) {
      core::VoxelIndex n = v;
      n[axis] += step;
      if (!map_.contains(n)) continue;
      const VoxelCode nc = map_.code(map_.linear(n));
      const bool unknown =
          predicted_is_known_ ? codeState(nc) == VoxelState::Unknown : codeSource(nc) != Source::Measured;
      if (unknown) return true;
    }
  return false;
}

bool FrontierStrategy::nearUnknown(const Eigen::Vector3d& p) const {
  if (o_.viewpoint_clearance <= 0.0) return false;
  return !core::everyVoxelInSphere(p, o_.viewpoint_clearance, map_.voxelSize(), [&](const core::VoxelIndex& v, double) {
    return !map_.contains(v) || codeState(map_.code(map_.linear(v))) != VoxelState::Unknown;
  });
}

void FrontierStrategy::removeCluster(int id) {
  const auto it = clusters_.find(id);
  if (it == clusters_.end()) return;
  for (uint32_t i : it->second.voxels) label_[i] = -1;
  clusters_.erase(it);
  dropCosts(id);
}

void FrontierStrategy::dropCosts(int id) {
  for (auto p = pair_cost_.begin(); p != pair_cost_.end();)
    p = p->first.first == id || p->first.second == id ? pair_cost_.erase(p) : std::next(p);
}

void FrontierStrategy::addClusters(std::vector<uint32_t> voxels, std::map<std::vector<uint32_t>, Cluster>& replaced,
                                   std::vector<int>& created) {
  // Split across the principal axis where the spread along it is too wide (FUEL's splitting).
  if (voxels.size() >= 2) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (uint32_t i : voxels) mean += core::voxelCenter(map_.voxelAt(i), map_.voxelSize());
    mean /= static_cast<double>(voxels.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (uint32_t i : voxels) {
      const Eigen::Vector3d d = core::voxelCenter(map_.voxelAt(i), map_.voxelSize()) - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d axis = solver.eigenvectors().col(2);  // the largest eigenvalue's
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (uint32_t i : voxels) {
      const double s = (core::voxelCenter(map_.voxelAt(i), map_.voxelSize()) - mean).dot(axis);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    if (hi - lo > o_.max_cluster_extent) {
      std::vector<uint32_t> low, high;
      for (uint32_t i : voxels)
        ((core::voxelCenter(map_.voxelAt(i), map_.voxelSize()) - mean).dot(axis) <= 0.0 ? low : high).push_back(i);
      if (!low.empty() && !high.empty()) {
        addClusters(std::move(low), replaced, created);
        addClusters(std::move(high), replaced, created);
        return;
      }
    }
  }
  if (static_cast<int>(voxels.size()) < o_.min_cluster_size) return;
  std::sort(voxels.begin(), voxels.end());
  Cluster c;
  const auto same = replaced.find(voxels);
  if (same != replaced.end()) {
    c = std::move(same->second);
    replaced.erase(same);
  } else {
    c.id = next_id_++;
    c.wait = o_.unreachable_wait;
    for (uint32_t i : voxels) c.centroid += core::voxelCenter(map_.voxelAt(i), map_.voxelSize());
    c.centroid /= static_cast<double>(voxels.size());
    c.voxels = std::move(voxels);
    pending_.push_back(c.id);
    created.push_back(c.id);
  }
  for (uint32_t i : c.voxels) label_[i] = c.id;
  clusters_.emplace(c.id, std::move(c));
}

void FrontierStrategy::mapChanged(const Eigen::Vector3d& center, double radius) {
  const core::VoxelIndex map_lo = map_.origin(), map_hi = map_.origin() + map_.dims() - core::VoxelIndex::Ones();
  core::VoxelIndex lo = map_lo, hi = map_hi;
  if (std::isfinite(radius)) {
    lo = lo.cwiseMax(map_.index(center - Eigen::Vector3d::Constant(radius)));
    hi = hi.cwiseMin(map_.index(center + Eigen::Vector3d::Constant(radius)));
  }
  // The voxels whose code changed since the last update (frontier flags read codes alone), and
  // those whose change can alter a collision check: a code, or an ESDF distance unless it stays above
  // the robot's radius (and measured or not), which the checks compare it with only. Only the cells
  // the map's change record has changed since a block was last looked at all through are compared.
  std::vector<uint32_t> recoded, dirty;
  const float robot_radius = static_cast<float>(checker_.options().radius);
  const auto compare = [&](const core::VoxelIndex& v) {
    const size_t i = map_.linear(v);
    const float d = map_.distance(i), seen = seen_distance_[i];
    const bool code_changed = seen_code_[i] != map_.code(i);
    const bool distance_changed = !(seen == d || (std::isnan(d) && std::isnan(seen)));
    if (!code_changed && !distance_changed) return;
    seen_code_[i] = map_.code(i);
    seen_distance_[i] = d;
    if (code_changed) recoded.push_back(static_cast<uint32_t>(i));
    if (code_changed || !(seen > robot_radius && d > robot_radius && std::isinf(seen) == std::isinf(d)))
      dirty.push_back(static_cast<uint32_t>(i));
  };
  const MapChanges& changes = map_.changes();
  MapChanges::CellMask every;
  every.fill(~uint64_t{0});
  const core::BlockIndex first = core::blockIndex(lo, maps::kBlockSize), last = core::blockIndex(hi, maps::kBlockSize);
  for (int bz = first.z(); bz <= last.z(); ++bz)
    for (int by = first.y(); by <= last.y(); ++by)
      for (int bx = first.x(); bx <= last.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const size_t block = changes.blockLinear(b);
        const uint64_t since = block_seen_[block];
        const std::vector<MapChanges::BlockCells> cells =
            since == kNeverLooked
                ? std::vector<MapChanges::BlockCells>{{static_cast<uint32_t>(block), every}}
                : changes.cellsChangedSince(since, all_changes_, {{static_cast<uint32_t>(block), every}});
        const core::VoxelIndex from = lo.cwiseMax(b * maps::kBlockSize);
        const core::VoxelIndex to =
            hi.cwiseMin(b * maps::kBlockSize + core::VoxelIndex::Constant(maps::kBlockSize - 1));
        for (const MapChanges::BlockCells& c : cells)
          for (size_t w = 0; w < c.cells.size(); ++w)
            for (uint64_t bits = c.cells[w]; bits != 0; bits &= bits - 1) {
              const int cell = static_cast<int>(64 * w) + __builtin_ctzll(bits);
              if (cell >= MapChanges::kCellsPerBlock) break;
              const core::VoxelIndex v0 = changes.cellFirstVoxel(block, cell);
              for (int z = std::max(v0.z(), from.z()); z <= std::min(v0.z() + MapChanges::kCellSize - 1, to.z()); ++z)
                for (int y = std::max(v0.y(), from.y()); y <= std::min(v0.y() + MapChanges::kCellSize - 1, to.y()); ++y)
                  for (int x = std::max(v0.x(), from.x()); x <= std::min(v0.x() + MapChanges::kCellSize - 1, to.x());
                       ++x)
                    compare({x, y, z});
            }
        // Looked at all through when the box holds every voxel the block has in the map.
        const core::VoxelIndex in_lo = map_lo.cwiseMax(b * maps::kBlockSize);
        const core::VoxelIndex in_hi =
            map_hi.cwiseMin(b * maps::kBlockSize + core::VoxelIndex::Constant(maps::kBlockSize - 1));
        if ((from.array() <= in_lo.array()).all() && (to.array() >= in_hi.array()).all())
          block_seen_[block] = changes.revision();
      }
  // In the map's voxel order, whatever order the blocks were looked at in (cluster ids follow it).
  std::sort(recoded.begin(), recoded.end());
  std::sort(dirty.begin(), dirty.end());
  forgetPathsThrough(dirty);
  // Frontier flags can change at a changed voxel and its 6-neighbours; the clusters holding or
  // touching a voxel whose flag changed are rebuilt with the whole components they belong to.
  std::vector<uint32_t> flipped;
  const auto refresh = [&](const core::VoxelIndex& v) {
    if (!map_.contains(v)) return;
    const size_t i = map_.linear(v);
    const uint8_t now = isFrontier(i);
    if (now == frontier_[i]) return;
    frontier_[i] = now;
    flipped.push_back(static_cast<uint32_t>(i));
  };
  for (uint32_t i : recoded) {
    const core::VoxelIndex v = map_.voxelAt(i);
    refresh(v);
    for (int axis = 0; axis < 3; ++axis)
      for (int step : {-1, 1}) {
        core::VoxelIndex n = v;
        n[axis] += step;
        refresh(n);
      }
  }
  rebuildAround(flipped);
}

void FrontierStrategy::rebuildAround(const std::vector<uint32_t>& flipped) {
  std::map<std::vector<uint32_t>, Cluster> replaced;
  const auto release = [&](int id) {
    const auto it = clusters_.find(id);
    if (it == clusters_.end()) return;
    for (uint32_t i : it->second.voxels) label_[i] = -1;
    replaced.emplace(it->second.voxels, std::move(it->second));
    clusters_.erase(it);
  };
  std::vector<uint32_t> seeds;
  for (uint32_t i : flipped) {
    const core::VoxelIndex v = map_.voxelAt(i);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const core::VoxelIndex n = v + core::VoxelIndex(dx, dy, dz);
          if (map_.contains(n) && label_[map_.linear(n)] >= 0) release(label_[map_.linear(n)]);
        }
    if (frontier_[i]) seeds.push_back(i);
  }
  for (const auto& [voxels, gone] : replaced) seeds.insert(seeds.end(), voxels.begin(), voxels.end());
  // Connected components (26-neighbourhood) of the frontier voxels from the seeds; a component that
  // reaches a cluster kept so far takes it in, so that every component is rebuilt whole.
  std::vector<int> created;
  std::vector<uint32_t> stack;
  constexpr int32_t kVisited = -2;
  // The voxels of the components rebuilt here: a part of one that addClusters ignored (split off
  // below min_cluster_size) keeps no label, and seeding from it again would flood the component anew
  // and release the clusters it has just made.
  std::unordered_set<uint32_t> rebuilt;
  for (uint32_t seed : seeds) {
    if (!frontier_[seed] || label_[seed] != -1 || rebuilt.count(seed)) continue;
    std::vector<uint32_t> component{seed};
    label_[seed] = kVisited;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const core::VoxelIndex v = map_.voxelAt(stack.back());
      stack.pop_back();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const core::VoxelIndex n = v + core::VoxelIndex(dx, dy, dz);
            if (!map_.contains(n)) continue;
            const uint32_t j = static_cast<uint32_t>(map_.linear(n));
            if (!frontier_[j] || label_[j] == kVisited) continue;
            if (label_[j] >= 0) release(label_[j]);
            label_[j] = kVisited;
            component.push_back(j);
            stack.push_back(j);
          }
    }
    for (uint32_t i : component) label_[i] = -1;
    rebuilt.insert(component.begin(), component.end());
    addClusters(std::move(component), replaced, created);
  }
  // New clusters inherit the viewpoints of the replaced cluster they share most voxels with.
  std::map<uint32_t, const Cluster*> old_owner;
  for (const auto& [voxels, gone] : replaced) {
    dropCosts(gone.id);
    for (uint32_t i : voxels) old_owner[i] = &gone;
  }
  for (int id : created) {
    Cluster& c = clusters_.at(id);
    std::map<const Cluster*, int> shared;
    for (uint32_t i : c.voxels) {
      const auto it = old_owner.find(i);
      if (it != old_owner.end()) ++shared[it->second];
    }
    const auto most = std::max_element(shared.begin(), shared.end(), [](const auto& a, const auto& b) {
      return a.second < b.second || (a.second == b.second && a.first->id > b.first->id);
    });
    if (most != shared.end()) c.inherited = ready(*most->first) ? most->first->viewpoints : most->first->inherited;
  }
}

void FrontierStrategy::forgetPathsThrough(const std::vector<uint32_t>& dirty) {
  // The changed blocks of the layers' grid, each grown by what a collision check at a point reads.
  std::unordered_set<core::BlockIndex, core::IndexHash> blocks;
  for (uint32_t i : dirty) blocks.insert(core::blockIndex(map_.voxelAt(i), maps::kBlockSize));
  const double grow = checker_.options().radius + 2.0 * map_.voxelSize();
  std::vector<Eigen::AlignedBox3d> changed;
  const double side = maps::kBlockSize * map_.voxelSize();
  for (const core::BlockIndex& b : blocks) {
    const Eigen::Vector3d low = b.cast<double>() * side;
    changed.emplace_back(low - Eigen::Vector3d::Constant(grow), low + Eigen::Vector3d::Constant(side + grow));
    tour_paths_.forget(changed.back());
  }
  for (auto p = pair_cost_.begin(); p != pair_cost_.end();) {
    const bool touched = std::any_of(changed.begin(), changed.end(), [&](const Eigen::AlignedBox3d& box) {
      return p->second.searched.intersects(box);
    });
    p = touched ? pair_cost_.erase(p) : std::next(p);
  }
}

bool FrontierStrategy::targetObsolete() const {
  // FUEL's "mostly covered": under half of the target's frontier voxels are still frontier.
  if (target_cluster_ < 0 || clusters_.count(target_cluster_)) return false;
  size_t left = 0;
  for (uint32_t i : target_voxels_) left += frontier_[i];
  return 2 * left < target_voxels_.size();
}

bool FrontierStrategy::inLineOfSight(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const core::VoxelIndex end = map_.index(to);
  bool clear = true;
  core::walkVoxels(from, to, map_.voxelSize(), [&](const core::VoxelIndex& v) {
    if (v == end) return false;
    if (!map_.contains(v) || caster_.blocks(map_.code(map_.linear(v)))) clear = false;
    return clear;
  });
  return clear;
}

FrontierStrategy::Viewpoint FrontierStrategy::view(const Cluster& c, const Eigen::Vector3d& p) const {
  const size_t n = c.voxels.size();
  const size_t stride = std::max<size_t>(
      1, (n + static_cast<size_t>(o_.coverage_samples) - 1) / static_cast<size_t>(o_.coverage_samples));
  std::vector<double> sums(static_cast<size_t>(caster_.sections()), 0.0);
  size_t sampled = 0;
  int section = 0;
  for (size_t k = 0; k < n; k += stride) {
    ++sampled;
    const Eigen::Vector3d q = core::voxelCenter(map_.voxelAt(c.voxels[k]), map_.voxelSize());
    const Eigen::Vector3d d = q - p;
    if (!caster_.inView(d) || !inLineOfSight(p, q)) continue;
    section = caster_.sectionOf(d.x(), d.y(), section);
    sums[static_cast<size_t>(section)] += 1.0;
  }
  const ViewGain best = bestWindow(sums, window_, std::atan2(c.centroid.y() - p.y(), c.centroid.x() - p.x()));
  return {p, best.yaw, best.gain * static_cast<double>(n) / static_cast<double>(std::max<size_t>(sampled, 1))};
}

void FrontierStrategy::evaluate(Cluster& c) {
  // Candidate k: ring, angle and level, the rings staggered by half an angle step.
  const int k = c.evaluated++;
  const int level = k % o_.viewpoint_levels;
  const int angle = k / o_.viewpoint_levels % o_.viewpoint_angles;
  const int ring = k / (o_.viewpoint_levels * o_.viewpoint_angles);
  const double r = o_.viewpoint_rings == 1
                       ? 0.5 * (o_.viewpoint_radius_min + o_.viewpoint_radius_max)
                       : o_.viewpoint_radius_min +
                             (o_.viewpoint_radius_max - o_.viewpoint_radius_min) * ring / (o_.viewpoint_rings - 1.0);
  const double a = 2.0 * M_PI * (angle + 0.5 * (ring % 2)) / o_.viewpoint_angles;
  // The levels centre on the cluster's height, kept within the middle third of the bounds' height:
  // a frontier at the floor or the ceiling is seen from further up or down, not flown to.
  const PlanningBounds& b = map_.bounds();
  const double third = (b.max.z() - b.min.z()) / 3.0;
  Eigen::Vector3d p = c.centroid + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  p.z() = std::clamp(p.z(), b.min.z() + third, b.max.z() - third) +
          (level - 0.5 * (o_.viewpoint_levels - 1)) * o_.viewpoint_level_spacing;
  const double margin = checker_.options().radius + map_.voxelSize();
  p.z() = std::clamp(p.z(), b.min.z() + margin, std::max(b.min.z() + margin, b.max.z() - margin));
  if (!map_.containsPoint(p) || !tour_checker_.isValid(p) || nearUnknown(p)) return;
  const Viewpoint v = view(c, p);
  if (v.coverage < o_.min_coverage) return;
  const auto at = std::upper_bound(c.viewpoints.begin(), c.viewpoints.end(), v,
                                   [](const Viewpoint& x, const Viewpoint& y) { return x.coverage > y.coverage; });
  c.viewpoints.insert(at, v);
  if (static_cast<int>(c.viewpoints.size()) > o_.viewpoints_kept) c.viewpoints.pop_back();
}

void FrontierStrategy::spend(int budget) {
  for (int k = 0; k < budget && !pending_.empty();) {
    const auto it = clusters_.find(pending_.front());
    if (it == clusters_.end() || ready(it->second)) {  // a removed or finished cluster costs nothing
      pending_.pop_front();
      continue;
    }
    evaluate(it->second);
    ++spent_;
    ++k;
    if (ready(it->second)) {  // its own viewpoints from now on: the costs of the inherited ones go
      it->second.inherited.clear();
      dropCosts(it->first);
    }
  }
}

double FrontierStrategy::legCost(double length, double yaw_from, double yaw_to) const {
  return std::max(length / options_.limits.v_max,
                  std::abs(dynamics::angleDifference(yaw_to, yaw_from)) / options_.limits.yaw_rate_max);
}

double FrontierStrategy::pathLength(const std::vector<Eigen::Vector3d>& points) const {
  double length = 0.0;
  for (size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  return length;
}

double FrontierStrategy::pairCost(int from, int to) {
  const std::pair<int, int> key{from, to};
  auto it = pair_cost_.find(key);
  if (it == pair_cost_.end()) {
    const Viewpoint& a = targetViewpoints(clusters_.at(from)).front();
    const Viewpoint& b = targetViewpoints(clusters_.at(to)).front();
    const auto path = tour_paths_.find(a.position, b.position);
    it = pair_cost_
             .emplace(key,
                      PairCost{path ? legCost(pathLength(*path), a.yaw, b.yaw) : kNoPathCost, tour_paths_.searched()})
             .first;
  }
  return it->second.cost;
}

bool FrontierStrategy::entersUnseen(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const CollisionOptions& c = checker_.options();
  const int steps = std::max(1, checker_.motionSteps((b - a).norm()));
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / steps);
    const bool seen = core::everyVoxelInSphere(p, c.radius, map_.voxelSize(), [&](const core::VoxelIndex& v, double) {
      return !map_.contains(v) || codeSource(map_.code(map_.linear(v))) == Source::Measured ||
             (core::voxelCenter(v, map_.voxelSize()) - checker_.robotPosition()).norm() <= c.clearing_radius;
    });
    if (!seen) return true;
  }
  return false;
}

std::vector<dynamics::Waypoint> FrontierStrategy::waypoints(const std::vector<Eigen::Vector3d>& points,
                                                            double start_yaw,
                                                            const std::map<size_t, double>& views) const {
  // Where a leg takes the robot's sphere into space the sensor has not measured, the camera faces
  // the leg's heading from before the leg begins, turning to the next heading (or to the view that
  // ends the leg) only within the distance the turn (on its ramp) takes at full speed before the
  // leg's end, and from the last yaw to the heading as early: those yaws are keys the trajectory
  // keeps (aimed waypoints), so that unseen space is in front of the camera when it is entered.
  // Through measured space the only keys are the views (and the heading of an unseen leg next): the
  // yaw turns to the next key on its own ramp while the robot flies at speed.
  const dynamics::RampLimits& l = options_.limits;
  const auto turn_distance = [&](double from, double to) {
    return l.v_max *
           dynamics::RampProfile(dynamics::angleDifference(to, from), 0.0, l.yaw_rate_max, l.yaw_accel_max).duration();
  };
  std::vector<bool> unseen(points.size(), false);  // leg k ends at points[k]
  for (size_t k = 1; k < points.size(); ++k) unseen[k] = entersUnseen(points[k - 1], points[k]);
  std::vector<dynamics::Waypoint> out{{points.front(), start_yaw, false}};
  double yaw = start_yaw;
  for (size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector3d a = points[k - 1], d = points[k] - a;
    const double h = heading(d, yaw);
    const auto view = views.find(k);
    const bool is_view = view != views.end();
    const bool onward_unseen = k + 1 < points.size() && unseen[k + 1];
    const double next = is_view ? view->second : heading(points[std::min(k + 1, points.size() - 1)] - points[k], h);
    if (!unseen[k]) {
      const bool key = is_view || onward_unseen;
      out.push_back({points[k], key ? next : yaw, is_view, key && !is_view});
      if (key) yaw = next;
      continue;
    }
    const double length = d.norm();
    if (length > 1e-9) {
      const double early = std::min(0.5 * length, turn_distance(yaw, h));
      const double late = std::min(0.5 * length, turn_distance(h, next));
      if (early > 1e-6 && early < length - late) out.push_back({a + d * (early / length), h, false, true});
      if (late > 1e-6 && length - late > early + 1e-6)
        out.push_back({a + d * ((length - late) / length), h, false, true});
    }
    out.push_back({points[k], next, is_view, !is_view});
    yaw = next;
  }
  // A pass-through point faces the next key (the yaw a rest-to-rest back-end turns to on the way).
  for (size_t k = out.size() - 1; k-- > 1;)
    if (!out[k].view && !out[k].aim) out[k].yaw = out[k + 1].yaw;
  return out;
}

std::vector<int> FrontierStrategy::order(const std::vector<int>& targets, const std::vector<double>& robot_costs) {
  const size_t n = targets.size() + 1;
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
  for (size_t j = 1; j < n; ++j) cost[0][j] = robot_costs[j - 1];
  for (size_t i = 1; i < n; ++i)
    for (size_t j = 1; j < n; ++j)
      if (i != j) cost[i][j] = pairCost(targets[i - 1], targets[j - 1]);
  const std::vector<int> tour = solveOpenAtsp(cost);
  std::vector<int> out;
  for (size_t k = 1; k < tour.size(); ++k) out.push_back(targets[static_cast<size_t>(tour[k] - 1)]);
  return out;
}

size_t FrontierStrategy::refine(const std::vector<int>& tour,
                                const std::vector<std::vector<double>>& first_costs) const {
  // Layered shortest path: layer 0 the first cluster's viewpoints (costs from the robot along their
  // paths), then each next cluster's viewpoints with straight-line leg costs (a lower bound).
  const size_t layers = std::min(tour.size(), static_cast<size_t>(o_.refine_clusters));
  std::vector<double> best = first_costs[0];
  std::vector<size_t> origin(best.size());
  for (size_t j = 0; j < origin.size(); ++j) origin[j] = j;
  const std::vector<Viewpoint>* previous = &targetViewpoints(clusters_.at(tour[0]));
  for (size_t layer = 1; layer < layers; ++layer) {
    const std::vector<Viewpoint>& here = targetViewpoints(clusters_.at(tour[layer]));
    std::vector<double> next(here.size(), std::numeric_limits<double>::infinity());
    std::vector<size_t> next_origin(here.size(), 0);
    for (size_t j = 0; j < here.size(); ++j)
      for (size_t i = 0; i < previous->size(); ++i) {
        const Viewpoint& a = (*previous)[i];
        const double c = best[i] + legCost((here[j].position - a.position).norm(), a.yaw, here[j].yaw);
        if (c < next[j]) {
          next[j] = c;
          next_origin[j] = origin[i];
        }
      }
    best = std::move(next);
    origin = std::move(next_origin);
    previous = &here;
  }
  return origin[static_cast<size_t>(std::min_element(best.begin(), best.end()) - best.begin())];
}

void FrontierStrategy::countLooks(const dynamics::Waypoint& camera) {
  // The frontier voxels in the camera's view now (in its field of view and within look_range, with
  // nothing in between): one that stays frontier after max_looks of them borders unknown space the
  // sensor does not resolve (behind an edge, inside furniture), and stops being frontier.
  const double reach = o_.look_range + o_.max_cluster_extent;
  std::vector<uint32_t> dropped;
  for (const auto& [id, c] : clusters_) {
    if ((c.centroid - camera.position).norm() > reach) continue;
    for (uint32_t i : c.voxels) {
      const Eigen::Vector3d q = core::voxelCenter(map_.voxelAt(i), map_.voxelSize());
      const Eigen::Vector3d d = q - camera.position;
      if (d.norm() > o_.look_range || !caster_.inView(d) ||
          std::abs(dynamics::angleDifference(std::atan2(d.y(), d.x()), camera.yaw)) > halfView() ||
          !inLineOfSight(camera.position, q))
        continue;
      if (looks_[i] < o_.max_looks && ++looks_[i] == o_.max_looks) dropped.push_back(i);
    }
  }
  for (uint32_t i : dropped) frontier_[i] = 0;
  rebuildAround(dropped);
}

std::optional<PlannerTarget> FrontierStrategy::next(const dynamics::TrajectoryPoint& state) {
  const dynamics::Waypoint from{state.position, state.yaw};
  countLooks(from);
  // The cluster that now holds most of the last target's voxels goes on being the goal while it is
  // not visited and can be reached: replanning refreshes the way there, it does not change the goal
  // (a goal chosen anew at every replan swings between rooms as the robot moves).
  std::map<int, int> holding;
  for (uint32_t i : target_voxels_)
    if (label_[i] >= 0) ++holding[label_[i]];
  int kept = -1;
  for (const auto& [id, n] : holding)
    if (kept == -1 || n > holding.at(kept)) kept = id;
  // Clusters whose best viewpoint the robot is at (in position and in view) are passed by: this step
  // goes elsewhere if anywhere else is worth it.
  const auto at = [&](const Viewpoint& v) {
    return (from.position - v.position).norm() <= o_.visit_distance &&
           std::abs(dynamics::angleDifference(from.yaw, v.yaw)) <= halfView();
  };
  std::vector<int> visited;
  for (const auto& [id, c] : clusters_)
    if (!targetViewpoints(c).empty() && at(targetViewpoints(c).front())) visited.push_back(id);
  // At the viewpoint it was sent to, the robot visits the goal; a goal still there after max_visits
  // visits has an unknown side no viewpoint shows, and its voxels are no frontier any more.
  if (kept >= 0 && target_cluster_ >= 0 && at(target_)) {
    visited.push_back(kept);
    bool used_up = false;
    for (uint32_t i : clusters_.at(kept).voxels) used_up |= ++visits_[i] >= o_.max_visits;
    if (used_up) {  // all its voxels, so that no later change of a neighbour flags one again
      for (uint32_t i : clusters_.at(kept).voxels) {
        visits_[i] = static_cast<uint8_t>(o_.max_visits);
        frontier_[i] = 0;
      }
      removeCluster(kept);
    }
  }
  if (std::count(visited.begin(), visited.end(), kept)) kept = -1;
  target_cluster_ = -1;

  data_ = PlanningData();
  data_.kind = options_.kind;
  std::vector<std::pair<double, int>> nearest;
  for (auto& [id, c] : clusters_) {
    FrontierClusterData cd{id, c.centroid, {}};
    for (uint32_t i : c.voxels) cd.voxels.push_back(core::voxelCenter(map_.voxelAt(i), map_.voxelSize()));
    data_.clusters.push_back(std::move(cd));
    std::vector<Viewpoint>& views = ready(c) ? c.viewpoints : c.inherited;
    if (views.empty() || state.time < c.retry_at) continue;
    // Viewpoints the map has since made unsafe are dropped; their pair costs go with the best one.
    const Viewpoint best = views.front();
    views.erase(std::remove_if(
                    views.begin(), views.end(),
                    [&](const Viewpoint& v) { return !tour_checker_.isValid(v.position) || nearUnknown(v.position); }),
                views.end());
    if (views.empty() || views.front().position != best.position) dropCosts(id);
    if (!views.empty()) nearest.push_back({(views.front().position - from.position).norm(), id});
  }
  const auto was_visited = [&](const auto& n) { return std::count(visited.begin(), visited.end(), n.second) > 0; };
  if (!std::all_of(nearest.begin(), nearest.end(), was_visited))
    nearest.erase(std::remove_if(nearest.begin(), nearest.end(), was_visited), nearest.end());
  std::sort(nearest.begin(), nearest.end());

  // Paths from the robot; the cache of open cells holds for this robot position only.
  paths_.clear();
  const double speed = state.velocity.norm();
  const auto robot_cost = [&](const std::vector<Eigen::Vector3d>& points, double yaw) {
    double c = legCost(pathLength(points), from.yaw, yaw);
    if (speed > 1e-6 && points.size() > 1 && (points[1] - points[0]).norm() > 1e-9) {
      const double cosine = state.velocity.dot(points[1] - points[0]) / (speed * (points[1] - points[0]).norm());
      c += o_.direction_weight * std::acos(std::clamp(cosine, -1.0, 1.0));
    }
    return c;
  };
  std::vector<int> reachable;
  std::vector<double> costs, rates;  // of the reachable: cost [s], frontier voxels seen per second
  std::map<int, std::vector<Eigen::Vector3d>> paths;
  std::vector<int> unreachable;
  // The max_targets nearest, and the next ones as long as none of those tried can be reached (a room
  // whose nearest frontiers lie behind its walls).
  for (size_t k = 0; k < nearest.size() && (k < static_cast<size_t>(o_.max_targets) || reachable.empty()); ++k) {
    const int id = nearest[k].second;
    const Viewpoint& vp = targetViewpoints(clusters_.at(id)).front();
    const auto points = paths_.find(from.position, vp.position);
    PlanningCandidate candidate{id, -1, id, vp.position, vp.yaw, vp.coverage, 0.0, 0.0};
    if (points) {
      clusters_.at(id).unreachable = 0;
      candidate.cost = robot_cost(*points, vp.yaw);
      candidate.utility = vp.coverage / std::max(candidate.cost, 1e-9);
      paths[id] = *points;
      reachable.push_back(id);
      costs.push_back(candidate.cost);
      rates.push_back(candidate.utility);
    } else if (++clusters_.at(id).unreachable >= o_.max_unreachable) {
      unreachable.push_back(id);
    }
    data_.candidates.push_back(candidate);
  }
  for (int id : unreachable) {  // not retried at every step: after a wait that doubles each time
    Cluster& c = clusters_.at(id);
    c.retry_at = state.time + c.wait;
    c.wait *= 2.0;
    c.unreachable = 0;
  }
  if (reachable.empty()) return std::nullopt;

  int chosen = reachable[static_cast<size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin())];
  std::vector<Eigen::Vector3d> points = paths.at(chosen);
  Viewpoint vp = targetViewpoints(clusters_.at(chosen)).front();
  if (o_.ordering != "greedy") {
    // The tour_size cheapest to reach, in FUEL's order; then the first cluster's viewpoint refined
    // with the next clusters'.
    std::vector<size_t> by_cost(reachable.size());
    for (size_t k = 0; k < by_cost.size(); ++k) by_cost[k] = k;
    std::stable_sort(by_cost.begin(), by_cost.end(), [&](size_t a, size_t b) { return costs[a] < costs[b]; });
    by_cost.resize(std::min(by_cost.size(), static_cast<size_t>(o_.tour_size)));
    std::vector<int> targets;
    std::vector<double> robot_costs;
    for (size_t k : by_cost) {
      targets.push_back(reachable[k]);
      robot_costs.push_back(costs[k]);
    }
    data_.tour = order(targets, robot_costs);
    // `rate`: with no goal kept, the tour starts at the cluster whose viewpoint sees most frontier
    // per second of the way there, as an NBV planner's next view would.
    const bool by_rate = kept < 0 && o_.ordering == "rate";
    const int first =
        by_rate ? reachable[static_cast<size_t>(std::max_element(rates.begin(), rates.end()) - rates.begin())] : kept;
    const auto goal = std::find(data_.tour.begin(), data_.tour.end(), first);
    if (goal != data_.tour.end())
      std::rotate(data_.tour.begin(), goal, goal + 1);
    else if (by_rate)
      data_.tour.insert(data_.tour.begin(), first);
    chosen = data_.tour.front();
    const std::vector<Viewpoint>& views = targetViewpoints(clusters_.at(chosen));
    std::vector<std::vector<double>> first_costs(1);
    std::vector<std::optional<std::vector<Eigen::Vector3d>>> first_paths;
    for (const Viewpoint& v : views) {
      first_paths.push_back(&v == &views.front() ? std::optional(paths.at(chosen))
                                                 : paths_.find(from.position, v.position));
      first_costs[0].push_back(first_paths.back() ? robot_cost(*first_paths.back(), v.yaw)
                                                  : std::numeric_limits<double>::infinity());
    }
    const size_t pick = refine(data_.tour, first_costs);
    points = *first_paths[pick];
    vp = views[pick];
  }
  data_.chosen = chosen;

  PlannerTarget target{{}, 0.0, vp.coverage, 0.0};
  target_cluster_ = chosen;
  target_ = vp;
  target_voxels_ = clusters_.at(chosen).voxels;
  // The motion flies on through the viewpoints of the next clusters of the tour (views_per_motion in
  // all), so that it passes a viewpoint at speed instead of coming to rest there.
  std::map<size_t, double> view_yaws{{points.size() - 1, vp.yaw}};  // point index -> the view's yaw
  Viewpoint last = vp;
  for (size_t k = 1; k < data_.tour.size() && static_cast<int>(k) < o_.views_per_motion; ++k) {
    const Viewpoint& next_view = targetViewpoints(clusters_.at(data_.tour[k])).front();
    const auto leg = tour_paths_.find(last.position, next_view.position);
    if (!leg) break;
    points.insert(points.end(), leg->begin() + 1, leg->end());
    view_yaws[points.size() - 1] = next_view.yaw;
    last = next_view;
  }
  if (o_.horizon > 0.0) {
    // Receding horizon: the first `horizon` metres, facing the way on.
    double left = o_.horizon;
    for (size_t k = 1; k < points.size(); ++k) {
      const Eigen::Vector3d d = points[k] - points[k - 1];
      if (d.norm() <= left) {
        left -= d.norm();
        continue;
      }
      // The cut end faces the way on where that enters unseen space, else the view beyond it.
      const auto beyond = view_yaws.lower_bound(k);
      const double onward = beyond != view_yaws.end() ? beyond->second : last.yaw;
      points[k] = points[k - 1] + d * (left / d.norm());
      points.resize(k + 1);
      view_yaws.erase(beyond, view_yaws.end());
      view_yaws[k] = entersUnseen(points[k - 1], points[k]) ? heading(d, vp.yaw) : onward;
      break;
    }
  }
  while (!view_yaws.empty() && view_yaws.rbegin()->first >= points.size()) view_yaws.erase(std::prev(view_yaws.end()));
  const double end_yaw = view_yaws.count(points.size() - 1) ? view_yaws.at(points.size() - 1) : last.yaw;
  target.cost = robot_cost(points, end_yaw);
  target.utility = vp.coverage / std::max(target.cost, 1e-9);
  target.path = waypoints(points, from.yaw, view_yaws);
  return target;
}

std::map<std::string, std::string> FrontierStrategy::parameters() const { return core::optionValues(o_); }

void FrontierStrategy::setParameter(const std::string& name, const std::string& value) {
  core::setOption(o_, name, value, section_);
  paths_.configure(o_.path_resolution, o_.max_path_cells);
  tour_paths_.configure(o_.tour_path_resolution, o_.max_path_cells, o_.max_detour);
  pair_cost_.clear();
}

std::unique_ptr<ExplorationStrategy> makeFrontierStrategy(const StrategyContext& context) {
  return std::make_unique<FrontierStrategy>(context);
}

}  // namespace scx::planners
