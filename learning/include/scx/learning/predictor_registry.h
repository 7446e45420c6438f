#pragma once
// Scene-completion predictors chosen by name from one table (README, Architecture):
//   oracle   the ground truth (learning/oracle_predictor.h)
//   replay   a recording of an earlier run (learning/replay_predictor.h)
//   network  the trained scene-completion network (learning/network_predictor.h)
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scx/core/ground_truth_grid.h"
#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/learning/network_predictor.h"
#include "scx/learning/oracle_predictor.h"
#include "scx/learning/replay_predictor.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

// The `predictor:` section of a scenario file.
const std::vector<std::string>& predictorKinds();

// Each kind's options lie in the section of its name (predictor.network, ...).
struct PredictorOptions : core::Options<PredictorOptions> {
  std::string kind = "oracle";
  core::ScVolumeOptions volume;
  OracleOptions oracle;
  ReplayOptions replay;
  NetworkOptions network;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, predictorKinds(), "the scene completion");
    v.section("volume", volume);
    v.section("oracle", oracle, kind == "oracle");
    v.section("replay", replay, kind == "replay");
    v.section("network", network, kind == "network");
  }
};

// What a predictor may need from the run.
struct PredictorInputs {
  const core::GroundTruthGrid* ground_truth = nullptr;  // the oracle's; must outlive the predictor
};

// The file of the trained model the predictor kind runs (as configured), or nothing for a kind that
// runs none.
std::optional<std::string> predictorModel(const PredictorOptions& options);
// Validates the options and builds the predictor named by options.kind (throws scx::Error naming what
// is wrong or missing).
std::unique_ptr<ScPredictor> makePredictor(const PredictorOptions& options, const PredictorInputs& inputs);

}  // namespace scx::learning
