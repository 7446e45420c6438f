#pragma once
// The options of the NBV tree (planner.tree), the `nbv` and `oracle` kinds' back-end (Active3D's
// planner as configured by SC-Explorer). Each numeric option is declared once, in parameters():
// YAML reading, validation, the planner's parameter listing and OMPL's declareParam use that table;
// the two switches and the segment cost model are read beside it. Where the paper says nothing, the
// defaults are the paper's release (ssc_exploration's planners/baseline.yaml on Active3D); each
// comment says whose they are.
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/core/parameter_table.h"

namespace scx::planners {

struct NbvPlannerOptions {
  double extension_range = 2.5;    // [m] SC-Explorer's configuration of Active3D
  double min_node_distance = 0.8;  // [m] Active3D's density range
  int neighbours = 30;             // candidates for the best parent and for rewiring
  double neighbour_radius = 2.6;   // [m], at least extension_range
  // The planning budget: sampling attempts per simulated second (the default is where T_C80 stops
  // improving with more sampling: experiments/results/planner_budget/).
  double sampling_attempts_per_second = 200.0;
  double update_range = 10.0;      // [m] around the robot, gains are refreshed at each root move (release)
  // Segments of the best branch one motion flies (the root advances along all of them); the paper
  // flies one. More give a trajectory back-end that keeps moving (replan: ahead) a longer path.
  int path_segments = 1;
  // Active3D's segment cropping (release: on): an extension blocked on its way is cut back to the
  // first blocked check point minus crop_margin, and dropped when that leaves at most
  // crop_min_length; without it, a blocked extension is dropped whole.
  bool crop_segments = true;
  double crop_margin = 0.3;        // [m] (release)
  double crop_min_length = 0.5;    // [m] (release)
  // Active3D flies the root's best child even when its utility is 0 (ties at random) and recovers
  // only when the root has no child (release: true); false recovers as soon as no child is worth
  // anything, and the recovery then replants the tree.
  bool execute_zero_utility = true;
  // A segment's cost (its execution time): `ramp` flies it from rest to rest (the paper's, Active3D's
  // velocity ramps); `continuous` enters it at v_max along the segment before it (a motion of
  // several segments flown without stopping: dynamics::segmentTime from a moving state), so that
  // going on costs less than turning, and turning back most.
  std::string segment_cost = "ramp";

  static const std::vector<std::string>& segmentCosts();  // ramp, continuous
  static const core::ParameterTable<NbvPlannerOptions>& parameters();
  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

}  // namespace scx::planners
