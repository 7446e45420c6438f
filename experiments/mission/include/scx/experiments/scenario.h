#pragma once
// A scenario file: everything a mission is a pure function of, together with its seed.
//
//   seed: 0                       # the run's seed (planner sampling, sensor noise)
//   world: {...}                  # sim::WorldOptions: file, or the generator and its seed
//   camera: {...}                 # sim::DepthCameraOptions
//   map:
//     measured: {...}             # maps::MeasuredLayerOptions (kind tsdf | octomap, voxel_size)
//     fusion: {...}               # maps::FusionOptions (kind occupancy | probabilistic | ...)
//     view: {...}                 # maps::MapOptions (kind measured | sc_layer | hierarchical | ...)
//   predictor: {...}              # learning::PredictorOptions (kind network | oracle | replay)
//   planner: {...}                # planners::ExplorationPlannerOptions (kind nbv | oracle, gain, ...)
//   dynamics: {...}               # dynamics::MavOptions
//   mission: {...}                # MissionOptions below
// Unknown keys anywhere are errors naming their path.
#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "scx/core/options.h"
#include "scx/dynamics/mav_model.h"
#include "scx/learning/predictor_registry.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/measured_layer_registry.h"
#include "scx/planners/exploration_planner.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_loader.h"

namespace scx::experiments {

struct MissionOptions : core::Options<MissionOptions> {
  double budget_s = 900.0;  // the paper's 15 minutes
  double render_rate = 5.0;
  double predict_rate = 1.0;  // the paper's network rate
  // The planner's snapshot of the map is refreshed at this rate (the paper replans at about the
  // network's rate); the map itself integrates every frame.
  double map_update_rate = 1.0;
  double eval_period = 30.0;
  double body_radius = 0.25;
  double start_yaw_deg = 0.0;
  // A recording of an earlier run (`scx explore --record`, learning/recording.h): instead of flying the
  // planner, the mission follows the recorded frames and fuses the recorded predictions, so that map
  // and fusion variants get identical input (Sec. VI-B to VI-D). World and camera must be the
  // recorded ones and `predictor` the recorded kind (its calibration feeds occupancy fusion); the
  // rates above are the recording's then, and a recording shorter than the budget freezes the metrics.
  std::string replay;
  // Write what the planner weighed at each replanning step (its tree, or its frontier clusters,
  // viewpoints and tour) into viewer_planner.bin.gz for the browser viewer (viewer_outputs.h).
  bool record_planner = true;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("budget_s", budget_s, Range::openClosed(0, 86400), "s", "simulated mission time");
    v.number("render_rate", render_rate, Range::closed(0.5, 60), "Hz",
             "depth frames integrated into the measured layer");
    v.number("predict_rate", predict_rate, Range::nonNegative(), "Hz",
             "scene completions, at most render_rate (0: no scene completion)");
    v.number("map_update_rate", map_update_rate, Range::positive(), "Hz",
             "refreshes of the planner's map snapshot, at most render_rate");
    v.number("eval_period", eval_period, Range::positive(), "s", "metrics against the ground truth");
    v.number("body_radius", body_radius, Range::open(0, 2), "m", "the airframe, checked against the world with FCL");
    v.number("start_yaw_deg", start_yaw_deg, Range::any(), "deg", "the robot's yaw at the start");
    v.text("replay", replay, "a recording the mission follows instead of flying the planner");
    v.flag("record_planner", record_planner, "write what the planner weighed for the viewer");
  }
  void check(const std::string& path) const;
};

struct MapSetup : core::Options<MapSetup> {
  maps::MeasuredLayerOptions measured;
  maps::FusionOptions fusion;
  maps::MapOptions view;

  template <class V>
  void fields(V& v) {
    v.section("measured", measured);
    v.section("fusion", fusion);
    v.section("view", view);
  }
  void check(const std::string& path) const;
};

struct Scenario : core::Options<Scenario> {
  uint64_t seed = 0;
  sim::WorldOptions world;
  sim::DepthCameraOptions camera;
  MapSetup map;
  learning::PredictorOptions predictor;
  planners::ExplorationPlannerOptions planner;
  dynamics::MavOptions dynamics;
  MissionOptions mission;
  YAML::Node resolved;   // the YAML the scenario was read from, with every override applied
  YAML::Node effective;  // every option's value in force, defaults included (core::ConfigNode::resolved)
  // planner.bounds absent: the mission plans within the world's bounds.
  bool planner_bounds_from_world = true;

  template <class V>
  void fields(V& v) {
    v.number("seed", seed, core::Range::nonNegative(), "", "the run's seed (planner sampling, sensor noise)");
    v.section("world", world);
    v.section("camera", camera);
    v.section("map", map);
    v.section("predictor", predictor);
    v.section("planner", planner);
    v.section("dynamics", dynamics);
    v.section("mission", mission);
  }
  // Reads, derives what follows from other options (the SC volume's voxel size, the planner's sensor
  // model) and validates; throws scx::Error naming the offending path.
  static Scenario fromYaml(const YAML::Node& root);
  void check(const std::string& path) const;
};

}  // namespace scx::experiments
