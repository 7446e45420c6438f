#include <algorithm>
#include <array>
#include <tuple>

#include <gtest/gtest.h>

#include "scx/sim/world_export.h"
#include "scx/sim/world_generator.h"
#include "scx/sim/world_loader.h"
#include "test_util.h"

using namespace scx;

namespace {

// A soup's triangles as (label, corner coordinates), sorted: equal for the same geometry whatever
// the order of triangles and vertices.
std::vector<std::tuple<int, std::array<float, 9>>> canonical(const sim::TriangleSoup& soup) {
  std::vector<std::tuple<int, std::array<float, 9>>> out;
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    std::array<float, 9> c{};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) c[3 * k + d] = soup.vertices[soup.triangles[t][k]][d];
    out.emplace_back(soup.labels[t], c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(WorldExport, AGeneratedWorldReadsBackAsTheSameMeshWorld) {
  sim::GeneratorOptions options;
  options.seed = 3;
  options.style = "office";
  const sim::World generated = sim::generateWorld(options);
  const std::string dir = test::tempPath("mesh_world");
  sim::writeMeshWorld(generated, dir);

  const sim::World imported = sim::loadWorldFile(dir + "/world.yaml");
  EXPECT_TRUE(imported.boxes.empty());
  EXPECT_FALSE(imported.meshes.empty());
  EXPECT_EQ(imported.name, generated.name);
  EXPECT_EQ(imported.start, generated.start);
  EXPECT_EQ(canonical(imported.triangulate()), canonical(generated.triangulate()));
}
