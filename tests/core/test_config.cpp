#include <gtest/gtest.h>

#include "test_util.h"

#include "scx/core/config.h"
#include "scx/core/error.h"

using scx::core::ConfigNode;

using scx::test::errorOf;

namespace {

struct Options {
  double rate = 1.0;
  std::string kind = "a";
  void read(ConfigNode n) {
    n.get("rate", rate);
    n.getChoice("kind", kind, {"a", "b"});
    n.finish();
  }
};

}  // namespace

TEST(Config, ReadsKnownKeysAndKeepsDefaults) {
  Options o;
  o.read(ConfigNode(YAML::Load("rate: 2.5"), "planner"));
  EXPECT_DOUBLE_EQ(o.rate, 2.5);
  EXPECT_EQ(o.kind, "a");
}

// resolved(): every value read, the defaults of absent keys included, children and lists of them,
// numbers in their shortest exact form; keys read by has()/yaml() as given.
TEST(Config, ResolvedHoldsEveryValueReadWithTheDefaults) {
  ConfigNode root(YAML::Load("inner: {rate: 0.1}\nlist: [{rate: 3}]\nraw: {x: 1}\nseed: 7\n"), "");
  uint64_t seed = 0;
  Eigen::Vector3d start(1, 2, 0.5);
  root.get("seed", seed);
  root.get("start", start);
  Options().read(root.child("inner"));
  Options().read(root.child("absent"));
  for (ConfigNode& element : root.children("list")) Options().read(element);
  root.child("raw");  // its keys read through yaml()
  root.finish();
  EXPECT_EQ(YAML::Dump(root.resolved()),
            "seed: 7\nstart: [1, 2, 0.5]\ninner:\n  rate: 0.1\n  kind: a\nabsent:\n  rate: 1\n  kind: a\n"
            "list:\n  - rate: 3\n    kind: a\nraw: {x: 1}");
}

TEST(Config, UnknownKeyIsNamedByPath) {
  Options o;
  EXPECT_EQ(errorOf([&] { o.read(ConfigNode(YAML::Load("rte: 2"), "planner")); }), "planner.rte: unknown key");
}

TEST(Config, UnknownChoiceListsAllowedValues) {
  Options o;
  EXPECT_EQ(errorOf([&] { o.read(ConfigNode(YAML::Load("kind: c"), "planner.gain")); }),
            "planner.gain.kind: unknown value 'c'; expected one of a, b");
}

TEST(Config, WrongTypeIsNamed) {
  Options o;
  EXPECT_EQ(errorOf([&] { o.read(ConfigNode(YAML::Load("rate: fast"), "p")); }),
            "p.rate: expected a number, got 'fast'");
}

TEST(Config, OverrideCreatesNestedKeysAndParsesLists) {
  YAML::Node root;
  scx::core::applyOverride(root, "world.seed=7");
  scx::core::applyOverride(root, "world.start=1,2,1.5");
  EXPECT_EQ(root["world"]["seed"].as<int>(), 7);
  ASSERT_TRUE(root["world"]["start"].IsSequence());
  EXPECT_DOUBLE_EQ(root["world"]["start"][2].as<double>(), 1.5);
  scx::core::applyOverride(root, "world.bounds={min: [0, 0, 0], max: [4, 3, 2.5]}");
  ASSERT_TRUE(root["world"]["bounds"].IsMap());
  EXPECT_DOUBLE_EQ(root["world"]["bounds"]["max"][1].as<double>(), 3.0);
  EXPECT_NE(errorOf([&] { scx::core::applyOverride(root, "novalue"); }), "");
}

TEST(Config, DuplicateKeysAreRefusedWithFileLineAndPath) {
  // yaml-cpp kept both: the mission used the first seed and summary.json recorded the second.
  EXPECT_EQ(errorOf([] { scx::core::parseYaml("seed: 0\nworld: {}\nseed: 5\n", "s.yaml"); }),
            "s.yaml:3: seed: duplicate key");
  EXPECT_EQ(
      errorOf([] { scx::core::parseYaml("map:\n  measured:\n    voxel_size: 0.1\n    voxel_size: 0.2\n", "s.yaml"); }),
      "s.yaml:4: map.measured.voxel_size: duplicate key");
  EXPECT_EQ(errorOf([] { scx::core::parseYaml("rooms:\n  - {min: 1, min: 2}\n", "w.yaml"); }),
            "w.yaml:2: rooms[0].min: duplicate key");
  EXPECT_EQ(errorOf([] { scx::core::parseYaml("{[1]: 2}", "w.yaml"); }), "w.yaml:1: a key must be a plain scalar");
  EXPECT_EQ(errorOf([] { scx::core::parseYaml("a: 1\nb: {a: 1}\n", "ok.yaml"); }), "");
}

TEST(Config, NestingIsBounded) {
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += "[";
  for (int i = 0; i < 70; ++i) deep += "]";
  EXPECT_EQ(errorOf([&] { scx::core::parseYaml(deep, "d.yaml"); }), "d.yaml:1: nested deeper than 64 levels");
}

TEST(Config, NegativeValuesAreNoUnsignedIntegers) {
  uint64_t seed = 0;
  ConfigNode n(YAML::Load("seed: -1"), "");
  EXPECT_EQ(errorOf([&] { n.get("seed", seed); }), "seed: expected a non-negative integer, got '-1'");
}
