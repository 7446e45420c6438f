#include "scx/learning/recording.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"
#include "scx/core/rng.h"
#include "zlib_blob.h"

namespace scx::learning {
namespace {

const std::string kMagic = "SCXRECRD";
constexpr uint32_t kVersion = 1;
constexpr int kOccupancyBytes = sizeof(float);

void writePose(core::BinaryWriter& w, const Eigen::Isometry3d& T) {
  for (int i = 0; i < 16; ++i) w.write(T.matrix().data()[i]);
}
Eigen::Isometry3d readPose(core::BinaryReader& r) {
  Eigen::Isometry3d T;
  for (int i = 0; i < 16; ++i) T.matrix().data()[i] = r.read<double>();
  return T;
}

void writeIntrinsics(core::BinaryWriter& w, const core::CameraIntrinsics& k) {
  w.write<int32_t>(k.width);
  w.write<int32_t>(k.height);
  for (const double v : {k.fx, k.fy, k.cx, k.cy, k.max_range}) w.write(v);
}
core::CameraIntrinsics readIntrinsics(core::BinaryReader& r) {
  core::CameraIntrinsics k;
  k.width = r.read<int32_t>();
  k.height = r.read<int32_t>();
  for (double* v : {&k.fx, &k.fy, &k.cx, &k.cy, &k.max_range}) *v = r.read<double>();
  try {
    k.validate("intrinsics");
  } catch (const Error& e) {
    r.fail(std::string("recorded frame: ") + e.what());
  }
  return k;
}

bool sameIntrinsics(const core::CameraIntrinsics& a, const core::CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy &&
         a.max_range == b.max_range;
}

size_t pixelCount(const core::CameraIntrinsics& k) { return static_cast<size_t>(k.width) * k.height; }

// Stored frame image: depth (pixels x float) | labels (pixels x uint8, when the frame has them).
size_t imageBytes(size_t pixels, bool labels) { return pixels * (sizeof(float) + (labels ? 1 : 0)); }

size_t predictionBytes(size_t voxels) { return voxels * (1 + kOccupancyBytes); }

}  // namespace

bool RecordingHeader::operator==(const RecordingHeader& o) const {
  return predictor == o.predictor && bypass_fusion == o.bypass_fusion && seed == o.seed && scenario == o.scenario &&
         depth_stored == o.depth_stored;
}

core::DepthFrame renderFrame(const sim::DepthCamera& camera, const Eigen::Isometry3d& T_W_C, double time,
                             uint64_t noise_seed) {
  core::Rng noise(noise_seed);
  return camera.render(T_W_C, time, &noise);
}

Recording::Recording(RecordingHeader header) : header_(std::move(header)) {}

void Recording::addFrame(const core::DepthFrame& frame, uint64_t noise_seed) {
  if (!frames_.empty() && frame.time < frames_.back().time)
    throw Error("recording: frame at t = " + std::to_string(frame.time) + " s precedes the previous one");
  RecordedFrame f;
  f.time = frame.time;
  f.T_W_C = frame.T_W_C;
  f.intrinsics = frame.intrinsics;
  f.noise_seed = noise_seed;
  if (header_.depth_stored) {
    frame.validate("recording: frame at t = " + std::to_string(frame.time) + " s");
    f.labels_stored = !frame.labels.empty();
    std::vector<uint8_t> raw(imageBytes(frame.depth.size(), f.labels_stored));
    std::memcpy(raw.data(), frame.depth.data(), frame.depth.size() * sizeof(float));
    std::copy(frame.labels.begin(), frame.labels.end(), raw.begin() + frame.depth.size() * sizeof(float));
    f.image = compressBlob(raw);
  }
  frames_.push_back(std::move(f));
}

void Recording::addPrediction(const core::ScPrediction& prediction) {
  if (!predictions_.empty() && prediction.time < predictions_.back().time)
    throw Error("recording: prediction at t = " + std::to_string(prediction.time) + " s precedes the previous one");
  const size_t n = prediction.voxelCount();
  if (prediction.valid.size() != n || prediction.probs.size() != n * core::kNumClasses)
    throw Error("recording: prediction at t = " + std::to_string(prediction.time) + " s has inconsistent sizes");
  std::vector<uint8_t> raw(predictionBytes(n));
  for (size_t i = 0; i < n; ++i) {
    const bool valid = prediction.valid[i] != 0;
    raw[i] = valid ? static_cast<uint8_t>(prediction.argmax(i)) : core::kIgnoreLabel;
    const float occupancy = valid ? prediction.occupancy(i) : 0.0f;
    uint8_t bytes[kOccupancyBytes];
    std::memcpy(bytes, &occupancy, kOccupancyBytes);
    for (int b = 0; b < kOccupancyBytes; ++b) raw[n * (1 + b) + i] = bytes[b];
  }
  StoredPrediction p;
  p.time = prediction.time;
  p.T_W_C = prediction.T_W_C;
  p.voxel_size = prediction.voxel_size;
  p.origin = prediction.origin;
  p.dims = prediction.dims;
  p.voxels = compressBlob(raw);
  predictions_.push_back(std::move(p));
}

core::DepthFrame Recording::depthFrame(size_t i, const sim::DepthCamera* camera) const {
  const RecordedFrame& f = frames_.at(i);
  if (!header_.depth_stored) {
    if (!camera) throw Error("recording: frame depth is not stored; a camera must re-render it");
    if (!sameIntrinsics(camera->intrinsics(), f.intrinsics))
      throw Error("recording: the camera's intrinsics differ from the recorded ones");
    return renderFrame(*camera, f.T_W_C, f.time, f.noise_seed);
  }
  const size_t pixels = pixelCount(f.intrinsics);
  const std::vector<uint8_t> raw =
      decompressBlob(f.image, imageBytes(pixels, f.labels_stored), source_ + ": frame " + std::to_string(i));
  core::DepthFrame frame;
  frame.time = f.time;
  frame.T_W_C = f.T_W_C;
  frame.intrinsics = f.intrinsics;
  frame.depth.resize(pixels);
  std::memcpy(frame.depth.data(), raw.data(), pixels * sizeof(float));
  frame.labels.assign(raw.begin() + static_cast<std::ptrdiff_t>(pixels * sizeof(float)), raw.end());
  return frame;
}

core::ScPrediction Recording::prediction(size_t i) const {
  const StoredPrediction& s = predictions_.at(i);
  core::ScPrediction p;
  p.time = s.time;
  p.T_W_C = s.T_W_C;
  p.voxel_size = s.voxel_size;
  p.origin = s.origin;
  p.dims = s.dims;
  const size_t n = p.voxelCount();
  const std::vector<uint8_t> raw =
      decompressBlob(s.voxels, predictionBytes(n), source_ + ": prediction " + std::to_string(i));
  p.probs.assign(n * core::kNumClasses, 0.0f);
  p.valid.assign(n, 0);
  for (size_t v = 0; v < n; ++v) {
    const uint8_t label = raw[v];
    if (label >= core::kNumClasses) continue;  // no prediction
    uint8_t bytes[kOccupancyBytes];
    for (int b = 0; b < kOccupancyBytes; ++b) bytes[b] = raw[n * (1 + b) + v];
    float occupancy;
    std::memcpy(&occupancy, bytes, kOccupancyBytes);
    p.valid[v] = 1;
    float* c = p.classProbs(v);
    c[0] = 1.0f - occupancy;  // exact: 1 - (1 - p) == p in float for p in [0, 1]
    if (label != 0) {
      // The recorded class stays the argmax even where the network's probabilities summed above 1.
      c[label] = std::max(occupancy, std::nextafter(c[0], 2.0f));
    } else {
      const float share = std::min(occupancy / (core::kNumClasses - 1), c[0]);  // ties go to empty
      std::fill(c + 1, c + core::kNumClasses, share);
    }
  }
  return p;
}

std::optional<size_t> Recording::predictionAt(double time) const {
  const auto it = std::lower_bound(predictions_.begin(), predictions_.end(), time,
                                   [](const StoredPrediction& p, double t) { return p.time < t; });
  if (it == predictions_.end() || it->time != time) return std::nullopt;
  return static_cast<size_t>(it - predictions_.begin());
}

void Recording::save(const std::string& path) const {
  core::BinaryWriter w(kMagic, kVersion);
  w.writeString(header_.predictor);
  w.write<uint8_t>(header_.bypass_fusion);
  w.write(header_.seed);
  w.writeString(header_.scenario);
  w.write<uint8_t>(header_.depth_stored);
  w.write<uint64_t>(frames_.size());
  for (const RecordedFrame& f : frames_) {
    w.write(f.time);
    writePose(w, f.T_W_C);
    writeIntrinsics(w, f.intrinsics);
    w.write(f.noise_seed);
    if (header_.depth_stored) {
      w.write<uint8_t>(f.labels_stored);
      w.writeVector(f.image);
    }
  }
  w.write<uint64_t>(predictions_.size());
  for (const StoredPrediction& p : predictions_) {
    w.write(p.time);
    writePose(w, p.T_W_C);
    w.write(p.voxel_size);
    for (int k = 0; k < 3; ++k) w.write<int32_t>(p.origin[k]);
    for (int k = 0; k < 3; ++k) w.write<int32_t>(p.dims[k]);
    w.writeVector(p.voxels);
  }
  w.save(path);
}

Recording Recording::load(const std::string& path) {
  core::BinaryReader r(path, kMagic, kVersion);
  RecordingHeader header;
  header.predictor = r.readString();
  header.bypass_fusion = r.read<uint8_t>() != 0;
  header.seed = r.read<uint64_t>();
  header.scenario = r.readString();
  header.depth_stored = r.read<uint8_t>() != 0;
  Recording recording(header);
  recording.source_ = path;
  // Counts are checked against the least bytes an entry takes, so that no count allocates beyond the file.
  constexpr size_t kFrameBytes = 8 + 16 * 8 + 2 * 4 + 5 * 8 + 8;
  constexpr size_t kPredictionBytes = 8 + 16 * 8 + 8 + 6 * 4 + 8;
  const auto frames = r.read<uint64_t>();
  if (frames > r.remaining() / kFrameBytes) r.fail("frame count exceeds the file");
  recording.frames_.resize(frames);
  for (RecordedFrame& f : recording.frames_) {
    f.time = r.read<double>();
    f.T_W_C = readPose(r);
    f.intrinsics = readIntrinsics(r);
    f.noise_seed = r.read<uint64_t>();
    if (header.depth_stored) {
      f.labels_stored = r.read<uint8_t>() != 0;
      f.image = r.readVector<uint8_t>();
    }
  }
  const auto predictions = r.read<uint64_t>();
  if (predictions > r.remaining() / kPredictionBytes) r.fail("prediction count exceeds the file");
  recording.predictions_.resize(predictions);
  for (StoredPrediction& p : recording.predictions_) {
    p.time = r.read<double>();
    p.T_W_C = readPose(r);
    p.voxel_size = r.read<double>();
    for (int k = 0; k < 3; ++k) p.origin[k] = r.read<int32_t>();
    for (int k = 0; k < 3; ++k) p.dims[k] = r.read<int32_t>();
    if (!(p.voxel_size > 0.0) || (p.dims.array() <= 0).any() || (p.dims.array() > 512).any())
      r.fail("prediction with invalid voxel size or dimensions");
    p.voxels = r.readVector<uint8_t>();
  }
  r.expectEnd();
  return recording;
}

}  // namespace scx::learning
