#include "scx/maps/tsdf_integrator.h"

#include <cmath>

#include "scx/core/registry.h"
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
  static const std::vector<std::string> kinds = core::entryNames(kIntegrators);
  return kinds;
}

std::unique_ptr<TsdfIntegrator> makeTsdfIntegrator(const TsdfIntegratorOptions& options) {
  options.validate("tsdf.integrator");
  return core::findEntry(kIntegrators, options.kind, "tsdf.integrator.kind").make(options);
}

const std::vector<std::string>& TsdfIntegratorOptions::weightings() {
  static const std::vector<std::string> names{"constant", "depth"};
  return names;
}

void TsdfIntegratorOptions::check(const std::string& path) const {
  core::require(!weight_dropoff || truncation_voxels > 1.0, path + ".weight_dropoff",
                "needs truncation_voxels above 1 (weights fall from -1 voxel to -truncation)");
  core::require(threads == 1 || kind == "projective", path + ".threads",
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
