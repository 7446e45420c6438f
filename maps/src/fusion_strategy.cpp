#include "scx/maps/fusion_strategy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <immintrin.h>

#include "scx/core/error.h"

namespace scx::maps {
namespace {

// The one table of strategy names (FusionKind order).
const std::vector<std::string> kFusionNames = {"occupancy", "probabilistic", "counting", "scfusion", "none"};

// The per-voxel arithmetic is vectorised with SSE2, which every x86-64 processor has.
#if !defined(__SSE2__)
#error "fusion_strategy.cpp needs SSE2"
#endif

// Predicted probabilities of exactly 0 or 1 (the oracle's) would have infinite log-odds; limiting
// them this close to 0 and 1 keeps the arithmetic finite while the clamp still reaches its bounds.
constexpr float kMeasurementLimit = 1e-6f;

// ScPrediction::argmax, vectorised: a voxel's 12 class probabilities in three SSE registers. The
// scalar loop (branching on network probabilities) took three quarters of the fusion's time. Same
// result: the first maximum wins (0 for NaN).
static_assert(core::kNumClasses == 12, "argmaxClass reads 12 classes as three SSE vectors");
int argmaxClass(const float* p) {
  const __m128 a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4), c = _mm_loadu_ps(p + 8);
  __m128 top = _mm_max_ps(_mm_max_ps(a, b), c);
  top = _mm_max_ps(top, _mm_shuffle_ps(top, top, _MM_SHUFFLE(2, 3, 0, 1)));
  top = _mm_max_ps(top, _mm_shuffle_ps(top, top, _MM_SHUFFLE(1, 0, 3, 2)));
  const unsigned at_top = static_cast<unsigned>(_mm_movemask_ps(_mm_cmpeq_ps(a, top))) |
                          static_cast<unsigned>(_mm_movemask_ps(_mm_cmpeq_ps(b, top))) << 4 |
                          static_cast<unsigned>(_mm_movemask_ps(_mm_cmpeq_ps(c, top))) << 8;
  return at_top ? __builtin_ctz(at_top) : 0;
}

// log(p / (1 - p)) of four probabilities (limited to kMeasurementLimit from 0 and 1), without
// branches or a library call (libm's logf, one voxel at a time, took most of the time of the
// strategies that need a logarithm per voxel): x = m 2^e with m in [2/3, 4/3); log(m) = 2 atanh(s),
// s = (m - 1) / (m + 1), |s| <= 1/5, by its series to s^9 (relative error below 3e-7).
// Deterministic on every platform, unlike libm.
__m128 logOdds4(__m128 p) {
  const __m128 one = _mm_set1_ps(1.0f);
  p = _mm_min_ps(_mm_max_ps(p, _mm_set1_ps(kMeasurementLimit)), _mm_set1_ps(1.0f - kMeasurementLimit));
  const __m128i bits = _mm_castps_si128(_mm_div_ps(p, _mm_sub_ps(one, p)));
  const __m128i exponent_bits =  // 0x3f2aaaab is 2/3
      _mm_and_si128(_mm_sub_epi32(bits, _mm_set1_epi32(0x3f2aaaab)), _mm_set1_epi32(static_cast<int>(0xff800000u)));
  const __m128 m = _mm_castsi128_ps(_mm_sub_epi32(bits, exponent_bits));
  const __m128 e = _mm_cvtepi32_ps(_mm_srai_epi32(exponent_bits, 23));
  const __m128 s = _mm_div_ps(_mm_sub_ps(m, one), _mm_add_ps(m, one));
  const __m128 s2 = _mm_mul_ps(s, s);
  __m128 series = _mm_set1_ps(1.0f / 9);
  for (const float c : {1.0f / 7, 1.0f / 5, 1.0f / 3, 1.0f})
    series = _mm_add_ps(_mm_set1_ps(c), _mm_mul_ps(s2, series));
  return _mm_add_ps(_mm_mul_ps(e, _mm_set1_ps(0.69314718f)), _mm_mul_ps(_mm_add_ps(s, s), series));
}

void countPrediction(ScVoxel& voxel, bool occupied) {
  if (voxel.predictions == std::numeric_limits<uint16_t>::max()) return;  // keeps the ratio
  ++voxel.predictions;
  voxel.occupied += occupied ? 1 : 0;
}

// Calls f with the kind as a compile-time constant: the one switch over strategies.
template <class F>
void withKind(FusionKind kind, F&& f) {
  using K = FusionKind;
  switch (kind) {
    case K::Occupancy:
      return f(std::integral_constant<K, K::Occupancy>{});
    case K::Probabilistic:
      return f(std::integral_constant<K, K::Probabilistic>{});
    case K::Counting:
      return f(std::integral_constant<K, K::Counting>{});
    case K::ScFusion:
      return f(std::integral_constant<K, K::ScFusion>{});
    case K::None:
      return f(std::integral_constant<K, K::None>{});
  }
}

}  // namespace

