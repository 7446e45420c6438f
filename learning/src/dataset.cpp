#include "scx/learning/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "scx/core/binary_io.h"
#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/pose.h"
#include "scx/core/rng.h"
#include "scx/learning/camera_room.h"
#include "scx/sim/ground_truth.h"
#include "zlib_blob.h"

namespace scx::learning {
namespace {

constexpr char kShardMagic[] = "SCXSHARD";
constexpr uint32_t kShardVersion = 2;

template <class T>
std::vector<uint8_t> compressVector(const std::vector<T>& values) {
  std::vector<uint8_t> raw(values.size() * sizeof(T));
  std::memcpy(raw.data(), values.data(), raw.size());
  return compressBlob(raw);
}

template <class T>
std::vector<T> decompressVector(core::BinaryReader& in, size_t count, const std::string& what) {
  const std::vector<uint8_t> raw = decompressBlob(in.readVector<uint8_t>(), count * sizeof(T), in.path() + ": " + what);
  std::vector<T> values(count);
  std::memcpy(values.data(), raw.data(), raw.size());
  return values;
}

// Free within `clearance` of p and inside the space the MAV can reach (observable free).
bool admissiblePosition(const core::GroundTruthGrid& gt, const Eigen::Vector3d& p, double clearance) {
  const double v = gt.voxelSize();
  const core::VoxelIndex c = core::voxelIndex(p, v);
  if (!gt.observable(c) || gt.occupied(c)) return false;
  const int r = static_cast<int>(std::ceil(clearance / v));
  for (int dz = -r; dz <= r; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const core::VoxelIndex n = c + core::VoxelIndex(dx, dy, dz);
        const Eigen::Vector3d nearest =
            p.cwiseMax(n.cast<double>() * v).cwiseMin((n.cast<double>().array() + 1.0).matrix() * v);
        if ((nearest - p).norm() <= clearance && gt.occupied(n)) return false;
      }
  return true;
}

}  // namespace

const std::vector<std::string>& splitNames() {
  static const std::vector<std::string> names{"train", "val", "test"};
  return names;
}

SplitSeeds splitSeeds(const std::string& split) {
  if (split == "train") return {1000, 1000};
  if (split == "val") return {2000, 100};
  if (split == "test") return {3000, 100};
  throw Error("--split: unknown split '" + split + "'; expected one of train, val, test");
}

void ViewSamplingOptions::check(const std::string& path) const {
  core::require(max_height >= min_height, path + ".max_height", "needs min_height <= max_height");
  core::require(max_pitch_deg >= min_pitch_deg, path + ".max_pitch_deg", "needs min_pitch_deg <= max_pitch_deg");
}

void DatasetOptions::check(const std::string& path) const {
  const SplitSeeds seeds = splitSeeds(split);
  core::require(static_cast<uint64_t>(worlds) <= seeds.capacity, path + ".worlds",
                "must be in 1.." + std::to_string(seeds.capacity) + " for split '" + split + "'");
  core::require(volume.placement == "ahead", path + ".volume.placement",
                "datasets record the 'ahead' placement only, not '" + volume.placement + "'");
}

std::vector<uint8_t> volumeTarget(const core::GroundTruthGrid& ground_truth, const core::ScVolumeOptions& volume,
                                  const Eigen::Isometry3d& T_W_C) {
  const core::VoxelIndex origin = volume.origin(T_W_C);
  std::vector<uint8_t> target(volume.voxelCount(), core::kIgnoreLabel);
  size_t i = 0;
  for (int z = 0; z < volume.dims.z(); ++z)
    for (int y = 0; y < volume.dims.y(); ++y)
      for (int x = 0; x < volume.dims.x(); ++x, ++i) {
        const core::VoxelIndex v = origin + core::VoxelIndex(x, y, z);
        if (ground_truth.contains(v)) target[i] = ground_truth.label(v);
      }
  return target;
}

std::vector<ScSample> synthesizeWorld(const DatasetOptions& options, uint64_t world_seed) {
  sim::GeneratorOptions generator = options.world;
  generator.seed = world_seed;
  const sim::World world = sim::generateWorld(generator);
  const core::GroundTruthGrid gt = sim::buildGroundTruth(world, options.volume.voxel_size);
  const sim::RayScene scene(world);
  const sim::DepthCamera camera(scene, options.camera);
  const Eigen::AlignedBox3d bounds = world.bounds();
  const auto& s = options.sampling;
  // Poses and noise from their own engines, so that changing one leaves the other's draws alone.
  core::Rng root(world_seed);
  core::Rng pose_rng = root.split(), noise_rng = root.split();

  std::vector<ScSample> samples;
  for (int view = 0; view < options.views; ++view) {
    bool found = false;
    Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
    for (int t = 0; t < s.max_tries && !found; ++t) {
      const Eigen::Vector3d p(pose_rng.uniform(bounds.min().x(), bounds.max().x()),
                              pose_rng.uniform(bounds.min().y(), bounds.max().y()),
                              pose_rng.uniform(s.min_height, s.max_height));
      const double yaw = pose_rng.uniform(-M_PI, M_PI);
      const double pitch = pose_rng.uniform(s.min_pitch_deg, s.max_pitch_deg) * M_PI / 180.0;
      if (!admissiblePosition(gt, p, s.clearance)) continue;
      T_W_C = core::cameraPose(p, yaw, pitch);
      found = true;
    }
    if (!found) break;
    ScSample sample;
    sample.world_seed = world_seed;
    sample.frame = camera.render(T_W_C, 0.0, options.camera.noise.enabled ? &noise_rng : nullptr);
    sample.frame.labels.clear();
    sample.target = volumeTarget(gt, options.volume, T_W_C);
    const NetworkInput input = makeNetworkInput(sample.frame, options.volume, 1.0);
    const core::VoxelIndex origin = options.volume.origin(T_W_C);
    const Eigen::Vector3i& dims = options.volume.dims;
    const std::vector<uint8_t> room = cameraRoomMask(gt, options.volume, T_W_C);
    sample.mask.resize(options.volume.voxelCount());
    size_t i = 0;
    for (int z = 0; z < dims.z(); ++z)
      for (int y = 0; y < dims.y(); ++y)
        for (int x = 0; x < dims.x(); ++x, ++i) {
          const bool observable = gt.observable(origin + core::VoxelIndex(x, y, z));
          sample.mask[i] =
              static_cast<uint8_t>(static_cast<uint8_t>(input.view[i]) | (observable ? kMaskObservableBit : 0) |
                                   (room[i] ? kMaskCameraRoomBit : 0));
        }
    samples.push_back(std::move(sample));
  }
  return samples;
}

void saveShard(const std::string& path, const core::ScVolumeOptions& volume, uint64_t world_seed,
               const std::vector<ScSample>& samples) {
  core::BinaryWriter out(kShardMagic, kShardVersion);
  for (int k = 0; k < 3; ++k) out.write<int32_t>(volume.dims[k]);
  out.write(volume.voxel_size);
  out.write(volume.ahead);
  out.write(volume.z_min);
  out.write<uint64_t>(world_seed);
  out.write<uint64_t>(samples.size());
  for (const auto& s : samples) {
    const Eigen::Matrix4d m = s.frame.T_W_C.matrix();
    out.append(m.data(), sizeof(double) * 16);
    const auto& k = s.frame.intrinsics;
    out.write<int32_t>(k.width);
    out.write<int32_t>(k.height);
    for (double value : {k.fx, k.fy, k.cx, k.cy, k.max_range}) out.write(value);
    out.writeVector(compressVector(s.frame.depth));
    out.writeVector(compressVector(s.target));
    out.writeVector(compressVector(s.mask));
  }
  out.save(path);
}

std::vector<ScSample> loadShard(const std::string& path, const core::ScVolumeOptions& volume) {
  core::BinaryReader in(path, kShardMagic, kShardVersion);
  Eigen::Vector3i dims;
  for (int k = 0; k < 3; ++k) dims[k] = in.read<int32_t>();
  const double voxel_size = in.read<double>(), ahead = in.read<double>(), z_min = in.read<double>();
  if (dims != volume.dims || voxel_size != volume.voxel_size || ahead != volume.ahead || z_min != volume.z_min)
    in.fail("its volume differs from the dataset's");
  const auto world_seed = in.read<uint64_t>();
  const auto count = in.read<uint64_t>();
  std::vector<ScSample> samples;
  for (uint64_t n = 0; n < count; ++n) {
    ScSample s;
    s.world_seed = world_seed;
    Eigen::Matrix4d m;
    in.extract(m.data(), sizeof(double) * 16);
    s.frame.T_W_C.matrix() = m;
    auto& k = s.frame.intrinsics;
    k.width = in.read<int32_t>();
    k.height = in.read<int32_t>();
    for (double* value : {&k.fx, &k.fy, &k.cx, &k.cy, &k.max_range}) *value = in.read<double>();
    if (k.width <= 0 || k.height <= 0 || k.width > 8192 || k.height > 8192) in.fail("bad image size");
    s.frame.depth = decompressVector<float>(in, static_cast<size_t>(k.width) * k.height, "depth");
    s.target = decompressVector<uint8_t>(in, volume.voxelCount(), "target");
    s.mask = decompressVector<uint8_t>(in, volume.voxelCount(), "mask");
    samples.push_back(std::move(s));
  }
  in.expectEnd();
  return samples;
}

ScDataset loadDataset(const std::string& dir, size_t max_samples) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir + ": no such dataset directory");
  std::vector<std::string> shards;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".scxds") shards.push_back(entry.path().string());
  if (shards.empty()) throw Error(dir + ": no dataset shards (*.scxds)");
  std::sort(shards.begin(), shards.end());
  ScDataset data;
  {
    core::BinaryReader head(shards.front(), kShardMagic, kShardVersion);
    for (int k = 0; k < 3; ++k) data.volume.dims[k] = head.read<int32_t>();
    data.volume.voxel_size = head.read<double>();
    data.volume.ahead = head.read<double>();
    data.volume.z_min = head.read<double>();
  }
  for (const auto& path : shards) {
    for (auto& s : loadShard(path, data.volume)) {
      if (max_samples != 0 && data.samples.size() >= max_samples) return data;
      data.samples.push_back(std::move(s));
    }
  }
  return data;
}

void buildDataset(const DatasetOptions& options, const std::string& dir,
                  const std::function<void(int, int, size_t)>& progress) {
  options.validate("dataset");
  core::makeDirectories(dir);
  const SplitSeeds seeds = splitSeeds(options.split);
  size_t total = 0;
  for (int w = 0; w < options.worlds; ++w) {
    const uint64_t seed = seeds.first + static_cast<uint64_t>(w);
    const std::vector<ScSample> samples = synthesizeWorld(options, seed);
    char name[64];
    std::snprintf(name, sizeof(name), "/shard_%06llu.scxds", static_cast<unsigned long long>(seed));
    saveShard(dir + name, options.volume, seed, samples);
    total += samples.size();
    if (progress) progress(w + 1, options.worlds, total);
  }
}

}  // namespace scx::learning
