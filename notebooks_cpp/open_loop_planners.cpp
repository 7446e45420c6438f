// # Planners compared on identical maps (issue 13)
//
// Question: closed loop, each run makes its own map and the seed-to-seed spread of T_C80 drowns the
// difference between planning formulations. Which planner chooses the better next view when all of
// them start from exactly the same map and state?
//
// Protocol: SC-Explorer is recorded on each world and seed of experiments/sweeps/open_loop_planners.yaml
// (300-s missions: the stretch where coverage grows). At its replanning times (the explore motions
// of the recording's nbv.csv, every kStride-th, up to kSnapshots per recording) the recording is
// re-fused up to that time (mission.replay) and each variant below plans once, fresh, from the
// robot's state then (experiments/plan_once.h), with the budget it would have accrued since the
// previous snapshot in its own unit (sampling attempts or viewpoint evaluations per simulated
// second). Each choice is scored by
//   true gain  the observable voxels not yet measured that the view at the end of its motion sees,
//              from the ground truth (trueViewGain)
//   cost       the duration of its timed trajectory [s]
//   gain / s   their ratio per choice
//   agreement  the share of snapshots where its target lies within 1 m and 45 deg of yaw of the
//              oracle's
// A variant that finds nothing worth a visit (it would turn in place) scores a true gain of 0 at
// the cost of the turn.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "notebook.h"
#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/experiments/plan_once.h"

using namespace scx::notebook;
namespace ex = scx::experiments;

namespace {

constexpr int kStride = 3;       // every third replanning of the recording
constexpr int kSnapshots = 10;   // at most, per recording
constexpr double kAgreeDistance = 1.0;          // [m]
constexpr double kAgreeYaw = 45.0 * M_PI / 180; // [rad]

struct Variant {
  std::string name;
  std::vector<std::string> overrides;  // on the recorded scenario
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v{
      {"oracle", {"planner.kind=oracle", "planner.gain.kind=sc", "planner.gain.ray_casting.mode=blocking"}},
      {"nbv exp", {"planner.gain.kind=exp"}},
      {"nbv sc", {"planner.gain.kind=sc"}},
      {"nbv hybrid", {"planner.gain.kind=hybrid"}},
      {"nbv occ", {"planner.gain.kind=occ"}},
      {"nbv conf", {"planner.gain.kind=conf"}},
      {"frontier greedy", {"planner.kind=frontier", "planner.frontier.ordering=greedy"}},
      {"frontier tour", {"planner.kind=frontier", "planner.frontier.ordering=tour"}},
  };
  return v;
}

// The times of the explore motions in a run's nbv.csv.
std::vector<double> replanningTimes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw scx::Error(path + ": cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<double> times;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string time, kind;
    std::getline(row, time, ',');
    std::getline(row, kind, ',');
    if (kind == "explore") times.push_back(std::stod(time));
  }
  return times;
}

// The resolved scenario of a run's summary.json back as YAML (whole numbers as integers: seeds and
// counts are read as such).
YAML::Node yamlOf(const nlohmann::json& j) {
  YAML::Node n;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) n[key] = yamlOf(value);
  } else if (j.is_array()) {
    n = YAML::Node(YAML::NodeType::Sequence);
    for (const auto& value : j) n.push_back(yamlOf(value));
  } else if (j.is_number()) {
    const double v = j.get<double>();
    n = v == std::floor(v) && std::abs(v) < 1e15 ? YAML::Node(static_cast<long long>(v)) : YAML::Node(v);
  } else if (j.is_boolean()) {
    n = j.get<bool>();
  } else if (j.is_string()) {
    n = j.get<std::string>();
  }
  return n;
}

struct Score {
  std::vector<double> gain, cost, ratio;
  int agree = 0, compared = 0;
};

std::string meanStd(const std::vector<double>& v, int digits) {
  if (v.empty()) return "-";
  double mean = 0, var = 0;
  for (double x : v) mean += x / v.size();
  for (double x : v) var += (x - mean) * (x - mean) / std::max<size_t>(1, v.size() - 1);
  return fixed(mean, digits) + " ± " + fixed(std::sqrt(var), digits);
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "open_loop_planners", "Planners compared on identical maps (open loop)",
                     [](const SweepResults& r, Notebook& nb) {
    std::map<std::string, Score> scores;
    int snapshots = 0, recordings = 0;
    for (const auto& run : r.runs) {
      if (run.id.find("__record__") == std::string::npos) continue;
      const std::string dir = r.dir + "/runs/" + run.id;
      std::ifstream summary_file(dir + "/summary.json");
      const nlohmann::json summary = nlohmann::json::parse(summary_file);
      const std::vector<double> times = replanningTimes(dir + "/nbv.csv");
      ++recordings;
      double previous = 0.0;
      int taken = 0;
      for (size_t k = kStride; k < times.size() && taken < kSnapshots; k += kStride, ++taken) {
        const double at = times[k];
        YAML::Node root = yamlOf(summary["config"]);
        root["mission"]["replay"] = dir + "/recording.screc";
        root["mission"]["budget_s"] = at;
        ex::Mission mission(ex::Scenario::fromYaml(root));
        const ex::MissionResult replayed = mission.run();
        const auto& last = replayed.flown.back();
        const scx::planners::RobotState state{last.position, last.yaw, last.time};
        const scx::planners::MapView view = mission.plannerView();
        std::optional<scx::dynamics::Waypoint> oracle;
        for (const Variant& v : variants()) {
          YAML::Node variant = YAML::Clone(root);
          for (const auto& o : v.overrides) scx::core::applyOverride(variant, o);
          scx::planners::ExplorationPlannerOptions options = ex::Scenario::fromYaml(variant).planner;
          options.bounds = mission.scenario().planner.bounds;
          const ex::PlanOutcome out = ex::planOnce(mission, view, options, run.seed, state, at - previous);
          Score& s = scores[v.name];
          const double cost = out.motion ? out.motion->trajectory.endTime() - state.time : 0.0;
          const bool explores = out.motion && out.motion->kind == scx::planners::MotionKind::Explore;
          s.gain.push_back(explores ? out.true_gain : 0.0);
          s.cost.push_back(cost);
          s.ratio.push_back(explores && cost > 0 ? out.true_gain / cost : 0.0);
          const scx::dynamics::Waypoint target = out.motion ? out.motion->path.back() : scx::dynamics::Waypoint{state.position, state.yaw};
          if (v.name == "oracle") oracle = target;
          if (oracle) {
            ++s.compared;
            s.agree += (target.position - oracle->position).norm() <= kAgreeDistance &&
                       std::abs(scx::dynamics::angleDifference(target.yaw, oracle->yaw)) <= kAgreeYaw;
          }
        }
        previous = at;
        ++snapshots;
      }
    }
    nb.section("Choices on identical maps");
    nb.paragraph(fmt::format("{} recordings, {} snapshots (every {}-th replanning of each, at most {}), {} variants.",
                             recordings, snapshots, kStride, kSnapshots, variants().size()));
    std::vector<std::vector<std::string>> rows;
    for (const Variant& v : variants()) {
      const Score& s = scores[v.name];
      rows.push_back({v.name, std::to_string(s.gain.size()), meanStd(s.gain, 0), meanStd(s.cost, 1),
                      meanStd(s.ratio, 1),
                      s.compared ? fixed(100.0 * s.agree / s.compared, 0) + " %" : "-"});
    }
    nb.table({"planner", "choices", "true gain [voxels]", "cost [s]", "true gain / s", "agrees with the oracle"}, rows);
  });
}
