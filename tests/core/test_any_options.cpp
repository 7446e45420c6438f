// core::AnyOptions: a held options struct is read, validated (its check included), listed and set
// by name exactly as the struct itself, and copies of it are independent.
#include <gtest/gtest.h>

#include "scx/core/any_options.h"
#include "test_util.h"

namespace {

using scx::core::AnyOptions;
using scx::core::Range;
using scx::test::errorOf;

struct Leg : scx::core::Options<Leg> {
  double length = 1.0;
  double width = 0.5;
  template <class V>
  void fields(V& v) {
    v.number("length", length, Range::positive(), "m", "along the leg");
    v.number("width", width, Range::positive(), "m", "across it");
  }
  void check(const std::string& path) const {
    scx::core::require(width <= length, path + ".width", "must not exceed length");
  }
};

struct Other : scx::core::Options<Other> {
  int count = 2;
  template <class V>
  void fields(V& v) {
    v.number("count", count, Range::closed(0, 5), "", "how many");
  }
};

// A struct holding a type-erased section, as the planner holds its kinds' sections.
struct Holder : scx::core::Options<Holder> {
  AnyOptions leg{Leg{}};
  bool in_use = true;
  template <class V>
  void fields(V& v) {
    v.section("leg", leg, in_use);
  }
};

}  // namespace

TEST(AnyOptions, ReadsAndResolvesTheHeldStructsKeys) {
  Holder h;
  scx::core::ConfigNode node(YAML::Load("{leg: {length: 3}}"), "toy");
  h.read(node);
  EXPECT_EQ(h.leg.as<Leg>().length, 3.0);
  EXPECT_EQ(h.leg.as<Leg>().width, 0.5);
  const YAML::Node resolved = node.resolved();
  EXPECT_EQ(resolved["leg"]["length"].as<double>(), 3.0);
  EXPECT_EQ(resolved["leg"]["width"].as<double>(), 0.5);
  EXPECT_EQ(errorOf([] {
              Holder x;
              x.read(scx::core::ConfigNode(YAML::Load("{leg: {height: 1}}"), "toy"));
            }),
            "toy.leg.height: unknown key");
}

TEST(AnyOptions, ValidatesRangesAndTheHeldChecksWhileInUse) {
  Holder h;
  h.leg.as<Leg>().length = -1.0;
  EXPECT_EQ(errorOf([&] { h.validate("toy"); }), "toy.leg.length: must be positive, got -1");
  h.leg.as<Leg>().length = 0.25;
  EXPECT_EQ(errorOf([&] { h.validate("toy"); }), "toy.leg.width: must not exceed length");
  h.in_use = false;
  EXPECT_NO_THROW(h.validate("toy"));
}

TEST(AnyOptions, ListsAndSetsKeysAsTheHeldStruct) {
  Holder h;
  std::vector<std::string> keys;
  for (const auto& info : scx::core::describeOptions(h)) keys.push_back(info.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"leg.length", "leg.width"}));
  scx::core::setOption(h.leg, "length", "2", "toy.leg");
  EXPECT_EQ(h.leg.as<Leg>().length, 2.0);
  EXPECT_EQ(errorOf([&] { scx::core::setOption(h.leg, "width", "3", "toy.leg"); }),
            "toy.leg.width: must not exceed length");
  EXPECT_EQ(h.leg.as<Leg>().width, 0.5);
}

TEST(AnyOptions, CopiesAreDeepAndTheTypeIsChecked) {
  AnyOptions a{Leg{}};
  AnyOptions b = a;
  b.as<Leg>().length = 7.0;
  EXPECT_EQ(a.as<Leg>().length, 1.0);
  a = b;
  EXPECT_EQ(a.as<Leg>().length, 7.0);
  EXPECT_EQ(a.get<Other>(), nullptr);
  EXPECT_THROW(a.as<Other>(), scx::Error);
  AnyOptions o{Other{}};
  EXPECT_EQ(o.as<Other>().count, 2);
}
