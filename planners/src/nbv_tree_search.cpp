#include "nbv_tree_search.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/PlannerData.h>

#include "scx/core/error.h"

namespace scx::planners {
namespace ob = ompl::base;

const std::vector<std::string>& NbvTreeOptions::segmentCosts() {
  static const std::vector<std::string> names{"ramp", "continuous"};
  return names;
}

void NbvTreeOptions::check(const std::string& path) const {
  core::require(neighbour_radius >= extension_range, path + ".neighbour_radius",
                "must be at least extension_range (the nearest node is always a candidate parent)");
}

NbvTreeSearch::NbvTreeSearch(const ob::SpaceInformationPtr& si, const CollisionChecker& checker,
                             const NbvTreeOptions& options, GainEvaluator& gain, const dynamics::RampLimits& limits,
                             core::Rng& rng, const std::string& section)
    : ob::Planner(si, "NbvTree"),
      checker_(checker),
      options_(options),
      section_(section),
      gain_(gain),
      limits_(limits),
      rng_(rng) {
  options.validate(section);
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  nn_.setDistanceFunction([this](const int& a, const int& b) {
    const Eigen::Vector3d& pa = a < 0 ? query_ : tree_.node(a).position;
    const Eigen::Vector3d& pb = b < 0 ? query_ : tree_.node(b).position;
    return (pa - pb).norm();
  });
  // Each option is a parameter; a refused value (setOption validates the whole struct) changes nothing.
  for (const core::OptionInfo& info : core::describeOptions(options_)) {
    const std::string key = info.key;
    params_.declareParam<std::string>(
        key, [this, key](const std::string& text) { core::setOption(options_, key, text, section_); },
        [this, key] { return core::optionValues(options_).at(key); });
    if (!info.range.suggestion().empty()) params_[key].setRangeSuggestion(info.range.suggestion());
  }
  sampler_ = si_->allocStateSampler();
  rng_sampler_ = dynamic_cast<RngStateSampler*>(sampler_.get());
  if (rng_sampler_) {
    // The sampling box, as "x y z" corners.
    const auto declare_corner = [this](const char* name, Eigen::Vector3d PlanningBounds::*corner) {
      params_.declareParam<std::string>(
          name,
          [this, corner, name](const std::string& text) {
            std::istringstream in(text);
            Eigen::Vector3d p;
            core::require(static_cast<bool>(in >> p.x() >> p.y() >> p.z()), std::string("planner.") + name,
                          "expected three numbers 'x y z'");
            PlanningBounds b = rng_sampler_->bounds();
            b.*corner = p;
            b.validate(std::string("planner.") + name);
            rng_sampler_->setBounds(b);
          },
          [this, corner] {
            const Eigen::Vector3d& p = rng_sampler_->bounds().*corner;
            std::ostringstream out;
            out << p.x() << ' ' << p.y() << ' ' << p.z();
            return out.str();
          });
    };
    declare_corner("sampling_bounds_min", &PlanningBounds::min);
    declare_corner("sampling_bounds_max", &PlanningBounds::max);
  }
  sample_ = si_->allocState();
  from_ = si_->allocState();
  to_ = si_->allocState();
}

NbvTreeSearch::~NbvTreeSearch() {
  si_->freeState(sample_);
  si_->freeState(from_);
  si_->freeState(to_);
  for (ob::State* s : data_states_) si_->freeState(s);
}

void NbvTreeSearch::clear() {
  ob::Planner::clear();
  nn_.clear();
  tree_ = NbvTree();
  records_.clear();
}

void NbvTreeSearch::reset(const dynamics::Waypoint& root) {
  root_velocity_.setZero();
  nn_.clear();
  records_.clear();
  newRecord(tree_.reset(root.position, root.yaw));
  nn_.add(tree_.root());
}

NbvTreeSearch::NodeRecord& NbvTreeSearch::newRecord(int id) {
  if (records_.size() <= static_cast<size_t>(id)) records_.resize(static_cast<size_t>(id) + 1);
  NodeRecord& r = records_[static_cast<size_t>(id)];
  r.viewed = false;
  r.segment.reset();
  return r;
}

ob::PlannerStatus NbvTreeSearch::solve(const ob::PlannerTerminationCondition& ptc) {
  if (tree_.size() == 0) return ob::PlannerStatus::INVALID_START;
  while (!ptc) expand();
  return tree_.node(tree_.root()).utility > 0.0 ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

int NbvTreeSearch::expand(int attempts) {
  int added = 0;
  for (int i = 0; i < attempts; ++i) added += expand() ? 1 : 0;
  return added;
}

bool NbvTreeSearch::motionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  setState(from_, a, 0.0);
  setState(to_, b, 0.0);
  return si_->checkMotion(from_, to_);
}

std::optional<Eigen::Vector3d> NbvTreeSearch::cropped(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const std::optional<double> blocked = checker_.blockedAt(from, to);
  if (!blocked) return to;
  const double length = *blocked - options_.crop_margin;
  if (length <= options_.crop_min_length) return std::nullopt;
  return from + (to - from) * (length / (to - from).norm());
}

std::vector<int> NbvTreeSearch::neighboursOf(const Eigen::Vector3d& p) {
  query_ = p;
  std::vector<int> near;
  nn_.nearestK(-1, static_cast<size_t>(options_.neighbours), near);
  near.erase(std::remove_if(near.begin(), near.end(),
                            [&](int id) { return (tree_.node(id).position - p).norm() > options_.neighbour_radius; }),
             near.end());
  return near;
}

bool NbvTreeSearch::expand() {
  ++attempts_;
  sampler_->sampleUniform(sample_);
  const Eigen::Vector3d goal = statePosition(sample_);
  query_ = goal;
  const int nearest = nn_.nearest(-1);
  const Eigen::Vector3d from = tree_.node(nearest).position;
  Eigen::Vector3d p = goal;
  const double length = (goal - from).norm();
  if (length > options_.extension_range) p = from + (goal - from) * (options_.extension_range / length);
  if (options_.crop_segments) {
    const std::optional<Eigen::Vector3d> kept = cropped(from, p);
    if (!kept) return false;
    p = *kept;
  }
  query_ = p;
  if ((tree_.node(nn_.nearest(-1)).position - p).norm() < options_.min_node_distance) return false;
  setState(to_, p, 0.0);
  if (!si_->isValid(to_) || !motionValid(from, p)) return false;

  const double travel_yaw = std::atan2(p.y() - from.y(), p.x() - from.x());
  gain_.cast(p, cast_);
  const ViewGain view = gain_.choose(cast_, travel_yaw);
  const dynamics::Waypoint here{p, view.yaw};

  // Best parent: the candidates by the utility the new node would have under them.
  std::vector<int> candidates = neighboursOf(p);
  if (std::find(candidates.begin(), candidates.end(), nearest) == candidates.end()) candidates.push_back(nearest);
  struct Option {
    int id;
    double cost, utility;
  };
  std::vector<Option> options;
  for (int c : candidates) {
    const TreeNode& n = tree_.node(c);
    const double cost = edgeCost(c, here);
    options.push_back({c, cost, (n.path_gain + view.gain) / (n.path_cost + cost)});
  }
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.utility > b.utility; });
  int parent = -1;
  double parent_cost = 0.0;
  for (const Option& o : options)
    if (o.id == nearest || motionValid(tree_.node(o.id).position, p)) {
      parent = o.id;
      parent_cost = o.cost;
      break;
    }
  const int id = tree_.insert(parent, p, view.yaw, view.gain, parent_cost);
  nn_.add(id);
  NodeRecord& record = newRecord(id);
  std::swap(record.view, cast_);
  record.viewed = true;
  segmentPassed(id, tree_.node(parent).position);

  // Rewiring through the new node where it raises a neighbour's utility.
  for (int c : candidates) {
    if (c == parent || c == tree_.root() || tree_.isAncestor(c, id)) continue;
    const double cost = edgeCost(id, waypoint(c));
    const double u = tree_.utilityIfRewired(c, id, cost);
    if (u > tree_.node(c).utility * (1.0 + 1e-12) && motionValid(p, tree_.node(c).position)) {
      tree_.rewire(c, id, cost);
      segmentPassed(c, p);
    }
  }
  return true;
}

