// BM_ScFuse/<strategy>: one 60 x 60 x 36 scene completion (the paper's volume at 0.08 m) fused into
// the SC layer on one thread, one benchmark per fusion strategy. The prediction is network-like
// (random class probabilities, two thirds of the voxels predicted empty) and its blocks exist already
// (steady state of a mission); every voxel is reset before each fusion, untimed, so that `scfusion`
// marks (and asks the measured layer about) every occupied voxel each time, as on first contact.
// The measured layer has observed half of the volume and answers through a block hash, a row at a
// time, as the TSDF layer does. BM_ScWriteAtClampBounds: the oracle's bypass. Counters: bytes per
// voxel of the SC layer and of a TSDF layer with the same blocks (voxel arrays, block objects and
// hash map).
#include <algorithm>

#include <benchmark/benchmark.h>

#include "scx/core/pose.h"
#include "scx/core/rng.h"
#include "scx/core/sc_prediction.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/maps/tsdf_voxel.h"

namespace {

// Observed wherever its block-hashed layer holds a voxel.
class HalfObservedLayer : public scx::maps::MeasuredLayer {
 public:
  HalfObservedLayer(const scx::core::ScPrediction& p) : observed_(p.voxel_size) {
    for (size_t i = 0; i < p.voxelCount(); ++i)
      if (p.voxelAt(i).x() < p.origin.x() + p.dims.x() / 2) observed_.allocateVoxel(p.voxelAt(i)) = 1;
  }
  std::string kind() const override { return "half_observed"; }
  double voxelSize() const override { return observed_.voxelSize(); }
  void integrate(const scx::core::DepthFrame&) override {}
  scx::core::VoxelState state(const scx::core::VoxelIndex& v) const override {
    const uint8_t* voxel = observed_.voxel(v);
    return voxel && *voxel ? scx::core::VoxelState::Free : scx::core::VoxelState::Unknown;
  }
  // As the TSDF layer answers a row: one block look-up per run inside a block.
  void observedRow(const scx::core::VoxelIndex& first, int count, uint8_t* out) const override {
    scx::core::VoxelIndex v = first;
    for (int k = 0; k < count;) {
      const scx::core::BlockIndex b = scx::core::blockIndex(v, scx::maps::kBlockSize);
      const auto* block = observed_.block(b);
      const int run = std::min(count - k, (b.x() + 1) * scx::maps::kBlockSize - v.x());
      for (int i = 0; i < run; ++i) out[k + i] = block ? (&block->voxelAt(v))[i] : 0;
      k += run;
      v.x() += run;
    }
  }
  void save(const std::string&) const override {}

 private:
  scx::maps::Layer<uint8_t> observed_;
};

scx::core::ScPrediction networkLikePrediction() {
  scx::core::DepthFrame frame;
  frame.T_W_C = scx::core::cameraPose({1.3, -0.7, 1.2}, 0.4);
  scx::core::ScPrediction p = scx::core::ScPrediction::empty(scx::core::ScVolumeOptions{}, frame);
  scx::core::Rng rng(1);
  for (size_t i = 0; i < p.voxelCount(); ++i) {
    p.valid[i] = 1;
    float* c = p.classProbs(i);
    const int top = rng.bernoulli(2.0 / 3.0) ? 0 : rng.uniformInt(1, scx::core::kNumClasses - 1);
    float sum = 0.0f;
    for (int k = 0; k < scx::core::kNumClasses; ++k)
      sum += (c[k] = static_cast<float>(rng.uniform()) + (k == top ? 6.0f : 0.0f));
    for (int k = 0; k < scx::core::kNumClasses; ++k) c[k] /= sum;
  }
  return p;
}

void resetVoxels(scx::maps::ScLayer& layer) {
  for (auto& [index, block] : layer.blocks())
    for (int i = 0; i < scx::maps::kBlockVoxels; ++i) block->voxel(i) = scx::maps::ScVoxel{};
}

template <class Fuse>
void fuseRepeatedly(benchmark::State& state, Fuse&& fuse) {
  const scx::core::ScPrediction prediction = networkLikePrediction();
  const HalfObservedLayer measured(prediction);
  scx::maps::ScLayer layer(prediction.voxel_size);
  fuse(prediction, layer, measured);  // allocates the blocks
  for (auto _ : state) {
    state.PauseTiming();
    resetVoxels(layer);
    state.ResumeTiming();
    fuse(prediction, layer, measured);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * prediction.voxelCount()));
  // Memory against a TSDF layer holding the same blocks (the paper's +33 % assumes a 12-byte TSDF
  // voxel and a 4-byte SC voxel).
  scx::maps::Layer<scx::maps::TsdfVoxel> tsdf(prediction.voxel_size);
  for (const auto& [index, block] : layer.blocks()) tsdf.allocateBlock(index);
  const auto voxels = static_cast<double>(layer.allocatedVoxels());
  state.counters["sc_bytes_per_voxel"] = static_cast<double>(layer.memoryBytes()) / voxels;
  state.counters["tsdf_bytes_per_voxel"] = static_cast<double>(tsdf.memoryBytes()) / voxels;
}

void BM_ScFuse(benchmark::State& state, const std::string& kind) {
  scx::maps::FusionOptions options;
  options.kind = kind;
  const scx::maps::FusionStrategy fusion(options);
  fuseRepeatedly(state, [&](const scx::core::ScPrediction& p, scx::maps::ScLayer& layer,
                            const scx::maps::MeasuredLayer& measured) { fusion.fuse(p, layer, &measured); });
}

void BM_ScWriteAtClampBounds(benchmark::State& state) {
  const scx::maps::FusionStrategy fusion{scx::maps::FusionOptions{}};
  fuseRepeatedly(state, [&](const scx::core::ScPrediction& p, scx::maps::ScLayer& layer,
                            const scx::maps::MeasuredLayer&) { fusion.writeAtClampBounds(p, layer); });
}

// On a machine shared with other work, the fastest repetition is the one least disturbed:
// run with --benchmark_repetitions=N to get a `_min` row besides mean and median.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

BENCHMARK_CAPTURE(BM_ScFuse, occupancy, std::string("occupancy"))
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_ScFuse, probabilistic, std::string("probabilistic"))
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_ScFuse, counting, std::string("counting"))
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_ScFuse, scfusion, std::string("scfusion"))
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", fastest);
BENCHMARK_CAPTURE(BM_ScFuse, none, std::string("none"))
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", fastest);
BENCHMARK(BM_ScWriteAtClampBounds)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", fastest);
