#include "scx/sim/world.h"

#include <cmath>
#include <cstring>
#include <set>
#include <tuple>
#include <unordered_map>

#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/core/voxel_index.h"

namespace scx::sim {
namespace {

// Appends an axis-aligned box with outward (counter-clockwise) faces.
void appendBox(TriangleSoup& soup, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, uint8_t label) {
  const int base = static_cast<int>(soup.vertices.size());
  for (int i = 0; i < 8; ++i)
    soup.vertices.emplace_back(static_cast<float>((i & 1) ? hi.x() : lo.x()),
                               static_cast<float>((i & 2) ? hi.y() : lo.y()),
                               static_cast<float>((i & 4) ? hi.z() : lo.z()));
  // Corner i has bits (x, y, z); each face as two triangles, wound counter-clockwise seen from outside.
  static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    soup.triangles.emplace_back(base + f[0], base + f[2], base + f[1]);
    soup.triangles.emplace_back(base + f[0], base + f[3], base + f[2]);
    soup.labels.push_back(label);
    soup.labels.push_back(label);
  }
}

void appendCylinder(TriangleSoup& soup, const Cylinder& c) {
  constexpr int kSegments = 32;
  const int base = static_cast<int>(soup.vertices.size());
  for (int i = 0; i < kSegments; ++i) {
    const double a = 2.0 * M_PI * i / kSegments;
    const float x = static_cast<float>(c.center.x() + c.radius * std::cos(a));
    const float y = static_cast<float>(c.center.y() + c.radius * std::sin(a));
    soup.vertices.emplace_back(x, y, static_cast<float>(c.z_min));
    soup.vertices.emplace_back(x, y, static_cast<float>(c.z_max));
  }
  const int bottom = static_cast<int>(soup.vertices.size());
  soup.vertices.emplace_back(static_cast<float>(c.center.x()), static_cast<float>(c.center.y()),
                             static_cast<float>(c.z_min));
  soup.vertices.emplace_back(static_cast<float>(c.center.x()), static_cast<float>(c.center.y()),
                             static_cast<float>(c.z_max));
  const int top = bottom + 1;
  for (int i = 0; i < kSegments; ++i) {
    const int j = (i + 1) % kSegments;
    const int b0 = base + 2 * i, t0 = b0 + 1, b1 = base + 2 * j, t1 = b1 + 1;
    soup.triangles.emplace_back(b0, b1, t1);
    soup.triangles.emplace_back(b0, t1, t0);
    soup.triangles.emplace_back(bottom, b1, b0);
    soup.triangles.emplace_back(top, t0, t1);
    for (int k = 0; k < 4; ++k) soup.labels.push_back(c.label);
  }
}

}  // namespace

void TriangleSoup::append(const TriangleSoup& other) {
  if (&other == this) {  // its ranges would be read while they grow
    const TriangleSoup copy = other;
    append(copy);
    return;
  }
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
  labels.insert(labels.end(), other.labels.begin(), other.labels.end());
}

Eigen::AlignedBox3d World::bounds() const {
  Eigen::AlignedBox3d b;
  for (const auto& box : boxes) b.extend(box.min).extend(box.max);
  for (const auto& c : cylinders) {
    b.extend(Eigen::Vector3d(c.center.x() - c.radius, c.center.y() - c.radius, c.z_min));
    b.extend(Eigen::Vector3d(c.center.x() + c.radius, c.center.y() + c.radius, c.z_max));
  }
  for (const auto& m : meshes)
    for (const auto& v : m.vertices) b.extend(v);
  for (const auto& cloud : clouds)
    for (const auto& p : cloud.points) {
      const double r = cloud.inflation + cloud.resolution;
      b.extend(p - Eigen::Vector3d::Constant(r)).extend(p + Eigen::Vector3d::Constant(r));
    }
  return clip ? b.intersection(*clip) : b;
}

TriangleSoup World::triangulate() const {
  TriangleSoup soup;
  for (const auto& box : boxes) appendBox(soup, box.min, box.max, box.label);
  for (const auto& c : cylinders) appendCylinder(soup, c);
  for (const auto& m : meshes) {
    const int base = static_cast<int>(soup.vertices.size());
    for (const auto& v : m.vertices) soup.vertices.push_back(v.cast<float>());
    for (const auto& t : m.triangles) {
      soup.triangles.push_back(t + Eigen::Vector3i::Constant(base));
      soup.labels.push_back(m.label);
    }
  }
  // A point cloud renders as the cubes of its occupied cells (inflation shows in the ground truth).
  for (const auto& cloud : clouds) {
    std::set<std::tuple<int, int, int>> cells;
    for (const auto& p : cloud.points) {
      const auto v = core::voxelIndex(p, cloud.resolution);
      cells.emplace(v.x(), v.y(), v.z());
    }
    for (const auto& [x, y, z] : cells) {
      const Eigen::Vector3d lo = Eigen::Vector3d(x, y, z) * cloud.resolution;
      appendBox(soup, lo, lo + Eigen::Vector3d::Constant(cloud.resolution), cloud.label);
    }
  }
  return soup;
}

void writeWorldPly(const TriangleSoup& soup, const std::string& path) {
  // A soup vertex is written once per class of the triangles using it (colours are per vertex), in
  // the order the triangles first use it.
  std::unordered_map<uint64_t, int32_t> written;  // soup vertex * 256 + class -> its index in the file
  std::vector<std::pair<int32_t, uint8_t>> vertices;
  std::vector<int32_t> corners(3 * soup.triangles.size());
  for (size_t t = 0; t < soup.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint64_t key = static_cast<uint64_t>(soup.triangles[t][k]) << 8 | soup.labels[t];
      const auto [it, added] = written.emplace(key, static_cast<int32_t>(vertices.size()));
      if (added) vertices.emplace_back(soup.triangles[t][k], soup.labels[t]);
      corners[3 * t + k] = it->second;
    }
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment scx world, colours by class\n"
      "element vertex " +
      std::to_string(vertices.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face " +
      std::to_string(soup.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  constexpr size_t kVertexBytes = 3 * 4 + 3;
  constexpr size_t kFaceBytes = 1 + 3 * 4;
  std::vector<uint8_t> out(header.size() + vertices.size() * kVertexBytes + soup.triangles.size() * kFaceBytes);
  std::memcpy(out.data(), header.data(), header.size());
  uint8_t* p = out.data() + header.size();
  for (const auto& [vertex, label] : vertices) {
    const auto color = core::classColor(label);
    std::memcpy(p, soup.vertices[vertex].data(), 12);
    std::memcpy(p + 12, color.data(), 3);
    p += kVertexBytes;
  }
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    *p++ = 3;
    std::memcpy(p, &corners[3 * t], 12);
    p += 12;
  }
  core::writeFileAtomic(path, out.data(), out.size());
}

}  // namespace scx::sim
