#pragma once
// The options of the `frontier` planner kind (planner.frontier): frontier-based exploration
// (Yamauchi's frontiers, with FUEL's clusters, viewpoints and global tour), on the same planning map,
// collision modes and trajectory back-ends as the NBV tree.
//
// Frontiers are measured-free voxels next to (6-neighbourhood) unknown space, where `definition` says
// what unknown means on the hierarchical map's view:
//   measured   not measured by the sensor, whatever the scene completion predicts (Yamauchi's
//              frontier on the measured layer: completion changes the paths, not the goals)
//   predicted  neither measured nor predicted (Unknown in the view): space the completion filled in
//              is no longer worth a visit, so the robot only goes where neither sensor nor network
//              knows the answer
// They are clustered (26-connectivity) within each updated region, clusters wider than
// max_cluster_extent split in halves along their longest side and smaller than min_cluster_size
// dropped. Each cluster gets viewpoint_samples candidate positions around its centroid (radius in
// [viewpoint_radius_min, viewpoint_radius_max], at its height), each scored by the frontier voxels
// of the cluster it sees (the gains' ray caster and yaw optimisation, eq:yaw_optimization); the
// budget unit is one such evaluation. A candidate with unknown space (in the view) within
// viewpoint_clearance is dropped, as FUEL's isNearUnknown does: a view taken there would sit beside
// space nobody has seen, which the collision check's clearing radius and centre check let pass. A
// cluster visited max_visits times without vanishing (its unknown neighbours cannot be seen) is
// ignored from then on.
//
// Ordering (`ordering`): greedy goes to the viewpoint of least cost, the velocity-ramp time along its
// path (A* through the planning map's free space in the scenario's collision mode); tour solves
// FUEL's asymmetric TSP over the nearest tour_size viewpoints, the robot the start, and goes to the
// first. A motion follows at most `horizon` metres of the path (0: all of it) before replanning.
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/core/parameter_table.h"

namespace scx::planners {

struct FrontierOptions {
  std::string definition = "measured";  // measured | predicted
  std::string ordering = "greedy";      // greedy | tour
  double evaluations_per_second = 200.0;  // the budget: viewpoint evaluations per simulated second
  int min_cluster_size = 8;             // [voxels]
  double max_cluster_extent = 2.0;      // [m] longest side of a cluster's bounding box
  int viewpoint_samples = 16;           // per cluster
  double viewpoint_radius_min = 1.0;    // [m] from the centroid, horizontally
  double viewpoint_radius_max = 2.5;    // [m]
  double viewpoint_clearance = 0.35;    // [m] free of unknown space around a viewpoint (0: not checked)
  int min_coverage = 8;                 // [voxels] seen for a viewpoint to be a target
  int max_visits = 2;                   // targets at one cluster before it is ignored
  int tour_size = 10;                   // viewpoints in the tour (ordering: tour)
  double path_resolution = 0.2;         // [m] of the A* grid
  int max_path_cells = 40000;           // A* expansions per path before it gives up
  int max_targets = 12;                 // nearest viewpoints whose paths next() searches
  double horizon = 3.0;                 // [m] of the path one motion follows; 0: the whole path

  // Each numeric option once: name, field, range (read(), validate() and the planner's parameters).
  static const core::ParameterTable<FrontierOptions>& parameters();
  static const std::vector<std::string>& definitions();
  static const std::vector<std::string>& orderings();
  void read(core::ConfigNode node);
  void validate(const std::string& path) const;

};

}  // namespace scx::planners
