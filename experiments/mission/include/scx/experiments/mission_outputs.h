#pragma once
// What `scx explore` writes for a mission:
//   metrics.csv      one row per evaluation time: the metrics over V, then over the unobserved voxels
//   summary.json     resolved config, seed, completed (false: stopped early by a signal), sim and
//                    wall time, wall time per stage, collisions,
//                    final metrics, time_to {C50, C80, M50, M80} (null where not reached),
//                    expected {E_E, E_P, E_C, E_M}
//   trajectory.csv   the flown states (render rate); motions.csv the motions the planner returned
//   measured_mesh.ply (TSDF layers: the zero level; OctoMap: the occupied voxels' faces), sc_voxels.ply
//                    (occupied predicted, unmeasured voxels within the world coloured by class, the
//                    voxel size in a header comment), measured.map and sc_layer.map (maps/layer_file.h)
//   coverage.png, quality.png  the metric curves (gnuplot; also .pdf, and the .gp/.dat that draw them from their folder)
//   path.png         the flown path over the floor plan (experiments/top_view.h; also .pdf, .gp, .dat)
//   viewer_*.bin.gz  what the browser viewer shows over time (viewer_outputs.h)
// metrics.csv depends on (scenario, seed) only; wall times go to summary.json alone.
#include <string>

#include <nlohmann/json.hpp>

#include "scx/experiments/metrics_file.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/yaml_json.h"

namespace scx::experiments {

nlohmann::json missionSummary(const Mission& mission, const MissionResult& result);
// trajectory.csv (time_s, x, y, z, yaw_rad, vx, vy, vz) and the same poses in TUM format
// (`timestamp tx ty tz qx qy qz qw`, the body frame in the world frame: a yaw about z), as evo and
// other SLAM and planning tools read it.
void writeTrajectoryCsv(const std::vector<dynamics::MavState>& flown, const std::string& path);
void writeTumTrajectory(const std::vector<dynamics::MavState>& flown, const std::string& path);
void writeMissionOutputs(const Mission& mission, const MissionResult& result, const std::string& dir);

}  // namespace scx::experiments