// Up to one block row of voxels, updated together so that logarithms go four at a time.
struct FusionStrategy::VoxelRow {
  static_assert(kBlockSize % 4 == 0, "rows are processed in groups of four");
  int count = 0;
  ScVoxel* voxels[kBlockSize];  // nullptr where the prediction holds none
  int labels[kBlockSize];
  float values[kBlockSize];      // occupancy probabilities, then per strategy
  uint8_t observed[kBlockSize];  // observed by the sensor (filled for, and read by, scfusion only)

  // Gives the lanes past `count` in the last group of four a harmless value.
  void pad() {
    for (int k = count; k % 4 != 0; ++k) values[k] = 0.5f;
  }
  void valuesToLogOdds() {
    for (int k = 0; k < count; k += 4) _mm_storeu_ps(values + k, logOdds4(_mm_loadu_ps(values + k)));
  }
};

namespace {

// Visits the prediction block row by block row, so that each block is looked up (and allocated, at
// its first predicted voxel) once: visit(row, global index of the row's first voxel).
template <class Row, class Visit>
void forEachPredictedRow(const core::ScPrediction& prediction, ScLayer& layer, Visit&& visit) {
  const core::VoxelIndex lo = prediction.origin;
  const core::VoxelIndex hi = prediction.origin + prediction.dims - core::VoxelIndex::Ones();
  const core::BlockIndex block_lo = core::blockIndex(lo, kBlockSize);
  const core::BlockIndex block_hi = core::blockIndex(hi, kBlockSize);
  Row row;
  for (int bz = block_lo.z(); bz <= block_hi.z(); ++bz)
    for (int by = block_lo.y(); by <= block_hi.y(); ++by)
      for (int bx = block_lo.x(); bx <= block_hi.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const core::VoxelIndex first = b * kBlockSize;
        const core::VoxelIndex from = first.cwiseMax(lo);
        const core::VoxelIndex to = (first + core::VoxelIndex::Constant(kBlockSize - 1)).cwiseMin(hi);
        ScLayer::BlockType* block = nullptr;
        row.count = to.x() - from.x() + 1;
        for (int z = from.z(); z <= to.z(); ++z)
          for (int y = from.y(); y <= to.y(); ++y) {
            const size_t linear = prediction.linear(from.x() - lo.x(), y - lo.y(), z - lo.z());
            const uint8_t* valid = &prediction.valid[linear];
            if (std::all_of(valid, valid + row.count, [](uint8_t v) { return v == 0; })) continue;
            if (!block) block = &layer.allocateBlock(b);
            ScVoxel* voxels =
                &block->voxel(ScLayer::BlockType::linear({from.x() - first.x(), y - first.y(), z - first.z()}));
            for (int k = 0; k < row.count; ++k) {
              row.voxels[k] = valid[k] ? voxels + k : nullptr;
              row.labels[k] = argmaxClass(prediction.classProbs(linear + k));
              row.values[k] = prediction.occupancy(linear + k);
            }
            row.pad();
            visit(row, core::VoxelIndex(from.x(), y, z));
          }
        if (block) block->markUpdated(nextBlockRevision());
      }
}

}  // namespace

const std::vector<std::string>& fusionKinds() { return kFusionNames; }

void FusionOptions::check(const std::string& path) const {
  core::require(clamp.x() > 0.0 && clamp.x() < 0.5 && clamp.y() > 0.5 && clamp.y() < 1.0, path + ".clamp",
                "must be [min, max] with 0 < min < 0.5 < max < 1");
}

