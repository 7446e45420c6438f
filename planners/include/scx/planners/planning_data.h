#pragma once
// What a planner weighed at one replanning step, as plain data for `scx plan`, reports and a viewer
// (ExplorationStrategy::data()). The NBV tree gives its nodes (candidates with parent links); the frontier
// planner its clusters, their viewpoints (candidates with their cluster) and the tour over them.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scx::planners {

struct PlanningCandidate {
  int id = -1;
  int parent = -1;   // the tree's parent candidate; -1 for the root and outside a tree
  int cluster = -1;  // the frontier cluster it views; -1 outside the frontier planner
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double gain = 0.0;     // the planner's own score of its view (a gain, or frontier voxels seen)
  double cost = 0.0;     // [s] the tree: along the branch from the root; frontier: from the robot
  double utility = 0.0;  // what the planner ranks by
};

struct FrontierClusterData {
  int id = -1;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> voxels;  // the centres of its frontier voxels
};

struct PlanningData {
  std::string kind;  // the planner kind (planner.kind)
  std::vector<PlanningCandidate> candidates;
  std::vector<FrontierClusterData> clusters;
  std::vector<int> tour;  // candidate ids in visiting order (the frontier tour)
  int chosen = -1;        // the candidate the last next() chose; -1 none
};

}  // namespace scx::planners
