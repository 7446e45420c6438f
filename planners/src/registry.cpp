#include "scx/planners/registry.h"

#include "scx/core/error.h"
#include "scx/planners/ceres_backend.h"
#include "scx/planners/exploration_planner.h"
#include "scx/planners/ramp_backend.h"

namespace scx::planners {
namespace {

// Gains of Sec. IV-F: values on (S, P occupied, P free, elsewhere), confidence weighting.
const GainEntry kGains[] = {
    {"exp", {0.0f, 1.0f, 1.0f, 1.0f, false}},     // eq:gain_exploration
    {"sc", {0.0f, 1.0f, 1.0f, 0.0f, false}},      // eq:gain_sc
    {"hybrid", {0.0f, 2.0f, 2.0f, 1.0f, false}},  // eq:gain_hybrid
    {"occ", {0.0f, 1.0f, 0.0f, 0.0f, false}},     // eq:gain_occ
    {"conf", {0.0f, 1.0f, 1.0f, 0.0f, true}},     // eq:gain_conf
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
    {"ramp",
     [](const TrajectoryOptions&, const dynamics::RampLimits& l) -> std::unique_ptr<TrajectoryBackend> {
       return std::make_unique<RampBackend>(l);
     }},
    {"ceres",
     [](const TrajectoryOptions& o, const dynamics::RampLimits& l) -> std::unique_ptr<TrajectoryBackend> {
       return std::make_unique<CeresBackend>(o.ceres, l);
     }},
};

const PlannerEntry kPlanners[] = {
    {"nbv", false, [](ExplorationPlannerOptions&) {}},
    {"oracle", true,
     [](ExplorationPlannerOptions& o) {
       o.gain.kind = "sc";  // P = the observable voxels not measured yet (PlanningMap::updateFromGroundTruth)
       o.gain.ray_casting.mode = "blocking";
       o.collision.mode = "optimistic";
     }},
};

template <class Entry, size_t N>
std::vector<std::string> namesOf(const Entry (&table)[N]) {
  std::vector<std::string> out;
  for (const Entry& e : table) out.emplace_back(e.name);
  return out;
}

template <class Entry, size_t N>
const Entry& lookup(const Entry (&table)[N], const std::string& name, const std::string& path) {
  for (const Entry& e : table)
    if (name == e.name) return e;
  std::string list;
  for (const Entry& e : table) list += (list.empty() ? "" : ", ") + std::string(e.name);
  throw Error(path + ": unknown value '" + name + "'; expected one of " + list);
}

}  // namespace

const GainEntry& gainEntry(const std::string& name, const std::string& path) { return lookup(kGains, name, path); }
const RayCastingModeEntry& rayCastingModeEntry(const std::string& name, const std::string& path) {
  return lookup(kRayCastingModes, name, path);
}
const CollisionModeEntry& collisionModeEntry(const std::string& name, const std::string& path) {
  return lookup(kCollisionModes, name, path);
}
const TrajectoryBackendEntry& trajectoryBackendEntry(const std::string& name, const std::string& path) {
  return lookup(kTrajectoryBackends, name, path);
}
const PlannerEntry& plannerEntry(const std::string& name, const std::string& path) {
  return lookup(kPlanners, name, path);
}

const std::vector<std::string>& gainKinds() {
  static const std::vector<std::string> names = namesOf(kGains);
  return names;
}
const std::vector<std::string>& rayCastingModes() {
  static const std::vector<std::string> names = namesOf(kRayCastingModes);
  return names;
}
const std::vector<std::string>& collisionModes() {
  static const std::vector<std::string> names = namesOf(kCollisionModes);
  return names;
}
const std::vector<std::string>& trajectoryBackends() {
  static const std::vector<std::string> names = namesOf(kTrajectoryBackends);
  return names;
}
const std::vector<std::string>& plannerKinds() {
  static const std::vector<std::string> names = namesOf(kPlanners);
  return names;
}

}  // namespace scx::planners
