#pragma once
// The NBV tree search: the sampling-based next-best-view planner of Sec. IV-D (Active3D's) as an
// OMPL planner. solve() expands the NbvTree one sampling attempt at a time until the termination
// condition holds.
//
// One expansion: sample a position uniformly in the bounds (the space's sampler, on the run's
// core::Rng); extend from the nearest node by at most extension_range, cut back where the way is
// blocked (crop_segments, as Active3D); reject it within min_node_distance of a node, in
// collision, or when the motion from the nearest node is not valid;
// evaluate its yaw-optimised gain (ties face the direction of travel from the nearest node); hang it
// from the one of the `neighbours` nearest nodes within neighbour_radius that maximises its
// utility (eq:global_utility) and reaches it by a valid motion; then rewire every other such
// neighbour (not an ancestor) through it where that raises the neighbour's utility. A segment's
// cost is its velocity-ramp execution time (dynamics::segmentTime), position and yaw concurrently,
// from rest or (segment_cost: continuous) from v_max along the segment before it.
//
// Execution: advanceRoot() makes the root's best child (argmax of u, ties at random) the root, the
// rest of the tree hanging from it (root moves of NbvTree); rootAt() does the same for a point
// between nodes; refresh() re-evaluates the gains of the nodes near the robot and prunes the
// subtrees whose segments the map now blocks.
//
// Each node keeps its last cast (section sums before the yaw is chosen, GainEvaluator::cast) and its
// segment's last passed check (CollisionChecker::passed); refresh() redoes either only where what it
// read may have changed (GainEvaluator::reuse, CollisionChecker::stillPasses): a change cell of the
// planning map its rays or spheres read changed since (map_changes.h), the segment's ends changed
// (a new parent), or the robot's clearing sphere reaches the segment now or did then. The yaw is
// chosen anew from the kept sums each time (its tie-break faces the parent's direction, which
// rewiring and root moves change), so the answers are the ones a full re-evaluation gives, bit for
// bit.
//
// Every option of NbvTreeOptions is an OMPL parameter (declareParam), e.g.
// planner.params().setParam("neighbours", "20"), and so is the sampling box ("sampling_bounds_min",
// "sampling_bounds_max", each "x y z"; the planning bounds by default).
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include "nbv_tree.h"
#include "scx/core/rng.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/gain.h"
#include "scx/planners/nbv_tree_options.h"
#include "scx/planners/ompl_space.h"

namespace scx::planners {

class NbvTreeSearch : public ompl::base::Planner {
 public:
  // The checker (the one the space's validity checkers use) and the gain evaluator (on its planning
  // map) must outlive the planner; the checker crops extensions (crop_segments).
  NbvTreeSearch(const ompl::base::SpaceInformationPtr& si, const CollisionChecker& checker,
                const NbvTreeOptions& options, GainEvaluator& gain, const dynamics::RampLimits& limits, core::Rng& rng,
                const std::string& section);
  ~NbvTreeSearch() override;

  // Expands until ptc says stop (each check of ptc is one sampling attempt away from the last).
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // Clears the tree and plants its root at the robot.
  void reset(const dynamics::Waypoint& root);
  // One sampling attempt; true when it added a node.
  bool expand();
  // `attempts` sampling attempts; returns the nodes added.
  int expand(int attempts);

  // Moves the root to its best child and returns that child's id, or -1 when the root has no child
  // (or, without execute_zero_utility, no child of positive utility): the caller recovers. Children
  // whose segment the map now blocks are pruned.
  int advanceRoot();
  // Moves the root to `at`, a moving state between nodes (the switch point of a motion planned
  // ahead): a new node there becomes the root and the rest of the tree is rewired as by a root move,
  // the old root hanging from it. The root's segments cost their time from `at`'s velocity
  // (dynamics::segmentTime from a moving state), so that the utility weighs turning back.
  void rootAt(const dynamics::TrajectoryPoint& at);
  // Re-evaluates gains and yaws of the nodes within update_range of `robot`, prunes the subtrees
  // whose segments are no longer valid, and recomputes all costs (the root's at rest), sums and
  // utilities.
  void refresh(const Eigen::Vector3d& robot);

  // Active3D's cropping of an extension (crop_segments): `to` itself where the motion from -> to is
  // valid, else the point crop_margin before its first blocked check point (CollisionChecker::
  // blockedAt), or nothing where that leaves at most crop_min_length.
  std::optional<Eigen::Vector3d> cropped(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  const NbvTree& tree() const { return tree_; }
  const NbvTreeOptions& options() const { return options_; }
  NbvTreeOptions& options() { return options_; }
  const std::string& section() const { return section_; }
  double segmentCost(const dynamics::Waypoint& from, const dynamics::Waypoint& to) const {
    return dynamics::segmentTime(from, to, limits_);
  }
  double segmentCost(const dynamics::TrajectoryPoint& from, const dynamics::Waypoint& to) const {
    return dynamics::segmentTime(from, to, limits_);
  }
  size_t attempts() const { return attempts_; }

 private:
  bool motionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // The cost of the segment parent -> to: its time from the velocity the robot has at `parent`
  // (the moving root's; under segment_cost `continuous`, v_max along the segment into it; else
  // rest). The costs of a rewired node's subtree follow its new parent at the next refresh().
  double edgeCost(int parent, const dynamics::Waypoint& to) const;
  // `cost` for hanging `node` from `root` by a straight segment, -1 where that segment is not valid.
  double attachCost(int root, int node, double cost);
  std::vector<int> neighboursOf(const Eigen::Vector3d& p);
  void rebuildNearestNeighbours();
  void removeSubtree(int id);
  dynamics::Waypoint waypoint(int id) const { return {tree_.node(id).position, tree_.node(id).yaw}; }

  // What the tree last computed for a node from the map (see above).
  struct NodeRecord {
    bool viewed = false;
    ViewCast view;
    std::optional<MotionCheck> segment;  // from its parent
  };
  // The record of a node just inserted (ids are reused): empty.
  NodeRecord& newRecord(int id);
  void segmentPassed(int id, const Eigen::Vector3d& from) {
    records_[static_cast<size_t>(id)].segment = checker_.passed(from, tree_.node(id).position);
  }

  const CollisionChecker& checker_;
  NbvTreeOptions options_;
  std::string section_;  // where the options come from ("planner.tree"), for errors
  GainEvaluator& gain_;
  dynamics::RampLimits limits_;
  core::Rng& rng_;
  NbvTree tree_;
  // Nearest neighbours by position; the id -1 stands for the point being queried.
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn_;
  Eigen::Vector3d query_ = Eigen::Vector3d::Zero();
  ompl::base::StateSamplerPtr sampler_;
  RngStateSampler* rng_sampler_ = nullptr;  // sampler_, when the space's allocator made ours
  ompl::base::State* sample_ = nullptr;
  ompl::base::State* from_ = nullptr;
  ompl::base::State* to_ = nullptr;
  mutable std::vector<ompl::base::State*> data_states_;
  size_t attempts_ = 0;
  Eigen::Vector3d root_velocity_ = Eigen::Vector3d::Zero();  // the robot's at the root (rootAt)
  std::vector<NodeRecord> records_;                          // by node id
  ViewCast cast_;                                            // a new node's, before it has an id
};

}  // namespace scx::planners
