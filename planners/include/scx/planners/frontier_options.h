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

#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"

namespace scx::planners {

struct FrontierOptions : core::Options<FrontierOptions> {
  std::string definition = "measured";
  std::string ordering = "tour";
  double evaluations_per_second = 1000.0;
  int min_cluster_size = 8;
  double max_cluster_extent = 2.0;
  double viewpoint_radius_min = 1.5;
  double viewpoint_radius_max = 2.5;
  int viewpoint_rings = 3;
  int viewpoint_angles = 12;
  int viewpoint_levels = 2;
  double viewpoint_level_spacing = 0.4;
  double viewpoint_clearance = core::kCollisionRadius;
  int coverage_samples = 64;
  int min_coverage = 8;
  int viewpoints_kept = 5;
  int max_visits = 2;
  double visit_distance = 1.0;
  int max_looks = 3;
  double look_range = 3.0;
  int max_unreachable = 3;
  double unreachable_wait = 10.0;
  int tour_size = 16;
  int refine_clusters = 3;
  double direction_weight = 1.5;
  double path_resolution = 0.2;
  double tour_path_resolution = 0.4;
  int max_path_cells = 200000;
  double max_detour = 3.0;
  int max_targets = 12;
  int views_per_motion = 2;
  double horizon = 5.0;

  static const std::vector<std::string>& definitions();
  static const std::vector<std::string>& orderings();
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("definition", definition, definitions(), "what unknown means for a frontier");
    v.choice("ordering", ordering, orderings(), "how the next cluster is chosen");
    v.number("evaluations_per_second", evaluations_per_second, Range::closed(1, 100000).by(1), "1/s",
             "the budget: viewpoint candidates evaluated per simulated second");
    v.number("min_cluster_size", min_cluster_size, Range::closed(1, 10000).by(1), "voxels",
             "smaller components are ignored");
    v.number("max_cluster_extent", max_cluster_extent, Range::closed(0.1, 100).by(0.1), "m",
             "spread of a cluster along its principal axis");
    v.number("viewpoint_radius_min", viewpoint_radius_min, Range::closed(0, 20).by(0.1), "m",
             "of the innermost ring, from the centroid");
    v.number("viewpoint_radius_max", viewpoint_radius_max, Range::closed(0, 20).by(0.1), "m",
             "of the outermost ring (at least _min)");
    v.number("viewpoint_rings", viewpoint_rings, Range::closed(1, 32).by(1), "",
             "rings of candidates around a cluster");
    v.number("viewpoint_angles", viewpoint_angles, Range::closed(1, 256).by(1), "", "per ring");
    v.number("viewpoint_levels", viewpoint_levels, Range::closed(1, 16).by(1), "", "heights per ring position");
    v.number("viewpoint_level_spacing", viewpoint_level_spacing, Range::closed(0, 5).by(0.1), "m",
             "between the heights");
    v.number("viewpoint_clearance", viewpoint_clearance, Range::closed(0, 5).by(0.05), "m",
             "free of unknown space around a viewpoint (0: not checked)");
    v.number("coverage_samples", coverage_samples, Range::closed(1, 100000).by(8), "",
             "cluster voxels whose visibility a candidate tests");
    v.number("min_coverage", min_coverage, Range::closed(1, 100000).by(1), "voxels", "seen for a viewpoint to be kept");
    v.number("viewpoints_kept", viewpoints_kept, Range::closed(1, 64).by(1), "", "per cluster, the best");
    v.number("max_visits", max_visits, Range::closed(1, 255).by(1), "", "arrivals at one cluster before it is ignored");
    v.number("visit_distance", visit_distance, Range::closed(0, 10).by(0.1), "m",
             "from its viewpoint (and facing it), where a replan counts as a visit");
    v.number("max_looks", max_looks, Range::closed(1, 255).by(1), "",
             "planning steps a frontier voxel is in view at and stays frontier");
    v.number("look_range", look_range, Range::closed(0, 20).by(0.1), "m", "within which a voxel in view counts a look");
    v.number("max_unreachable", max_unreachable, Range::closed(1, 255).by(1), "",
             "failed path searches in a row before a cluster waits");
    v.number("unreachable_wait", unreachable_wait, Range::closed(0, 3600).by(5), "s", "the first wait");
    v.number("tour_size", tour_size, Range::closed(1, 64).by(1), "", "clusters in the tour (ordering: tour)");
    v.number("refine_clusters", refine_clusters, Range::closed(1, 16).by(1), "",
             "first clusters of the tour whose viewpoints are refined together");
    v.number("direction_weight", direction_weight, Range::closed(0, 100).by(0.5), "s/rad",
             "on the turn from the robot's velocity to its first leg");
    v.number("path_resolution", path_resolution, Range::closed(0.05, 2).by(0.05), "m",
             "of the A* grid of paths from the robot (flown)");
    v.number("tour_path_resolution", tour_path_resolution, Range::closed(0.05, 2).by(0.05), "m",
             "of the A* grid between viewpoints (the tour's costs and legs)");
    v.number("max_path_cells", max_path_cells, Range::closed(1, 10000000).by(1000), "",
             "A* expansions per path before it gives up");
    v.number("max_detour", max_detour, Range::closed(1, 100).by(0.5), "",
             "between viewpoints, A* gives up on paths longer than this times the straight distance");
    v.number("max_targets", max_targets, Range::closed(1, 1000).by(1), "",
             "nearest clusters whose paths from the robot next() searches (more while none is reached)");
    v.number("views_per_motion", views_per_motion, Range::closed(1, 16).by(1), "",
             "viewpoints of the tour one motion flies through (ordering: tour)");
    v.number("horizon", horizon, Range::closed(0, 100).by(0.5), "m",
             "of the path one motion follows; 0: the whole path");
  }
  void check(const std::string& path) const;
  int candidates() const { return viewpoint_rings * viewpoint_angles * viewpoint_levels; }
};

}  // namespace scx::planners
