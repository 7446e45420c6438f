#include "scx/sim/world_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "ply_structure.h"
#include "point_cloud_file.h"
#include "point_spacing.h"
#include "scx/core/data_files.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/building.h"

namespace scx::sim {
namespace {

constexpr double kAutoStartHeight = 1.2;  // [m] above the lowest geometry
// [m] A start may lie this far outside the box of the geometry: above a floor-only mesh, say. Further
// out, the ground-truth grid would grow to include it and the mission would fly nowhere.
constexpr double kStartMargin = 2.0;

uint8_t classOf(core::ConfigNode& node, const std::string& fallback) {
  std::string name = fallback;
  node.get("class", name);
  const auto label = core::classFromName(name, node.pathOf("class"));
  if (label == core::SemanticClass::Empty)
    throw Error(node.pathOf("class") + ": 'empty' is free space, not a class of geometry");
  return static_cast<uint8_t>(label);
}

// The file's bytes, refused beyond limits.max_file_bytes before they are read.
std::vector<uint8_t> readWorldBytes(const std::string& path, const WorldLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": world file does not exist");
  requireWithinLimit(std::filesystem::file_size(path, ec), limits.max_file_bytes, "max_file_bytes", path, "bytes");
  return core::readFileBytes(path);
}

// The kind of a world file by its first bytes (PLY, PCD), else by its extension (OBJ, YAML).
WorldFileKind kindOf(const std::string& path, const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) throw Error(path + ": world file is empty");
  auto startsWith = [&](const std::string& prefix) {
    return bytes.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), bytes.begin());
  };
  if (startsWith("ply\n") || startsWith("ply\r\n")) return WorldFileKind::Ply;
  // PCL writes "# .PCD v0.7" first; a header may also start right at VERSION or FIELDS.
  if (startsWith("# .PCD") || startsWith("VERSION") || startsWith("FIELDS")) return WorldFileKind::Pcd;
  const std::string ext = core::fileExtension(path);
  if (ext == "obj") return WorldFileKind::Obj;
  if (ext == "yaml" || ext == "yml") return WorldFileKind::Yaml;
  if (ext == "ply" || ext == "pcd") throw Error(path + ": not a ." + ext + " file (its content does not start as one)");
  throw Error(path + ": unknown world file type '." + ext + "'; expected .yaml, .yml, .obj, .ply or .pcd");
}

TriangleMesh loadMesh(const std::string& path, double scale, const Eigen::Vector3d& offset, uint8_t label,
                      const WorldLimits& limits) {
  const std::vector<uint8_t> bytes = readWorldBytes(path, limits);
  const WorldFileKind kind = kindOf(path, bytes);
  if (kind != WorldFileKind::Ply && kind != WorldFileKind::Obj) throw Error(path + ": not a mesh file (.obj or .ply)");
  if (kind == WorldFileKind::Ply) detail::checkPlyStructure(bytes, path, limits);
  // Assimp reads the checked bytes, not the file again; validating its data structure first turns
  // out-of-range face indices into an error instead of a crash in the later steps.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
          aiProcess_PreTransformVertices,
      kind == WorldFileKind::Ply ? "ply" : "obj");
  if (!scene) throw Error(path + ": cannot read mesh: " + importer.GetErrorString());
  TriangleMesh mesh;
  mesh.label = label;
  uint64_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  requireWithinLimit(faces, limits.max_faces, "max_faces", path, "faces");
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    requireWithinLimit(mesh.vertices.size() + in->mNumVertices, limits.max_points, "max_points", path, "vertices");
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      const Eigen::Vector3d q = Eigen::Vector3d(p.x, p.y, p.z) * scale + offset;
      if (!q.allFinite()) throw Error(path + ": vertex " + std::to_string(v) + " is not finite");
      mesh.vertices.push_back(q);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f)
      if (in->mFaces[f].mNumIndices == 3)
        mesh.triangles.emplace_back(base + static_cast<int>(in->mFaces[f].mIndices[0]),
                                    base + static_cast<int>(in->mFaces[f].mIndices[1]),
                                    base + static_cast<int>(in->mFaces[f].mIndices[2]));
  }
  if (mesh.triangles.empty()) throw Error(path + ": mesh contains no triangles");
  return mesh;
}