FusionStrategy::FusionStrategy(const FusionOptions& options) {
  options.validate("fusion");
  size_t k = 0;
  while (kFusionNames[k] != options.kind) ++k;
  kind_ = static_cast<FusionKind>(k);
  min_log_odds_ = logOdds(options.clamp.x());
  max_log_odds_ = logOdds(options.clamp.y());
  class_increment_[0] = logOdds(options.free_probability);
  for (int c = 1; c < core::kNumClasses; ++c) {
    const double p = options.class_confidence[c];
    class_increment_[c] = static_cast<float>(std::log((1.0 + p) / (1.0 - p)));
  }
  scfusion_increment_ = logOdds(options.scfusion_probability);
}

const std::string& FusionStrategy::name() const { return kFusionNames[static_cast<size_t>(kind_)]; }

template <FusionKind kKind>
void FusionStrategy::updateRow(VoxelRow& row) const {
  if constexpr (kKind == FusionKind::Occupancy) {
    for (int k = 0; k < row.count; ++k)
      if (ScVoxel* v = row.voxels[k]) {
        v->log_odds = clampLogOdds(v->log_odds + class_increment_[row.labels[k]]);
        countPrediction(*v, row.labels[k] != 0);
      }
  } else if constexpr (kKind == FusionKind::ScFusion) {
    // Without branches on the (random) labels: a voxel not marked adds 0, which leaves it as it
    // was (fused log-odds always lie within the clamp bounds), and a marked one was never predicted,
    // so its counts cannot saturate.
    for (int k = 0; k < row.count; ++k)
      if (ScVoxel* v = row.voxels[k]) {
        const bool mark = (row.labels[k] != 0) & !v->predicted() & (row.observed[k] == 0);
        v->log_odds = clampLogOdds(v->log_odds + static_cast<float>(mark) * scfusion_increment_);
        v->predictions = static_cast<uint16_t>(v->predictions + mark);
        v->occupied = static_cast<uint16_t>(v->occupied + mark);
      }
  } else {  // one logarithm per voxel: of the occupancy, or of the occupied fraction (counting)
    if constexpr (kKind == FusionKind::Counting)
      for (int k = 0; k < row.count; ++k)
        if (ScVoxel* v = row.voxels[k]) {
          countPrediction(*v, row.labels[k] != 0);
          row.values[k] = static_cast<float>(v->occupied) / static_cast<float>(v->predictions);
        }
    row.valuesToLogOdds();
    for (int k = 0; k < row.count; ++k)
      if (ScVoxel* v = row.voxels[k]) {
        if constexpr (kKind == FusionKind::Probabilistic) {
          v->log_odds = clampLogOdds(v->log_odds + row.values[k]);
        } else {
          v->log_odds = clampLogOdds(row.values[k]);
        }
        if constexpr (kKind != FusionKind::Counting) countPrediction(*v, row.labels[k] != 0);
      }
  }
}

void FusionStrategy::update(ScVoxel& voxel, int label, float occupancy, bool observed) const {
  VoxelRow row;
  row.count = 1;
  row.voxels[0] = &voxel;
  row.labels[0] = label;
  row.values[0] = occupancy;
  row.observed[0] = observed;
  row.pad();
  withKind(kind_, [&](auto kind) { updateRow<decltype(kind)::value>(row); });
}

void FusionStrategy::fuse(const core::ScPrediction& prediction, ScLayer& layer, const MeasuredLayer* measured) const {
  withKind(kind_, [&](auto kind) {
    constexpr FusionKind kKind = decltype(kind)::value;
    forEachPredictedRow<VoxelRow>(prediction, layer, [&](VoxelRow& row, const core::VoxelIndex& start) {
      // Only scfusion asks the sensor, a row at a time: the row lies inside one block of the
      // measured layer, so that is one virtual call and one block look-up instead of one per voxel.
      if constexpr (kKind == FusionKind::ScFusion) {
        if (measured)
          measured->observedRow(start, row.count, row.observed);
        else
          std::fill(row.observed, row.observed + row.count, uint8_t{0});
      }
      updateRow<kKind>(row);
    });
  });
}

void FusionStrategy::writeAtClampBounds(const core::ScPrediction& prediction, ScLayer& layer) const {
  const float bounds[2] = {min_log_odds_, max_log_odds_};  // indexed, not branched on
  forEachPredictedRow<VoxelRow>(prediction, layer, [&](VoxelRow& row, const core::VoxelIndex&) {
    for (int k = 0; k < row.count; ++k)
      if (ScVoxel* v = row.voxels[k]) {
        const bool occupied = row.labels[k] != 0;
        v->log_odds = bounds[occupied];
        countPrediction(*v, occupied);
      }
  });
}

}  // namespace scx::maps
