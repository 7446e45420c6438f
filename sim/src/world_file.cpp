#include "world_file.h"

#include <cmath>

#include "scx/core/error.h"
#include "scx/core/semantic_class.h"

namespace scx::sim::world_file {
void checkGeometryClass(const std::string& name, const std::string& path) {
  if (core::classFromName(name, path) == core::SemanticClass::Empty)
    throw Error(path + ": 'empty' is free space, not a class of geometry");
}

const std::vector<std::string>& Opening::kinds() {
  static const std::vector<std::string> names{"doorway", "closed_door", "window"};
  return names;
}

void Opening::check(const std::string& path) const {
  if (!from || !to) throw Error(path + ": an opening needs 'from' and 'to'");
}

const std::vector<std::string>& RoomOpening::sides() {
  static const std::vector<std::string> names{"south", "east", "north", "west"};
  return names;
}

void Room::check(const std::string& path) const {
  if (!min || !max) throw Error(path + ": a room needs 'min' and 'max'");
}

void Wall::check(const std::string& path) const {
  if (!from || !to) throw Error(path + ": a wall needs 'from' and 'to'");
}

void Box::check(const std::string& path) const {
  if (!min || !max) throw Error(path + ": a box needs 'min' and 'max'");
  checkGeometryClass(class_name, core::keyPath(path, "class"));
}

void Cylinder::check(const std::string& path) const {
  if (!center || !radius || !z) throw Error(path + ": a cylinder needs 'center', 'radius' and 'z' [bottom, top]");
  if (!(*radius > 0) || !(z->y() > z->x())) throw Error(path + ": needs radius > 0 and z top > bottom");
  checkGeometryClass(class_name, core::keyPath(path, "class"));
}

void Mesh::check(const std::string& path) const {
  if (file.empty()) throw Error(path + ": a mesh needs 'file'");
  checkGeometryClass(class_name, core::keyPath(path, "class"));
}

void PointCloud::check(const std::string& path) const {
  if (file.empty()) throw Error(path + ": a point cloud needs 'file'");
  if (!(inflation.value_or(0.0) >= 0) || !(resolution.value_or(1.0) > 0) || !std::isfinite(resolution.value_or(1.0)))
    throw Error(path + ": needs inflation >= 0 and a finite resolution > 0");
  checkGeometryClass(class_name, core::keyPath(path, "class"));
}

const std::vector<std::string>& File::unitNames() {
  static const std::vector<std::string> names{"m", "cm", "mm"};
  return names;
}

void File::check(const std::string& path) const {
  if (units.empty()) throw Error("world file has no 'units' (one of m, cm, mm)");
  core::requireChoice(units, unitNames(), core::keyPath(path, "units"));
}

}  // namespace scx::sim::world_file
