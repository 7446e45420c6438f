#include "scx/experiments/mission.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "scx/core/error.h"
#include "scx/core/pose.h"
#include "scx/core/rng.h"
#include "scx/experiments/log.h"
#include "scx/experiments/viewer_record.h"
#include "scx/experiments/world_collision.h"
#include "scx/learning/recording.h"
#include "scx/learning/replay_predictor.h"
#include "scx/maps/layer_file.h"
#include "scx/sim/ground_truth.h"

namespace scx::experiments {
namespace {

constexpr double kTimeEpsilon = 1e-9;

const char* const kStageNames[] = {"render", "integrate", "predict", "fuse", "plan", "dynamics", "metrics"};

// Adds the wall time of a scope to one stage.
class StageTimer {
 public:
  StageTimer(MissionResult& r, Stage s) : slot_(r.stage_wall_s[static_cast<size_t>(s)]), start_(Clock::now()) {}
  ~StageTimer() { slot_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  double& slot_;
  Clock::time_point start_;
};

}  // namespace

const char* toString(Stage stage) { return kStageNames[static_cast<size_t>(stage)]; }

struct Mission::State {
  explicit State(const Scenario& sc)
      : scenario(sc),
        world(setUpStep("world loaded", [&] { return sim::loadWorld(sc.world); })),
        truth(
            setUpStep("ground truth built", [&] { return sim::buildGroundTruth(world, sc.map.measured.voxel_size); })),
        scene(world),
        camera(scene, sc.camera),
        collision(world),
        measured(maps::makeMeasuredLayer(sc.map.measured)),
        sc_layer(sc.map.measured.voxel_size),
        labels(sc.map.measured.voxel_size),
        noise_seeds(sc.seed ^ 0x5eedf00dULL),
        viewer(sc.map.measured.voxel_size, 1.0 / sc.mission.map_update_rate, sc.camera.max_range, world.bounds()) {
    learning::PredictorInputs inputs;
    inputs.ground_truth = &truth;
    predictor = learning::makePredictor(sc.predictor, inputs);
    if (!sc.mission.replay.empty()) openReplay();
    maps::FusionOptions fusion_options = sc.map.fusion;
    // The class confidences p(c) of eq:fusion_occupancy belong to the network that was calibrated.
    predictor->calibrateFusion(fusion_options);
    fusion = std::make_unique<maps::FusionStrategy>(fusion_options);
    map = std::make_unique<maps::HierarchicalMap>(sc.map.view, measured.get(), &sc_layer, measured->occupancy());
    if (sc.planner_bounds_from_world) {
      const Eigen::AlignedBox3d b = world.bounds();
      scenario.planner.bounds.min = b.min();
      scenario.planner.bounds.max = b.max();
    }
    planner = std::make_unique<planners::ExplorationPlanner>(scenario.planner, sc.seed);
    mav = std::make_unique<dynamics::MavSimulator>(sc.dynamics);
    dynamics::MavState start;
    start.position = world.start;
    start.yaw = sc.mission.start_yaw_deg * M_PI / 180.0;
    mav->reset(start);
  }

  Scenario scenario;
  sim::World world;
  core::GroundTruthGrid truth;
  sim::RayScene scene;
  sim::DepthCamera camera;
  WorldCollision collision;
  std::unique_ptr<maps::MeasuredLayer> measured;
  maps::ScLayer sc_layer;
  maps::Layer<uint8_t> labels;
  std::unique_ptr<learning::ScPredictor> predictor;
  std::unique_ptr<maps::FusionStrategy> fusion;
  std::unique_ptr<maps::HierarchicalMap> map;
  std::unique_ptr<planners::ExplorationPlanner> planner;
  std::unique_ptr<dynamics::MavSimulator> mav;
  std::unique_ptr<learning::Recording> recording;
  std::shared_ptr<const learning::Recording> replay;  // mission.replay: the run this one follows
  std::unique_ptr<learning::ScPredictor> replay_predictor;
  core::Rng noise_seeds;
  ViewerRecorder viewer;
  uint64_t revision = 0;

