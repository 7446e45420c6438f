#pragma once
// The measured layer as the paper builds it (Sec. IV-C): a voxblox-style TSDF and its ESDF.
// Classification follows ssc_exploration's TSDF map: weight 0 is Unknown; an observed voxel whose
// signed distance is below one voxel (in front of or behind the surface) is Occupied; otherwise Free.
#include <memory>
#include <string>

#include "scx/core/config.h"
#include "scx/maps/esdf.h"
#include "scx/maps/layer.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/mesh.h"
#include "scx/maps/tsdf_integrator.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

struct TsdfLayerOptions : core::Options<TsdfLayerOptions> {
  TsdfIntegratorOptions integrator;
  EsdfOptions esdf;

  template <class V>
  void fields(V& v) {
    v.section("integrator", integrator);
    v.section("esdf", esdf);
  }
};

class TsdfLayer final : public MeasuredLayer {
 public:
  static constexpr const char* kVoxelType = "tsdf";

  TsdfLayer(double voxel_size, const TsdfLayerOptions& options);
  // Reads a map file of voxel type "tsdf" and rebuilds the ESDF; a file of another voxel size than
  // `voxel_size` is refused.
  static std::unique_ptr<TsdfLayer> load(const std::string& path, double voxel_size, const TsdfLayerOptions& options);

  std::string kind() const override { return "tsdf"; }
  double voxelSize() const override { return tsdf_.voxelSize(); }
  // Integrates into the TSDF, then updates the ESDF where the TSDF changed.
  void integrate(const core::DepthFrame& frame) override;
  // The two halves of integrate, for callers that read the ESDF less often than they integrate (a
  // mission refreshing its planner at 1 Hz from 5 Hz frames): the ESDF stays as it was until
  // updateEsdf(), which catches up with every frame integrated since.
  void integrateTsdf(const core::DepthFrame& frame);
  void updateEsdf();
  core::VoxelState state(const core::VoxelIndex& v) const override;
  // One block look-up per run of the row inside a block.
  void observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const override;
  void stateRow(const core::VoxelIndex& first, int count, core::VoxelState* out) const override;
  uint64_t blockRevision(const core::BlockIndex& b) const override { return tsdf_.blockRevision(b); }
  bool isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const override {
    return esdf_.isSphereFree(center, radius, unknown_blocks);
  }
  void save(const std::string& path) const override;
  void integrateDeferred(const core::DepthFrame& frame) override { integrateTsdf(frame); }
  void flush() override { updateEsdf(); }
  const Esdf* distanceField() const override { return &esdf_; }
  bool surfaceMesh(Mesh& mesh) const override {
    mesh = extractMesh(tsdf_);
    return true;
  }

  // TSDF distance at the voxel holding p; false where unobserved.
  bool distance(const Eigen::Vector3d& p, double& d) const;
  bool distanceAt(const core::VoxelIndex& v, double& d) const;

  const Layer<TsdfVoxel>& tsdf() const { return tsdf_; }
  const Esdf& esdf() const { return esdf_; }
  const TsdfLayerOptions& options() const { return options_; }

 private:
  TsdfLayerOptions options_;
  Layer<TsdfVoxel> tsdf_;
  std::unique_ptr<TsdfIntegrator> integrator_;
  Esdf esdf_;
};

// The classification rule of the TSDF layer, for one voxel.
core::VoxelState classifyTsdf(const TsdfVoxel& voxel, double voxel_size);

}  // namespace scx::maps
