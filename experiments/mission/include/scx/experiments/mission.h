#pragma once
// A closed-loop exploration mission (Sec. III, V): the MAV flies the planner's trajectories in the
// dynamics simulator; depth is rendered from the flown states at mission.render_rate and integrated
// into the measured layer; scene completions are predicted and fused at mission.predict_rate; the
// planner expands its tree by its sampling budget every step and replans when the NBV is reached (or,
// with planner.execution.replan: ahead, before: exploration_planner.h); the dynamics track every
// motion's trajectory, and the tracking error is kept;
// metrics are computed every eval_period. The mission stops at the budget or at a collision of the
// body sphere with the world (its metrics then stay frozen). A pure function of the scenario: the
// wall clock is only measured, never consulted.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scx/dynamics/mav_model.h"
#include "scx/experiments/clearance.h"
#include "scx/experiments/metrics.h"
#include "scx/experiments/scenario.h"
#include "scx/experiments/viewer_record.h"
#include "scx/maps/layer.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/sc_layer.h"
#include "scx/planners/exploration_planner.h"

namespace scx::experiments {

// The stages whose wall time the summary reports.
enum class Stage { Render, Integrate, Predict, Fuse, Plan, Dynamics, Metrics, Count };
const char* toString(Stage stage);

// A motion the planner returned (motions.csv), whatever its kind chose it by.
struct MotionRecord {
  double time = 0.0;
  planners::MotionKind kind = planners::MotionKind::Explore;
  dynamics::Waypoint target;
  double utility = 0.0;
  std::string trajectory_backend;
  planners::Fallback fallback = planners::Fallback::None;
  dynamics::Trajectory trajectory;  // as planned; flown from `time` until the next record's
};

// How closely the flown states (at the dynamics' output rate) followed the reference trajectories.
struct TrackingError {
  double sum = 0.0, max = 0.0;  // [m] of |flown position - reference position|
  size_t samples = 0;
  void add(double error);
  double mean() const { return samples > 0 ? sum / static_cast<double>(samples) : 0.0; }
};

// What the planner weighed when it chose at one replanning step (mission.record_planner).
struct PlannerStepRecord {
  double time = 0.0;            // [s] of the step
  planners::PlanningData data;  // ExplorationStrategy::data() right after the step's choice
};

struct MissionResult {
  std::vector<MetricsSample> metrics;     // every eval_period from 0 to the budget
  std::vector<dynamics::MavState> flown;  // at the render rate
  TrackingError tracking;
  std::optional<FlownClearance> clearance;  // of the states flown (none in a replay, which flies nothing)
  std::vector<MotionRecord> motions;
  std::vector<PlannerStepRecord> planner_steps;  // one per motion, where mission.record_planner
  double sim_time_s = 0.0;                       // simulated time flown (the collision time if any)
  std::optional<double> collision_time;
  std::array<double, static_cast<size_t>(Stage::Count)> stage_wall_s{};
  double wall_time_s = 0.0;
  size_t frames = 0, predictions = 0;
  bool completed = true;  // false: stopped (MissionObserver::stop) before its budget or collision
};

// Where a mission is, after each evaluation (every mission.eval_period of simulated time).
struct MissionProgress {
  double sim_time = 0.0, budget = 0.0;                  // [s] simulated
  double wall_time = 0.0;                               // [s] since run() began: for display only
  const std::vector<MetricsSample>* metrics = nullptr;  // every evaluation so far, the latest last
};

// What run() reports while it flies, and how it is stopped early. Neither changes what the mission
// does up to the stop: the mission stays a pure function of its scenario.
struct MissionObserver {
  std::function<void(const MissionProgress&)> evaluated;  // after each evaluation
  // Polled once per control step (1 / mission.render_rate simulated): true ends the flight there,
  // with MissionResult::completed false and the metrics evaluated so far (a Ctrl-C).
  std::function<bool()> stop;
};

// Stops inside run(): after the frame sensed at or first after each time of `times` (ascending,
// [s]), `at` is called with that time and the state flown then, the maps up to date to that frame;
// it may plan on plannerView() (the open-loop comparison of planners does, on a replay).
struct MissionPauses {
  std::vector<double> times;
  std::function<void(double time, const dynamics::MavState& state)> at;
};

class Mission {
 public:
  // Builds the world, ground truth, layers, predictor, planner and MAV (throws scx::Error naming what
  // is wrong). `record_path`: write the run's frames and predictions there (learning/recording.h).
  explicit Mission(const Scenario& scenario, std::string record_path = "");
  ~Mission();

  MissionResult run(const MissionObserver& observer = {}, const MissionPauses& pauses = {});

  // The final maps, for the outputs.
  const maps::MeasuredLayer& measured() const;
  const maps::ScLayer& scLayer() const;
  // The class of the latest occupied prediction per SC voxel (0 where none), for colouring.
  const maps::Layer<uint8_t>& scLabels() const;
  const Scenario& scenario() const;
  // The maps over time, for the viewer's files (viewer_outputs.h).
  const ViewerRecord& viewerRecord() const;
  const core::GroundTruthGrid& groundTruth() const;
  const sim::World& world() const;

  // Replaces the maps with the ones a run saved in run_dir (measured.map, sc_layer.map), as `scx plan`
  // plans on them; throws scx::Error naming a missing or incompatible file.
  void loadMaps(const std::string& run_dir);
  // What a planner of this scenario sees of the maps now (the measured layer's derived structures
  // brought up to date first): the hierarchical map, its ESDF and the ground truth for kinds that
  // plan on it.
  planners::MapView plannerView();

 private:
  struct State;
  // Called after each sensed frame with its time and the flown state.
  using Sensed = std::function<void(double, const dynamics::MavState&)>;
  using Stop = std::function<bool()>;  // polled before each step: true ends the flight
  // The two ways a mission moves: flying the planner's motions, or following mission.replay.
  void flyPlanner(MissionResult& result, const Sensed& sensed, const Stop& stop);
  void replayRecording(MissionResult& result, const Sensed& sensed, const Stop& stop);

  std::unique_ptr<State> s_;
  std::string recording_path_;
};

}  // namespace scx::experiments
