#pragma once
// The registration tables of the planners' pluggable parts, all in registry.cpp: adding a gain, a
// ray casting or collision mode, a trajectory back-end or a planner kind is one line there. Plain
// constant arrays looked up by name (no static-initialiser registration); an unknown name is an
// scx::Error naming the config path and the names that exist.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scx/core/any_options.h"

namespace scx::dynamics {
struct RampLimits;
}

namespace scx::planners {

struct TrajectoryOptions;
class TrajectoryBackend;
struct ExplorationPlannerOptions;
struct StrategyContext;
class ExplorationStrategy;

// A gain (gain.h): a voxel's value I(v) as a function of its state and source (its VoxelCode,
// map_changes.h), times a function of its fused occupancy probability where `weight` is set.
struct GainEntry {
  const char* name;
  float (*value)(uint8_t code);
  double (*weight)(float probability);  // null: the value alone
};
struct RayCastingModeEntry {
  const char* name;
  bool predicted_blocks;  // predicted occupied voxels stop rays
};
struct CollisionModeEntry {
  const char* name;
  bool predicted_free_traversable;
};
struct TrajectoryBackendEntry {
  const char* name;
  bool starts_moving;  // continues from a moving state (planner.execution.replan: ahead needs it)
  std::unique_ptr<TrajectoryBackend> (*make)(const TrajectoryOptions&, const dynamics::RampLimits&);
};
// A planner kind (exploration_strategy.h). Nothing here changes other settings: a kind that needs some
// refuses the others (check), naming both keys.
struct PlannerEntry {
  const char* name;
  const char* options;             // its options section under `planner` (kinds may share one)
  core::AnyOptions (*defaults)();  // that section's options struct, with its defaults
  const char* budget_unit;         // what ExplorationStrategy::spend counts
  bool ground_truth;               // plans on MapView::ground_truth instead of the hierarchical map
  // Units of budget per simulated second, from the kind's options section.
  double (*budget_rate)(const core::AnyOptions&);
  std::unique_ptr<ExplorationStrategy> (*make)(const StrategyContext&);
  // Throws scx::Error naming both keys of a combination the kind cannot plan with; may be null.
  void (*check)(const ExplorationPlannerOptions&, const std::string& path);
};

// Look-ups by name; `path` names the config field in errors.
const GainEntry& gainEntry(const std::string& name, const std::string& path);
const RayCastingModeEntry& rayCastingModeEntry(const std::string& name, const std::string& path);
const CollisionModeEntry& collisionModeEntry(const std::string& name, const std::string& path);
const TrajectoryBackendEntry& trajectoryBackendEntry(const std::string& name, const std::string& path);
const PlannerEntry& plannerEntry(const std::string& name, const std::string& path);
// The options section of a planner kind ("" for an unknown kind: validation names it).
const char* plannerSection(const std::string& kind);
// One options section per section name of the table, in table order, with its defaults.
struct PlannerSection {
  std::string name;
  core::AnyOptions options;
};
std::vector<PlannerSection> plannerSectionDefaults();

// The names of each table, in table order.
const std::vector<std::string>& gainKinds();
const std::vector<std::string>& rayCastingModes();
const std::vector<std::string>& collisionModes();
const std::vector<std::string>& trajectoryBackends();
const std::vector<std::string>& plannerKinds();

}  // namespace scx::planners
