#pragma once
// Marching cubes of the TSDF's zero level, and its PLY export.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/maps/layer.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from the free side
};

// Cubes span eight observed voxel centres (cubes touching unobserved voxels are skipped). A vertex
// on a cube edge is shared by every cube around that edge, and each face's ambiguity is resolved
// from the face alone (its inside corners are cut apart), so neighbouring cubes always agree and a
// closed zero level gives a closed mesh. Polygons whose every fan would put a diagonal on a cube face
// get a vertex at their centroid instead, so that every edge has exactly two triangles.
Mesh extractMesh(const Layer<TsdfVoxel>& tsdf);

// Binary little-endian PLY (float vertices, int triangles), written atomically.
void writeMeshPly(const Mesh& mesh, const std::string& path);

}  // namespace scx::maps
