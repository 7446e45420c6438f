#include "scx/experiments/mission_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/data_files.h"
#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/experiments/build_info.h"
#include "scx/experiments/file_digest.h"
#include "scx/experiments/plot.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/top_view.h"
#include "scx/experiments/viewer_outputs.h"
#include "scx/experiments/viewer_record.h"
#include "scx/maps/layer_file.h"
#include "scx/maps/mesh.h"
#include "scx/maps/octomap_export.h"
#include "scx/maps/voxel_mesh.h"

namespace scx::experiments {
namespace {

nlohmann::json jsonNumber(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json metricsJson(const MapMetrics& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : metricInfos()) j[info.name] = jsonNumber(m.*info.field);
  return j;
}

// One metric over the evaluation times.
std::vector<double> series(const std::vector<MetricsSample>& m, double MapMetrics::*field) {
  std::vector<double> out;
  for (const auto& s : m) out.push_back(std::isnan(s.all.*field) ? 0.0 : s.all.*field);
  return out;
}

void writeScVoxelsPly(const Mission& mission, const std::string& path) {
  const maps::ScLayer& sc = mission.scLayer();
  const maps::MeasuredLayer& measured = mission.measured();
  std::vector<std::pair<Eigen::Vector3f, std::array<uint8_t, 3>>> points;
  for (const core::BlockIndex& b : sc.sortedBlockIndices()) {
    const auto* block = sc.block(b);
    for (int i = 0; i < maps::kBlockVoxels; ++i) {
      const maps::ScVoxel& v = block->voxel(i);
      if (!v.predicted() || v.log_odds < 0.0f) continue;
      const core::VoxelIndex index = block->firstVoxel() + maps::Block<maps::ScVoxel>::local(i);
      if (measured.observed(index) || !inScBounds(index, sc.voxelSize(), mission.world().bounds())) continue;
      const uint8_t* label = mission.scLabels().voxel(index);
      points.emplace_back(core::voxelCenter(index, sc.voxelSize()).cast<float>(),
                          core::classColor(label && *label ? *label : static_cast<int>(core::SemanticClass::Objects)));
    }
  }
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment scx SC voxels: predicted occupied, not measured, "
      "centres within the world's bounds\ncomment voxel_size " +
      fmt::format("{}", sc.voxelSize()) + " (m; the points are voxel centres)\nelement vertex " +
      std::to_string(points.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const auto& [p, c] : points) {
    out.append(reinterpret_cast<const char*>(p.data()), 12);
    out.append(reinterpret_cast<const char*>(c.data()), 3);
  }
  core::writeTextAtomic(path, out);
}

// Path length [m] of the flown states up to `until` [s] (linear between the last state before and
// the first after it).
double pathLength(const std::vector<dynamics::MavState>& flown, double until) {
  double length = 0.0;
  for (size_t i = 1; i < flown.size() && flown[i - 1].time < until; ++i) {
    const double share = std::min(1.0, (until - flown[i - 1].time) / (flown[i].time - flown[i - 1].time));
    length += share * (flown[i].position - flown[i - 1].position).norm();
  }
  return length;
}

// How the mission flew: speeds, path length (whole and until T_M80), stalls of M before T_M80 (or the
// budget), tracking and the trajectory back-end's fallbacks, the latter among the trajectories that
// move the robot (turns in place are timed by `ramp` anyway).
nlohmann::json flightSummary(const MissionResult& result, double budget_s) {
  std::vector<double> times;
  for (const auto& s : result.metrics) times.push_back(s.time);
  const std::vector<double> measured = series(result.metrics, &MapMetrics::M);
  const std::optional<double> t_m80 = timeToReach(times, measured, 0.8);
  const auto moves = [](const MotionRecord& n) { return n.kind != planners::MotionKind::Turn; };
  nlohmann::json fallbacks = nlohmann::json::object();
  for (const planners::Fallback f :
       {planners::Fallback::Solver, planners::Fallback::Collision, planners::Fallback::Limits})
    fallbacks[planners::toString(f)] =
        std::count_if(result.motions.begin(), result.motions.end(),
                      [&](const MotionRecord& n) { return moves(n) && n.fallback == f; });
  const double flown_time = result.flown.empty() ? 0.0 : result.flown.back().time;
  const double length = pathLength(result.flown, flown_time);
  return {{"path_length_m", length},
          {"mean_speed_mps", flown_time > 0.0 ? length / flown_time : 0.0},
          {"exploring_speed_mps",
           t_m80 && *t_m80 > 0.0 ? nlohmann::json(pathLength(result.flown, *t_m80) / *t_m80) : nlohmann::json(nullptr)},
          {"path_to_m80_m", t_m80 ? nlohmann::json(pathLength(result.flown, *t_m80)) : nlohmann::json(nullptr)},
          {"stalls", stallCount(times, measured, t_m80 ? *t_m80 : budget_s)},
          {"tracking_error_m", {{"mean", result.tracking.mean()}, {"max", result.tracking.max}}},
          {"trajectories", std::count_if(result.motions.begin(), result.motions.end(), moves)},
          {"fallbacks", fallbacks}};
}

// How close the body came to the ground truth's occupied voxels (clearance.h); null without a flight.
nlohmann::json clearanceSummary(const std::optional<FlownClearance>& c) {
  if (!c || c->empty()) return nullptr;
  return {{"min_m", c->min()},
          {"min_time_s", c->minTime()},
          {"p01_m", c->percentile01()},
          {"below_radius_s", c->belowRadiusSeconds()}};
}

// The evaluated volume: the ground-truth grid's box and its observable voxels (the metrics' denominator).
nlohmann::json worldSummary(const core::GroundTruthGrid& truth) {
  const Eigen::Vector3d lo = truth.origin().cast<double>() * truth.voxelSize();
  const Eigen::Vector3d hi = (truth.origin() + truth.dims()).cast<double>() * truth.voxelSize();
  return {{"bounds_m", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}},
          {"voxel_size_m", truth.voxelSize()},
          {"observable_voxels", truth.observableCount()}};
}

// The network's model file and its SHA-256, where a network predicts (null otherwise).
nlohmann::json modelSummary(const Scenario& sc) {
  const std::optional<std::string> model = learning::predictorModel(sc.predictor);
  if (!model) return nullptr;
  const std::string file = core::findDataFile(*model);
  return {{"file", std::filesystem::absolute(file).lexically_normal().string()}, {"sha256", sha256OfFile(file)}};
}

}  // namespace

