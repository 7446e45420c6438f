#include "scx/experiments/scenario.h"

#include <cmath>

#include "scx/core/error.h"
#include "scx/planners/registry.h"

namespace scx::experiments {

void MissionOptions::read(core::ConfigNode node) {
  node.get("budget_s", budget_s);
  node.get("render_rate", render_rate);
  node.get("predict_rate", predict_rate);
  node.get("map_update_rate", map_update_rate);
  node.get("eval_period", eval_period);
  node.get("body_radius", body_radius);
  node.get("start_yaw_deg", start_yaw_deg);
  node.get("replay", replay);
  node.get("record_planner", record_planner);
  node.finish();
}

void MissionOptions::validate(const std::string& path) const {
  using core::require;
  require(std::isfinite(budget_s) && budget_s > 0 && budget_s <= 86400, path + ".budget_s", "must be in (0, 86400] s");
  require(render_rate >= 0.5 && render_rate <= 60, path + ".render_rate", "must be in [0.5, 60] Hz");
  require(predict_rate >= 0 && predict_rate <= render_rate, path + ".predict_rate",
          "must be in [0, render_rate] Hz (0: no scene completion)");
  require(map_update_rate > 0 && map_update_rate <= render_rate, path + ".map_update_rate",
          "must be in (0, render_rate] Hz");
  require(eval_period > 0 && std::isfinite(eval_period), path + ".eval_period", "must be positive");
  require(body_radius > 0 && body_radius < 2, path + ".body_radius", "must be in (0, 2) m");
  require(std::isfinite(start_yaw_deg), path + ".start_yaw_deg", "must be finite");
}

void MapSetup::read(core::ConfigNode node) {
  measured.read(node.child("measured"));
  fusion.read(node.child("fusion"));
  view.read(node.child("view"));
  node.finish();
}

void MapSetup::validate(const std::string& path) const {
  measured.validate(path + ".measured");
  fusion.validate(path + ".fusion");
  view.validate(path + ".view");
  maps::checkViewOnLayer(view, measured, path);
}

Scenario Scenario::fromYaml(const YAML::Node& root) {
  Scenario s;
  s.resolved = YAML::Clone(root);
  const YAML::Node& const_root = root;  // const access creates no keys
  // A `planner` that is no mapping is refused by its ConfigNode below; yaml-cpp throws on its subscript.
  const YAML::Node planner = const_root["planner"];
  s.planner_bounds_from_world = !(planner && planner.IsMap() && planner["bounds"]);
  core::ConfigNode node(root, "");
  node.get("seed", s.seed);
  s.world.read(node.child("world"));
  s.camera.read(node.child("camera"));
  s.map.read(node.child("map"));
  s.predictor.read(node.child("predictor"));
  s.planner.read(node.child("planner"));
  s.dynamics.read(node.child("dynamics"));
  s.mission.read(node.child("mission"));
  node.finish();
  s.effective = node.resolved();
  s.camera.validate("camera");
  // The planner sees what the camera sees (planners::GainOptions::fitToCamera).
  const core::CameraIntrinsics k = s.camera.intrinsics();
  s.planner.gain.fitToCamera({k.max_range, k.verticalFov() * 180.0 / M_PI, k.horizontalFov() * 180.0 / M_PI},
                             "planner.gain");
  s.validate();
  return s;
}

void Scenario::validate() const {
  world.validate("world");
  camera.validate("camera");
  map.validate("map");
  predictor.validate("predictor");
  planner.validate("planner");
  dynamics.validate("dynamics");
  mission.validate("mission");
  // The SC volume lies on the map's grid: one voxel size for both (DESIGN.md).
  if (std::abs(predictor.volume.voxel_size - map.measured.voxel_size) > 1e-12)
    throw Error("predictor.volume.voxel_size: " + std::to_string(predictor.volume.voxel_size) +
                " m differs from map.measured.voxel_size " + std::to_string(map.measured.voxel_size) +
                " m; the SC layer shares the measured layer's grid");
  // Conservative checking traverses measured free space only: on a view without measurements the
  // robot could not leave its clearing radius, a run that explores nothing.
  const bool conservative =
      !planners::collisionModeEntry(planner.collision.mode, "planner.collision.mode").predicted_free_traversable;
  if (conservative && !maps::mapVariantAnswersMeasured(map.view.kind))
    throw Error("planner.collision.mode: '" + planner.collision.mode +
                "' traverses measured free space only, and map.view.kind '" + map.view.kind +
                "' answers no voxel as measured; plan optimistically on it");
}

}  // namespace scx::experiments