void NbvTreeSearch::rebuildNearestNeighbours() {
  nn_.clear();
  const std::vector<int> ids = tree_.ids();
  nn_.add(ids);
}

void NbvTreeSearch::removeSubtree(int id) {
  tree_.removeSubtree(id);
  rebuildNearestNeighbours();
}

double NbvTreeSearch::edgeCost(int parent, const dynamics::Waypoint& to) const {
  const TreeNode& p = tree_.node(parent);
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  if (parent == tree_.root()) {
    velocity = root_velocity_;
  } else if (options_.segment_cost == "continuous") {
    const Eigen::Vector3d in = p.position - tree_.node(p.parent).position;
    if (in.norm() > 0.0) velocity = in.normalized() * limits_.v_max;
  }
  if (velocity.isZero()) return segmentCost(waypoint(parent), to);
  dynamics::TrajectoryPoint at = dynamics::TrajectoryPoint::atRest(0.0, p.position, p.yaw);
  at.velocity = velocity;
  return segmentCost(at, to);
}

double NbvTreeSearch::attachCost(int root, int node, double cost) {
  if (!motionValid(tree_.node(root).position, tree_.node(node).position)) return -1.0;
  segmentPassed(node, tree_.node(root).position);  // moveRoot hangs it from `root`
  return cost;
}

