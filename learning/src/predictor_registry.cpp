#include "scx/learning/predictor_registry.h"

#include <cmath>

#include "scx/core/error.h"
#include "scx/core/registry.h"

namespace scx::learning {
namespace {

std::unique_ptr<ScPredictor> makeOracle(const PredictorOptions& options, const PredictorInputs& inputs) {
  core::require(inputs.ground_truth != nullptr, "predictor.kind", "'oracle' needs the world's ground truth");
  return std::make_unique<OraclePredictor>(*inputs.ground_truth, options.volume, options.oracle);
}

std::unique_ptr<ScPredictor> makeReplay(const PredictorOptions& options, const PredictorInputs&) {
  return std::make_unique<ReplayPredictor>(std::make_shared<const Recording>(Recording::load(options.replay.file)));
}

std::unique_ptr<ScPredictor> makeNetwork(const PredictorOptions& options, const PredictorInputs&) {
  return NetworkPredictor::fromOptions(options.network, options.volume);
}

struct PredictorEntry {
  const char* name;
  std::unique_ptr<ScPredictor> (*make)(const PredictorOptions&, const PredictorInputs&);
};

// The one registration table.
const PredictorEntry kPredictors[] = {
    {"oracle", makeOracle},
    {"replay", makeReplay},
    {"network", makeNetwork},
};

}  // namespace

const std::vector<std::string>& predictorKinds() {
  static const std::vector<std::string> names = core::entryNames(kPredictors);
  return names;
}

std::unique_ptr<ScPredictor> makePredictor(const PredictorOptions& options, const PredictorInputs& inputs) {
  options.validate("predictor");
  return core::findEntry(kPredictors, options.kind, "predictor.kind").make(options, inputs);
}

}  // namespace scx::learning
