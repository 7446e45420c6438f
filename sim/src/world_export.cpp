#include "scx/sim/world_export.h"

#include <map>

#include <fmt/format.h>

#include "scx/core/files.h"
#include "scx/core/semantic_class.h"

namespace scx::sim {

void writeMeshWorld(const World& world, const std::string& dir) {
  core::makeDirectories(dir);
  const TriangleSoup soup = world.triangulate();
  std::map<uint8_t, TriangleSoup> by_class;
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    TriangleSoup& part = by_class[soup.labels[t]];
    const int base = static_cast<int>(part.vertices.size());
    for (int k = 0; k < 3; ++k) part.vertices.push_back(soup.vertices[soup.triangles[t][k]]);
    part.triangles.emplace_back(base, base + 1, base + 2);
    part.labels.push_back(soup.labels[t]);
  }
  std::string yaml = fmt::format("# Written by scx world --mesh-world from world '{}'.\nunits: m\nname: {}\nmeshes:\n",
                                 world.name, world.name);
  for (const auto& [label, part] : by_class) {
    const std::string& name = core::className(label);
    writeWorldPly(part, dir + "/" + name + ".ply");
    yaml += fmt::format("  - {{file: {}.ply, class: {}}}\n", name, name);
  }
  // Full precision, so that the start reads back exactly.
  yaml += fmt::format("start: [{}, {}, {}]\n", world.start.x(), world.start.y(), world.start.z());
  core::writeTextAtomic(dir + "/world.yaml", yaml);
}

}  // namespace scx::sim