// Without an inflation, the cloud gets the one that closes the gaps between its own points (FUEL's
// 0.1-m clouds on 0.08-m voxels left holes in floors and walls), within limits.max_inflation.
PointCloud loadCloud(const std::string& path, double scale, std::optional<double> inflation, double resolution,
                     uint8_t label, const WorldLimits& limits) {
  PointCloud cloud;
  cloud.points = detail::parsePcd(readWorldBytes(path, limits), path, limits);
  for (auto& p : cloud.points) p *= scale;
  cloud.spacing = detail::medianPointSpacing(cloud.points);
  cloud.inflation_from_spacing = !inflation;
  cloud.inflation = inflation ? *inflation : std::min(detail::gapClosingInflation(cloud.spacing), limits.max_inflation);
  cloud.resolution = resolution;
  cloud.label = label;
  return cloud;
}

// Centre of the bounds, 1.2 m above the lowest geometry: the start of imported worlds without one.
Eigen::Vector3d automaticStart(const World& world) {
  const Eigen::AlignedBox3d b = world.bounds();
  const Eigen::Vector3d c = b.center();
  return {c.x(), c.y(), std::min(b.min().z() + kAutoStartHeight, c.z())};
}

std::string pointText(const Eigen::Vector3d& p) { return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z()); }

std::string boxText(const Eigen::AlignedBox3d& b) { return pointText(b.min()) + " .. " + pointText(b.max()) + " m"; }

// The thickness of the slabs of world.floor_z and world.ceiling_z: more than a voxel of any grid.
constexpr double kPlaneThickness = 0.2;

// world.floor_z / ceiling_z: slabs over the (clipped) box of the geometry.
void addPlanes(World& world, const WorldOptions& options) {
  const Eigen::AlignedBox3d b = world.bounds();
  auto slab = [&](double z0, double z1, core::SemanticClass c) {
    world.boxes.push_back({Eigen::Vector3d(b.min().x(), b.min().y(), z0), Eigen::Vector3d(b.max().x(), b.max().y(), z1),
                           static_cast<uint8_t>(c)});
  };
  if (options.floor_z) slab(*options.floor_z - kPlaneThickness, *options.floor_z, core::SemanticClass::Floor);
  if (options.ceiling_z) slab(*options.ceiling_z, *options.ceiling_z + kPlaneThickness, core::SemanticClass::Ceiling);
}

void requireStartInside(const World& world, const std::string& key) {
  Eigen::AlignedBox3d b = world.bounds();
  b.min().array() -= kStartMargin;
  b.max().array() += kStartMargin;
  const Eigen::Vector3d& s = world.start;
  if (!b.contains(s))
    throw Error(key + ": (" + std::to_string(s.x()) + ", " + std::to_string(s.y()) + ", " + std::to_string(s.z()) +
                ") lies outside the world's bounds [" + std::to_string(world.bounds().min().x()) + ", " +
                std::to_string(world.bounds().min().y()) + ", " + std::to_string(world.bounds().min().z()) + "] .. [" +
                std::to_string(world.bounds().max().x()) + ", " + std::to_string(world.bounds().max().y()) + ", " +
                std::to_string(world.bounds().max().z()) + "] m (grown by " + std::to_string(kStartMargin) + " m)");
}

double unitScale(core::ConfigNode& node, const std::string& path) {
  if (!node.has("units")) throw Error(path + ": world file has no 'units' (one of m, cm, mm)");
  std::string units;
  node.getChoice("units", units, {"m", "cm", "mm"});
  return units == "m" ? 1.0 : units == "cm" ? 0.01 : 0.001;
}

Opening::Kind openingKind(core::ConfigNode& node) {
  std::string kind = "doorway";
  node.getChoice("kind", kind, {"doorway", "closed_door", "window"});
  return kind == "doorway" ? Opening::Kind::Doorway
                           : kind == "window" ? Opening::Kind::Window : Opening::Kind::ClosedDoor;
}

Opening readOpening(core::ConfigNode node, double s) {
  Opening o;
  o.kind = openingKind(node);
  if (!node.has("from") || !node.has("to")) throw Error(node.path() + ": an opening needs 'from' and 'to'");
  node.get("from", o.from);
  node.get("to", o.to);
  o.top = o.kind == Opening::Kind::Window ? 2.0 / s : 2.1 / s;
  o.bottom = o.kind == Opening::Kind::Window ? 0.9 / s : 0.0;
  node.get("bottom", o.bottom);
  node.get("top", o.top);
  node.finish();
  o.from *= s;
  o.to *= s;
  o.bottom *= s;
  o.top *= s;
  return o;
}

