#include "scx/learning/predictor_registry.h"

#include <cmath>

#include "scx/core/error.h"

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

void readVolume(core::ConfigNode node, core::ScVolumeOptions& volume) {
  std::vector<double> dims;
  node.get("dims", dims);
  if (node.has("dims")) {
    core::require(dims.size() == 3, node.pathOf("dims"), "expected 3 integers");
    for (int k = 0; k < 3; ++k) {
      core::require(dims[k] == std::floor(dims[k]) && std::abs(dims[k]) < 1e6, node.pathOf("dims"),
                    "expected 3 integers");
      volume.dims[k] = static_cast<int>(dims[k]);
    }
  }
  node.get("voxel_size", volume.voxel_size);
  node.getChoice("placement", volume.placement, core::ScVolumeOptions::placements());
  node.get("ahead", volume.ahead);
  node.get("z_min", volume.z_min);
  node.finish();
}

}  // namespace

const std::vector<std::string>& predictorKinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : kPredictors) out.emplace_back(entry.name);
    return out;
  }();
  return names;
}

void PredictorOptions::read(core::ConfigNode node) {
  node.getChoice("kind", kind, predictorKinds());
  readVolume(node.child("volume"), volume);
  oracle.read(node.child("oracle"));
  replay.read(node.child("replay"));
  network.read(node.child("network"));
  node.finish();
}

void PredictorOptions::validate(const std::string& path) const {
  bool known = false;
  for (const auto& entry : kPredictors) known = known || kind == entry.name;
  core::require(known, path + ".kind", "unknown predictor '" + kind + "'");
  volume.validate(path + ".volume");
  oracle.validate(path + ".oracle");
  if (kind == "replay") replay.validate(path + ".replay");
  if (kind == "network") network.validate(path + ".network");
}

std::unique_ptr<ScPredictor> makePredictor(const PredictorOptions& options, const PredictorInputs& inputs) {
  options.validate("predictor");
  for (const auto& entry : kPredictors)
    if (options.kind == entry.name) return entry.make(options, inputs);
  throw Error("predictor.kind: unknown predictor '" + options.kind + "'");
}

}  // namespace scx::learning