  // Checks that the recording of mission.replay was made in this world with this camera and predictor,
  // and makes its predictions the ones fused (the scenario's predictor keeps the calibration).
  void openReplay() {
    const std::string& file = scenario.mission.replay;
    replay = std::make_shared<const learning::Recording>(learning::Recording::load(file));
    if (replay->frameCount() == 0)
      throw Error("mission.replay: " + file + " holds no frames (its run was stopped before the end?)");
    const YAML::Node recorded = YAML::Load(replay->header().scenario);
    for (const char* key : {"world", "camera"})
      if (YAML::Dump(recorded[key]) != YAML::Dump(scenario.resolved[key]))
        throw Error("mission.replay: " + file + " was recorded with another `" + key +
                    "` section than this scenario's");
    if (replay->header().predictor != predictor->kind())
      throw Error("mission.replay: " + file + " holds predictions of '" + replay->header().predictor +
                  "', the scenario's predictor is '" + predictor->kind() + "'");
    if (replay->predictionCount() > 0 &&
        std::abs(replay->prediction(0).voxel_size - scenario.map.measured.voxel_size) > 1e-12)
      throw Error("mission.replay: " + file + " holds predictions at " +
                  std::to_string(replay->prediction(0).voxel_size) + " m voxels, map.measured.voxel_size is " +
                  std::to_string(scenario.map.measured.voxel_size) + " m");
    replay_predictor = std::make_unique<learning::ReplayPredictor>(replay);
  }

  // Integrates a frame, and predicts from it and fuses when `predict` is set.
  void sense(const core::DepthFrame& frame, uint64_t noise_seed, bool predict, MissionResult& result) {
    {
      StageTimer t(result, Stage::Integrate);
      // Derived structures (the TSDF's ESDF) are read by the planner only: they catch up when the
      // planner's view does.
      measured->integrateDeferred(frame);
    }
    ++result.frames;
    ++revision;
    if (recording) recording->addFrame(frame, noise_seed);
    if (!predict) return;
    learning::ScPredictor& source = replay_predictor ? *replay_predictor : *predictor;
    core::ScPrediction prediction;
    {
      StageTimer t(result, Stage::Predict);
      prediction = source.predict(frame);
    }
    {
      StageTimer t(result, Stage::Fuse);
      if (source.bypassesFusion())
        fusion->writeAtClampBounds(prediction, sc_layer);
      else
        fusion->fuse(prediction, sc_layer, measured.get());
      rememberLabels(prediction);
    }
    ++result.predictions;
    if (recording) recording->addPrediction(prediction);
  }

  // Renders the flown pose and senses it.
  void senseFlown(double time, bool predict, MissionResult& result) {
    const dynamics::MavState& st = mav->state();
    const uint64_t noise_seed = noise_seeds.next();
    core::DepthFrame frame;
    {
      StageTimer t(result, Stage::Render);
      frame = learning::renderFrame(camera, core::cameraPose(st.position, st.yaw), time, noise_seed);
    }
    sense(frame, noise_seed, predict, result);
  }

  void rememberLabels(const core::ScPrediction& p) {
    for (size_t i = 0; i < p.voxelCount(); ++i) {
      if (!p.valid[i]) continue;
      const int label = p.argmax(i);
      if (label != 0) labels.allocateVoxel(p.voxelAt(i)) = static_cast<uint8_t>(label);
    }
  }

