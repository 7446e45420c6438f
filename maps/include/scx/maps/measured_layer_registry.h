#pragma once
// The registration table of measured layer kinds (tsdf, octomap): construction and map files by name.
#include <memory>
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/octomap_layer.h"
#include "scx/maps/tsdf_layer.h"

namespace scx::maps {

struct MeasuredLayerOptions {
  std::string kind = "tsdf";   // one of measuredLayerKinds()
  double voxel_size = 0.08;    // [m]
  TsdfLayerOptions tsdf;
  OctomapLayerOptions octomap;

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

const std::vector<std::string>& measuredLayerKinds();
std::unique_ptr<MeasuredLayer> makeMeasuredLayer(const MeasuredLayerOptions& options);
// Refuses (scx::Error naming <path>.view.kind and <path>.measured.kind) a map view that needs what
// the measured layer kind does not keep (the `scfusion` view merges occupancy probabilities).
void checkViewOnLayer(const MapOptions& view, const MeasuredLayerOptions& measured, const std::string& path);
// Reads a map file written by MeasuredLayer::save; the voxel type in its header picks the kind, and
// its voxel size must equal options.voxel_size.
std::unique_ptr<MeasuredLayer> loadMeasuredLayer(const std::string& path, const MeasuredLayerOptions& options);

}  // namespace scx::maps