// A room: floor slab below z = 0, ceiling slab above its height, four walls on its rectangle (wall
// centre lines on the rectangle), openings given per side.
void readRoom(core::ConfigNode node, double s, World& world) {
  Eigen::Vector2d lo, hi;
  if (!node.has("min") || !node.has("max")) throw Error(node.path() + ": a room needs 'min' and 'max'");
  node.get("min", lo);
  node.get("max", hi);
  lo *= s;
  hi *= s;
  if (!(hi.array() > lo.array()).all()) throw Error(node.path() + ": max must exceed min");
  double height = 2.6 / s, thickness = 0.15 / s;
  node.get("height", height);
  node.get("wall_thickness", thickness);
  height *= s;
  thickness *= s;
  const double m = 0.5 * thickness;
  world.boxes.push_back({Eigen::Vector3d(lo.x() - m, lo.y() - m, -0.1), Eigen::Vector3d(hi.x() + m, hi.y() + m, 0.0),
                         static_cast<uint8_t>(core::SemanticClass::Floor)});
  world.boxes.push_back({Eigen::Vector3d(lo.x() - m, lo.y() - m, height),
                         Eigen::Vector3d(hi.x() + m, hi.y() + m, height + 0.1),
                         static_cast<uint8_t>(core::SemanticClass::Ceiling)});
  const char* sides[4] = {"south", "east", "north", "west"};
  Wall walls[4];
  walls[0].start = lo, walls[0].end = {hi.x(), lo.y()};
  walls[1].start = {hi.x(), lo.y()}, walls[1].end = hi;
  walls[2].start = {lo.x(), hi.y()}, walls[2].end = hi;
  walls[3].start = lo, walls[3].end = {lo.x(), hi.y()};
  for (auto& w : walls) {
    w.thickness = thickness;
    w.height = height;
  }
  for (core::ConfigNode o : node.children("openings")) {
    std::string side = "south";
    o.getChoice("side", side, {"south", "east", "north", "west"});
    const int k = side == "south" ? 0 : side == "east" ? 1 : side == "north" ? 2 : 3;
    walls[k].openings.push_back(readOpening(o, s));
  }
  node.finish();
  for (int k = 0; k < 4; ++k) addWall(world, walls[k], node.path() + "." + sides[k] + " wall");
}

World loadYamlWorld(const std::string& path, const WorldLimits& limits) {
  const std::vector<uint8_t> bytes = readWorldBytes(path, limits);
  const YAML::Node root = core::parseYaml(std::string(bytes.begin(), bytes.end()), path);
  if (!root || root.IsNull()) throw Error(path + ": world file is empty");
  core::ConfigNode node(root, "");
  const double s = unitScale(node, path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  auto resolve = [&](const std::string& f) {
    return std::filesystem::path(f).is_absolute() || dir.empty() ? f : dir + "/" + f;
  };
  World world;
  world.limits = limits;
  world.name = std::filesystem::path(path).stem().string();
  node.get("name", world.name);
  for (core::ConfigNode r : node.children("rooms")) readRoom(r, s, world);
  for (core::ConfigNode w : node.children("walls")) {
    Wall wall;
    if (!w.has("from") || !w.has("to")) throw Error(w.path() + ": a wall needs 'from' and 'to'");
    w.get("from", wall.start);
    w.get("to", wall.end);
    wall.thickness = 0.15 / s;
    wall.height = 2.6 / s;
    w.get("thickness", wall.thickness);
    w.get("height", wall.height);
    w.get("z_min", wall.z_min);
    wall.start *= s;
    wall.end *= s;
    wall.thickness *= s;
    wall.height *= s;
    wall.z_min *= s;
    for (core::ConfigNode o : w.children("openings")) wall.openings.push_back(readOpening(o, s));
    w.finish();
    addWall(world, wall, w.path());
  }
  for (core::ConfigNode b : node.children("boxes")) {
    Box box;
    if (!b.has("min") || !b.has("max")) throw Error(b.path() + ": a box needs 'min' and 'max'");
    b.get("min", box.min);
    b.get("max", box.max);
    box.min *= s;
    box.max *= s;
    box.label = classOf(b, "furniture");
    b.finish();
    if (!(box.max.array() > box.min.array()).all()) throw Error(b.path() + ": max must exceed min");
    world.boxes.push_back(box);
  }
  for (core::ConfigNode c : node.children("cylinders")) {
    Cylinder cyl;
    Eigen::Vector2d z;
    if (!c.has("center") || !c.has("radius") || !c.has("z"))
      throw Error(c.path() + ": a cylinder needs 'center', 'radius' and 'z' [bottom, top]");
    c.get("center", cyl.center);
    c.get("radius", cyl.radius);
    c.get("z", z);
    cyl.center *= s;
    cyl.radius *= s;
    cyl.z_min = z.x() * s;
    cyl.z_max = z.y() * s;
    cyl.label = classOf(c, "objects");
    c.finish();
    if (!(cyl.radius > 0) || !(cyl.z_max > cyl.z_min)) throw Error(c.path() + ": needs radius > 0 and z top > bottom");
    world.cylinders.push_back(cyl);
  }
  for (core::ConfigNode m : node.children("meshes")) {
    std::string file;
    m.get("file", file);
    if (file.empty()) throw Error(m.path() + ": a mesh needs 'file'");
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    m.get("offset", offset);
    const uint8_t label = classOf(m, "objects");
    m.finish();
    world.meshes.push_back(loadMesh(resolve(file), s, offset * s, label, limits));
  }
  for (core::ConfigNode c : node.children("point_clouds")) {
    std::string file;
    double inflation = 0.0, resolution = 0.1 / s;
    c.get("file", file);
    if (file.empty()) throw Error(c.path() + ": a point cloud needs 'file'");
    const bool given = c.has("inflation");
    c.get("inflation", inflation);
    c.get("resolution", resolution);
    const uint8_t label = classOf(c, "objects");
    c.finish();
    if (!(inflation >= 0) || !(resolution > 0) || !std::isfinite(resolution))
      throw Error(c.path() + ": needs inflation >= 0 and a finite resolution > 0");
    if (inflation * s > limits.max_inflation)
      throw Error(c.pathOf("inflation") + ": " + std::to_string(inflation * s) + " m exceeds " +
                  limitKey("max_inflation") + " = " + std::to_string(limits.max_inflation) + " m");
    world.clouds.push_back(loadCloud(resolve(file), s, given ? std::optional<double>(inflation * s) : std::nullopt,
                                     resolution * s, label, limits));
  }
  const bool has_start = node.has("start");
  node.get("start", world.start);
  world.start *= s;
  node.finish();
  if (world.empty()) throw Error(path + ": world has no geometry");
  if (has_start) requireStartInside(world, path + ": start");
  else world.start = automaticStart(world);
  return world;
}

}  // namespace

