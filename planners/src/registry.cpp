#include "scx/planners/registry.h"

#include <algorithm>
#include <cmath>

#include "ceres_backend.h"
#include "frontier_strategy.h"
#include "nbv_strategy.h"
#include "ramp_backend.h"
#include "scx/core/error.h"
#include "scx/core/registry.h"
#include "scx/planners/exploration_planner.h"
#include "scx/planners/nbv_tree_options.h"

namespace scx::planners {
namespace {

// The voxel sets of Sec. IV-F: S, measured by the sensor; P, predicted (occupied or free above the
// confidence cut-offs) and not measured; the rest is unknown in both layers.
bool measured(uint8_t code) { return codeSource(code) == core::Source::Measured; }
bool predicted(uint8_t code) {
  return codeSource(code) == core::Source::Predicted && codeState(code) != core::VoxelState::Unknown;
}

float explorationValue(uint8_t code) { return measured(code) ? 0.0f : 1.0f; }
float predictedValue(uint8_t code) { return predicted(code) ? 1.0f : 0.0f; }
float hybridValue(uint8_t code) { return predicted(code) ? 2.0f : measured(code) ? 0.0f : 1.0f; }
float predictedOccupiedValue(uint8_t code) {
  return predicted(code) && codeState(code) == core::VoxelState::Occupied ? 1.0f : 0.0f;
}
double confidenceWeight(float probability) { return std::abs(0.5 - static_cast<double>(probability)); }

const GainEntry kGains[] = {
    {"exp", explorationValue, nullptr},          // eq:gain_exploration
    {"sc", predictedValue, nullptr},             // eq:gain_sc
    {"hybrid", hybridValue, nullptr},            // eq:gain_hybrid
    {"occ", predictedOccupiedValue, nullptr},    // eq:gain_occ
    {"conf", predictedValue, confidenceWeight},  // eq:gain_conf
};

const RayCastingModeEntry kRayCastingModes[] = {
    {"blocking", true},
    {"non_blocking", false},
};

const CollisionModeEntry kCollisionModes[] = {
    {"conservative", false},
    {"optimistic", true},
};

const TrajectoryBackendEntry kTrajectoryBackends[] = {
    {"ramp", false,
     [](const TrajectoryOptions&, const dynamics::RampLimits& l) -> std::unique_ptr<TrajectoryBackend> {
       return std::make_unique<RampBackend>(l);
     }},
    {"ceres", true,
     [](const TrajectoryOptions& o, const dynamics::RampLimits& l) -> std::unique_ptr<TrajectoryBackend> {
       return std::make_unique<CeresBackend>(o.ceres, l);
     }},
};

core::AnyOptions treeDefaults() { return core::AnyOptions(NbvTreeOptions{}); }
core::AnyOptions frontierDefaults() { return core::AnyOptions(FrontierOptions{}); }
double treeBudget(const core::AnyOptions& o) { return o.as<NbvTreeOptions>().sampling_attempts_per_second; }
double frontierBudget(const core::AnyOptions& o) { return o.as<FrontierOptions>().evaluations_per_second; }

// The oracle plans with full knowledge (Sec. VI-G): on the ground truth, `sc` counts the observable
// voxels not measured yet (PlanningMap::updateFromGroundTruth), rays stop at true occupancy and the
// whole free space is known to be free.
void checkOracle(const ExplorationPlannerOptions& o, const std::string& path) {
  const auto require = [&](const std::string& value, const char* wanted, const std::string& key, const char* why) {
    if (value != wanted)
      throw Error(path + ".kind: 'oracle' needs " + path + "." + key + ": " + wanted + " (" + why + "), not '" + value +
                  "'");
  };
  require(o.gain.kind, "sc", "gain.kind", "the observable voxels not yet measured");
  require(o.gain.ray_casting.mode, "blocking", "gain.ray_casting.mode", "rays stop at the true surfaces");
  require(o.collision.mode, "optimistic", "collision.mode", "the true free space is known");
}

const PlannerEntry kPlanners[] = {
    {"nbv", "tree", treeDefaults, "sampling attempts", false, treeBudget, makeNbvStrategy, nullptr},
    {"oracle", "tree", treeDefaults, "sampling attempts", true, treeBudget, makeNbvStrategy, checkOracle},
    {"frontier", "frontier", frontierDefaults, "viewpoint evaluations", false, frontierBudget, makeFrontierStrategy,
     nullptr},
};

}  // namespace

const GainEntry& gainEntry(const std::string& name, const std::string& path) {
  return core::findEntry(kGains, name, path);
}
const RayCastingModeEntry& rayCastingModeEntry(const std::string& name, const std::string& path) {
  return core::findEntry(kRayCastingModes, name, path);
}
const CollisionModeEntry& collisionModeEntry(const std::string& name, const std::string& path) {
  return core::findEntry(kCollisionModes, name, path);
}
const TrajectoryBackendEntry& trajectoryBackendEntry(const std::string& name, const std::string& path) {
  return core::findEntry(kTrajectoryBackends, name, path);
}
const PlannerEntry& plannerEntry(const std::string& name, const std::string& path) {
  return core::findEntry(kPlanners, name, path);
}
const char* plannerSection(const std::string& kind) {
  for (const PlannerEntry& e : kPlanners)
    if (kind == e.name) return e.options;
  return "";
}

std::vector<PlannerSection> plannerSectionDefaults() {
  std::vector<PlannerSection> sections;
  for (const PlannerEntry& e : kPlanners) {
    const bool listed =
        std::any_of(sections.begin(), sections.end(), [&](const auto& s) { return s.name == e.options; });
    if (!listed) sections.push_back({e.options, e.defaults()});
  }
  return sections;
}

const std::vector<std::string>& gainKinds() {
  static const std::vector<std::string> names = core::entryNames(kGains);
  return names;
}
const std::vector<std::string>& rayCastingModes() {
  static const std::vector<std::string> names = core::entryNames(kRayCastingModes);
  return names;
}
const std::vector<std::string>& collisionModes() {
  static const std::vector<std::string> names = core::entryNames(kCollisionModes);
  return names;
}
const std::vector<std::string>& trajectoryBackends() {
  static const std::vector<std::string> names = core::entryNames(kTrajectoryBackends);
  return names;
}
const std::vector<std::string>& plannerKinds() {
  static const std::vector<std::string> names = core::entryNames(kPlanners);
  return names;
}

}  // namespace scx::planners
