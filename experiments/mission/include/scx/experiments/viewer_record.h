#pragma once
// What the browser viewer (viewer/, `scx view`) needs of a mission that its final maps do not hold:
// when each voxel was first measured, and how each SC voxel's state changed over time, so that the
// page shows the map at any time t by a threshold instead of a snapshot per step.
//
// The recorder samples the maps after the sensed frames on the grid of mission.map_update_rate (the
// rate at which the planner's snapshot of the map is refreshed) and after the last frame. At each
// sample it
//   - scans the measured layer within camera.max_range (+ margin) of the camera positions since the
//     previous sample (within the world's bounds) and notes each newly observed voxel's sample;
//   - scans the SC blocks that fusion marked `updated` (the recorder is the consumer of the SC
//     layer's flags and clears them) and logs every voxel within the world's bounds (centre inside,
//     as sc_voxels.ply keeps them: inScBounds) whose encoded state or class changed.
// The state at sample s is then: the last event of each voxel at or before s, and "measured" where
// its first observation is at or before s. The state at the last sample is the final maps'.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "scx/maps/layer.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/sc_layer.h"

namespace scx::experiments {

// An SC voxel's state as the viewer filters it: 0 never predicted; else bit 7 set when occupied
// (log-odds >= 0, the p = 0.5 split of sc_voxels.ply), and in bits 0-6 one plus its confidence
// level: the largest k for which eq:confidence at tau_c = k / kScConfidenceLevels decides the voxel
// (|l| >= log((1 + tau_c) / (1 - tau_c)); the level of tau_c = 1, kScConfidenceLevels, is never reached).
constexpr int kScConfidenceLevels = 20;
uint8_t encodeScState(const maps::ScVoxel& voxel);

struct ScEvent {
  uint32_t voxel = 0;  // index into ViewerRecord::sc_voxels
  uint8_t state = 0;   // encodeScState
  uint8_t label = 0;   // class of its latest occupied prediction (0 none)
};

struct ViewerRecord {
  explicit ViewerRecord(double voxel_size) : first_observed(voxel_size) {}

  std::vector<double> sample_times;         // [s] one per sample
  std::vector<core::VoxelIndex> sc_voxels;  // every voxel a prediction reached, in order of first event
  std::vector<ScEvent> events;              // in sample order
  std::vector<uint32_t> events_per_sample;  // events[...] of sample s follow those of s - 1
  // The sample index at which each measured voxel was first observed, plus one (0 = never).
  maps::Layer<uint32_t> first_observed;

  static constexpr uint32_t kNever = UINT32_MAX;
  // The sample at which a voxel was first observed, kNever if it was not.
  uint32_t firstObservedSample(const core::VoxelIndex& v) const;
};

// Whether an SC voxel lies in the world (its centre within the world's bounds): predictions beyond
// the world are neither in sc_voxels.ply nor in the viewer.
bool inScBounds(const core::VoxelIndex& v, double voxel_size, const Eigen::AlignedBox3d& world);

class ViewerRecorder {
 public:
  // sample_period [s]; camera_range [m]: camera.max_range, beyond which (plus the TSDF's truncation
  // band and the camera's offset from the body, well within kObserveMargin) no frame observes a voxel;
  // world: the world's bounds, outside which (but for the margin) neither the measured mesh nor a
  // prediction lies, so that the scan stays within them.
  ViewerRecorder(double voxel_size, double sample_period, double camera_range, const Eigen::AlignedBox3d& world);
  static constexpr double kObserveMargin = 1.0;  // [m]

  // After each sensed frame: samples when the frame is on the sample grid.
  void sensed(double time, const Eigen::Vector3d& camera_position, const maps::MeasuredLayer& measured,
              maps::ScLayer& sc, const maps::Layer<uint8_t>& labels);
  // After the last frame: samples it unless that was done.
  void finish(const maps::MeasuredLayer& measured, maps::ScLayer& sc, const maps::Layer<uint8_t>& labels);

  const ViewerRecord& record() const { return record_; }

 private:
  void sample(const maps::MeasuredLayer& measured, maps::ScLayer& sc, const maps::Layer<uint8_t>& labels);
  void scanMeasured(const maps::MeasuredLayer& measured, uint32_t sample_plus_one);
  void scanSc(maps::ScLayer& sc, const maps::Layer<uint8_t>& labels);

  double sample_period_;
  double observe_radius_;
  Eigen::AlignedBox3d world_;   // the world's bounds
  Eigen::AlignedBox3d region_;  // the world's bounds and the margin
  double next_sample_ = 0.0;
  double last_time_ = -1.0;
  bool sampled_last_ = false;
  Eigen::Vector3d box_min_, box_max_;  // camera positions since the last sample
  bool box_empty_ = true;
  ViewerRecord record_;
  struct ScTrack {
    uint32_t id = 0;    // 1 + index into record_.sc_voxels (0: not seen yet)
    uint16_t last = 0;  // the last logged state << 8 | label
  };
  maps::Layer<ScTrack> sc_tracks_;
  // Per measured block, its revision when last scanned: an unchanged block has no new observations.
  std::unordered_map<core::BlockIndex, uint64_t, core::IndexHash> scanned_;
};

}  // namespace scx::experiments
