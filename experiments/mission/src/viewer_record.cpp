#include "scx/experiments/viewer_record.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace scx::experiments {
namespace {
constexpr double kTimeEpsilon = 1e-9;
}  // namespace

uint8_t encodeScState(const maps::ScVoxel& voxel) {
  if (!voxel.predicted()) return 0;
  // The cut-offs of eq:confidence at tau_c = k / levels, computed as the hierarchical map does, so
  // that "level >= k" is its rule at that tau_c exactly (tau_c = 1 admits nothing).
  static const std::array<float, kScConfidenceLevels + 1> cutoffs = [] {
    std::array<float, kScConfidenceLevels + 1> c{};
    for (int k = 0; k < kScConfidenceLevels; ++k) {
      const double tau = static_cast<double>(k) / kScConfidenceLevels;
      c[k] = static_cast<float>(std::log((1.0 + tau) / (1.0 - tau)));
    }
    c[kScConfidenceLevels] = std::numeric_limits<float>::infinity();
    return c;
  }();
  const float magnitude = std::abs(voxel.log_odds);
  const int level = static_cast<int>(std::upper_bound(cutoffs.begin(), cutoffs.end(), magnitude) - cutoffs.begin()) - 1;
  return static_cast<uint8_t>((voxel.log_odds >= 0.0f ? 0x80 : 0) | (level + 1));
}

uint32_t ViewerRecord::firstObservedSample(const core::VoxelIndex& v) const {
  const uint32_t* s = first_observed.voxel(v);
  return s && *s ? *s - 1 : kNever;
}

bool inScBounds(const core::VoxelIndex& v, double voxel_size, const Eigen::AlignedBox3d& world) {
  return world.contains(core::voxelCenter(v, voxel_size));
}

ViewerRecorder::ViewerRecorder(double voxel_size, double sample_period, double camera_range,
                               const Eigen::AlignedBox3d& world)
    : sample_period_(sample_period),
      observe_radius_(camera_range + kObserveMargin),
      world_(world),
      region_(world.min() - Eigen::Vector3d::Constant(kObserveMargin),
              world.max() + Eigen::Vector3d::Constant(kObserveMargin)),
      record_(voxel_size),
      sc_tracks_(voxel_size) {}

void ViewerRecorder::sensed(double time, const Eigen::Vector3d& camera_position, const maps::MeasuredLayer& measured,
                            maps::ScLayer& sc, const maps::Layer<uint8_t>& labels) {
  last_time_ = time;
  box_min_ = box_empty_ ? camera_position : box_min_.cwiseMin(camera_position);
  box_max_ = box_empty_ ? camera_position : box_max_.cwiseMax(camera_position);
  box_empty_ = false;
  sampled_last_ = time >= next_sample_ - kTimeEpsilon;
  if (!sampled_last_) return;
  while (next_sample_ <= time + kTimeEpsilon) next_sample_ += sample_period_;
  sample(measured, sc, labels);
}

void ViewerRecorder::finish(const maps::MeasuredLayer& measured, maps::ScLayer& sc,
                            const maps::Layer<uint8_t>& labels) {
  if (last_time_ >= 0.0 && !sampled_last_) sample(measured, sc, labels);
  sampled_last_ = true;
}

void ViewerRecorder::sample(const maps::MeasuredLayer& measured, maps::ScLayer& sc,
                            const maps::Layer<uint8_t>& labels) {
  record_.sample_times.push_back(last_time_);
  scanMeasured(measured, static_cast<uint32_t>(record_.sample_times.size()));
  const size_t before = record_.events.size();
  scanSc(sc, labels);
  record_.events_per_sample.push_back(static_cast<uint32_t>(record_.events.size() - before));
  box_empty_ = true;
}

void ViewerRecorder::scanMeasured(const maps::MeasuredLayer& measured, uint32_t sample_plus_one) {
  if (box_empty_) return;
  const double v = measured.voxelSize();
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(observe_radius_);
  const core::VoxelIndex lo = core::voxelIndex((box_min_ - r).cwiseMax(region_.min()), v);
  const core::VoxelIndex hi = core::voxelIndex((box_max_ + r).cwiseMin(region_.max()), v);
  const core::BlockIndex blo = core::blockIndex(lo, maps::kBlockSize), bhi = core::blockIndex(hi, maps::kBlockSize);
  uint8_t row[maps::kBlockSize];
  for (int bz = blo.z(); bz <= bhi.z(); ++bz)
    for (int by = blo.y(); by <= bhi.y(); ++by)
      for (int bx = blo.x(); bx <= bhi.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const uint64_t revision = measured.blockRevision(b);
        if (revision != maps::kUntrackedRevision) {
          uint64_t& seen = scanned_[b];
          if (seen == revision) continue;
          seen = revision;
        }
        maps::Block<uint32_t>* block = record_.first_observed.block(b);
        const core::VoxelIndex first = b * maps::kBlockSize;
        for (int z = 0; z < maps::kBlockSize; ++z)
          for (int y = 0; y < maps::kBlockSize; ++y) {
            measured.observedRow(first + core::VoxelIndex(0, y, z), maps::kBlockSize, row);
            const int at = maps::Block<uint32_t>::linear({0, y, z});
            for (int x = 0; x < maps::kBlockSize; ++x) {
              if (!row[x]) continue;
              if (!block) block = &record_.first_observed.allocateBlock(b);
              uint32_t& s = block->voxel(at + x);
              if (!s) s = sample_plus_one;
            }
          }
      }
}

void ViewerRecorder::scanSc(maps::ScLayer& sc, const maps::Layer<uint8_t>& labels) {
  // Sorted, so that the voxel table and the events are the same for the same mission.
  for (const core::BlockIndex& b : sc.sortedBlockIndices()) {
    maps::Block<maps::ScVoxel>& block = *sc.block(b);
    if (!block.updated) continue;
    block.updated = false;
    const maps::Block<uint8_t>* label_block = labels.block(b);
    maps::Block<ScTrack>& tracks = sc_tracks_.allocateBlock(b);
    for (int i = 0; i < maps::kBlockVoxels; ++i) {
      const uint8_t state = encodeScState(block.voxel(i));
      if (state == 0) continue;
      const core::VoxelIndex index = block.firstVoxel() + maps::Block<ScTrack>::local(i);
      if (!inScBounds(index, sc.voxelSize(), world_)) continue;
      const uint8_t label = label_block ? label_block->voxel(i) : 0;
      ScTrack& track = tracks.voxel(i);
      const uint16_t key = static_cast<uint16_t>(state << 8 | label);
      if (track.last == key) continue;
      if (!track.id) {
        record_.sc_voxels.push_back(index);
        track.id = static_cast<uint32_t>(record_.sc_voxels.size());
      }
      track.last = key;
      record_.events.push_back({track.id - 1, state, label});
    }
  }
}

}  // namespace scx::experiments
