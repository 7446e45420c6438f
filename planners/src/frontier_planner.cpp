#include "frontier_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "atsp.h"
#include "scx/core/error.h"
#include "scx/core/voxel_sphere.h"
#include "scx/planners/exploration_planner.h"

namespace scx::planners {
namespace {

using core::Source;
using core::VoxelState;

constexpr float kNoValue[kVoxelCodes] = {};
// A tour leg no path was found for: the solver puts it last.
constexpr double kNoPathCost = 1e6;

}  // namespace

FrontierPlanner::FrontierPlanner(const PlannerContext& c)
    : options_(c.options),
      o_(c.options.frontier),
      map_(c.map),
      checker_(c.checker),
      rng_(c.rng),
      predicted_is_known_(o_.definition == "predicted"),
      look_before_flying_(collisionModeEntry(c.options.collision.mode, "planner.collision.mode").predicted_free_traversable),
      caster_(c.map, c.options.gain.ray_casting, c.options.gain.yaw_sections),
      window_(c.options.gain.yaw_window),
      paths_(c.map, c.checker, o_.path_resolution, o_.max_path_cells),
      frontier_(c.map.size(), 0),
      label_(c.map.size(), -1),
      visits_(c.map.size(), 0) {
  o_.validate("planner.frontier");
}

bool FrontierPlanner::isFrontier(size_t i) const {
  const VoxelCode c = map_.code(i);
  if (codeState(c) != VoxelState::Free || codeSource(c) != Source::Measured) return false;
  if (visits_[i] >= o_.max_visits) return false;
  const core::VoxelIndex v = map_.voxelAt(i);
  for (int axis = 0; axis < 3; ++axis)
    for (int step : {-1, 1}) {
      core::VoxelIndex n = v;
      n[axis] += step;
      if (!map_.contains(n)) continue;
      const VoxelCode nc = map_.code(map_.linear(n));
      const bool unknown = predicted_is_known_ ? codeState(nc) == VoxelState::Unknown : codeSource(nc) != Source::Measured;
      if (unknown) return true;
    }
  return false;
}

bool FrontierPlanner::nearUnknown(const Eigen::Vector3d& p) const {
  if (o_.viewpoint_clearance <= 0.0) return false;
  return !core::everyVoxelInSphere(p, o_.viewpoint_clearance, map_.voxelSize(), [&](const core::VoxelIndex& v, double) {
    return !map_.contains(v) || codeState(map_.code(map_.linear(v))) != VoxelState::Unknown;
  });
}

void FrontierPlanner::removeCluster(int id) {
  const auto it = clusters_.find(id);
  if (it == clusters_.end()) return;
  for (uint32_t i : it->second.voxels) label_[i] = -1;
  clusters_.erase(it);
  for (auto p = pair_cost_.begin(); p != pair_cost_.end();)
    p = p->first.first == id || p->first.second == id ? pair_cost_.erase(p) : std::next(p);
}

void FrontierPlanner::addClusters(std::vector<uint32_t> voxels) {
  Eigen::AlignedBox3i box;
  for (uint32_t i : voxels) box.extend(Eigen::Vector3i(map_.voxelAt(i)));
  const Eigen::Vector3i side = box.sizes() + Eigen::Vector3i::Ones();
  int axis;
  const int longest = side.maxCoeff(&axis);
  if (longest * map_.voxelSize() > o_.max_cluster_extent && voxels.size() >= 2) {
    // Halves along the longest side, at the middle of the box.
    const double middle = 0.5 * (box.min()[axis] + box.max()[axis]);
    std::vector<uint32_t> low, high;
    for (uint32_t i : voxels) (map_.voxelAt(i)[axis] <= middle ? low : high).push_back(i);
    addClusters(std::move(low));
    addClusters(std::move(high));
    return;
  }
  if (static_cast<int>(voxels.size()) < o_.min_cluster_size) return;
  Cluster c;
  c.id = next_id_++;
  c.box = box;
  for (uint32_t i : voxels) {
    label_[i] = c.id;
    c.centroid += core::voxelCenter(map_.voxelAt(i), map_.voxelSize());
  }
  c.centroid /= static_cast<double>(voxels.size());
  c.voxels = std::move(voxels);
  pending_.push_back(c.id);
  clusters_.emplace(c.id, std::move(c));
}

void FrontierPlanner::mapChanged(const Eigen::Vector3d& center, double radius) {
  core::VoxelIndex lo = map_.origin(), hi = map_.origin() + map_.dims() - core::VoxelIndex::Ones();
  if (std::isfinite(radius)) {
    lo = lo.cwiseMax(map_.index(center - Eigen::Vector3d::Constant(radius)));
    hi = hi.cwiseMin(map_.index(center + Eigen::Vector3d::Constant(radius)));
  }
  const Eigen::AlignedBox3i region{Eigen::Vector3i(lo), Eigen::Vector3i(hi)};
  // The clusters reaching into the region are rebuilt from scratch, with their voxels outside it.
  std::vector<uint32_t> candidates;
  std::vector<int> touched;
  for (const auto& [id, c] : clusters_)
    if (c.box.intersects(region)) touched.push_back(id);
  for (int id : touched) {
    for (uint32_t i : clusters_.at(id).voxels)
      if (!region.contains(Eigen::Vector3i(map_.voxelAt(i)))) candidates.push_back(i);
    removeCluster(id);
  }
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const size_t i = map_.linear({x, y, z});
        frontier_[i] = isFrontier(i);
        if (frontier_[i]) candidates.push_back(static_cast<uint32_t>(i));
      }
  // Connected components (26-neighbourhood) of unlabelled frontier voxels.
  std::vector<uint32_t> stack;
  for (uint32_t seed : candidates) {
    if (!frontier_[seed] || label_[seed] != -1) continue;
    std::vector<uint32_t> component{seed};
    label_[seed] = -2;  // visited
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
            if (!frontier_[j] || label_[j] != -1) continue;
            label_[j] = -2;
            component.push_back(j);
            stack.push_back(j);
          }
    }
    for (uint32_t i : component) label_[i] = -1;
    addClusters(std::move(component));
  }
}