nlohmann::json missionSummary(const Mission& mission, const MissionResult& result) {
  const Scenario& sc = mission.scenario();
  std::vector<double> times;
  for (const auto& s : result.metrics) times.push_back(s.time);
  auto time_to = [&](double MapMetrics::*field, double target) -> nlohmann::json {
    const auto t = timeToReach(times, series(result.metrics, field), target);
    return t ? nlohmann::json(*t) : nlohmann::json(nullptr);
  };
  nlohmann::json stages = nlohmann::json::object();
  for (size_t i = 0; i < static_cast<size_t>(Stage::Count); ++i)
    stages[toString(static_cast<Stage>(i))] = result.stage_wall_s[i];
  const BuildInfo build = buildInfo();
  return {
      {"scx", {{"version", build.version}, {"commit", build.commit}}},
      {"config", yamlToJson(sc.effective)},
      {"config_given", yamlToJson(sc.resolved)},
      {"model", modelSummary(sc)},
      {"seed", sc.seed},
      {"world", worldSummary(mission.groundTruth())},
      {"completed", result.completed},
      {"sim_time_s", result.sim_time_s},
      {"budget_s", sc.mission.budget_s},
      {"wall_time_s", result.wall_time_s},
      {"speed_up", result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0},
      {"stage_wall_time_s", stages},
      {"frames", result.frames},
      {"predictions", result.predictions},
      {"motions", result.motions.size()},
      {"flight", flightSummary(result, sc.mission.budget_s)},
      {"collisions", result.collision_time ? 1 : 0},
      {"clearance", clearanceSummary(result.clearance)},
      {"collision_time_s", result.collision_time ? nlohmann::json(*result.collision_time) : nlohmann::json(nullptr)},
      {"final", metricsJson(result.metrics.back().all)},
      {"final_unobserved", metricsJson(result.metrics.back().unobserved)},
      {"time_to",
       {{"C50", time_to(&MapMetrics::C, 0.5)},
        {"C80", time_to(&MapMetrics::C, 0.8)},
        {"M50", time_to(&MapMetrics::M, 0.5)},
        {"M80", time_to(&MapMetrics::M, 0.8)}}},
      {"expected",
       {{"E_E", expectedPerformance(times, series(result.metrics, &MapMetrics::E))},
        {"E_P", expectedPerformance(times, series(result.metrics, &MapMetrics::P))},
        {"E_C", expectedPerformance(times, series(result.metrics, &MapMetrics::C))},
        {"E_M", expectedPerformance(times, series(result.metrics, &MapMetrics::M))}}}};
}

