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

const std::string* networkModel(const PredictorOptions& options) { return &options.network.model; }

struct PredictorEntry {
  const char* name;
  std::unique_ptr<ScPredictor> (*make)(const PredictorOptions&, const PredictorInputs&);
  // The file of the trained model it runs (null: none), which a run's summary names and hashes.
  const std::string* (*model)(const PredictorOptions&);
};

// The one registration table.
const PredictorEntry kPredictors[] = {
    {"oracle", makeOracle, nullptr},
    {"replay", makeReplay, nullptr},
    {"network", makeNetwork, networkModel},
};

}  // namespace

const std::vector<std::string>& predictorKinds() {
  static const std::vector<std::string> names = core::entryNames(kPredictors);
  return names;
}

std::optional<std::string> predictorModel(const PredictorOptions& options) {
  const PredictorEntry& entry = core::findEntry(kPredictors, options.kind, "predictor.kind");
  if (!entry.model) return std::nullopt;
  return *entry.model(options);
}

std::unique_ptr<ScPredictor> makePredictor(const PredictorOptions& options, const PredictorInputs& inputs) {
  options.validate("predictor");
  return core::findEntry(kPredictors, options.kind, "predictor.kind").make(options, inputs);
}

}  // namespace scx::learning
