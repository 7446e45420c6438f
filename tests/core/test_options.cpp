// core::Options: one field list drives reading, validation, the resolved config, the listing and
// setting one field by name.
#include <optional>

#include <gtest/gtest.h>

#include "scx/core/options.h"
#include "test_util.h"

namespace {

using scx::core::Range;
using scx::test::errorOf;

struct Inner : scx::core::Options<Inner> {
  int count = 3;
  template <class V>
  void fields(V& v) {
    v.number("count", count, Range::closed(1, 10).by(1), "", "how many");
  }
};

struct Toy : scx::core::Options<Toy> {
  std::string preset = "none";
  std::string mode = "a";
  double radius = 1.5;
  bool loud = false;
  Eigen::Vector2d span{0.0, 1.0};
  std::optional<double> height;
  Inner inner;
  Inner spare;
  double weights[2] = {0.5, 0.5};

  static const std::vector<std::string>& modes() {
    static const std::vector<std::string> names{"a", "b"};
    return names;
  }
  static const std::vector<std::string>& presets() {
    static const std::vector<std::string> names{"none", "big"};
    return names;
  }
  template <class V>
  void fields(V& v) {
    v.preset(
        "preset", preset, presets(),
        [this](const std::string& name, const std::string&) {
          if (name == "big") radius = 2.0;
        },
        "sets radius");
    v.choice("mode", mode, modes(), "the mode");
    v.number("radius", radius, Range::closed(0.5, 2.0).by(0.25), "m", "the radius");
    v.flag("loud", loud, "speaks");
    v.value("span", span, "m", "from and to");
    v.optional("height", height, Range::positive(), "m", "absent: automatic");
    v.section("inner", inner);
    v.section("spare", spare, mode == "b");
    v.section("weights", [this](auto& s) {
      s.number("first", weights[0], Range::closedOpen(0, 1), "", "");
      s.number("second", weights[1], Range::closedOpen(0, 1), "", "");
    });
  }
  void check(const std::string& path) const {
    scx::core::require(span.x() < span.y(), path + ".span", "needs from < to");
  }
};

Toy read(const std::string& yaml, YAML::Node* resolved = nullptr) {
  Toy t;
  scx::core::ConfigNode node(YAML::Load(yaml), "toy");
  t.read(node);
  if (resolved) *resolved = node.resolved();
  return t;
}

}  // namespace

TEST(Options, ReadsThePresentKeysKeepsTheDefaultsAndResolvesEveryKey) {
  YAML::Node resolved;
  const Toy t = read("{mode: b, inner: {count: 7}, weights: {second: 0.25}, height: 2}", &resolved);
  EXPECT_EQ(t.mode, "b");
  EXPECT_EQ(t.radius, 1.5);
  EXPECT_EQ(t.inner.count, 7);
  EXPECT_EQ(t.weights[0], 0.5);
  EXPECT_EQ(t.weights[1], 0.25);
  ASSERT_TRUE(t.height);
  EXPECT_EQ(*t.height, 2.0);
  EXPECT_EQ(resolved["radius"].as<double>(), 1.5);
  EXPECT_EQ(resolved["inner"]["count"].as<int>(), 7);
  EXPECT_EQ(resolved["spare"]["count"].as<int>(), 3);
  EXPECT_EQ(resolved["weights"]["first"].as<double>(), 0.5);
  EXPECT_EQ(resolved["height"].as<double>(), 2.0);
  EXPECT_FALSE(read("{}", &resolved).height);
  EXPECT_FALSE(resolved["height"]);  // an optional not given is not in the resolved config
}

TEST(Options, UnknownKeysAndWrongTypesAreRefusedWithTheirPath) {
  EXPECT_EQ(errorOf([] { read("{radius: 1, colour: red}"); }), "toy.colour: unknown key");
  EXPECT_EQ(errorOf([] { read("{inner: {cout: 1}}"); }), "toy.inner.cout: unknown key");
  EXPECT_EQ(errorOf([] { read("{weights: {third: 1}}"); }), "toy.weights.third: unknown key");
  EXPECT_EQ(errorOf([] { read("{mode: c}"); }), "toy.mode: unknown value 'c'; expected one of a, b");
  EXPECT_EQ(errorOf([] { read("{radius: big}"); }), "toy.radius: expected a number, got 'big'");
}

