#include "scx/maps/mesh.h"

#include <array>
#include <cstdint>
#include <unordered_map>

#include "scx/core/files.h"

namespace scx::maps {
namespace {

// Cube corners are numbered x + 2y + 4z; an edge runs from a corner `a` along `axis` to
// a | (1 << axis).
struct Edge {
  int a;
  int axis;
};

// The surface polygons of each of the 256 inside/outside patterns, as loops of edge numbers,
// derived from the cube's faces instead of a hand-typed table: on each face, walked counter-clockwise
// about its outward normal, every crossing into the inside is joined to the next crossing out of it.
// Each crossing edge lies on two faces, entered on one and left on the other, so the segments close
// into loops; their orientation puts the free side in front.
// A polygon is cut into a fan from its apex-th vertex, unless a diagonal of every fan would run
// along a cube face (where the neighbouring cube may cut the same pair of vertices: four triangles
// on one edge); then from a new vertex at its centroid (apex = -1).
struct Polygon {
  std::vector<int> loop;
  int apex;
};
struct CaseTable {
  std::array<Edge, 12> edges;
  std::array<std::vector<Polygon>, 256> polygons;
};

CaseTable buildCaseTable() {
  CaseTable t;
  int edge_id[8][3];
  int count = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int a = 0; a < 8; ++a)
      if (!(a & (1 << axis))) {
        t.edges[count] = {a, axis};
        edge_id[a][axis] = count++;
      }
  const auto edgeBetween = [&](int p, int q) {
    const int lo = p & q, axis = (p ^ q) == 1 ? 0 : ((p ^ q) == 2 ? 1 : 2);
    return edge_id[lo][axis];
  };
  const auto shareFace = [&](int e, int f) {
    const int corners[4] = {t.edges[e].a, t.edges[e].a | (1 << t.edges[e].axis), t.edges[f].a,
                            t.edges[f].a | (1 << t.edges[f].axis)};
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < 2; ++s) {
        bool all = true;
        for (int c : corners) all &= ((c >> k) & 1) == s;
        if (all) return true;
      }
    return false;
  };
  for (int pattern = 0; pattern < 256; ++pattern) {
    const auto inside = [&](int c) { return (pattern >> c) & 1; };
    std::array<int, 12> next;
    next.fill(-1);
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < 2; ++s) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        std::array<int, 4> ring;
        const int ij[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int n = 0; n < 4; ++n) {
          const int m = s ? n : 3 - n;  // the reverse walk about the normal -e_k
          ring[n] = (s << k) | (ij[m][0] << i) | (ij[m][1] << j);
        }
        std::vector<std::pair<int, bool>> crossings;  // edge, entering
        for (int n = 0; n < 4; ++n) {
          const int p = ring[n], q = ring[(n + 1) % 4];
          if (inside(p) != inside(q)) crossings.emplace_back(edgeBetween(p, q), inside(q) != 0);
        }
        for (size_t c = 0; c < crossings.size(); ++c)
          if (crossings[c].second) next[crossings[c].first] = crossings[(c + 1) % crossings.size()].first;
      }
    std::array<bool, 12> used{};
    for (int start = 0; start < 12; ++start) {
      if (next[start] < 0 || used[start]) continue;
      std::vector<int> loop;
      for (int e = start; !used[e]; e = next[e]) {
        used[e] = true;
        loop.push_back(e);
      }
      int apex = -1;
      const int n = static_cast<int>(loop.size());
      for (int i = 0; i < n && apex < 0; ++i) {
        bool clean = true;
        for (int j = 2; j + 1 < n; ++j) clean &= !shareFace(loop[i], loop[(i + j) % n]);
        if (clean) apex = i;
      }
      t.polygons[pattern].push_back({std::move(loop), apex});
    }
  }
  return t;
}

const CaseTable& caseTable() {
  static const CaseTable table = buildCaseTable();
  return table;
}

