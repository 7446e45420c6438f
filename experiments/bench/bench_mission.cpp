// BM_Mission15: the default 15-minute SC-Explorer mission (experiments/configs/sc_explorer.yaml: the
// default world, seed 0, the shipped network on one thread), once, wall time; the counters are the
// stages' wall times in seconds (experiments/mission.h) and the final coverage. Run it from the
// repository root (the config and the model are named relative to it) in the same run as
// BM_TsdfIntegrate and BM_OctomapInsert, so that its ratio to them compares across machines:
//   build/bin/scx_bench --benchmark_filter='BM_(Mission15|TsdfIntegrate/integrator:0/width:160|OctomapInsert/width:160)'
#include "scx/core/config.h"
#include "scx/experiments/mission.h"
#include <benchmark/benchmark.h>

namespace {

void BM_Mission15(benchmark::State& state) {
  const char* config = "experiments/configs/sc_explorer.yaml";
  scx::experiments::Scenario scenario;
  try {
    scenario = scx::experiments::Scenario::fromYaml(scx::core::loadYamlFile(config));
  } catch (const std::exception& e) {
    state.SkipWithError((std::string(config) + ": " + e.what() + " (run from the repository root)").c_str());
    return;
  }
  scx::experiments::MissionResult result;
  for (auto _ : state) {
    scx::experiments::Mission mission(scenario);
    result = mission.run();
  }
  for (int s = 0; s < static_cast<int>(scx::experiments::Stage::Count); ++s)
    state.counters[std::string(scx::experiments::toString(static_cast<scx::experiments::Stage>(s))) + "_s"] =
        result.stage_wall_s[s];
  state.counters["frames"] = static_cast<double>(result.frames);
  state.counters["final_C"] = result.metrics.back().all.C;
}
BENCHMARK(BM_Mission15)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