TEST(Options, APresetSetsTheFieldsAfterItAndLaterKeysWin) {
  EXPECT_EQ(read("{preset: big}").radius, 2.0);
  EXPECT_EQ(read("{preset: big, radius: 0.75}").radius, 0.75);
  EXPECT_EQ(read("{radius: 0.75}").radius, 0.75);
}

TEST(Options, ValidationChecksRangesChoicesSectionsInUseAndTheCrossFieldRule) {
  Toy t;
  t.radius = 0.5;
  EXPECT_NO_THROW(t.validate("toy"));
  t.radius = 2.0000001;
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.radius: must be in [0.5, 2] m, got 2.0000001");
  t.radius = std::nan("");
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.radius: must be in [0.5, 2] m, got nan");
  t.radius = 1.0;
  t.height = -1.0;
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.height: must be positive, got -1");
  t.height.reset();
  t.weights[1] = 1.0;
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.weights.second: must be in [0, 1), got 1");
  t.weights[1] = 0.0;
  t.spare.count = 0;  // not in use while mode is a
  EXPECT_NO_THROW(t.validate("toy"));
  t.mode = "b";
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.spare.count: must be in [1, 10], got 0");
  t.spare.count = 1;
  t.span = {1.0, 0.0};
  EXPECT_EQ(errorOf([&] { t.validate("toy"); }), "toy.span: needs from < to");
}

TEST(Options, RangesSayWhatTheyAllow) {
  EXPECT_EQ(Range::positive().problem("m"), "must be positive");
  EXPECT_EQ(Range::nonNegative().problem(""), "must not be negative");
  EXPECT_EQ(Range::atLeast(1).problem(""), "must be at least 1");
  EXPECT_EQ(Range::openClosed(0, 60).problem("s"), "must be in (0, 60] s");
  EXPECT_EQ(Range::open(0, 0.5).text(), "(0, 0.5)");
  EXPECT_EQ(Range::positive().text(), "(0, inf)");
  EXPECT_EQ(Range::any().problem(""), "must be finite");
  EXPECT_TRUE(Range::closedOpen(0, 1).contains(0.0));
  EXPECT_FALSE(Range::closedOpen(0, 1).contains(1.0));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(Range::closed(0.5, 2).by(0.25).suggestion(), "0.5:0.25:2");
  EXPECT_EQ(Range::positive().by(1).suggestion(), "");
}

TEST(Options, TheListingHoldsEveryKeyOnceWithItsValueRangeAndDescription) {
  Toy t;
  std::vector<std::string> keys;
  for (const auto& info : scx::core::describeOptions(t)) keys.push_back(info.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"preset", "mode", "radius", "loud", "span", "height", "inner.count",
                                            "spare.count", "weights.first", "weights.second"}));
  const auto infos = scx::core::describeOptions(t);
  EXPECT_EQ(infos[1].allowed, "a | b");
  EXPECT_EQ(infos[2].value, "1.5");
  EXPECT_EQ(infos[2].allowed, "[0.5, 2]");
  EXPECT_EQ(infos[2].unit, "m");
  EXPECT_EQ(infos[2].doc, "the radius");
  EXPECT_EQ(infos[4].value, "[0, 1]");
  EXPECT_EQ(infos[5].value, "");
  const auto values = scx::core::optionValues(t);
  EXPECT_EQ(values.at("inner.count"), "3");
  EXPECT_EQ(values.count("height"), 0u);
}

TEST(Options, SetOptionSetsOneKeyOrLeavesTheStructUnchanged) {
  Toy t;
  scx::core::setOption(t, "inner.count", "9", "toy");
  EXPECT_EQ(t.inner.count, 9);
  scx::core::setOption(t, "mode", "b", "toy");
  EXPECT_EQ(t.mode, "b");
  EXPECT_EQ(errorOf([&] { scx::core::setOption(t, "inner.count", "2.5", "toy"); }),
            "toy.inner.count: expected an integer, got '2.5'");
  EXPECT_EQ(errorOf([&] { scx::core::setOption(t, "inner.count", "11", "toy"); }),
            "toy.inner.count: must be in [1, 10], got 11");
  EXPECT_EQ(errorOf([&] { scx::core::setOption(t, "colour", "1", "toy"); }), "toy.colour: unknown key");
  EXPECT_EQ(errorOf([&] { scx::core::setOption(t, "radius", "[1", "toy"); }), "toy.radius: cannot take the value '[1'");
  EXPECT_EQ(t.inner.count, 9);
  EXPECT_EQ(t.radius, 1.5);
}
