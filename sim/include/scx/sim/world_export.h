#pragma once
// A world written as an imported one: one PLY mesh per semantic class (writeWorldPly) and a YAML
// world file naming them with their class and the start, which sim::loadWorld reads back. This is
// how a generated world becomes a mesh world, the input that imported scenes (meshes from other
// tools) take, e.g. to study a planner or the network on mesh input with sensor noise.
#include <string>

#include "scx/sim/world.h"

namespace scx::sim {

// Writes DIR/world.yaml and DIR/<class>.ply (atomically; creates DIR).
void writeMeshWorld(const World& world, const std::string& dir);

}  // namespace scx::sim