void FrontierPlanner::evaluate(Cluster& c) {
  ++c.evaluated;
  const double r = o_.viewpoint_radius_min + (o_.viewpoint_radius_max - o_.viewpoint_radius_min) * rng_.uniform(0.0, 1.0);
  const double a = rng_.uniform(-M_PI, M_PI);
  Eigen::Vector3d p = c.centroid + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  const PlanningBounds& b = map_.bounds();
  const double margin = checker_.options().radius + map_.voxelSize();
  p.z() = std::clamp(p.z(), b.min.z() + margin, std::max(b.min.z() + margin, b.max.z() - margin));
  if (!map_.containsPoint(p) || !checker_.isValid(p) || nearUnknown(p)) return;
  std::vector<double> sums(static_cast<size_t>(caster_.sections()), 0.0);
  visible_.clear();
  caster_.cast(p, kNoValue, false, sums.data(), &visible_);
  for (const VisibleVoxel& v : visible_)
    if (label_[v.index] == c.id) sums[v.section] += v.weight;
  const ViewGain view = bestWindow(sums, window_, std::atan2(c.centroid.y() - p.y(), c.centroid.x() - p.x()));
  if (!c.best || view.gain > c.best->coverage) c.best = Viewpoint{p, view.yaw, view.gain};
}

void FrontierPlanner::spend(int budget) {
  for (int k = 0; k < budget && !pending_.empty(); ++k) {
    const auto it = clusters_.find(pending_.front());
    if (it == clusters_.end()) {
      pending_.pop_front();
      --k;  // a removed cluster costs nothing
      continue;
    }
    evaluate(it->second);
    ++spent_;
    if (it->second.evaluated >= o_.viewpoint_samples) pending_.pop_front();
  }
}

