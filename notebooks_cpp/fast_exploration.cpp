// # Fast exploration: the FUEL-class frontier planner against the NBV systems
//
// Question: does a frontier planner that never stops (FUEL's incremental frontier clusters,
// viewpoints on rings, cached costs and an open ATSP tour, minimum-time trajectories flown while
// the next one is planned) explore faster than the paper's NBV systems, rest-to-rest and continuous,
// on the same maps, collision modes and dynamic limits (v_max 1 m/s, a_max 1 m/s^2, yaw 90 deg/s)?
//
// In the field it does: FUEL (Zhou et al., RA-L 2021) explores 3-8 times faster than classic
// frontier exploration and NBVP at about 0.8 of v_max. This notebook holds scx's frontier planner
// (frontier_tsdf.yaml, frontier_sc.yaml) to that: on the paper-scale flats (p0-p2, 900 s) its mean
// paired T_M80 ratio to Active3D + TSDF at most 0.6, shorter in at least 12 of 15 pairs and below 1
// against Active3D + TSDF in continuous flight, an exploring speed of at least 0.85 m/s, every run
// reaching C and M = 80 %, no stall and no collision, a plan stage of at most 15 ms per simulated
// second; on the default worlds (w0-w2, 300 s) M = 80 % sooner than Active3D + TSDF by the verdict
// rule, no stall, no collision. One sweep at one commit, fast_exploration.yaml.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "notebook.h"

#include "scx/experiments/group_stats.h"

using namespace scx;
using namespace scx::notebook;
using experiments::MapMetrics;
using experiments::RunResult;