  MetricsSample evaluate(double time, MissionResult& result) const {
    StageTimer t(result, Stage::Metrics);
    return evaluateMap(
        truth, [this](const core::VoxelIndex& v) { return map->query(v); },
        [this](const core::VoxelIndex& v) { return measured->observed(v); }, time);
  }
};

void TrackingError::add(double error) {
  sum += error;
  max = std::max(max, error);
  ++samples;
}

Mission::Mission(const Scenario& scenario, std::string record_path) : s_(std::make_unique<State>(scenario)) {
  if (record_path.empty()) return;
  if (s_->replay) throw Error("--record: a replayed mission (mission.replay) records nothing new");
  learning::RecordingHeader header;
  header.predictor = s_->predictor->kind();
  header.bypass_fusion = s_->predictor->bypassesFusion();
  header.seed = scenario.seed;
  YAML::Emitter e;
  e << scenario.resolved;
  header.scenario = e.c_str();
  s_->recording = std::make_unique<learning::Recording>(header);
  s_->recording->save(record_path);  // fail early on an unwritable path
  recording_path_ = std::move(record_path);
}

Mission::~Mission() = default;

MissionResult Mission::run(const MissionObserver& observer, const MissionPauses& pauses) {
  State& s = *s_;
  const MissionOptions& o = s.scenario.mission;
  MissionResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  double next_eval = 0.0;
  size_t next_pause = 0;
  // Called after every sensed frame: evaluates on the eval_period grid, keeps the flown state.
  auto sensed = [&](double t, const dynamics::MavState& state) {
    for (; next_pause < pauses.times.size() && t >= pauses.times[next_pause] - kTimeEpsilon; ++next_pause)
      pauses.at(pauses.times[next_pause], state);
    if (t >= next_eval - kTimeEpsilon) {
      result.metrics.push_back(s.evaluate(t, result));
      next_eval += o.eval_period;
      if (observer.evaluated) observer.evaluated({t, o.budget_s, wall(), &result.metrics});
    }
    result.flown.push_back(state);
    s.viewer.sensed(t, state.position, *s.measured, s.sc_layer, s.labels);
  };
  const Stop stop = [&] {
    if (!observer.stop || !observer.stop()) return false;
    result.completed = false;
    return true;
  };
  if (s.replay)
    replayRecording(result, sensed, stop);
  else
    flyPlanner(result, sensed, stop);
  s.viewer.finish(*s.measured, s.sc_layer, s.labels);
  if (!result.completed) {  // stopped: what was evaluated so far, nothing made up for the rest
    if (s.recording) s.recording->save(recording_path_);
    result.wall_time_s = wall();
    return result;
  }

  // The mission ended early (a collision, or the end of a replayed recording): the metrics stay
  // frozen for the rest of the budget. The last sample lands on the budget either way.
  const bool ended_early = result.sim_time_s < o.budget_s - kTimeEpsilon;
  const MetricsSample last = ended_early ? s.evaluate(result.sim_time_s, result) : result.metrics.back();
  for (; ended_early && next_eval <= o.budget_s + kTimeEpsilon; next_eval += o.eval_period) {
    MetricsSample frozen = last;
    frozen.time = next_eval;
    result.metrics.push_back(frozen);
  }
  if (result.metrics.back().time < o.budget_s - kTimeEpsilon) {
    MetricsSample end = ended_early ? last : s.evaluate(result.sim_time_s, result);
    end.time = o.budget_s;
    result.metrics.push_back(end);
  }
  if (s.recording) s.recording->save(recording_path_);
  result.wall_time_s = wall();
  return result;
}

void Mission::flyPlanner(MissionResult& result, const Sensed& sensed, const Stop& stop) {
  State& s = *s_;
  const MissionOptions& o = s.scenario.mission;
  const double dt = 1.0 / o.render_rate;
  const double predict_period = o.predict_rate > 0 ? 1.0 / o.predict_rate : INFINITY;
  const double map_update_period = 1.0 / o.map_update_rate;
  double next_predict = 0.0, next_map_update = 0.0;
  uint64_t planner_revision = 0;  // what the planner sees: s.revision, sampled at map_update_rate
  result.clearance.emplace(s.scenario.planner.collision.radius);
  auto sense = [&](double t) {
    const bool predict = t >= next_predict - kTimeEpsilon;
    if (predict) next_predict += predict_period;
    s.senseFlown(t, predict, result);
    sensed(t, s.mav->state());
  };

  sense(0.0);
  dynamics::Trajectory current({dynamics::TrajectoryPoint{0.0, s.world.start}});
  const long steps = static_cast<long>(std::floor(o.budget_s / dt + kTimeEpsilon));
  long step = 0;
  for (; step < steps && !stop(); ++step) {
    const double t = step * dt;
    const dynamics::MavState now = s.mav->state();
    if (t >= next_map_update - kTimeEpsilon) {
      if (planner_revision != s.revision) {
        StageTimer timer(result, Stage::Integrate);
        s.measured->flush();
      }
      planner_revision = s.revision;
      next_map_update += map_update_period;
    }
    {
      StageTimer timer(result, Stage::Plan);
      const planners::MapView view{s.map.get(), s.measured->distanceField(),
                                   s.planner->plansOnGroundTruth() ? &s.truth : nullptr, planner_revision};
      if (auto motion = s.planner->step(view, {now.position, now.yaw, t}, s.planner->budget(dt))) {
        current = motion->trajectory;
        result.motions.push_back({t, motion->kind, motion->path.back(), motion->utility, motion->trajectory_backend,
                                  motion->fallback, current});
        if (o.record_planner) result.planner_steps.push_back({t, s.planner->strategy()->data()});
      }
    }
    std::vector<dynamics::MavState> flown;
    {
      StageTimer timer(result, Stage::Dynamics);
      flown = s.mav->fly(current, (step + 1) * dt);
    }
    for (const auto& st : flown) result.tracking.add((st.position - current.sample(st.time).position).norm());
    for (const auto& st : flown) {
      result.clearance->add(st.time, groundTruthClearance(s.truth, st.position));
      if (s.collision.collides(st.position, o.body_radius)) {
        result.collision_time = st.time;
        break;
      }
    }
    if (result.collision_time) break;
    sense((step + 1) * dt);
  }
  result.sim_time_s = result.collision_time ? *result.collision_time : step * dt;
}

void Mission::replayRecording(MissionResult& result, const Sensed& sensed, const Stop& stop) {
  State& s = *s_;
  const learning::Recording& rec = *s.replay;
  const double budget = s.scenario.mission.budget_s;
  for (size_t i = 0; i < rec.frameCount() && rec.frame(i).time <= budget + kTimeEpsilon && !stop(); ++i) {
    const learning::RecordedFrame& recorded = rec.frame(i);
    core::DepthFrame frame;
    {
      StageTimer t(result, Stage::Render);
      frame = rec.depthFrame(i, &s.camera);
    }
    s.sense(frame, recorded.noise_seed, rec.predictionAt(recorded.time).has_value(), result);
    dynamics::MavState state;
    state.time = recorded.time;
    state.position = recorded.T_W_C.translation();
    state.yaw = core::cameraHeading(recorded.T_W_C);
    sensed(recorded.time, state);
    result.sim_time_s = recorded.time;
  }
}

const maps::MeasuredLayer& Mission::measured() const { return *s_->measured; }
const maps::ScLayer& Mission::scLayer() const { return s_->sc_layer; }
const maps::Layer<uint8_t>& Mission::scLabels() const { return s_->labels; }
const Scenario& Mission::scenario() const { return s_->scenario; }
const ViewerRecord& Mission::viewerRecord() const { return s_->viewer.record(); }
const core::GroundTruthGrid& Mission::groundTruth() const { return s_->truth; }
const sim::World& Mission::world() const { return s_->world; }

void Mission::loadMaps(const std::string& run_dir) {
  State& s = *s_;
  const maps::MeasuredLayerOptions& options = s.scenario.map.measured;
  s.measured = maps::loadMeasuredLayer(run_dir + "/measured.map", options);
  s.sc_layer = maps::readLayerFile<maps::ScVoxel>(run_dir + "/sc_layer.map", "sc", options.voxel_size);
  s.map = std::make_unique<maps::HierarchicalMap>(s.scenario.map.view, s.measured.get(), &s.sc_layer,
                                                  s.measured->occupancy());
  ++s.revision;
}

planners::MapView Mission::plannerView() {
  State& s = *s_;
  s.measured->flush();
  return {s.map.get(), s.measured->distanceField(), s.planner->plansOnGroundTruth() ? &s.truth : nullptr, s.revision};
}

}  // namespace scx::experiments
