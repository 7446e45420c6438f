#include "scx/maps/measured_layer_registry.h"

#include <cmath>

#include "scx/core/error.h"
#include "scx/core/registry.h"
#include "scx/maps/layer_file.h"

namespace scx::maps {
namespace {

struct LayerEntry {
  const char* name;
  const char* voxel_type;  // in map files
  bool occupancy;          // keeps occupancy probabilities (MeasuredLayer::occupancy())
  std::unique_ptr<MeasuredLayer> (*make)(const MeasuredLayerOptions&);
  std::unique_ptr<MeasuredLayer> (*load)(const std::string&, const MeasuredLayerOptions&);
};

// The registration table: adding a layer kind is one line here.
const LayerEntry kLayers[] = {
    {"tsdf", TsdfLayer::kVoxelType, false,
     [](const MeasuredLayerOptions& o) -> std::unique_ptr<MeasuredLayer> {
       return std::make_unique<TsdfLayer>(o.voxel_size, o.tsdf);
     },
     [](const std::string& path, const MeasuredLayerOptions& o) -> std::unique_ptr<MeasuredLayer> {
       return TsdfLayer::load(path, o.voxel_size, o.tsdf);
     }},
    {"octomap", OctomapLayer::kVoxelType, true,
     [](const MeasuredLayerOptions& o) -> std::unique_ptr<MeasuredLayer> {
       return std::make_unique<OctomapLayer>(o.voxel_size, o.octomap);
     },
     [](const std::string& path, const MeasuredLayerOptions& o) -> std::unique_ptr<MeasuredLayer> {
       return OctomapLayer::load(path, o.voxel_size, o.octomap);
     }},
};

std::string kindList() {
  std::string list;
  for (const auto& e : kLayers) list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

}  // namespace

const std::vector<std::string>& measuredLayerKinds() {
  static const std::vector<std::string> kinds = core::entryNames(kLayers);
  return kinds;
}

bool keepsOccupancy(const std::string& kind) { return core::findEntry(kLayers, kind, "measured.kind").occupancy; }

void checkViewOnLayer(const MapOptions& view, const MeasuredLayerOptions& measured, const std::string& path) {
  if (mapVariantNeedsOccupancy(view.kind) && !keepsOccupancy(measured.kind)) {
    std::string kinds;
    for (const auto& e : kLayers)
      if (e.occupancy) kinds += (kinds.empty() ? "" : ", ") + std::string(e.name);
    throw Error(path + ".view.kind: '" + view.kind + "' merges the measured layer's occupancy probabilities, which " +
                path + ".measured.kind '" + measured.kind + "' does not keep (one that does: " + kinds + ")");
  }
}

std::unique_ptr<MeasuredLayer> makeMeasuredLayer(const MeasuredLayerOptions& options) {
  options.validate("measured");
  return core::findEntry(kLayers, options.kind, "measured.kind").make(options);
}

std::unique_ptr<MeasuredLayer> loadMeasuredLayer(const std::string& path, const MeasuredLayerOptions& options) {
  options.validate("measured");
  const std::string type = mapFileVoxelType(path);
  for (const auto& e : kLayers)
    if (type == e.voxel_type) return e.load(path, options);
  throw Error(path + ": voxel type '" + type + "' is no measured layer (expected one of " + kindList() + ")");
}

}  // namespace scx::maps
