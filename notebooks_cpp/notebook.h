#pragma once
// What every literate study in notebooks_cpp/ shares. A notebook is one question of the paper's
// Sec. VI: it runs (or reads) its sweep, experiments/sweeps/<study>.yaml, computes the answer from
// the runs, and writes REPORT_DIR/notebook.md (its text, then the tables and figures of
// `scx report`, written beside it). Its comments carry the narrative; its code is the analysis.
//
//   build/bin/notebook_<study> [--run [--jobs N] [--worlds A,B] [--seeds 0,1] [--smoke]] [--skip-missing]
//                              --in SWEEP_DIR [--also SWEEP_DIR ...] --out REPORT_DIR
// --run runs the sweep into SWEEP_DIR first (resumable; --worlds/--seeds a part of it; --smoke: its
// first world and seed with 10-second missions in a small world, as the test suite does). --also
// reads the runs of further finished sweeps beside it (their groups must differ from the first's;
// their reports are appended too). Run from the repository root. The report opens with the commit
// that made the runs and the notebook's claims (claim.h), also written to REPORT_DIR/claims.json.
#include <functional>
#include <string>
#include <vector>

#include "claim.h"
#include "scx/experiments/group_stats.h"
#include "scx/experiments/run_results.h"

namespace scx::notebook {

using experiments::MetricField;
using experiments::SweepResults;
using experiments::VoxelSet;

struct Args {
  std::string in, out;
  std::vector<std::string> also;  // further sweep outputs read beside `in`
  bool run = false, smoke = false, skip_missing = false;
  int jobs = 1;
  std::vector<std::string> worlds;        // --run: only these of the sweep's worlds
  std::vector<unsigned long long> seeds;  // --run: only these seeds
};

// Markdown built up by a notebook.
class Notebook {
 public:
  void section(const std::string& title);
  void paragraph(const std::string& text);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // A finding of the paper and scx's answer: listed before the sections (scx::Error on a repeated id).
  void claim(const Claim& claim);
  const std::string& markdown() const { return md_; }
  const std::vector<Claim>& claims() const { return claims_; }

 private:
  std::string md_;
  std::vector<Claim> claims_;
};

// "12.3" with `digits` decimals, "-" for NaN.
std::string fixed(double value, int digits = 1);
// The group's mean time to `target` of a metric over all voxels, in minutes to two decimals (the
// evaluation grid is a sixth of a minute), with the paper's `*`
// when not every run reached it (those count at the budget).
std::string minutesTo(const SweepResults& results, const std::string& group, MetricField field, double target);
// The mean time itself [min] (unreached runs at the budget).
double meanMinutesTo(const SweepResults& results, const std::string& group, MetricField field, double target);

// Whether every one of `groups` has runs (a claim needs all of its groups; a smoke or partial sweep may lack some).
bool hasRuns(const SweepResults& results, const std::vector<std::string>& groups);

// A run's time to `target` of a metric [s], its budget where never reached, as the report counts it.
double timeTo(const experiments::RunResult& run, MetricField field, double target);
// The paper's early point of a mission: one minute, or half the budget of a shorter (smoke) run [s].
double earlyTime(const experiments::RunResult& run);
// A run's final (at its budget) and expected (eq:metric_expected) value of a metric.
double finalOf(const experiments::RunResult& run, VoxelSet set, MetricField field);
double expectedOf(const experiments::RunResult& run, VoxelSet set, MetricField field);

// f(baseline's run, group's run) for each run of `group` whose world and seed `baseline` also ran.
std::vector<double> perPair(
    const SweepResults& results, const std::string& baseline, const std::string& group,
    const std::function<double(const experiments::RunResult&, const experiments::RunResult&)>& f);
// "k of n": of the n runs of `group` paired with `baseline`'s, the k whose `value` is exactly the
// baseline run's (identical runs, where the value sums a whole curve such as E_M).
std::string pairsAlike(const SweepResults& results, const std::string& baseline, const std::string& group,
                       const std::function<double(const experiments::RunResult&)>& value);
// The mean and sample std over the pairs of a per-run value's difference, group minus baseline.
experiments::MeanStd pairedDifference(const SweepResults& results, const std::string& baseline,
                                      const std::string& group,
                                      const std::function<double(const experiments::RunResult&)>& value);

// How a group flew until M = 80 %: mean path length [m] and speed [m/s] over its runs that reached
// it, from their flight summaries (T_M80 = path / speed).
struct FlightUntilM80 {
  double path = 0, speed = 0;
  std::string text() const;  // "59 m at 0.65 m/s"
};
FlightUntilM80 flightUntilM80(const SweepResults& results, const std::string& group);
// Which of path length and speed makes the larger part of the difference in T_M80 between two
// groups: "the path length differs more (path x1.65, speed x1.03)".
std::string pathOrSpeed(const FlightUntilM80& group, const FlightUntilM80& baseline);

// SC-Explorer-style comparisons: runs of two groups paired by (world, seed). speed_up is
// T_baseline / T_group - 1 per pair (positive: the group is faster), mean and sample std over the
// pairs; `faster` counts the pairs where the group reached the target sooner.
struct PairedSpeedUp {
  experiments::MeanStd speed_up;
  size_t pairs = 0, faster = 0;
};
PairedSpeedUp pairedSpeedUp(const SweepResults& results, const std::string& baseline, const std::string& group,
                            MetricField field, double target);
// "12.3 ± 4.5" of a MeanStd times `scale`.
std::string plusMinus(const experiments::MeanStd& m, double scale, int digits);
// "+12 ± 30 % (9 of 15 pairs faster)"
std::string describe(const PairedSpeedUp& p);

// A column of a comparison with the paper: its title and how scx's figure of a group is computed.
struct Column {
  std::string title;
  std::function<std::string(const SweepResults&, const std::string& group)> ours;
};
Column timeToColumn(const std::string& title, MetricField field, double target);                   // [min], `*`
Column expectedColumn(const std::string& title, MetricField field, VoxelSet set = VoxelSet::All);  // [%]
Column finalColumn(const std::string& title, MetricField field, VoxelSet set = VoxelSet::All);     // [%]

// One row: a group of the sweep and the paper's figures for it, as printed there ("-*" included);
// none for a row of scx's own (printed n/a, and left out where the sweep did not run the group).
struct PaperRow {
  std::string label, group;
  std::vector<std::string> paper;
};
// A table with, per column, scx's figure and the paper's side by side ("scx / paper").
void compareWithPaper(Notebook& nb, const SweepResults& results, const std::vector<Column>& columns,
                      const std::vector<PaperRow>& rows);

// Parses the arguments, runs the sweep when asked, loads it, lets `analyse` write its sections,
// and writes REPORT_DIR/notebook.md with scx report's output. Returns the process exit code;
// errors are one line on stderr.
int runNotebook(int argc, char** argv, const std::string& study, const std::string& title,
                const std::function<void(const SweepResults&, Notebook&)>& analyse);

}  // namespace scx::notebook