uint64_t edgeKey(const core::VoxelIndex& a, int axis) {
  constexpr int64_t kOffset = 1 << 20;
  const auto c = [&](int i) { return static_cast<uint64_t>(a[i] + kOffset) & 0x1FFFFF; };
  return (c(0) | (c(1) << 21) | (c(2) << 42)) << 2 | static_cast<uint64_t>(axis);
}

}  // namespace

Mesh extractMesh(const Layer<TsdfVoxel>& tsdf) {
  const CaseTable& table = caseTable();
  const double v = tsdf.voxelSize();
  Mesh mesh;
  std::unordered_map<uint64_t, int> vertex_of_edge;
  std::array<const TsdfVoxel*, 8> corner;
  std::array<core::VoxelIndex, 8> corner_index;
  for (const core::BlockIndex& b : tsdf.sortedBlockIndices()) {
    const Block<TsdfVoxel>& block = *tsdf.block(b);
    for (int linear = 0; linear < kBlockVoxels; ++linear) {
      const core::VoxelIndex base = block.firstVoxel() + Block<TsdfVoxel>::local(linear);
      int pattern = 0;
      bool complete = true;
      for (int c = 0; c < 8 && complete; ++c) {
        corner_index[c] = base + core::VoxelIndex(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        corner[c] = c == 0 ? &block.voxel(linear) : tsdf.voxel(corner_index[c]);
        complete = corner[c] && corner[c]->weight > 0.0f;
        if (complete && corner[c]->distance < 0.0f) pattern |= 1 << c;
      }
      if (!complete || pattern == 0 || pattern == 255) continue;
      const auto vertex = [&](int e) {
        const Edge& edge = table.edges[e];
        const auto [it, fresh] = vertex_of_edge.try_emplace(edgeKey(corner_index[edge.a], edge.axis),
                                                            static_cast<int>(mesh.vertices.size()));
        if (fresh) {
          const int bcorner = edge.a | (1 << edge.axis);
          const float da = corner[edge.a]->distance, db = corner[bcorner]->distance;
          const double s = da / (da - db);
          const Eigen::Vector3d pa = core::voxelCenter(corner_index[edge.a], v);
          const Eigen::Vector3d pb = core::voxelCenter(corner_index[bcorner], v);
          mesh.vertices.push_back((pa + s * (pb - pa)).cast<float>());
        }
        return it->second;
      };
      for (const Polygon& polygon : table.polygons[pattern]) {
        const int n = static_cast<int>(polygon.loop.size());
        int ring[12];
        for (int k = 0; k < n; ++k) ring[k] = vertex(polygon.loop[(k + std::max(polygon.apex, 0)) % n]);
        if (polygon.apex >= 0) {
          for (int k = 1; k + 1 < n; ++k) mesh.triangles.emplace_back(ring[0], ring[k], ring[k + 1]);
          continue;
        }
        Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
        for (int k = 0; k < n; ++k) centroid += mesh.vertices[ring[k]];
        const int c = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(centroid / static_cast<float>(n));
        for (int k = 0; k < n; ++k) mesh.triangles.emplace_back(c, ring[k], ring[(k + 1) % n]);
      }
    }
  }
  return mesh;
}

void writeMeshPly(const Mesh& mesh, const std::string& path) {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(mesh.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const size_t header = out.size();
  out.resize(header + mesh.vertices.size() * 12 + mesh.triangles.size() * 13);
  char* p = out.data() + header;
  for (const auto& vtx : mesh.vertices) {
    std::memcpy(p, vtx.data(), 12);
    p += 12;
  }
  for (const auto& tri : mesh.triangles) {
    *p++ = 3;
    const int32_t idx[3] = {tri.x(), tri.y(), tri.z()};
    std::memcpy(p, idx, 12);
    p += 12;
  }
  core::writeFileAtomic(path, out.data(), out.size());
}

}  // namespace scx::maps