namespace {

const std::string kFrontier = "frontier_tsdf/base", kFrontierSc = "frontier_sc/base", kTsdf = "active3d_tsdf/base",
                  kTsdfContinuous = "active3d_tsdf_continuous/base", kOurs = "sc_explorer/base",
                  kOursContinuous = "sc_explorer_continuous/base";
const std::vector<std::string> kSystems = {kFrontier, kFrontierSc, kTsdf, kTsdfContinuous, kOurs, kOursContinuous};

// The targets the frontier planner is held to.
constexpr double kMaxRatio = 0.6;            // mean paired T_M80 ratio to Active3D + TSDF, paper scale
constexpr size_t kMinShorterPairs = 12;      // of 15
constexpr double kMinExploringSpeed = 0.85;  // [m/s]
constexpr double kMaxPlanMsPerS = 15.0;

// The runs on the worlds whose names start with `prefix` (p: paper scale, w: the default worlds).
SweepResults onWorlds(const SweepResults& r, const std::string& prefix) {
  SweepResults out = r;
  out.runs.erase(std::remove_if(out.runs.begin(), out.runs.end(),
                                [&](const RunResult& run) { return run.world.rfind(prefix, 0) != 0; }),
                 out.runs.end());
  return out;
}

std::string labelOf(const std::string& group) {
  if (group == kFrontier) return "Frontier + TSDF";
  if (group == kFrontierSc) return "Frontier + SC map";
  if (group == kTsdf) return "Active3D + TSDF";
  if (group == kTsdfContinuous) return "Active3D + TSDF continuous";
  if (group == kOurs) return "SC-Explorer";
  if (group == kOursContinuous) return "SC-Explorer continuous";
  return group;
}

// Mean and std of T_M80(group) / T_M80(baseline) over the pairs, and how many pairs are shorter.
struct Ratio {
  experiments::MeanStd ratio;
  size_t pairs = 0, shorter = 0;
  std::string text() const {
    return plusMinus(ratio, 1.0, 2) + " (" + std::to_string(shorter) + " of " + std::to_string(pairs) +
           " pairs shorter)";
  }
};
Ratio ratioTo(const SweepResults& r, const std::string& baseline, const std::string& group) {
  const std::vector<double> ratios = perPair(r, baseline, group, [](const RunResult& b, const RunResult& g) {
    return timeTo(g, &MapMetrics::M, 0.8) / timeTo(b, &MapMetrics::M, 0.8);
  });
  Ratio out{experiments::meanStd(ratios), ratios.size(), 0};
  for (double q : ratios) out.shorter += q < 1.0;
  return out;
}

// Counts over a group's runs: those that reached C and M = 80 %, stalled, collided; mean speed and plan cost.
struct Conduct {
  size_t runs = 0, reached = 0, stalled = 0, collided = 0;
  experiments::MeanStd exploring_speed, plan_ms_per_s;
  std::string text() const {
    return std::to_string(reached) + " of " + std::to_string(runs) + " runs reach C and M = 80 %, " +
           std::to_string(stalled) + " stall, " + std::to_string(collided) + " collide; exploring speed " +
           plusMinus(exploring_speed, 1.0, 2) + " m/s; plan stage " + plusMinus(plan_ms_per_s, 1.0, 1) +
           " ms per simulated second";
  }
};
Conduct conductOf(const SweepResults& r, const std::string& group) {
  Conduct c;
  std::vector<double> speeds, plans;
  for (const RunResult* run : r.runsOf(group)) {
    ++c.runs;
    const bool reached =
        timeTo(*run, &MapMetrics::C, 0.8) < run->budget_s && timeTo(*run, &MapMetrics::M, 0.8) < run->budget_s;
    c.reached += reached;
    c.collided += run->collided;
    c.stalled += run->flight && run->flight->stalls > 0;
    if (run->flight) speeds.push_back(run->flight->exploring_speed_mps);
    plans.push_back(run->plan_ms_per_s);
  }
  c.exploring_speed = experiments::meanStd(speeds);
  c.plan_ms_per_s = experiments::meanStd(plans);
  return c;
}

// Holds when every part holds; partly when the planner is at least faster than the baseline.
Verdict targetVerdict(bool all_met, bool faster) {
  return all_met ? Verdict::Holds : faster ? Verdict::Partly : Verdict::DoesNotHold;
}

void paperScaleClaims(const SweepResults& all, Notebook& nb) {
  const SweepResults r = onWorlds(all, "p");
  if (!hasRuns(r, {kFrontier, kTsdf, kTsdfContinuous})) return;
  const Ratio rest = ratioTo(r, kTsdf, kFrontier), continuous = ratioTo(r, kTsdfContinuous, kFrontier);
  const bool faster = rest.ratio.mean < 1.0 && continuous.ratio.mean < 1.0;
  nb.claim(
      {"frontier_faster_paper_scale",
       "A FUEL-class frontier planner explores several times faster than NBV planners (FUEL, RA-L 2021: 3-8x); "
       "scx's target on the paper-scale flats: mean paired T_M80 ratio of Frontier + TSDF to Active3D + TSDF at "
       "most 0.6, shorter in at least 12 of 15 pairs, and below 1 against Active3D + TSDF continuous",
       "T_M80 ratio of Frontier + TSDF to Active3D + TSDF " + rest.text() + ", to Active3D + TSDF continuous " +
           continuous.text(),
       targetVerdict(rest.ratio.mean <= kMaxRatio && rest.shorter >= kMinShorterPairs && continuous.ratio.mean < 1.0,
                     faster),
       "T_M80 " + minutesTo(r, kFrontier, &MapMetrics::M, 0.8) + " min against " +
           minutesTo(r, kTsdf, &MapMetrics::M, 0.8) + " (Active3D + TSDF) and " +
           minutesTo(r, kTsdfContinuous, &MapMetrics::M, 0.8) +
           " min (continuous); until M = 80 % Frontier + TSDF flies " + flightUntilM80(r, kFrontier).text() +
           ", Active3D + TSDF " + flightUntilM80(r, kTsdf).text() + ": " +
           pathOrSpeed(flightUntilM80(r, kFrontier), flightUntilM80(r, kTsdf)) + "."});
  const Conduct c = conductOf(r, kFrontier);
  nb.claim(
      {"frontier_flies_fast_and_safe",
       "FUEL flies at about 0.8 of v_max without stopping; scx's target on the paper-scale flats: an exploring speed "
       "of at least 0.85 m/s, every run reaching C and M = 80 %, no stall (30 s with M growing under 0.1 point "
       "before T_M80), no collision, a plan stage of at most 15 ms per simulated second",
       "Frontier + TSDF: " + c.text(),
       targetVerdict(c.exploring_speed.mean >= kMinExploringSpeed && c.reached == c.runs && c.stalled == 0 &&
                         c.collided == 0 && c.plan_ms_per_s.mean <= kMaxPlanMsPerS,
                     c.collided == 0 && c.reached == c.runs),
       "Frontier + SC map: " + conductOf(r, kFrontierSc).text() + "; Active3D + TSDF: " + conductOf(r, kTsdf).text() +
           "."});
}

void defaultWorldClaims(const SweepResults& all, Notebook& nb) {
  const SweepResults r = onWorlds(all, "w");
  if (!hasRuns(r, {kFrontier, kTsdf})) return;
  const PairedSpeedUp up = pairedSpeedUp(r, kTsdf, kFrontier, &MapMetrics::M, 0.8);
  const Conduct c = conductOf(r, kFrontier);
  const Verdict sooner = directionVerdict(up.speed_up, +1);
  nb.claim({"frontier_faster_default_worlds",
            "On the default worlds the frontier planner measures M = 80 % sooner than Active3D + TSDF (the verdict "
            "rule), without stalls or collisions",
            "paired T_M80 speed-up of Frontier + TSDF over Active3D + TSDF " + describe(up) + "; " + c.text(),
            c.stalled == 0 && c.collided == 0 ? sooner : allOf({sooner, Verdict::Partly}),
            "T_M80 " + minutesTo(r, kFrontier, &MapMetrics::M, 0.8) + " min against " +
                minutesTo(r, kTsdf, &MapMetrics::M, 0.8) + " min; Frontier + SC map " +
                minutesTo(r, kFrontierSc, &MapMetrics::M, 0.8) + " min."});
}

// Per world set, each system's times, flight and conduct.
void systemsTable(const SweepResults& all, Notebook& nb, const std::string& prefix, const std::string& title) {
  const SweepResults r = onWorlds(all, prefix);
  std::vector<std::vector<std::string>> rows;
  for (const std::string& g : kSystems) {
    if (!hasRuns(r, {g})) continue;
    const Conduct c = conductOf(r, g);
    rows.push_back({labelOf(g), minutesTo(r, g, &MapMetrics::C, 0.8), minutesTo(r, g, &MapMetrics::M, 0.8),
                    flightUntilM80(r, g).text(), std::to_string(c.stalled) + "/" + std::to_string(c.runs),
                    std::to_string(c.collided) + "/" + std::to_string(c.runs), plusMinus(c.plan_ms_per_s, 1.0, 1)});
  }
  if (rows.empty()) return;
  nb.section(title);
  nb.table({"system", "T_C80 [min]", "T_M80 [min]", "until M = 80 %", "runs that stall", "collisions", "plan [ms/s]"},
           rows);
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "fast_exploration", "Fast exploration: the FUEL-class frontier planner",
      [](const SweepResults& r, Notebook& nb) {
        paperScaleClaims(r, nb);
        defaultWorldClaims(r, nb);
        systemsTable(r, nb, "p", "The paper-scale flats (p0-p2, 900 s)");
        systemsTable(r, nb, "w", "The default worlds (w0-w2, 300 s)");
        nb.paragraph(
            "`*`: not every run reached the target; such runs count at the budget. Tuning runs (worlds no "
            "comparison uses): experiments/sweeps/fast_exploration_tuning.yaml.");
      });
}
