#pragma once
// The registration table of measured layer kinds (tsdf, octomap): construction and map files by name.
#include <memory>
#include <string>
#include <vector>

#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/octomap_layer.h"
#include "scx/maps/tsdf_layer.h"

namespace scx::maps {

const std::vector<std::string>& measuredLayerKinds();

// Each kind's options lie in the section of its name (measured.tsdf, measured.octomap).
struct MeasuredLayerOptions : core::Options<MeasuredLayerOptions> {
  std::string kind = "tsdf";
  double voxel_size = core::kVoxelSize;
  TsdfLayerOptions tsdf;
  OctomapLayerOptions octomap;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, measuredLayerKinds(), "the measured layer");
    v.number("voxel_size", voxel_size, core::Range::positive(), "m", "of the measured and SC layers");
    v.section("tsdf", tsdf, kind == "tsdf");
    v.section("octomap", octomap, kind == "octomap");
  }
};
std::unique_ptr<MeasuredLayer> makeMeasuredLayer(const MeasuredLayerOptions& options);
// Refuses (scx::Error naming <path>.view.kind and <path>.measured.kind) a map view that needs what
// the measured layer kind does not keep (the `scfusion` view merges occupancy probabilities).
void checkViewOnLayer(const MapOptions& view, const MeasuredLayerOptions& measured, const std::string& path);
// Reads a map file written by MeasuredLayer::save; the voxel type in its header picks the kind, and
// its voxel size must equal options.voxel_size.
std::unique_ptr<MeasuredLayer> loadMeasuredLayer(const std::string& path, const MeasuredLayerOptions& options);

}  // namespace scx::maps
