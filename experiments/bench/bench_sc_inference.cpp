// BM_ScInference/<threads>: one scene completion, batch 1, from a 160 x 120 depth image to an
// ScPrediction (input projection, network, softmax, output layout), with the default network
// architecture (learning/sc_network.h; the shipped model's, whose weights do not change the cost) and
// LibTorch's intra-op thread count as the argument.
#include <benchmark/benchmark.h>

#include "scx/core/pose.h"
#include "scx/learning/network_predictor.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_generator.h"

namespace {

void BM_ScInference(benchmark::State& state) {
  const scx::sim::World world = scx::sim::generateWorld({});
  const scx::sim::RayScene scene(world);
  const scx::sim::DepthCameraOptions camera_options;
  const scx::sim::DepthCamera camera(scene, camera_options);
  const scx::core::DepthFrame frame = camera.render(scx::core::cameraPose(world.start, 0.3, 0.1), 0.0);
  auto network = std::make_shared<scx::learning::ScNetwork>(
      scx::learning::NetworkConfig{}, scx::learning::InputConventions{camera_options.intrinsics(), {}, 5.0});
  scx::learning::setTorchThreads(static_cast<int>(state.range(0)));
  scx::learning::NetworkPredictor predictor(network);
  for (auto _ : state) benchmark::DoNotOptimize(predictor.predict(frame));
  state.counters["parameters"] = static_cast<double>(network->parameterCount());
}
BENCHMARK(BM_ScInference)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