WorldFileKind worldFileKind(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": world file does not exist");
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> prefix(16);
  in.read(reinterpret_cast<char*>(prefix.data()), static_cast<std::streamsize>(prefix.size()));
  prefix.resize(static_cast<size_t>(in.gcount()));
  return kindOf(path, prefix);
}

World loadWorldFile(const std::string& path, const WorldLimits& limits) {
  const WorldFileKind kind = worldFileKind(path);
  if (kind == WorldFileKind::Yaml) {
    // Keys of a world file are named by their path inside it; the refusal names the file too.
    try {
      return loadYamlWorld(path, limits);
    } catch (const Error& e) {
      if (std::string(e.what()).rfind(path + ":", 0) == 0) throw;
      throw Error(path + ": " + e.what());
    }
  }
  World world;
  world.limits = limits;
  const auto objects = static_cast<uint8_t>(core::SemanticClass::Objects);
  if (kind == WorldFileKind::Pcd) world.clouds.push_back(loadCloud(path, 1.0, std::nullopt, 0.1, objects, limits));
  else world.meshes.push_back(loadMesh(path, 1.0, Eigen::Vector3d::Zero(), objects, limits));
  world.name = std::filesystem::path(path).stem().string();
  world.start = automaticStart(world);
  return world;
}

void WorldBounds::check(const std::string& path) const {
  core::require(min && max, path, "needs 'min' and 'max'");
  core::require((min->array() < max->array()).all(), path, "needs finite min < max in x, y and z");
}

void WorldOptions::check(const std::string& path) const {
  if (floor_z && ceiling_z) core::require(*floor_z < *ceiling_z, path + ".ceiling_z", "must lie above floor_z");
}

World loadWorld(const WorldOptions& options) {
  options.validate("world");
  World world = options.file.empty() ? generateWorld(options.generator) : loadWorldFile(core::findDataFile(options.file), options.limits);
  world.limits = options.limits;
  if (options.bounds) {
    const Eigen::AlignedBox3d geometry = world.bounds();
    world.clip = options.bounds->box();
    if (world.bounds().isEmpty() || (world.bounds().sizes().array() <= 0).any())
      throw Error("world.bounds: do not overlap the world's geometry " + boxText(geometry));
    if (!options.file.empty() && !options.start) world.start = automaticStart(world);
  }
  addPlanes(world, options);
  // A plane closes the map only if no free space leads round its edge: the ground truth keeps to the box.
  if ((options.floor_z || options.ceiling_z) && !world.clip) world.clip = world.bounds();
  if (options.start) {
    world.start = *options.start;
    requireStartInside(world, "world.start");
  }
  if (world.clip && !world.bounds().contains(world.start))
    throw Error("world.bounds: the start " + pointText(world.start) + " lies outside them " + boxText(world.bounds()));
  return world;
}

}  // namespace scx::sim
