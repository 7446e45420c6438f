#pragma once
// Synthetic scene-completion data (Sec. IV-A): depth frames rendered from procedural worlds
// at poses a MAV would fly, with the ground truth of the SC volume placed as core::ScVolumeOptions
// places it for the pose. Deterministic by seed.
//
// One shard per world, DIR/shard_<world seed>.scxds (core/binary_io.h framing, magic "SCXSHARD",
// version 2, trailing CRC-32):
//   volume dims (3 x int32) | voxel_size | ahead | z_min (double) | world seed (uint64) | count (uint64)
//   per sample: T_W_C (4 x 4 doubles, column-major) | intrinsics width, height (int32), fx, fy, cx, cy,
//   max_range (double) | blobs (zlib, learning/src/zlib_blob.h) of the depth (float per pixel), the
//   target (uint8 per voxel, ScPrediction order: the class, 255 outside the world's bounds) and the
//   mask (uint8 per voxel: bits 0-1 the ViewClass, bit 2 the ground truth's observable flag, bit 3 in
//   the camera's room, learning/camera_room.h). Version 1 lacked bit 3 and is refused.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scx/core/depth_frame.h"
#include "scx/core/ground_truth_grid.h"
#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/core/shared_defaults.h"
#include "scx/learning/network_input.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_generator.h"

namespace scx::learning {

// Disjoint world-seed ranges per split, away from the low seeds missions evaluate on.
struct SplitSeeds {
  uint64_t first = 0;
  uint64_t capacity = 0;  // seeds available to the split
};
SplitSeeds splitSeeds(const std::string& split);  // one of splitNames() (throws scx::Error otherwise)
const std::vector<std::string>& splitNames();     // train, val, test

// How the camera is placed: as a MAV flies.
struct ViewSamplingOptions : core::Options<ViewSamplingOptions> {
  double min_height = 0.8;
  double max_height = 2.0;
  double min_pitch_deg = -5.0;
  double max_pitch_deg = 15.0;
  double clearance = core::kCollisionRadius;
  int max_tries = 2000;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("min_height", min_height, Range::positive(), "m", "lowest camera height above the floor");
    v.number("max_height", max_height, Range::positive(), "m", "highest (at least min_height)");
    v.number("min_pitch_deg", min_pitch_deg, Range::open(-90, 90), "deg", "lowest pitch (positive looks down)");
    v.number("max_pitch_deg", max_pitch_deg, Range::open(-90, 90), "deg", "highest (at least min_pitch_deg)");
    v.number("clearance", clearance, Range::nonNegative(), "m", "free space around the camera");
    v.number("max_tries", max_tries, Range::atLeast(1), "", "pose draws per view before the world is given up");
  }
  void check(const std::string& path) const;
};

struct DatasetOptions : core::Options<DatasetOptions> {
  std::string split = "train";
  int worlds = 10;
  int views = 10;
  sim::GeneratorOptions world;  // its seed is replaced by the split's seed of each world
  sim::DepthCameraOptions camera;
  core::ScVolumeOptions volume;
  ViewSamplingOptions sampling;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("split", split, splitNames(), "the world seeds' range");
    v.number("worlds", worlds, Range::atLeast(1), "", "worlds (at most the split's seeds)");
    v.number("views", views, Range::atLeast(1), "", "views per world");
    v.section("world", world);
    v.section("camera", camera);
    v.section("volume", volume);
    v.section("sampling", sampling);
  }
  void check(const std::string& path) const;
};

// Bits of ScSample::mask.
constexpr uint8_t kMaskViewBits = 0x03;
constexpr uint8_t kMaskObservableBit = 0x04;
constexpr uint8_t kMaskCameraRoomBit = 0x08;

struct ScSample {
  uint64_t world_seed = 0;
  core::DepthFrame frame;       // depth, pose and intrinsics (no labels)
  std::vector<uint8_t> target;  // class per voxel, 255 = ignore
  std::vector<uint8_t> mask;    // ViewClass, observable and camera-room bits per voxel

  ViewClass view(size_t i) const { return static_cast<ViewClass>(mask[i] & kMaskViewBits); }
  bool observable(size_t i) const { return (mask[i] & kMaskObservableBit) != 0; }
  bool inCameraRoom(size_t i) const { return (mask[i] & kMaskCameraRoomBit) != 0; }
};

// The target of the volume placed for T_W_C: the ground-truth class of every voxel, 255 outside the
// grid's bounds (ScPrediction order).
std::vector<uint8_t> volumeTarget(const core::GroundTruthGrid& ground_truth, const core::ScVolumeOptions& volume,
                                  const Eigen::Isometry3d& T_W_C);

// Samples of one world (the world seed decides the poses and the noise). Fewer than `views` only when
// no admissible pose is found within max_tries.
std::vector<ScSample> synthesizeWorld(const DatasetOptions& options, uint64_t world_seed);

void saveShard(const std::string& path, const core::ScVolumeOptions& volume, uint64_t world_seed,
               const std::vector<ScSample>& samples);
std::vector<ScSample> loadShard(const std::string& path, const core::ScVolumeOptions& volume);

struct ScDataset {
  core::ScVolumeOptions volume;
  std::vector<ScSample> samples;
};
// Every shard of a directory, in seed order; throws scx::Error when there is none or when shards
// disagree on the volume. At most max_samples samples (0 = all).
ScDataset loadDataset(const std::string& dir, size_t max_samples = 0);

// Writes the shards of options.split into dir; reports every finished world through `progress`.
void buildDataset(const DatasetOptions& options, const std::string& dir,
                  const std::function<void(int done, int total, size_t samples)>& progress);

}  // namespace scx::learning
