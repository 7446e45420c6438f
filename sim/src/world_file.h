#pragma once
// The entries of a YAML world file (world_loader.h), declared once as options structs: every key
// with its default in the file's units, read and validated through core::Options. Defaults that
// depend on the units (a room's 2.6 m height) or on another key (a window's sill) are optional
// here and filled in where the geometry is built.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"

namespace scx::sim::world_file {

// A geometry class by name; "empty" is free space, not a class of geometry.
void checkGeometryClass(const std::string& name, const std::string& path);

struct Opening : core::Options<Opening> {
  std::string kind = "doorway";
  std::optional<double> from, to, bottom, top;

  static const std::vector<std::string>& kinds();
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("kind", kind, kinds(), "what fills the opening");
    v.optional("from", from, Range::any(), "", "along the wall, from its start (required)");
    v.optional("to", to, Range::any(), "", "along the wall (required)");
    v.optional("bottom", bottom, Range::any(), "", "above the wall's base (default: 0, a window 0.9 m)");
    v.optional("top", top, Range::any(), "", "above the wall's base (default: 2.1 m, a window 2 m)");
  }
  void check(const std::string& path) const;
};

// An opening in one side of a room.
struct RoomOpening : core::Options<RoomOpening> {
  std::string side = "south";
  Opening opening;

  static const std::vector<std::string>& sides();
  template <class V>
  void fields(V& v) {
    v.choice("side", side, sides(), "the room's wall it lies in");
    opening.fields(v);
  }
  void check(const std::string& path) const { opening.check(path); }
};

struct Room : core::Options<Room> {
  std::optional<Eigen::Vector2d> min, max;
  std::optional<double> height, wall_thickness;
  std::vector<RoomOpening> openings;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.optional("min", min, Range::any(), "", "the rectangle's lowest corner (required)");
    v.optional("max", max, Range::any(), "", "its highest corner (required)");
    v.optional("height", height, Range::positive(), "", "of the ceiling (default: 2.6 m)");
    v.optional("wall_thickness", wall_thickness, Range::positive(), "", "(default: 0.15 m)");
    v.list("openings", openings, "doors and windows in its walls");
  }
  void check(const std::string& path) const;
};

struct Wall : core::Options<Wall> {
  std::optional<Eigen::Vector2d> from, to;
  std::optional<double> thickness, height;
  double z_min = 0.0;
  std::vector<Opening> openings;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.optional("from", from, Range::any(), "", "start of its centre line (required)");
    v.optional("to", to, Range::any(), "", "end of its centre line (required)");
    v.optional("thickness", thickness, Range::positive(), "", "(default: 0.15 m)");
    v.optional("height", height, Range::positive(), "", "(default: 2.6 m)");
    v.number("z_min", z_min, Range::any(), "", "its base");
    v.list("openings", openings, "doors and windows in it");
  }
  void check(const std::string& path) const;
};

struct Box : core::Options<Box> {
  std::optional<Eigen::Vector3d> min, max;
  std::string class_name = "furniture";

  template <class V>
  void fields(V& v) {
    v.optional("min", min, core::Range::any(), "", "lowest corner (required)");
    v.optional("max", max, core::Range::any(), "", "highest corner (required)");
    v.text("class", class_name, "its semantic class");
  }
  void check(const std::string& path) const;
};

struct Cylinder : core::Options<Cylinder> {
  std::optional<Eigen::Vector2d> center, z;
  std::optional<double> radius;
  std::string class_name = "objects";

  template <class V>
  void fields(V& v) {
    v.optional("center", center, core::Range::any(), "", "its axis (required)");
    v.optional("radius", radius, core::Range::any(), "", "(required)");
    v.optional("z", z, core::Range::any(), "", "[bottom, top] (required)");
    v.text("class", class_name, "its semantic class");
  }
  void check(const std::string& path) const;
};

struct Mesh : core::Options<Mesh> {
  std::string file;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::string class_name = "objects";

  template <class V>
  void fields(V& v) {
    v.text("file", file, "OBJ or PLY, relative to the world file (required)");
    v.value("offset", offset, "", "added to its vertices");
    v.text("class", class_name, "its semantic class");
  }
  void check(const std::string& path) const;
};

struct PointCloud : core::Options<PointCloud> {
  std::string file;
  std::optional<double> inflation;
  std::optional<double> resolution;
  std::string class_name = "objects";

  template <class V>
  void fields(V& v) {
    v.text("file", file, "PCD, relative to the world file (required)");
    v.optional("inflation", inflation, core::Range::any(), "", "around each point (default: closing its spacing)");
    v.optional("resolution", resolution, core::Range::any(), "", "of the cloud (default: 0.1 m)");
    v.text("class", class_name, "its semantic class");
  }
  void check(const std::string& path) const;
};

struct File : core::Options<File> {
  std::string units;
  std::string name;
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Mesh> meshes;
  std::vector<PointCloud> point_clouds;
  std::optional<Eigen::Vector3d> start;

  static const std::vector<std::string>& unitNames();
  double scale() const { return units == "m" ? 1.0 : units == "cm" ? 0.01 : 0.001; }
  template <class V>
  void fields(V& v) {
    v.text("units", units, "m, cm or mm: the unit of every length in the file (required)");
    v.text("name", name, "the world's name (default: the file's stem)");
    v.list("rooms", rooms, "rectangular rooms with floor, ceiling and walls");
    v.list("walls", walls, "free-standing walls");
    v.list("boxes", boxes, "axis-aligned boxes");
    v.list("cylinders", cylinders, "upright cylinders");
    v.list("meshes", meshes, "triangle meshes");
    v.list("point_clouds", point_clouds, "point-cloud occupancy maps");
    v.optional("start", start, core::Range::any(), "", "the robot's start (default: automatic)");
  }
  void check(const std::string& path) const;
};

}  // namespace scx::sim::world_file
