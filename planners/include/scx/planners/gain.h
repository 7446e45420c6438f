#pragma once
// Information gains (Sec. IV-F), one chosen by name, all of one structure: a value per voxel class
// summed over the visible voxels (eq:ray_casting), optionally weighted by the SC confidence.
// With S the measured voxels and P the unmeasured voxels whose hierarchical state is Occupied or
// Free with source Predicted:
//   exp     eq:gain_exploration  0 on S, 1 elsewhere
//   sc      eq:gain_sc           1 on P, 0 elsewhere
//   hybrid  eq:gain_hybrid       2 on P, 0 on S, 1 elsewhere (= exp + sc)
//   occ     eq:gain_occ          1 on P predicted occupied, 0 elsewhere
//   conf    eq:gain_conf         |0.5 - p(v)| on P, 0 elsewhere
// The oracle planner uses `sc` on its ground-truth map, where P is the observable voxels not yet
// measured.
//
// Yaw optimisation (eq:yaw_optimization): the visible voxels of the whole circle are summed per
// azimuth section (12 of 30 deg); the yaw is the centre of the window of consecutive sections (by
// default as many as the camera's horizontal FoV spans: 3 for 90 deg) with the largest sum; among
// equal windows the one facing the direction of travel wins. The gain is that window's sum.
//
// The sensor model (range, vertical FoV, window) follows the scenario's camera: fitToCamera() fills
// what is unset and refuses an explicit value that sees farther or wider than the camera.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/planners/planning_map.h"
#include "scx/planners/ray_caster.h"
#include "scx/planners/registry.h"

namespace scx::planners {

struct ViewGain {
  double gain = 0.0;
  double yaw = 0.0;
  int first_section = 0;  // the chosen window: sections first_section .. first_section + window - 1
};

// The camera the planner's sensor model is fitted to (the scenario's `camera`).
struct CameraLimits {
  double range = 0.0;               // [m] camera.max_range
  double vertical_fov_deg = 0.0;    // from camera.width, camera.height and camera.hfov_deg
  double horizontal_fov_deg = 0.0;  // camera.hfov_deg
};

struct GainOptions : core::Options<GainOptions> {
  std::string kind = "hybrid";
  int yaw_sections = 12;
  int yaw_window = 0;  // 0 until fitted to the camera
  RayCastingOptions ray_casting;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("kind", kind, gainKinds(), "the information gain");
    v.number("yaw_sections", yaw_sections, Range::atLeast(1), "", "sections of the full turn a view is scored in");
    v.number("yaw_window", yaw_window, Range::nonNegative(), "",
             "sections of the horizontal FoV (unset, 0: from camera.hfov_deg)");
    v.section("ray_casting", ray_casting);
  }
  void check(const std::string& path) const;
  // Sets the unset range, vertical FoV and window from the camera (the window: the whole sections
  // its horizontal FoV spans, at least 1); an explicit one beyond the camera's is an scx::Error
  // naming both keys. `path` names this section.
  void fitToCamera(const CameraLimits& camera, const std::string& path);
};

// A cast kept for reuse: its section sums before a yaw is chosen, and what they depend on: the
// position, and the planning map's change cells its rays read (over all yaws) at the snapshot's
// revision then.
struct ViewCast {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  uint64_t revision = 0;
  std::vector<double> sums;
  CellsRead cells;
};

// The window of `window` consecutive sections of `sums` with the largest sum (yaw optimisation,
// eq:yaw_optimization), ties facing travel_yaw; the sections start at azimuth 0 counter-clockwise.
ViewGain bestWindow(const std::vector<double>& sums, int window, double travel_yaw);
// The centre yaw of the window of `window` sections of `sections` starting at `first_section`.
double windowYaw(int first_section, int window, int sections);

class GainEvaluator {
 public:
  GainEvaluator(const PlanningMap& map, const GainOptions& options);

  const GainOptions& options() const { return options_; }
  const GainEntry& entry() const { return entry_; }
  // The yaw-optimised gain at `position`; travel_yaw breaks ties between equal windows.
  ViewGain evaluate(const Eigen::Vector3d& position, double travel_yaw);
  // The same, recording the visible voxels of the whole circle.
  ViewGain evaluate(const Eigen::Vector3d& position, double travel_yaw, std::vector<VisibleVoxel>& visible);
  // The centre yaw of the window starting at `first_section`.
  double windowYaw(int first_section) const;

  // Casts at `position` into `cast` (its storage reused); choose() then gives what evaluate() does.
  void cast(const Eigen::Vector3d& position, ViewCast& cast);
  ViewGain choose(const ViewCast& cast, double travel_yaw) const {
    return bestWindow(cast.sums, options_.yaw_window, travel_yaw);
  }
  // Whether a cast at `position` now gives `cast`'s sums, bit for bit; if so, `cast` is brought to
  // the snapshot's revision. It does where the position is the same and either
  //   no voxel in a cell its rays read has changed its value or whether it blocks, or
  //   the sums are all 0 and in those cells no voxel has become worth something or stopped
  //   blocking, nor in the cells the coarse rays read started blocking: every ray then walks as
  //   far as before (the finest may stop earlier) through voxels worth 0, or
  //   the sums are all 0 and so is what the rays near the changed cells add (RayCaster::castsNothing);
  // for `conf` a probability change in those cells counts as a change of value.
  bool reuse(ViewCast& cast, const Eigen::Vector3d& position);

  RayCaster& rayCaster() { return caster_; }

 private:
  const PlanningMap& map_;
  GainOptions options_;
  const GainEntry& entry_;
  float table_[kVoxelCodes];
  // Code changes (and for `conf`, probability changes) as reuse() tells them apart: of value or
  // blocking; to a value or from blocking; to blocking.
  MapChanges::Reads changed_, revealing_, blocking_;
  RayCaster caster_;
  std::vector<double> sums_;
};

}  // namespace scx::planners
