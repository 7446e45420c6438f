#pragma once
// The options of the NBV tree (planner.tree), the `nbv` and `oracle` kinds' back-end (Active3D's
// planner as configured by SC-Explorer). Each numeric option is declared once, in parameters():
// YAML reading, validation, the planner's parameter listing and OMPL's declareParam use that table.
#include <string>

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
  double update_range = 5.0;       // [m] around the robot, gains are refreshed at each root move
  // Segments of the best branch one motion flies (the root advances along all of them); the paper
  // flies one. More give a trajectory back-end that keeps moving (replan: ahead) a longer path.
  int path_segments = 1;

  static const core::ParameterTable<NbvPlannerOptions>& parameters();
  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

}  // namespace scx::planners
