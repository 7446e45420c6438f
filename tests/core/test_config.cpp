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
  EXPECT_NE(errorOf([&] { scx::core::applyOverride(root, "novalue"); }), "");
}
