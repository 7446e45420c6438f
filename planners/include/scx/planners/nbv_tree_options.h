#pragma once
// The options of the NBV tree (planner.tree), the `nbv` and `oracle` kinds' strategy (Active3D's
// planner as configured by SC-Explorer). Every option is an OMPL parameter of the planner too
// (declareParam, from the field list). Where the paper says nothing, the defaults are the paper's
// release (ssc_exploration's planners/baseline.yaml on Active3D); each comment says whose they are.
#include <string>
#include <vector>

#include "scx/core/options.h"

namespace scx::planners {

struct NbvTreeOptions : core::Options<NbvTreeOptions> {
  double extension_range = 2.5;    // SC-Explorer's configuration of Active3D
  double min_node_distance = 0.8;  // Active3D's density range
  int neighbours = 30;
  double neighbour_radius = 2.6;
  // The planning budget: sampling attempts per simulated second (the default is where T_C80 stops
  // improving with more sampling: experiments/results/planner_budget/).
  double sampling_attempts_per_second = 200.0;
  double update_range = 10.0;  // release
  // Segments of the best branch one motion flies (the root advances along all of them); the paper
  // flies one. More give a trajectory back-end that keeps moving (replan: ahead) a longer path.
  int path_segments = 1;
  // Active3D's segment cropping (release: on): an extension blocked on its way is cut back to the
  // first blocked check point minus crop_margin, and dropped when that leaves at most
  // crop_min_length; without it, a blocked extension is dropped whole.
  bool crop_segments = true;
  double crop_margin = 0.3;      // release
  double crop_min_length = 0.5;  // release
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
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("extension_range", extension_range, Range::closed(0.1, 10).by(0.1), "m", "longest extension of a sample");
    v.number("min_node_distance", min_node_distance, Range::closed(0, 5).by(0.1), "m", "least distance between nodes");
    v.number("neighbours", neighbours, Range::closed(1, 200).by(1), "",
             "candidates for the best parent and for rewiring");
    v.number("neighbour_radius", neighbour_radius, Range::closed(0.1, 20).by(0.1), "m",
             "of the candidates (at least extension_range)");
    v.number("sampling_attempts_per_second", sampling_attempts_per_second, Range::closed(1, 1e4).by(1), "1/s",
             "the planning budget (simulated seconds)");
    v.number("update_range", update_range, Range::closed(0, 100).by(0.5), "m",
             "around the robot, gains are refreshed at each root move");
    v.number("path_segments", path_segments, Range::closed(1, 16).by(1), "",
             "segments of the best branch one motion flies");
    v.flag("crop_segments", crop_segments, "cut a blocked extension back instead of dropping it");
    v.number("crop_margin", crop_margin, Range::closed(0, 5).by(0.05), "m", "kept from the first blocked check point");
    v.number("crop_min_length", crop_min_length, Range::closed(0, 10).by(0.05), "m",
             "a cropped extension no longer than this is dropped");
    v.flag("execute_zero_utility", execute_zero_utility, "fly the root's best child even at utility 0");
    v.choice("segment_cost", segment_cost, segmentCosts(), "a segment's execution time from rest or moving");
  }
  void check(const std::string& path) const;
};

}  // namespace scx::planners
