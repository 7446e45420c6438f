#pragma once
// A recording of one run's depth frames and scene completions, so that every fusion method and map
// variant is fed identical input (Sec. VI-B). One file per run.
//
// File (core/binary_io.h framing: magic "SCXRECRD", version 1, little endian, trailing CRC-32):
//   header      predictor kind (string) | bypass_fusion (uint8) | seed (uint64)
//               | scenario (string: the run's resolved YAML, to rebuild world and camera)
//               | depth_stored (uint8)
//   frames      count (uint64), then per frame:
//               time (double) | T_W_C (4 x 4 doubles, column-major) | intrinsics: width, height
//               (int32), fx, fy, cx, cy, max_range (double) | noise_seed (uint64)
//               | if depth_stored: labels_stored (uint8) | blob of the depth (width x height
//               float), then, if labels_stored, the labels (width x height uint8)
//   predictions count (uint64), then per prediction:
//               time (double) | T_W_C (4 x 4 doubles) | voxel_size (double) | origin (3 x int32)
//               | dims (3 x int32) | blob of, per voxel (x fastest), the argmax class (uint8; 255 where
//               the voxel holds no prediction), then the occupancy probability 1 - p(empty) (float)
//               as four byte planes (byte 0 of every voxel, then byte 1, ...), which compresses well
//   a blob is its length (uint64) | raw size (uint64) | zlib stream.
// The depth itself is not stored unless asked for: on replay it is re-rendered from the world, which
// is deterministic given the frame's noise seed (renderFrame below).
//
// A replayed prediction reproduces the recorded argmax class and occupancy bit for bit, which is all
// that fusion reads; its class probabilities are p(empty) = 1 - occupancy, the recorded class holding
// the occupancy (an empty voxel's occupancy spread evenly over the 11 other classes).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/camera.h"
#include "scx/core/depth_frame.h"
#include "scx/core/sc_prediction.h"
#include "scx/sim/depth_camera.h"

namespace scx::learning {

struct RecordingHeader {
  std::string predictor;       // kind of the predictor that produced the predictions
  bool bypass_fusion = false;  // its ScPredictor::bypassesFusion()
  uint64_t seed = 0;           // the run's seed
  std::string scenario;        // the run's resolved scenario (YAML)
  bool depth_stored = false;   // store every frame's depth and labels instead of re-rendering them

  bool operator==(const RecordingHeader& o) const;
};

struct RecordedFrame {
  double time = 0.0;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  core::CameraIntrinsics intrinsics;
  uint64_t noise_seed = 0;
  bool labels_stored = false;
  std::vector<uint8_t> image;  // compressed depth (and labels) when depth_stored, else empty
};

// A frame of a run rendered with its own noise engine, Rng(noise_seed), so that it can be re-rendered
// alone on replay. Missions that record render every frame through this.
core::DepthFrame renderFrame(const sim::DepthCamera& camera, const Eigen::Isometry3d& T_W_C, double time,
                             uint64_t noise_seed);

class Recording {
 public:
  explicit Recording(RecordingHeader header);

  const RecordingHeader& header() const { return header_; }

  // Appends a frame (times must not decrease); its depth is kept only when depth_stored.
  void addFrame(const core::DepthFrame& frame, uint64_t noise_seed);
  // Appends a prediction (times must not decrease), compressed.
  void addPrediction(const core::ScPrediction& prediction);

  size_t frameCount() const { return frames_.size(); }
  size_t predictionCount() const { return predictions_.size(); }
  const RecordedFrame& frame(size_t i) const { return frames_.at(i); }
  // The frame's depth: the stored one, or else re-rendered by `camera` (which must then be given and
  // have the recorded intrinsics; throws scx::Error otherwise).
  core::DepthFrame depthFrame(size_t i, const sim::DepthCamera* camera) const;

  double predictionTime(size_t i) const { return predictions_.at(i).time; }
  core::ScPrediction prediction(size_t i) const;
  // Index of the prediction recorded at exactly `time`, if any.
  std::optional<size_t> predictionAt(double time) const;

  void save(const std::string& path) const;
  static Recording load(const std::string& path);

 private:
  struct StoredPrediction {
    double time = 0.0;
    Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
    double voxel_size = 0.0;
    core::VoxelIndex origin = core::VoxelIndex::Zero();
    Eigen::Vector3i dims = Eigen::Vector3i::Zero();
    std::vector<uint8_t> voxels;  // compressed classes and occupancy planes
  };

  RecordingHeader header_;
  std::vector<RecordedFrame> frames_;
  std::vector<StoredPrediction> predictions_;
  std::string source_ = "recording";  // the file it was loaded from: named by errors of its blocks
};

}  // namespace scx::learning