double FrontierPlanner::pathCost(const std::vector<dynamics::Waypoint>& path) const {
  double t = 0.0;
  for (size_t k = 1; k < path.size(); ++k) t += dynamics::segmentTime(path[k - 1], path[k], options_.limits);
  return t;
}

std::vector<dynamics::Waypoint> FrontierPlanner::waypoints(const std::vector<Eigen::Vector3d>& points,
                                                           double start_yaw, double end_yaw) const {
  // Between the ends the camera looks where the robot goes. Where the collision mode lets the robot
  // fly through space no sensor has seen (predicted free), it also turns to face each way before it
  // flies and only turns to the view on arrival: it then stays in the measured part of the map as
  // long as it faces the direction of travel (the paper's discussion of optimistic planning), where
  // turning while flying would take it sideways into unseen space.
  std::vector<dynamics::Waypoint> out{{points.front(), start_yaw}};
  const auto turn_to = [&out](double yaw, bool view) {
    if (std::abs(dynamics::angleDifference(yaw, out.back().yaw)) > 1e-6) out.push_back({out.back().position, yaw, view});
  };
  for (size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector3d d = points[k] - points[k - 1];
    const double heading = d.head<2>().norm() > 1e-9 ? std::atan2(d.y(), d.x()) : out.back().yaw;
    const bool last = k + 1 == points.size();
    if (look_before_flying_) {
      turn_to(heading, false);
      out.push_back({points[k], heading, false});
    } else {
      // Only the viewpoint at the end is a view; the A* points before it are passed through.
      out.push_back({points[k], last ? end_yaw : heading, last});
    }
  }
  if (look_before_flying_) {
    turn_to(end_yaw, true);
    out.back().view = true;
  }
  return out;
}

std::vector<int> FrontierPlanner::order(const std::vector<int>& targets, const std::vector<double>& robot_costs) {
  const size_t n = targets.size() + 1;
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
  for (size_t j = 1; j < n; ++j) cost[0][j] = robot_costs[j - 1];
  for (size_t i = 1; i < n; ++i)
    for (size_t j = 1; j < n; ++j) {
      if (i == j) continue;
      const std::pair<int, int> key{targets[i - 1], targets[j - 1]};
      auto it = pair_cost_.find(key);
      if (it == pair_cost_.end()) {
        const Viewpoint& a = *clusters_.at(key.first).best;
        const Viewpoint& b = *clusters_.at(key.second).best;
        const auto path = paths_.find(a.position, b.position);
        it = pair_cost_.emplace(key, path ? pathCost(waypoints(*path, a.yaw, b.yaw)) : kNoPathCost).first;
      }
      cost[i][j] = it->second;
    }
  const std::vector<int> tour = solveOpenAtsp(cost);
  std::vector<int> out;
  for (size_t k = 1; k < tour.size(); ++k) out.push_back(targets[static_cast<size_t>(tour[k] - 1)]);
  return out;
}

