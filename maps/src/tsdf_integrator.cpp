#include "scx/maps/tsdf_integrator.h"

#include <cmath>

#include "tsdf_integration.h"

namespace scx::maps {
namespace {

struct IntegratorEntry {
  const char* name;
  std::unique_ptr<TsdfIntegrator> (*make)(const TsdfIntegratorOptions&);
};

// The registration table: adding an integrator is one line here.
constexpr IntegratorEntry kIntegrators[] = {
    {"projective", internal::makeProjectiveIntegrator},
    {"merged", internal::makeMergedIntegrator},
};

}  // namespace

const std::vector<std::string>& tsdfIntegratorKinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> out;
    for (const auto& e : kIntegrators) out.emplace_back(e.name);
    return out;
  }();
  return kinds;
}

std::unique_ptr<TsdfIntegrator> makeTsdfIntegrator(const TsdfIntegratorOptions& options) {
  options.validate("tsdf.integrator");
  for (const auto& e : kIntegrators)
    if (options.kind == e.name) return e.make(options);
  return nullptr;  // unreachable: validate() refuses unknown kinds
}

void TsdfIntegratorOptions::read(core::ConfigNode node) {
  node.getChoice("kind", kind, tsdfIntegratorKinds());
  node.get("truncation_voxels", truncation_voxels);
  node.getChoice("weighting", weighting, {"constant", "depth"});
  node.get("weight_dropoff", weight_dropoff);
  node.get("max_weight", max_weight);
  node.get("max_range", max_range);
  node.get("carve_free_space", carve_free_space);
  node.get("normal_correction", normal_correction);
  node.get("threads", threads);
  node.finish();
  validate(node.path());
}

void TsdfIntegratorOptions::validate(const std::string& path) const {
  const auto at = [&](const char* key) { return path.empty() ? std::string(key) : path + "." + key; };
  bool known = false;
  std::string list;
  for (const auto& e : kIntegrators) {
    known |= kind == e.name;
    list += (list.empty() ? "" : ", ") + std::string(e.name);
  }
  core::require(known, at("kind"), "unknown value '" + kind + "'; expected one of " + list);
  core::require(weighting == "constant" || weighting == "depth", at("weighting"),
                "unknown value '" + weighting + "'; expected one of constant, depth");
  core::require(std::isfinite(truncation_voxels) && truncation_voxels >= 1.0, at("truncation_voxels"),
                "must be at least 1");
  core::require(!weight_dropoff || truncation_voxels > 1.0, at("weight_dropoff"),
                "needs truncation_voxels above 1 (weights fall from -1 voxel to -truncation)");
  core::require(std::isfinite(max_weight) && max_weight > 0.0, at("max_weight"), "must be positive");
  core::require(std::isfinite(max_range) && max_range > 0.0, at("max_range"), "must be positive");
  core::require(threads >= 1 && threads <= 256, at("threads"), "must be in [1, 256]");
  core::require(threads == 1 || kind == "projective", at("threads"),
                "only the projective integrator runs on several threads");
}

namespace internal {

TsdfUpdate::TsdfUpdate(const TsdfIntegratorOptions& options, double voxel)
    : truncation(static_cast<float>(options.truncation_voxels * voxel)),
      voxel_size(static_cast<float>(voxel)),
      max_weight(static_cast<float>(options.max_weight)),
      max_range(static_cast<float>(options.max_range)),
      constant_weight(options.weighting == "constant"),
      dropoff(options.weight_dropoff),
      carve(options.carve_free_space) {}

}  // namespace internal
}  // namespace scx::maps
