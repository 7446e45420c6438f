#include "scx/maps/octomap_layer.h"

#include <cmath>
#include <sstream>

#include <octomap/OcTree.h>

#include "frame_size.h"
#include "scx/maps/layer_file.h"

namespace scx::maps {
namespace {

void configure(octomap::OcTree& tree, const OctomapLayerOptions& o) {
  tree.setProbHit(o.prob_hit);
  tree.setProbMiss(o.prob_miss);
  tree.setClampingThresMin(o.clamping_min);
  tree.setClampingThresMax(o.clamping_max);
  tree.setOccupancyThres(o.occupancy_threshold);
}

}  // namespace

void OctomapLayerOptions::check(const std::string& path) const {
  core::require(occupancy_threshold > clamping_min && occupancy_threshold < clamping_max, path + ".occupancy_threshold",
                "must lie between clamping_min and clamping_max");
}

OctomapLayer::OctomapLayer(double voxel_size, const OctomapLayerOptions& options)
    : voxel_size_(voxel_size), options_(options), tree_(std::make_unique<octomap::OcTree>(voxel_size)) {
  options_.validate("octomap");
  configure(*tree_, options_);
}

OctomapLayer::~OctomapLayer() = default;

std::unique_ptr<OctomapLayer> OctomapLayer::load(const std::string& path, double voxel_size,
                                                 const OctomapLayerOptions& options) {
  MapFileHeader header;
  core::BinaryReader r = openMapFile(path, header);
  expectMapFileHeader(r, header, {voxel_size, 0, kVoxelType, sizeof(float)});
  std::istringstream in(r.readString());
  r.expectEnd();
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
  auto* octree = dynamic_cast<octomap::OcTree*>(tree.get());
  if (!octree) r.fail("the octree in the file cannot be read");
  if (octree->getResolution() != voxel_size) r.fail("octree resolution differs from the header");
  auto layer = std::make_unique<OctomapLayer>(voxel_size, options);
  tree.release();
  layer->tree_.reset(octree);
  configure(*layer->tree_, layer->options_);
  return layer;
}

void OctomapLayer::integrate(const core::DepthFrame& frame) {
  internal::requireFrameSize(frame, "octomap layer");
  const core::CameraIntrinsics& k = frame.intrinsics;
  octomap::Pointcloud cloud;
  cloud.reserve(static_cast<size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float z = frame.at(u, v);
      const Eigen::Vector3d ray = k.pixelRay(u, v);
      // Without a return, a point beyond the max range: OctoMap then frees the ray up to the range.
      const Eigen::Vector3d p_C =
          z > 0.0f ? Eigen::Vector3d(ray * z) : Eigen::Vector3d(ray.normalized() * (2.0 * options_.max_range));
      const Eigen::Vector3d p = frame.T_W_C * p_C;
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
  const Eigen::Vector3d o = frame.T_W_C.translation();
  tree_->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), options_.max_range,
                          /*lazy_eval=*/false, /*discretize=*/false);
}

const octomap::OcTreeNode* OctomapLayer::find(const core::VoxelIndex& v) const {
  octomap::OcTreeKey key;
  const Eigen::Vector3d c = core::voxelCenter(v, voxel_size_);
  if (!tree_->coordToKeyChecked(octomap::point3d(c.x(), c.y(), c.z()), key)) return nullptr;
  return tree_->search(key);
}

bool OctomapLayer::probability(const core::VoxelIndex& v, double& p) const {
  const octomap::OcTreeNode* node = find(v);
  if (!node) return false;
  p = node->getOccupancy();
  return true;
}

core::VoxelState OctomapLayer::state(const core::VoxelIndex& v) const {
  const octomap::OcTreeNode* node = find(v);
  if (!node) return core::VoxelState::Unknown;
  return tree_->isNodeOccupied(node) ? core::VoxelState::Occupied : core::VoxelState::Free;
}

void OctomapLayer::observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const {
  core::VoxelIndex v = first;
  for (int k = 0; k < count; ++k, ++v.x()) out[k] = find(v) != nullptr;
}

void OctomapLayer::save(const std::string& path) const {
  std::ostringstream out;
  tree_->write(out);
  core::BinaryWriter w = beginMapFile({voxel_size_, 0, kVoxelType, sizeof(float)});
  w.writeString(out.str());
  w.save(path);
}

}  // namespace scx::maps
