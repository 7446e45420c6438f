// The measured layer on the same recorded frames of the default world (seed 0): 16 frames turning
// through a full circle at the start position, 90 deg horizontal field of view, 5 m range, 0.08 m
// voxels, at 160x120 and 640x480. Each iteration integrates the next frame into one map; the TSDF
// and OctoMap benchmarks run exactly one turn (every frame once, into a fresh map, as a mission meets
// new views) per repetition, so that both average over the same frames: OctoMap's time grows with
// the length of the rays, from ~0.1 s for a frame of a near wall to ~0.4 s for one into open space.
//   BM_TsdfIntegrate/<integrator>/<width>  integrator 0 projective, 1 merged, 2 projective on 2 threads;
//                                         counters: bytes per allocated voxel (the voxel array, and
//                                         with the block and hash overhead)
//   BM_OctomapInsert/<width>               octomap::OcTree::insertPointCloud, exact (not discretized)
//   BM_EsdfUpdate/<width>                  the incremental ESDF update after one more frame (the TSDF
//                                         integration of that frame untimed)
//   BM_EsdfRebuild/<width>                 a full ESDF rebuild of the same map, for comparison
#include <cmath>
#include <map>
#include <octomap/OcTree.h>

#include <benchmark/benchmark.h>

#include "scx/core/pose.h"
#include "scx/core/shared_defaults.h"
#include "scx/maps/esdf.h"
#include "scx/maps/octomap_layer.h"
#include "scx/maps/tsdf_integrator.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_generator.h"

namespace {

using scx::core::DepthFrame;

constexpr double kVoxel = scx::core::kVoxelSize;
constexpr int kFrames = 16;

// Rendered once per width and kept for every benchmark of the run.
const std::vector<DepthFrame>& recordedFrames(int width) {
  static std::map<int, std::vector<DepthFrame>> recorded;
  auto& frames = recorded[width];
  if (frames.empty()) {
    const scx::sim::World world = scx::sim::generateWorld(scx::sim::GeneratorOptions{});
    const scx::sim::RayScene scene(world);
    scx::sim::DepthCameraOptions options;
    options.width = width;
    options.height = width * 3 / 4;
    options.hfov_deg = 90.0;
    options.max_range = scx::core::kSensorRange;
    const scx::sim::DepthCamera camera(scene, options);
    for (int i = 0; i < kFrames; ++i)
      frames.push_back(camera.render(scx::core::cameraPose(world.start, i * 2.0 * M_PI / kFrames), 0.1 * i));
  }
  return frames;
}

scx::maps::TsdfIntegratorOptions integratorOptions(int64_t which) {
  scx::maps::TsdfIntegratorOptions options;
  options.kind = which == 1 ? "merged" : "projective";
  options.threads = which == 2 ? 2 : 1;
  return options;
}

void BM_TsdfIntegrate(benchmark::State& state) {
  const auto& frames = recordedFrames(static_cast<int>(state.range(1)));
  const scx::maps::TsdfIntegratorOptions options = integratorOptions(state.range(0));
  scx::maps::Layer<scx::maps::TsdfVoxel> layer(kVoxel);
  auto integrator = scx::maps::makeTsdfIntegrator(options);
  size_t k = 0;
  for (auto _ : state) integrator->integrate(frames[k++ % frames.size()], layer);
  state.SetLabel(options.kind + (options.threads > 1 ? " x" + std::to_string(options.threads) : ""));
  state.counters["bytes_per_voxel"] = sizeof(scx::maps::TsdfVoxel);
  state.counters["bytes_per_voxel_all"] =
      static_cast<double>(layer.memoryBytes()) / static_cast<double>(layer.allocatedVoxels());
  state.counters["blocks"] = static_cast<double>(layer.blockCount());
}

void BM_OctomapInsert(benchmark::State& state) {
  const auto& frames = recordedFrames(static_cast<int>(state.range(0)));
  scx::maps::OctomapLayer layer(kVoxel, scx::maps::OctomapLayerOptions());
  size_t k = 0;
  for (auto _ : state) layer.integrate(frames[k++ % frames.size()]);
  state.counters["leaves"] = static_cast<double>(layer.tree().getNumLeafNodes());
  state.counters["bytes_per_leaf"] =
      static_cast<double>(layer.tree().memoryUsage()) / static_cast<double>(layer.tree().getNumLeafNodes());
}

// A map of half the recorded frames, its ESDF up to date.
struct EsdfScene {
  scx::maps::Layer<scx::maps::TsdfVoxel> tsdf{kVoxel};
  std::unique_ptr<scx::maps::TsdfIntegrator> integrator = scx::maps::makeTsdfIntegrator({});
  scx::maps::Esdf esdf{kVoxel, scx::maps::EsdfOptions()};

  explicit EsdfScene(const std::vector<DepthFrame>& frames) {
    for (int i = 0; i < kFrames / 2; ++i) {
      integrator->integrate(frames[i], tsdf);
      esdf.update(tsdf);
    }
  }
};

void BM_EsdfUpdate(benchmark::State& state) {
  const auto& frames = recordedFrames(static_cast<int>(state.range(0)));
  EsdfScene scene(frames);
  size_t k = kFrames / 2, changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    scene.integrator->integrate(frames[k++ % frames.size()], scene.tsdf);
    for (const auto& kv : scene.tsdf.blocks()) changed += kv.second->updated;
    state.ResumeTiming();
    scene.esdf.update(scene.tsdf);
  }
  state.counters["changed_blocks"] = static_cast<double>(changed) / static_cast<double>(state.iterations());
  state.counters["esdf_blocks"] = static_cast<double>(scene.esdf.layer().blockCount());
}

void BM_EsdfRebuild(benchmark::State& state) {
  EsdfScene scene(recordedFrames(static_cast<int>(state.range(0))));
  for (auto _ : state) scene.esdf.rebuild(scene.tsdf);
  state.counters["esdf_blocks"] = static_cast<double>(scene.esdf.layer().blockCount());
}

}  // namespace

BENCHMARK(BM_TsdfIntegrate)
    ->ArgsProduct({{0, 1, 2}, {160, 640}})
    ->ArgNames({"integrator", "width"})
    ->Iterations(kFrames)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OctomapInsert)
    ->ArgName("width")
    ->Arg(160)
    ->Arg(640)
    ->Iterations(kFrames)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EsdfUpdate)->ArgName("width")->Arg(160)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EsdfRebuild)->ArgName("width")->Arg(640)->Unit(benchmark::kMillisecond);
