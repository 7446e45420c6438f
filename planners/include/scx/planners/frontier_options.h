#pragma once
// The options of the `frontier` planner kind (planner.frontier): FUEL-class frontier exploration
// (frontier clusters kept incrementally, viewpoints on rings, a cached cost matrix, a global tour,
// local refinement of the next viewpoints), on the same planning map, collision modes, ray casting
// rule and trajectory back-ends as the NBV tree.
//
// Frontiers are measured-free voxels next to (6-neighbourhood) unknown space, where `definition` says
// what unknown means on the hierarchical map's view:
//   measured   not measured by the sensor, whatever the scene completion predicts (Yamauchi's
//              frontier on the measured layer: completion changes the paths, not the goals)
//   predicted  neither measured nor predicted (Unknown in the view): space the completion filled in
//              is no longer worth a visit, so the robot only goes where neither sensor nor network
//              knows the answer
// Clusters: connected components (26-connectivity) of frontier voxels, rebuilt only within the region
// a map update refreshed; a component whose spread along its principal axis exceeds
// max_cluster_extent is split in two across that axis (recursively), and one of fewer than
// min_cluster_size voxels is ignored. A rebuilt cluster with exactly the voxels of one it replaces is
// that cluster: it keeps its viewpoints and costs.
// Viewpoints: candidates on viewpoint_rings rings (radii from viewpoint_radius_min to _max around the
// centroid) of viewpoint_angles positions, at viewpoint_levels heights viewpoint_level_spacing apart
// around the centroid's (that height kept within the middle third of the bounds' height); a candidate sees the cluster's voxels (at most
// coverage_samples of them, evenly picked) that lie within the sensor's range and vertical field of
// view and in line of sight (the gains' ray-casting rule says what blocks), and the yaw window
// (eq:yaw_optimization) that holds most of them is its yaw and coverage. A candidate within
// viewpoint_clearance of unknown space is dropped (FUEL's isNearUnknown), as is one whose coverage is
// under min_coverage; each cluster keeps its viewpoints_kept best. The budget unit is one candidate.
// Costs (FUEL's): from viewpoint a to b, the larger of the A* path length over v_max (on a grid of
// tour_path_resolution, which may be coarser than the flown paths' path_resolution: these costs only
// order the tour, and most of a step's searching goes to them) and the yaw change over the yaw rate
// (a pair whose path would be longer than max_detour times their distance counts as unconnected and
// comes last in the tour); from the robot, the path term also grows by direction_weight times the
// angle between the robot's velocity and the path's first leg. Costs between clusters are cached and
// recomputed only where a map update touched what their path search read.
// Ordering (`ordering`): greedy goes to the viewpoint of least cost; tour solves the open asymmetric
// TSP from the robot over the tour_size clusters cheapest to reach (of the max_targets nearest, whose
// paths from the robot are searched, or of the nearest after them while none is reached), then
// refines the viewpoints of the first refine_clusters clusters of the tour together (a layered
// shortest path over their kept viewpoints); rate is tour whose first cluster, while no goal is kept,
// is the reachable one whose best viewpoint sees most frontier voxels per second of its cost (an NBV
// planner's next view): the tour's least total time serves the small clusters near the way before
// the large ones, which ends exploration soonest but measures most of the world later. The goal, once
// chosen, stays first while it is not visited and can be reached (the cluster that holds most of its
// voxels after an update): replanning refreshes the way there. A motion goes on through the
// viewpoints of the tour's next clusters, views_per_motion in all, so that it passes a viewpoint at
// speed, and follows at most `horizon` metres of that path (0: all of it): flying ahead, the next
// plan starts before it ends. A cluster whose viewpoint no path reached max_unreachable times in a
// row is not a target for unreachable_wait seconds (simulated), a wait that doubles each time (a
// door may be measured later, but an unreachable goal is not retried at every step); a cluster the
// robot came to view max_visits times without it vanishing (its unknown side cannot be seen from
// there) is ignored from then on, and so is a frontier voxel in the camera's view (within
// look_range, in line of sight) at max_looks planning steps: its unknown neighbour is one the
// sensor does not resolve (behind an edge, inside furniture).
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/core/parameter_table.h"

namespace scx::planners {

struct FrontierOptions {
  std::string definition = "measured";  // measured | predicted
  std::string ordering = "tour";        // greedy | tour | rate
  double evaluations_per_second = 1000.0;  // the budget: viewpoint candidates evaluated per simulated second
  int min_cluster_size = 8;             // [voxels]
  double max_cluster_extent = 2.0;      // [m] spread of a cluster along its principal axis
  double viewpoint_radius_min = 1.5;    // [m] from the centroid, horizontally
  double viewpoint_radius_max = 2.5;    // [m]
  int viewpoint_rings = 3;
  int viewpoint_angles = 12;            // per ring
  int viewpoint_levels = 2;             // heights per ring position
  double viewpoint_level_spacing = 0.4; // [m]
  double viewpoint_clearance = 0.35;    // [m] free of unknown space around a viewpoint (0: not checked)
  int coverage_samples = 64;            // cluster voxels whose visibility a candidate tests
  int min_coverage = 8;                 // [voxels] seen for a viewpoint to be kept
  int viewpoints_kept = 5;              // per cluster, the best
  int max_visits = 2;                   // arrivals at one cluster before it is ignored
  double visit_distance = 1.0;          // [m] from its viewpoint (and facing it), where a replan counts as a visit
  int max_looks = 3;                    // planning steps a frontier voxel is in view at and stays frontier
  double look_range = 3.0;              // [m] within which a voxel in view counts a look
  int max_unreachable = 3;              // failed path searches in a row before a cluster waits
  double unreachable_wait = 10.0;       // [s] the first wait
  int tour_size = 16;                   // clusters in the tour (ordering: tour)
  int refine_clusters = 3;              // first clusters of the tour whose viewpoints are refined together
  double direction_weight = 1.5;        // [s/rad] on the turn from the robot's velocity to its first leg
  double path_resolution = 0.2;         // [m] of the A* grid of paths from the robot (flown)
  double tour_path_resolution = 0.4;    // [m] of the A* grid between viewpoints (the tour's costs and legs)
  int max_path_cells = 200000;          // A* expansions per path before it gives up
  double max_detour = 3.0;              // between viewpoints, A* gives up on paths longer than this times the straight distance
  int max_targets = 12;                 // nearest clusters whose paths from the robot next() searches (more while none is reached)
  int views_per_motion = 2;             // viewpoints of the tour one motion flies through (ordering: tour)
  double horizon = 5.0;                 // [m] of the path one motion follows; 0: the whole path

  // Each numeric option once: name, field, range (read(), validate() and the planner's parameters).
  static const core::ParameterTable<FrontierOptions>& parameters();
  static const std::vector<std::string>& definitions();
  static const std::vector<std::string>& orderings();
  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
  int candidates() const { return viewpoint_rings * viewpoint_angles * viewpoint_levels; }
};

}  // namespace scx::planners
