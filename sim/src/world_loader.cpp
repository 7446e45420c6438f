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
#include "world_file.h"

namespace scx::sim {
namespace {

constexpr double kAutoStartHeight = 1.2;  // [m] above the lowest geometry
// [m] A start may lie this far outside the box of the geometry: above a floor-only mesh, say. Further
// out, the ground-truth grid would grow to include it and the mission would fly nowhere.
constexpr double kStartMargin = 2.0;

uint8_t classOf(const std::string& name) { return static_cast<uint8_t>(core::classFromName(name, "class")); }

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
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                  aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                      aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices,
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

Opening openingOf(const world_file::Opening& e, double s) {
  Opening o;
  o.kind = e.kind == "doorway"  ? Opening::Kind::Doorway
           : e.kind == "window" ? Opening::Kind::Window
                                : Opening::Kind::ClosedDoor;
  const bool window = o.kind == Opening::Kind::Window;
  o.from = *e.from * s;
  o.to = *e.to * s;
  o.bottom = e.bottom.value_or(window ? 0.9 / s : 0.0) * s;
  o.top = e.top.value_or(window ? 2.0 / s : 2.1 / s) * s;
  return o;
}

// A room: floor slab below z = 0, ceiling slab above its height, four walls on its rectangle (wall
// centre lines on the rectangle), openings given per side.
void addRoom(const world_file::Room& room, double s, const std::string& path, World& world) {
  const Eigen::Vector2d lo = *room.min * s, hi = *room.max * s;
  if (!(hi.array() > lo.array()).all()) throw Error(path + ": max must exceed min");
  const double height = room.height.value_or(2.6 / s) * s;
  const double thickness = room.wall_thickness.value_or(0.15 / s) * s;
  const double m = 0.5 * thickness;
  world.boxes.push_back({Eigen::Vector3d(lo.x() - m, lo.y() - m, -0.1), Eigen::Vector3d(hi.x() + m, hi.y() + m, 0.0),
                         static_cast<uint8_t>(core::SemanticClass::Floor)});
  world.boxes.push_back({Eigen::Vector3d(lo.x() - m, lo.y() - m, height),
                         Eigen::Vector3d(hi.x() + m, hi.y() + m, height + 0.1),
                         static_cast<uint8_t>(core::SemanticClass::Ceiling)});
  const std::vector<std::string>& sides = world_file::RoomOpening::sides();  // south, east, north, west
  Wall walls[4];
  walls[0].start = lo, walls[0].end = {hi.x(), lo.y()};
  walls[1].start = {hi.x(), lo.y()}, walls[1].end = hi;
  walls[2].start = {lo.x(), hi.y()}, walls[2].end = hi;
  walls[3].start = lo, walls[3].end = {lo.x(), hi.y()};
  for (auto& w : walls) {
    w.thickness = thickness;
    w.height = height;
  }
  for (const auto& o : room.openings) {
    const size_t k = static_cast<size_t>(std::find(sides.begin(), sides.end(), o.side) - sides.begin());
    walls[k].openings.push_back(openingOf(o.opening, s));
  }
  for (size_t k = 0; k < 4; ++k) addWall(world, walls[k], path + "." + sides[k] + " wall");
}

World loadYamlWorld(const std::string& path, const WorldLimits& limits) {
  const std::vector<uint8_t> bytes = readWorldBytes(path, limits);
  const YAML::Node root = core::parseYaml(std::string(bytes.begin(), bytes.end()), path);
  if (!root || root.IsNull()) throw Error(path + ": world file is empty");
  world_file::File file;
  file.name = std::filesystem::path(path).stem().string();
  file.read(core::ConfigNode(root, ""));
  file.validate("");
  const double s = file.scale();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  auto resolve = [&](const std::string& f) {
    return std::filesystem::path(f).is_absolute() || dir.empty() ? f : dir + "/" + f;
  };
  World world;
  world.limits = limits;
  world.name = file.name;
  for (size_t i = 0; i < file.rooms.size(); ++i) addRoom(file.rooms[i], s, core::elementPath("rooms", i), world);
  for (size_t i = 0; i < file.walls.size(); ++i) {
    const world_file::Wall& w = file.walls[i];
    Wall wall;
    wall.start = *w.from * s;
    wall.end = *w.to * s;
    wall.thickness = w.thickness.value_or(0.15 / s) * s;
    wall.height = w.height.value_or(2.6 / s) * s;
    wall.z_min = w.z_min * s;
    for (const auto& o : w.openings) wall.openings.push_back(openingOf(o, s));
    addWall(world, wall, core::elementPath("walls", i));
  }
  for (size_t i = 0; i < file.boxes.size(); ++i) {
    const world_file::Box& b = file.boxes[i];
    const Box box{*b.min * s, *b.max * s, classOf(b.class_name)};
    if (!(box.max.array() > box.min.array()).all())
      throw Error(core::elementPath("boxes", i) + ": max must exceed min");
    world.boxes.push_back(box);
  }
  for (const auto& c : file.cylinders) {
    Cylinder cyl;
    cyl.center = *c.center * s;
    cyl.radius = *c.radius * s;
    cyl.z_min = c.z->x() * s;
    cyl.z_max = c.z->y() * s;
    cyl.label = classOf(c.class_name);
    world.cylinders.push_back(cyl);
  }
  for (const auto& m : file.meshes)
    world.meshes.push_back(loadMesh(resolve(m.file), s, m.offset * s, classOf(m.class_name), limits));
  for (size_t i = 0; i < file.point_clouds.size(); ++i) {
    const world_file::PointCloud& c = file.point_clouds[i];
    const double inflation = c.inflation.value_or(0.0) * s;
    if (inflation > limits.max_inflation)
      throw Error(core::elementPath("point_clouds", i) + ".inflation: " + std::to_string(inflation) + " m exceeds " +
                  limitKey("max_inflation") + " = " + std::to_string(limits.max_inflation) + " m");
    world.clouds.push_back(loadCloud(resolve(c.file), s, c.inflation ? std::optional<double>(inflation) : std::nullopt,
                                     c.resolution.value_or(0.1 / s) * s, classOf(c.class_name), limits));
  }
  if (world.empty()) throw Error(path + ": world has no geometry");
  if (file.start) {
    world.start = *file.start * s;
    requireStartInside(world, path + ": start");
  } else {
    world.start = automaticStart(world);
  }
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
  if (kind == WorldFileKind::Pcd)
    world.clouds.push_back(loadCloud(path, 1.0, std::nullopt, 0.1, objects, limits));
  else
    world.meshes.push_back(loadMesh(path, 1.0, Eigen::Vector3d::Zero(), objects, limits));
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
  World world = options.file.empty() ? generateWorld(options.generator)
                                     : loadWorldFile(core::findDataFile(options.file), options.limits);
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
