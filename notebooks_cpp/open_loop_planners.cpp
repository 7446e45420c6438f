// # Planners compared on identical maps
//
// Question: closed loop, each run makes its own map, and the seed-to-seed spread of T_C80 drowns the
// difference between planning formulations. Which planner chooses the better next view when all of
// them start from exactly the same map and robot state?
//
// Protocol: SC-Explorer is recorded on each world and seed of experiments/sweeps/open_loop_planners.yaml
// (the record stage; the scenario comes back from the recording's own header). Each recording is
// replayed once (mission.replay: its frames and completions re-fused in order), pausing at every
// replanning time of the recorded mission (its explore motions in motions.csv; with kStride > 1 every
// kStride-th). At each pause every variant below plans once, fresh, from the robot's state then
// (experiments/plan_once.h), with the budget it would have accrued since the previous replanning of
// the recording, in its own unit: sampling attempts (NBV, oracle) or viewpoint evaluations (frontier)
// per simulated second, at each kind's default rate. Each choice is scored by
//   true gain  the observable voxels not yet measured that the camera sees from the pose at the end
//              of its motion, from the ground truth (trueViewGain: what the view truly adds)
//   cost       the duration of its timed trajectory [s]
//   gain / s   their ratio per choice
//   agreement  the share of pauses where its target lies within 1 m and 45 deg of yaw of the
//              oracle's target
// A variant that finds nothing worth a visit turns in place (recovery): it scores the true gain of
// the turned view at the cost of the turn, as a mission would fly it.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "notebook.h"
#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/experiments/plan_once.h"
#include "scx/experiments/run_folder.h"
#include "scx/learning/recording.h"

using namespace scx::notebook;
namespace ex = scx::experiments;

namespace {

constexpr int kStride = 1;                       // every replanning of the recording
constexpr double kAgreeDistance = 1.0;           // [m]
constexpr double kAgreeYaw = 45.0 * M_PI / 180;  // [rad]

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

// The times of the explore motions in a run's motion records.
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

struct Score {
  std::vector<double> gain, cost, ratio;
  int agree = 0;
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
  return runNotebook(
      argc, argv, "open_loop_planners", "Planners compared on identical maps (open loop)",
      [](const SweepResults& r, Notebook& nb) {
        std::map<std::string, Score> scores;
        int pauses = 0, recordings = 0;
        for (const auto& run : r.runs) {
          if (run.id.find("__record__") == std::string::npos) continue;
          const std::string dir = r.dir + "/runs/" + run.id;
          const std::string recording = dir + "/recording.screc";
          YAML::Node root =
              scx::core::parseYaml(scx::learning::Recording::load(recording).header().scenario, recording);
          const std::vector<double> all = replanningTimes(scx::experiments::motionRecordsPath(dir));
          std::vector<double> times, budgets;
          for (size_t k = 0; k < all.size(); k += kStride) {
            times.push_back(all[k]);
            budgets.push_back(all[k] - (k > 0 ? all[k - 1] : 0.0));
          }
          if (times.empty()) continue;
          ++recordings;
          root["mission"]["replay"] = recording;
          root["mission"]["budget_s"] = times.back();
          ex::Mission mission(ex::Scenario::fromYaml(root));
          std::vector<scx::planners::ExplorationPlannerOptions> options;
          for (const Variant& v : variants()) {
            YAML::Node variant = YAML::Clone(root);
            for (const auto& o : v.overrides) scx::core::applyOverride(variant, o);
            options.push_back(ex::Scenario::fromYaml(variant).planner);
          }
          size_t next = 0;
          ex::MissionPauses plan_at{
              times, [&](double, const scx::dynamics::MavState& flown) {
                const scx::planners::RobotState state{flown.position, flown.yaw, flown.time};
                const scx::planners::MapView view = mission.plannerView();
                scx::dynamics::Waypoint oracle;
                for (size_t i = 0; i < variants().size(); ++i) {
                  const ex::PlanOutcome out = ex::planOnce(mission, view, options[i], run.seed, state, budgets[next]);
                  Score& s = scores[variants()[i].name];
                  const double cost = out.motion ? out.motion->trajectory.endTime() - state.time : 0.0;
                  s.gain.push_back(out.true_gain);
                  s.cost.push_back(cost);
                  s.ratio.push_back(cost > 0 ? out.true_gain / cost : 0.0);
                  const scx::dynamics::Waypoint target =
                      out.motion ? out.motion->path.back() : scx::dynamics::Waypoint{state.position, state.yaw};
                  if (i == 0) oracle = target;
                  s.agree += (target.position - oracle.position).norm() <= kAgreeDistance &&
                             std::abs(scx::dynamics::angleDifference(target.yaw, oracle.yaw)) <= kAgreeYaw;
                }
                ++next;
                ++pauses;
              }};
          mission.run({}, plan_at);
        }
        nb.section("Choices on identical maps");
        const std::string which = kStride == 1 ? "every replanning" : fmt::format("every {}-th replanning", kStride);
        nb.paragraph(fmt::format("{} recordings, {} pauses ({} of each), {} variants; mean ± std over the pauses.",
                                 recordings, pauses, which, variants().size()));
        std::vector<std::vector<std::string>> rows;
        for (const Variant& v : variants()) {
          const Score& s = scores[v.name];
          rows.push_back({v.name, std::to_string(s.gain.size()), meanStd(s.gain, 0), meanStd(s.cost, 1),
                          meanStd(s.ratio, 1),
                          s.gain.empty() ? "-" : fixed(100.0 * s.agree / s.gain.size(), 0) + " %"});
        }
        nb.table({"planner", "choices", "true gain [voxels]", "cost [s]", "true gain / s", "agrees with the oracle"},
                 rows);
      });
}
