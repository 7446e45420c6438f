#pragma once
// The `frontier` kind's strategy (the frontier definition, clusters, viewpoints, costs and ordering
// are described with its options in frontier_options.h). State kept between steps, all derived from
// the planning map: a frontier flag and a cluster label per voxel, each voxel's answer at the last
// update (so that an update works on what changed only), the clusters with their kept viewpoints,
// the queue of clusters whose candidates are still to be evaluated (the budget drains it), and the
// cost cache between clusters with the box each cost's path search read.
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "grid_path.h"
#include "scx/planners/exploration_strategy.h"
#include "scx/planners/frontier_options.h"
#include "scx/planners/ray_caster.h"

namespace scx::planners {

class FrontierStrategy final : public ExplorationStrategy {
 public:
  struct Viewpoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    double coverage = 0.0;  // cluster voxels in view (estimated from the sampled ones)
  };
  struct Cluster {
    int id = -1;
    std::vector<uint32_t> voxels;  // linear indices in the planning map, ascending
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int evaluated = 0;                  // candidates evaluated
    std::vector<Viewpoint> viewpoints;  // the best first, at most viewpoints_kept
    // Until its own candidates are all evaluated, a cluster that replaced others flies to the
    // viewpoints of the one it shares most voxels with (a frontier seen a little more stays a goal).
    std::vector<Viewpoint> inherited;
    int unreachable = 0;    // path searches from the robot that failed in a row
    double retry_at = 0.0;  // [s] simulated: not a target before (after max_unreachable failures)
    double wait = 0.0;      // [s] the next such wait (doubles at each)
  };
  // A cached cost between the best viewpoints of two clusters, and what its path search read.
  struct PairCost {
    double cost = 0.0;
    Eigen::AlignedBox3d searched;
  };

  explicit FrontierStrategy(const StrategyContext& context);

  void start(const dynamics::Waypoint&) override {}  // everything it keeps derives from the map
  void spend(int budget) override;
  size_t spent() const override { return spent_; }
  void mapChanged(const Eigen::Vector3d& center, double radius) override;
  std::optional<PlannerTarget> next(const dynamics::TrajectoryPoint& state) override;
  bool targetObsolete() const override;
  PlanningData data() const override { return data_; }
  std::map<std::string, std::string> parameters() const override;
  void setParameter(const std::string& name, const std::string& value) override;

  const std::map<int, Cluster>& clusters() const { return clusters_; }
  bool frontier(size_t voxel) const { return frontier_[voxel] != 0; }
  bool ready(const Cluster& c) const { return c.evaluated >= o_.candidates(); }
  // The viewpoints a target may be chosen from: its own once ready, else those it inherited.
  const std::vector<Viewpoint>& targetViewpoints(const Cluster& c) const {
    return ready(c) ? c.viewpoints : c.inherited;
  }
  // The cost between two clusters' best viewpoints (cached, or searched and cached now).
  double pairCost(int from, int to);
  const std::map<std::pair<int, int>, PairCost>& pairCosts() const { return pair_cost_; }
  // A* expansions of its path searches (from the robot and between viewpoints) since construction.
  size_t pathExpansions() const { return paths_.expansions() + tour_paths_.expansions(); }
  // The waypoints along `points` from start_yaw, the points of `views` (index -> yaw) views, with
  // heading keys where a leg enters unseen space.
  std::vector<dynamics::Waypoint> waypoints(const std::vector<Eigen::Vector3d>& points, double start_yaw,
                                            const std::map<size_t, double>& views) const;

 private:
  bool isFrontier(size_t voxel) const;
  // Whether a voxel whose centre lies within viewpoint_clearance of `p` is unknown in the view.
  bool nearUnknown(const Eigen::Vector3d& p) const;
  void removeCluster(int id);
  // Rebuilds the clusters holding or touching these voxels (whose frontier flags changed) with the
  // whole components they belong to.
  void rebuildAround(const std::vector<uint32_t>& flipped);
  // Counts a look at each frontier voxel in the camera's view from `camera` (see max_looks).
  void countLooks(const dynamics::Waypoint& camera);
  void dropCosts(int id);  // the cached costs from and to a cluster
  // Forgets the cached path cells and pair costs a change of these voxels can have altered.
  void forgetPathsThrough(const std::vector<uint32_t>& dirty);
  // Splits a component and files its parts: parts equal to one of `replaced` keep that cluster.
  // `created` receives the ids of new clusters.
  void addClusters(std::vector<uint32_t> voxels, std::map<std::vector<uint32_t>, Cluster>& replaced,
                   std::vector<int>& created);
  void evaluate(Cluster& cluster);
  // Coverage and yaw of a candidate position for a cluster (coverage 0 where nothing is in view).
  Viewpoint view(const Cluster& cluster, const Eigen::Vector3d& p) const;
  bool inLineOfSight(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  // Half the camera's horizontal view, the yaw window's (a pose within it of a view's yaw faces it).
  double halfView() const { return M_PI * window_ / caster_.sections(); }
  double legCost(double length, double yaw_from, double yaw_to) const;
  // Whether the robot's sphere along a -> b takes in a voxel the sensor has not measured (unknown,
  // or predicted only) outside the clearing sphere.
  bool entersUnseen(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  double pathLength(const std::vector<Eigen::Vector3d>& points) const;
  std::vector<int> order(const std::vector<int>& targets, const std::vector<double>& robot_costs);
  // The viewpoint of the tour's first cluster that the layered shortest path over the first
  // refine_clusters clusters' viewpoints starts with.
  size_t refine(const std::vector<int>& tour, const std::vector<std::vector<double>>& first_costs) const;

  const ExplorationPlannerOptions& options_;
  std::string section_;  // where o_ comes from ("planner.frontier"), for errors
  FrontierOptions o_;
  const PlanningMap& map_;
  const CollisionChecker& checker_;
  CollisionChecker tour_checker_;  // the same checks without the clearing sphere: costs depend on the map only
  bool predicted_is_known_;
  RayCaster caster_;
  int window_;
  GridPathFinder paths_;       // from the robot (its clearing sphere counts): cleared at every next()
  GridPathFinder tour_paths_;  // between viewpoints: cells forgotten where the map changed
  std::vector<uint8_t> frontier_;
  std::vector<int32_t> label_;
  std::vector<uint8_t> visits_;
  std::vector<uint8_t> looks_;
  // The answers each voxel had at the last update: what an update changed is what differs.
  std::vector<VoxelCode> seen_code_;
  std::vector<float> seen_distance_;
  MapChanges::Reads all_changes_;     // every code change, and the distances
  std::vector<uint64_t> block_seen_;  // per block of map_.changes(): the revision it was last looked at all through
  std::map<int, Cluster> clusters_;
  std::deque<int> pending_;
  std::map<std::pair<int, int>, PairCost> pair_cost_;
  int next_id_ = 0;
  size_t spent_ = 0;
  int target_cluster_ = -1;              // the cluster the last motion went to view
  Viewpoint target_;                     // its viewpoint
  std::vector<uint32_t> target_voxels_;  // its frontier voxels then
  PlanningData data_;
};

std::unique_ptr<ExplorationStrategy> makeFrontierStrategy(const StrategyContext& context);

}  // namespace scx::planners