std::optional<PlannerTarget> FrontierPlanner::next(const dynamics::TrajectoryPoint& state) {
  const dynamics::Waypoint from{state.position, state.yaw};
  robot_ = from;
  // A cluster the robot has looked at from its viewpoint and that is still there.
  if (target_final_ && clusters_.count(target_cluster_)) {
    bool exhausted = false;
    for (uint32_t i : clusters_.at(target_cluster_).voxels) exhausted |= ++visits_[i] >= o_.max_visits;
    if (exhausted) {
      for (uint32_t i : clusters_.at(target_cluster_).voxels) frontier_[i] = 0;
      removeCluster(target_cluster_);
    }
  }
  target_cluster_ = -1;
  target_final_ = false;

  data_ = PlanningData();
  data_.kind = options_.kind;
  std::vector<std::pair<double, int>> nearest;
  for (const auto& [id, c] : clusters_) {
    FrontierClusterData cd{id, c.centroid, {}};
    for (uint32_t i : c.voxels) cd.voxels.push_back(core::voxelCenter(map_.voxelAt(i), map_.voxelSize()));
    data_.clusters.push_back(std::move(cd));
    if (c.best && c.best->coverage >= o_.min_coverage && checker_.isValid(c.best->position))
      nearest.push_back({(c.best->position - from.position).norm(), id});
  }
  std::sort(nearest.begin(), nearest.end());
  if (static_cast<int>(nearest.size()) > o_.max_targets) nearest.resize(static_cast<size_t>(o_.max_targets));

  // Paths from the robot; the cache of open cells holds for this robot position only.
  paths_.clear();
  pair_cost_.clear();
  std::vector<int> reachable;
  std::vector<double> costs;
  std::map<int, std::vector<dynamics::Waypoint>> paths;
  for (const auto& [distance, id] : nearest) {
    const Viewpoint& vp = *clusters_.at(id).best;
    const auto points = paths_.find(from.position, vp.position);
    PlanningCandidate candidate{id, -1, id, vp.position, vp.yaw, vp.coverage, 0.0, 0.0};
    if (points) {
      paths[id] = waypoints(*points, from.yaw, vp.yaw);
      candidate.cost = pathCost(paths[id]);
      candidate.utility = vp.coverage / std::max(candidate.cost, 1e-9);
      reachable.push_back(id);
      costs.push_back(candidate.cost);
    }
    data_.candidates.push_back(candidate);
  }
  if (reachable.empty()) return std::nullopt;

  int chosen = reachable.front();
  if (o_.ordering == "tour") {
    // The tour_size cheapest to reach, in FUEL's order.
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
    chosen = data_.tour.front();
  } else {
    const size_t cheapest = static_cast<size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin());
    chosen = reachable[cheapest];
  }
  data_.chosen = chosen;

  std::vector<dynamics::Waypoint> path = paths.at(chosen);
  const Viewpoint& vp = *clusters_.at(chosen).best;
  PlannerTarget target{{}, 0.0, vp.coverage, pathCost(path)};
  target.utility = vp.coverage / std::max(target.cost, 1e-9);
  target_cluster_ = chosen;
  target_final_ = true;
  if (o_.horizon > 0.0) {
    // Receding horizon: the first `horizon` metres, facing the way on.
    double left = o_.horizon;
    for (size_t k = 1; k < path.size(); ++k) {
      const Eigen::Vector3d d = path[k].position - path[k - 1].position;
      if (d.norm() <= left) {
        left -= d.norm();
        continue;
      }
      path[k] = {path[k - 1].position + d * (left / d.norm()), std::atan2(d.y(), d.x())};
      path.resize(k + 1);
      target_final_ = false;
      break;
    }
  }
  target.path = std::move(path);
  return target;
}

std::map<std::string, std::string> FrontierPlanner::parameters() const {
  std::map<std::string, std::string> out = core::parameterValues(FrontierOptions::parameters(), o_);
  out["definition"] = o_.definition;
  out["ordering"] = o_.ordering;
  return out;
}

void FrontierPlanner::setParameter(const std::string& name, const std::string& value) {
  FrontierOptions changed = o_;
  if (name == "definition" || name == "ordering")
    (name == "definition" ? changed.definition : changed.ordering) = value;
  else if (!core::setParameter(FrontierOptions::parameters(), changed, name, value, "planner.frontier"))
    throw Error("planner.frontier: no parameter '" + name + "'");
  changed.validate("planner.frontier");
  o_ = changed;
  paths_.configure(o_.path_resolution, o_.max_path_cells);
}

std::unique_ptr<PlannerBackend> makeFrontierBackend(const PlannerContext& context) {
  return std::make_unique<FrontierPlanner>(context);
}

}  // namespace scx::planners