int NbvTreeSearch::advanceRoot() {
  for (;;) {
    const int best = tree_.bestChild(rng_);
    if (best == -1 || (!options_.execute_zero_utility && tree_.node(best).utility <= 0.0)) return -1;
    const int old_root = tree_.root();
    if (!motionValid(tree_.node(old_root).position, tree_.node(best).position)) {
      removeSubtree(best);
      continue;
    }
    root_velocity_.setZero();  // the robot reaches a node at rest (or plans there ahead: rootAt)
    const double back = segmentCost(waypoint(best), waypoint(old_root));
    tree_.moveRoot(
        best, [this](int root, int node) { return attachCost(root, node, edgeCost(root, waypoint(node))); }, back);
    rebuildNearestNeighbours();
    return best;
  }
}

void NbvTreeSearch::rootAt(const dynamics::TrajectoryPoint& at) {
  const int old_root = tree_.root();
  // The segments from the moving root cost what flying them from its velocity takes (edgeCost).
  const double back = segmentCost(at, waypoint(old_root));
  const int id = tree_.insert(old_root, at.position, at.yaw, 0.0, back);
  newRecord(id);
  root_velocity_ = at.velocity;
  tree_.moveRoot(
      id, [&](int root, int node) { return attachCost(root, node, edgeCost(root, waypoint(node))); }, back);
  rebuildNearestNeighbours();
}

void NbvTreeSearch::refresh(const Eigen::Vector3d& robot) {
  root_velocity_.setZero();
  const double range2 = options_.update_range * options_.update_range;
  bool pruned = false;
  // Parents before children, so that a pruned subtree is not visited.
  std::vector<int> order{tree_.root()};
  for (size_t i = 0; i < order.size(); ++i) {
    const int id = order[i];
    if (!tree_.node(id).alive) continue;
    if (id != tree_.root() && (tree_.node(id).position - robot).squaredNorm() <= range2) {
      const Eigen::Vector3d& position = tree_.node(id).position;
      const Eigen::Vector3d& from = tree_.node(tree_.node(id).parent).position;
      NodeRecord& record = records_[static_cast<size_t>(id)];
      if ((!record.segment || !checker_.stillPasses(*record.segment, from, position)) && !motionValid(from, position)) {
        tree_.removeSubtree(id);
        pruned = true;
        continue;
      }
      record.segment = checker_.passed(from, position);  // by now, whether checked or known to pass
      if (!record.viewed || !gain_.reuse(record.view, position)) {
        gain_.cast(position, record.view);
        record.viewed = true;
      }
      const Eigen::Vector3d d = position - from;
      const ViewGain view = gain_.choose(record.view, std::atan2(d.y(), d.x()));
      tree_.setView(id, view.yaw, view.gain);
    }
    const auto& children = tree_.node(id).children;
    order.insert(order.end(), children.begin(), children.end());
  }
  // Yaws may have changed: every segment cost follows.
  for (int id : tree_.ids())
    if (id != tree_.root()) tree_.setCost(id, edgeCost(tree_.node(id).parent, waypoint(id)));
  tree_.recomputeAll();
  if (pruned) rebuildNearestNeighbours();
}

void NbvTreeSearch::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  // PlannerData keeps pointers to the states: they live until the next call.
  for (ob::State* s : data_states_) si_->freeState(s);
  data_states_.clear();
  std::vector<unsigned> index(tree_.ids().empty() ? 0 : static_cast<size_t>(tree_.ids().back()) + 1);
  for (int id : tree_.ids()) {
    ob::State* s = data_states_.emplace_back(si_->allocState());
    setState(s, tree_.node(id).position, tree_.node(id).yaw);
    index[static_cast<size_t>(id)] = id == tree_.root() ? data.addStartVertex(ob::PlannerDataVertex(s, id))
                                                        : data.addVertex(ob::PlannerDataVertex(s, id));
  }
  for (int id : tree_.ids())
    if (id != tree_.root())
      data.addEdge(index[static_cast<size_t>(tree_.node(id).parent)], index[static_cast<size_t>(id)]);
}

}  // namespace scx::planners
