// core::ParameterTable: one declaration per numeric option drives reading, validation, listing and
// setting by name.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "scx/core/parameter_table.h"

namespace {

struct Toy {
  double radius = 1.5;
  int count = 3;
  static const scx::core::ParameterTable<Toy>& parameters() {
    static const scx::core::ParameterTable<Toy> table{{"radius", &Toy::radius, 0.5, 2.0, 0.25},
                                                      {"count", &Toy::count, 1, 10, 1}};
    return table;
  }
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const scx::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParameterTable, ReadsThePresentKeysAndKeepsTheDefaults) {
  Toy t;
  scx::core::ConfigNode node(YAML::Load("{count: 7}"), "toy");
  scx::core::readParameters(Toy::parameters(), node, t);
  node.finish();
  EXPECT_EQ(t.count, 7);
  EXPECT_EQ(t.radius, 1.5);
}

TEST(ParameterTable, RangesAreInclusiveAndRefusalsNameTheKey) {
  Toy t;
  t.radius = 0.5;
  t.count = 10;
  EXPECT_NO_THROW(scx::core::validateParameters(Toy::parameters(), t, "toy"));
  t.radius = 2.0000001;
  EXPECT_EQ(errorOf([&] { scx::core::validateParameters(Toy::parameters(), t, "toy"); }),
            "toy.radius: must be in [0.5, 2], got 2.0000001");
  t.radius = std::nan("");
  EXPECT_NE(errorOf([&] { scx::core::validateParameters(Toy::parameters(), t, "toy"); }).find("toy.radius"),
            std::string::npos);
  t.radius = 1.0;
  t.count = 0;
  EXPECT_EQ(errorOf([&] { scx::core::validateParameters(Toy::parameters(), t, "toy"); }),
            "toy.count: must be in [1, 10], got 0");
}

TEST(ParameterTable, ListsSetsAndSuggestsRanges) {
  Toy t;
  const auto listed = scx::core::parameterValues(Toy::parameters(), t);
  EXPECT_EQ(listed, (std::map<std::string, std::string>{{"radius", "1.5"}, {"count", "3"}}));
  EXPECT_TRUE(scx::core::setParameter(Toy::parameters(), t, "count", "9", "toy"));
  EXPECT_EQ(t.count, 9);
  EXPECT_FALSE(scx::core::setParameter(Toy::parameters(), t, "colour", "9", "toy"));
  EXPECT_NE(errorOf([&] { scx::core::setParameter(Toy::parameters(), t, "count", "2.5", "toy"); }).find("toy.count"),
            std::string::npos);
  EXPECT_EQ(t.count, 9);
  EXPECT_EQ(scx::core::rangeSuggestion(Toy::parameters()[0]), "0.5:0.25:2");
}
