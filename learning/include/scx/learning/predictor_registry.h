#pragma once
// Scene-completion predictors chosen by name from one table (../shared/DESIGN.md):
//   oracle   the ground truth (learning/oracle_predictor.h)
//   replay   a recording of an earlier run (learning/replay_predictor.h)
//   network  the trained scene-completion network (learning/network_predictor.h)
#include <memory>
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/core/ground_truth_grid.h"
#include "scx/core/sc_prediction.h"
#include "scx/learning/network_predictor.h"
#include "scx/learning/oracle_predictor.h"
#include "scx/learning/replay_predictor.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

// The `predictor:` section of a scenario file.
struct PredictorOptions {
  std::string kind = "oracle";
  core::ScVolumeOptions volume;  // keys dims, voxel_size, ahead, z_min
  OracleOptions oracle;
  ReplayOptions replay;
  NetworkOptions network;

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

// What a predictor may need from the run.
struct PredictorInputs {
  const core::GroundTruthGrid* ground_truth = nullptr;  // the oracle's; must outlive the predictor
};

const std::vector<std::string>& predictorKinds();
// Validates the options and builds the predictor named by options.kind (throws scx::Error naming what
// is wrong or missing).
std::unique_ptr<ScPredictor> makePredictor(const PredictorOptions& options, const PredictorInputs& inputs);

}  // namespace scx::learning