void writeTrajectoryCsv(const std::vector<dynamics::MavState>& flown, const std::string& path) {
  std::ostringstream traj;
  traj << "time_s,x,y,z,yaw_rad,vx,vy,vz\n";
  for (const auto& s : flown)
    traj << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", s.time, s.position.x(),
                        s.position.y(), s.position.z(), s.yaw, s.velocity.x(), s.velocity.y(), s.velocity.z());
  core::writeTextAtomic(path, traj.str());
}

void writeTumTrajectory(const std::vector<dynamics::MavState>& flown, const std::string& path) {
  std::ostringstream tum;
  for (const auto& s : flown)
    tum << fmt::format("{:.3f} {:.4f} {:.4f} {:.4f} 0 0 {:.9f} {:.9f}\n", s.time, s.position.x(), s.position.y(),
                       s.position.z(), std::sin(0.5 * s.yaw), std::cos(0.5 * s.yaw));
  core::writeTextAtomic(path, tum.str());
}

void writeMissionOutputs(const Mission& mission, const MissionResult& result, const std::string& dir) {
  core::makeDirectories(dir);
  writeMetricsCsv(result.metrics, dir + "/metrics.csv");
  core::writeTextAtomic(dir + "/summary.json", missionSummary(mission, result).dump(2) + "\n");

  writeTrajectoryCsv(result.flown, dir + "/trajectory.csv");
  writeTumTrajectory(result.flown, dir + "/trajectory.tum");
  std::ostringstream motions;
  motions << "time_s,kind,x,y,z,yaw_rad,utility,backend,fallback\n";
  for (const auto& n : result.motions)
    motions << fmt::format("{:.3f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.6g},{},{}\n", n.time, planners::toString(n.kind),
                           n.target.position.x(), n.target.position.y(), n.target.position.z(), n.target.yaw, n.utility,
                           n.trajectory_backend, planners::toString(n.fallback));
  core::writeTextAtomic(dir + "/" + kMotionRecordsFile, motions.str());

  mission.measured().save(dir + "/measured.map");
  const core::GroundTruthGrid& truth = mission.groundTruth();
  maps::writeOctomapBinary(mission.measured(), truth.origin(), truth.dims(), dir + "/measured.bt");
  maps::writeLayerFile(mission.scLayer(), dir + "/sc_layer.map", "sc");
  // TSDF layers: their zero level; others (OctoMap): the faces of the occupied voxels in the world's box.
  maps::Mesh mesh;
  if (!mission.measured().surfaceMesh(mesh))
    mesh = maps::occupiedVoxelMesh(mission.measured(), truth.origin(), truth.dims());
  maps::writeMeshPly(mesh, dir + "/measured_mesh.ply");
  writeScVoxelsPly(mission, dir + "/sc_voxels.ply");
  writeViewerOutputs(mission, result, dir);

  std::vector<double> minutes;
  for (const auto& s : result.metrics) minutes.push_back(s.time / 60.0);
  plotLines(dir + "/coverage",
            {{"exploration E", minutes, series(result.metrics, &MapMetrics::E), {}},
             {"coverage C", minutes, series(result.metrics, &MapMetrics::C), {}},
             {"measured M", minutes, series(result.metrics, &MapMetrics::M), {}}},
            {"coverage over time", "time [min]", "fraction of observable voxels", 0, 1});
  plotLines(dir + "/quality",
            {{"precision P", minutes, series(result.metrics, &MapMetrics::P), {}},
             {"P_o", minutes, series(result.metrics, &MapMetrics::P_o), {}},
             {"P_f", minutes, series(result.metrics, &MapMetrics::P_f), {}},
             {"R_o", minutes, series(result.metrics, &MapMetrics::R_o), {}}},
            {"map quality over time", "time [min]", "fraction", 0, 1});
  std::vector<Eigen::Vector2d> path;
  for (const auto& s : result.flown) path.push_back(s.position.head<2>());
  plotTopView(dir + "/path", truth, "flown path over the floor plan", path);
}

}  // namespace scx::experiments
