// BM_RenderDepth: one depth + class frame of the default world (seed 0) at 640x480 and 160x120, on
// one thread, cycling through 8 yaws at the start position.
#include <cmath>

#include <benchmark/benchmark.h>

#include "scx/core/pose.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_generator.h"

namespace {

void BM_RenderDepth(benchmark::State& state) {
  const scx::sim::World world = scx::sim::generateWorld(scx::sim::GeneratorOptions{});
  const scx::sim::RayScene scene(world);
  scx::sim::DepthCameraOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  const scx::sim::DepthCamera camera(scene, options);
  int k = 0;
  size_t hits = 0;
  for (auto _ : state) {
    const auto frame = camera.render(scx::core::cameraPose(world.start, (k++ % 8) * M_PI / 4), 0.0);
    for (const float d : frame.depth) hits += d > 0;
    benchmark::DoNotOptimize(frame.depth.data());
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * options.width * options.height, benchmark::Counter::kIsRate);
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / (static_cast<double>(state.iterations()) * options.width * options.height);
}

}  // namespace

BENCHMARK(BM_RenderDepth)->Args({640, 480})->Args({160, 120})->Unit(benchmark::kMillisecond);
