#include "scx/maps/tsdf_layer.h"

#include <algorithm>

#include "scx/maps/layer_file.h"

namespace scx::maps {

core::VoxelState classifyTsdf(const TsdfVoxel& voxel, double voxel_size) {
  if (voxel.weight <= 0.0f) return core::VoxelState::Unknown;
  // In float, as the voxel stores it: 0.08f is below 0.08.
  return voxel.distance < static_cast<float>(voxel_size) ? core::VoxelState::Occupied : core::VoxelState::Free;
}

TsdfLayer::TsdfLayer(double voxel_size, const TsdfLayerOptions& options)
    : options_(options),
      tsdf_(voxel_size),
      integrator_(makeTsdfIntegrator(options.integrator)),
      esdf_(voxel_size, options.esdf) {}

std::unique_ptr<TsdfLayer> TsdfLayer::load(const std::string& path, double voxel_size,
                                           const TsdfLayerOptions& options) {
  auto layer = std::make_unique<TsdfLayer>(voxel_size, options);
  layer->tsdf_ = readLayerFile<TsdfVoxel>(path, kVoxelType, voxel_size);
  layer->esdf_.rebuild(layer->tsdf_);
  return layer;
}

void TsdfLayer::integrate(const core::DepthFrame& frame) {
  integrateTsdf(frame);
  updateEsdf();
}

void TsdfLayer::integrateTsdf(const core::DepthFrame& frame) { integrator_->integrate(frame, tsdf_); }

void TsdfLayer::updateEsdf() { esdf_.update(tsdf_); }

core::VoxelState TsdfLayer::state(const core::VoxelIndex& v) const {
  const TsdfVoxel* voxel = tsdf_.voxel(v);
  return voxel ? classifyTsdf(*voxel, tsdf_.voxelSize()) : core::VoxelState::Unknown;
}

void TsdfLayer::observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const {
  tsdf_.visitRow(first, count, [&](const TsdfVoxel* voxels, int k, int n) {
    for (int i = 0; i < n; ++i) out[k + i] = voxels && voxels[i].weight > 0.0f;
  });
}

void TsdfLayer::stateRow(const core::VoxelIndex& first, int count, core::VoxelState* out) const {
  tsdf_.visitRow(first, count, [&](const TsdfVoxel* voxels, int k, int n) {
    for (int i = 0; i < n; ++i)
      out[k + i] = voxels ? classifyTsdf(voxels[i], tsdf_.voxelSize()) : core::VoxelState::Unknown;
  });
}

bool TsdfLayer::distanceAt(const core::VoxelIndex& v, double& d) const {
  const TsdfVoxel* voxel = tsdf_.voxel(v);
  if (!voxel || voxel->weight <= 0.0f) return false;
  d = voxel->distance;
  return true;
}

bool TsdfLayer::distance(const Eigen::Vector3d& p, double& d) const {
  return distanceAt(core::voxelIndex(p, tsdf_.voxelSize()), d);
}

void TsdfLayer::save(const std::string& path) const { writeLayerFile(tsdf_, path, kVoxelType); }

}  // namespace scx::maps
