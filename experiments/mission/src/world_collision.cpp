#include "scx/experiments/world_collision.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "scx/core/error.h"

namespace scx::experiments {

struct WorldCollision::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

WorldCollision::WorldCollision(const sim::World& world) : impl_(std::make_unique<Impl>()) {
  const sim::TriangleSoup soup = world.triangulate();
  if (soup.triangles.empty()) throw Error("world collision: world '" + world.name + "' has no triangles");
  std::vector<fcl::Vector3d> vertices;
  vertices.reserve(soup.vertices.size());
  for (const auto& v : soup.vertices) vertices.emplace_back(v.cast<double>());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  impl_->model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  impl_->model->beginModel();
  impl_->model->addSubModel(vertices, triangles);
  impl_->model->endModel();
  impl_->object = std::make_unique<fcl::CollisionObjectd>(impl_->model);
}

WorldCollision::~WorldCollision() = default;

bool WorldCollision::collides(const Eigen::Vector3d& center, double radius) const { return distance(center) <= radius; }

double WorldCollision::distance(const Eigen::Vector3d& center) const {
  // A point (sphere of radius 0) against the triangles: exact Euclidean distance to the surface.
  auto point = std::make_shared<fcl::Sphered>(0.0);
  fcl::CollisionObjectd probe(point, fcl::Transform3d(Eigen::Translation3d(center)));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(impl_->object.get(), &probe, request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace scx::experiments
