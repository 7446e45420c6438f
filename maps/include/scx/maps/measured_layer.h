#pragma once
// The measured map layer (Sec. IV-C): sensor measurements only. Implemented by the TSDF layer
// (voxblox-style, with its ESDF) and by the OctoMap layer (SCFusion baseline), so that every planner
// and metric runs on either. Kinds are chosen by name in measured_layer_registry.h.
#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "scx/core/depth_frame.h"
#include "scx/core/voxel_index.h"
#include "scx/core/voxel_state.h"
#include "scx/maps/layer.h"

namespace scx::maps {

class Esdf;
class MeasuredOccupancy;
struct Mesh;

class MeasuredLayer {
 public:
  virtual ~MeasuredLayer() = default;

  virtual std::string kind() const = 0;
  virtual double voxelSize() const = 0;
  virtual void integrate(const core::DepthFrame& frame) = 0;

  virtual core::VoxelState state(const core::VoxelIndex& v) const = 0;
  core::VoxelState stateAt(const Eigen::Vector3d& p) const { return state(core::voxelIndex(p, voxelSize())); }
  // Observed by the sensor at least once (state is not Unknown).
  bool observed(const core::VoxelIndex& v) const { return state(v) != core::VoxelState::Unknown; }
  // observed() of the `count` voxels first, first + x, ..., first + (count - 1) x into out[0..count):
  // one call for a row, so that a layer can look its storage up once per run (the per-voxel virtual
  // call and look-up dominated the fusion of a prediction). The default asks state() per voxel.
  virtual void observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const;
  // state() of such a row (the planner's snapshot refresh reads whole rows).
  virtual void stateRow(const core::VoxelIndex& first, int count, core::VoxelState* out) const;

  // The revision of a block of the layer's grid (layer.h): equal revisions, equal state() and
  // occupancy of every voxel of the block. kUntrackedRevision for a layer without blocks.
  virtual uint64_t blockRevision(const core::BlockIndex&) const { return kUntrackedRevision; }

  // Whether a sphere is clear of measured obstacles; with unknown_blocks, unobserved space blocks too.
  // The default scans the voxels whose centres lie in the sphere: none may be Occupied (nor Unknown,
  // with unknown_blocks). The TSDF layer answers from its ESDF instead.
  virtual bool isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const;

  // A map file (layer_file.h) that loadMeasuredLayer() reads back.
  virtual void save(const std::string& path) const = 0;

  // For callers that read derived structures (the TSDF's ESDF) less often than they integrate:
  // integrateDeferred() may leave them as they were until flush() catches up with every frame since.
  virtual void integrateDeferred(const core::DepthFrame& frame) { integrate(frame); }
  virtual void flush() {}
  // The ESDF of the measured surfaces (planner collision, clearance); null for a layer without one.
  virtual const Esdf* distanceField() const { return nullptr; }
  // The occupancy probabilities (the `scfusion` view merges them); null for a layer without them.
  virtual const MeasuredOccupancy* occupancy() const { return nullptr; }
  // The measured surface as a triangle mesh; false for a layer that has none to give.
  virtual bool surfaceMesh(Mesh&) const { return false; }
};

}  // namespace scx::maps
