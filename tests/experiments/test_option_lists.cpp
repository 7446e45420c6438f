// Every option of a scenario is declared once, in its struct's fields(): the listing (scx config
// --keys), reading, the resolved config (summary.json) and validation cover exactly that set of keys.
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "out_of_range.h"
#include "scx/experiments/scenario.h"
#include "test_util.h"

namespace {

using scx::test::outOfRange;

using scx::experiments::Scenario;

// The dotted keys of every leaf of a YAML mapping.
void leafKeys(const YAML::Node& node, const std::string& prefix, std::multiset<std::string>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.Scalar();
    if (kv.second.IsMap())
      leafKeys(kv.second, key + ".", out);
    else
      out.insert(key);
  }
}

Scenario withOverrides(const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& o : overrides) scx::core::applyOverride(root, o);
  return Scenario::fromYaml(root);
}

}  // namespace

TEST(OptionLists, TheListingIsTheResolvedConfigKeyForKey) {
  const Scenario s = withOverrides({});
  std::multiset<std::string> listed, resolved;
  for (const auto& info : scx::core::describeOptions(s))
    if (!info.value.empty()) listed.insert(info.key);  // an optional not given is not resolved
  leafKeys(s.effective, "", resolved);
  EXPECT_EQ(listed, resolved);
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()).size(), listed.size()) << "a key listed twice";
}

TEST(OptionLists, EveryKeyIsReadAtItsOwnValue) {
  const Scenario s = withOverrides({});
  for (const auto& info : scx::core::describeOptions(s)) {
    if (info.value.empty()) continue;
    const Scenario again = withOverrides({info.key + "=" + info.value});
    EXPECT_EQ(scx::core::optionValues(again).at(info.key), info.value) << info.key;
  }
}

// Each number is refused outside its range, naming its key, in a scenario where its section is in
// use (the kind-specific sections need their kind).
TEST(OptionLists, EveryNumberIsValidatedByItsKey) {
  const std::vector<std::vector<std::string>> setups = {
      {},
      {"map.measured.kind=octomap"},
      {"planner.kind=frontier", "planner.trajectory.backend=ceres"},
      {"predictor.kind=network"},
      {"predictor.kind=replay", "predictor.replay.file=x.screc"},
  };
  for (const auto& info : scx::core::describeOptions(withOverrides({}))) {
    if (info.type != "number" && info.type != "integer") continue;
    std::vector<std::string> errors;
    for (const auto& setup : setups) {
      std::vector<std::string> overrides = setup;
      overrides.push_back(info.key + "=" + outOfRange(info));
      errors.push_back(scx::test::errorOf([&] { withOverrides(overrides); }));
    }
    const bool refused = std::any_of(errors.begin(), errors.end(),
                                     [&](const std::string& e) { return e.rfind(info.key + ":", 0) == 0; });
    EXPECT_TRUE(refused) << info.key << "=" << outOfRange(info) << " was not refused by name: " << errors.front();
  }
}
