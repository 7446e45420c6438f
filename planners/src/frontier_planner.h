#pragma once
// The `frontier` kind's back-end (the frontier definition, clustering, viewpoints and ordering are
// described with its options in frontier_options.h). State kept between steps, all derived from the
// planning map: a frontier flag and a cluster label per voxel, the clusters with their viewpoints,
// and the queue of clusters whose viewpoints are still to be evaluated (the budget drains it).
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "grid_path.h"
#include "scx/planners/frontier_options.h"
#include "scx/planners/planner_backend.h"
#include "scx/planners/ray_caster.h"

namespace scx::planners {

class FrontierPlanner final : public PlannerBackend {
 public:
  struct Viewpoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    double coverage = 0.0;  // frontier voxels of the cluster in view (weighted as the gains' counts)
  };
  struct Cluster {
    int id = -1;
    std::vector<uint32_t> voxels;  // linear indices in the planning map
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::AlignedBox3i box;       // of the voxel indices
    int evaluated = 0;             // viewpoint samples evaluated
    std::optional<Viewpoint> best;
  };

  explicit FrontierPlanner(const PlannerContext& context);

  void start(const dynamics::Waypoint& root) override { robot_ = root; }
  void spend(int budget) override;
  size_t spent() const override { return spent_; }
  void mapChanged(const Eigen::Vector3d& center, double radius) override;
  std::optional<PlannerTarget> next(const dynamics::TrajectoryPoint& state) override;
  PlanningData data() const override { return data_; }
  std::map<std::string, std::string> parameters() const override;
  void setParameter(const std::string& name, const std::string& value) override;

  const std::map<int, Cluster>& clusters() const { return clusters_; }
  bool frontier(size_t voxel) const { return frontier_[voxel] != 0; }

 private:
  bool isFrontier(size_t voxel) const;
  // Whether a voxel whose centre lies within viewpoint_clearance of `p` is unknown in the view.
  bool nearUnknown(const Eigen::Vector3d& p) const;
  void removeCluster(int id);
  void addClusters(std::vector<uint32_t> voxels);
  void evaluate(Cluster& cluster);
  double pathCost(const std::vector<dynamics::Waypoint>& path) const;
  std::vector<dynamics::Waypoint> waypoints(const std::vector<Eigen::Vector3d>& points, double start_yaw,
                                            double end_yaw) const;
  std::vector<int> order(const std::vector<int>& targets, const std::vector<double>& robot_costs);

  const ExplorationPlannerOptions& options_;
  FrontierOptions o_;
  const PlanningMap& map_;
  const CollisionChecker& checker_;
  core::Rng& rng_;
  bool predicted_is_known_;
  bool look_before_flying_;  // the collision mode flies through unmeasured (predicted free) space
  RayCaster caster_;
  int window_;
  GridPathFinder paths_;
  std::vector<uint8_t> frontier_;
  std::vector<int32_t> label_;
  std::vector<uint8_t> visits_;
  std::map<int, Cluster> clusters_;
  std::deque<int> pending_;
  std::map<std::pair<int, int>, double> pair_cost_;  // between clusters' viewpoints, for the tour
  int next_id_ = 0;
  size_t spent_ = 0;
  dynamics::Waypoint robot_;
  int target_cluster_ = -1;  // the cluster the last motion went to view
  bool target_final_ = false;  // the last motion ended at its viewpoint (not cut at the horizon)
  std::vector<VisibleVoxel> visible_;
  PlanningData data_;
};

std::unique_ptr<PlannerBackend> makeFrontierBackend(const PlannerContext& context);

}  // namespace scx::planners
