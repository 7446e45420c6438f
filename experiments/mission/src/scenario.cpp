#include "scx/experiments/scenario.h"

#include <cmath>

#include "scx/core/error.h"
#include "scx/planners/registry.h"

namespace scx::experiments {

void MissionOptions::check(const std::string& path) const {
  using core::require;
  require(predict_rate <= render_rate, path + ".predict_rate",
          "must be in [0, render_rate] Hz (0: no scene completion)");
  require(map_update_rate <= render_rate, path + ".map_update_rate", "must be in (0, render_rate] Hz");
}

void MapSetup::check(const std::string& path) const { maps::checkViewOnLayer(view, measured, path); }

Scenario Scenario::fromYaml(const YAML::Node& root) {
  Scenario s;
  s.resolved = YAML::Clone(root);
  const YAML::Node& const_root = root;  // const access creates no keys
  // A `planner` that is no mapping is refused by its ConfigNode below; yaml-cpp throws on its subscript.
  const YAML::Node planner = const_root["planner"];
  s.planner_bounds_from_world = !(planner && planner.IsMap() && planner["bounds"]);
  core::ConfigNode node(root, "");
  s.read(node);
  s.effective = node.resolved();
  s.predictor.volume.voxel_size = s.map.measured.voxel_size;  // the SC volume lies on the map's grid
  s.camera.validate("camera");
  // The planner sees what the camera sees (planners::GainOptions::fitToCamera).
  const core::CameraIntrinsics k = s.camera.intrinsics();
  s.planner.gain.fitToCamera({k.max_range, k.verticalFov() * 180.0 / M_PI, k.horizontalFov() * 180.0 / M_PI},
                             "planner.gain");
  s.validate("");
  return s;
}

void Scenario::check(const std::string&) const {
  // The planner keeps its sphere off what it takes for occupied; a sphere smaller than the simulated
  // body plans motions on which the body touches the world.
  core::require(planner.collision.radius >= mission.body_radius, "planner.collision.radius",
                "must be at least mission.body_radius (" + core::numberText(mission.body_radius) + " m), got " +
                    core::numberText(planner.collision.radius));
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
