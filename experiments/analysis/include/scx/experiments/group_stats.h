#pragma once
// Statistics of a group's runs (its worlds x seeds pooled) as the paper reports them (Sec. V-C):
// mean and sample standard deviation, times to a target, final and expected performance,
// speed-ups, and mean curves over time.
#include <cmath>
#include <string>
#include <vector>

#include "scx/experiments/report_spec.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {

using Runs = std::vector<const RunResult*>;
using MetricField = double MapMetrics::*;

struct MeanStd {
  double mean = 0, std = 0;  // NaN without values; std is the sample one, NaN for one value
  size_t n = 0;              // finite values among the inputs
  // The standard error of the mean, std / sqrt(n); NaN where under two values leave the spread unknown.
  double standardError() const { return n < 2 || !std::isfinite(std) ? NAN : std / std::sqrt(static_cast<double>(n)); }
};
MeanStd meanStd(const std::vector<double>& values);

// The worlds (in order of appearance) and seeds (ascending) of runs.
std::vector<std::string> worldsOf(const Runs& runs);
std::vector<unsigned long long> seedsOf(const Runs& runs);

// One metric of a run over its evaluation times, NaN where undefined.
std::vector<double> seriesOf(const RunResult& run, VoxelSet set, MetricField field);

// eq:metric_time over a group: a run that never reaches the target counts at its budget, so the
// mean is a lower bound unless every run reached it (the paper's mark).
struct TargetTime {
  MeanStd seconds;
  size_t reached = 0, runs = 0;
  bool allReached() const { return reached == runs; }
};
// Like the mission's summary.json, these read an undefined value as 0.
TargetTime targetTime(const Runs& runs, VoxelSet set, MetricField field, double target);
MeanStd expectedValue(const Runs& runs, VoxelSet set, MetricField field);  // eq:metric_expected
MeanStd finalValue(const Runs& runs, VoxelSet set, MetricField field);     // F_f, at the budget

// T_baseline / T_method - 1: the paper's speed-up, and tab:ablation's dT against its reference.
double speedUp(double baseline_time, double method_time);

// A run's metric at `time` [s], linear between evaluations; scx::Error outside its evaluations.
double valueAt(const RunResult& run, VoxelSet set, MetricField field, double time);

// The times a group's curves use: every run's evaluation times within the span all runs cover.
std::vector<double> commonTimes(const Runs& runs);
// Why commonTimes is not every run's own times (interpolated, or cut short), or "" when it is.
std::string commonTimesNote(const std::string& group, const Runs& runs);

struct Curve {
  std::vector<double> time, mean, std;  // std NaN where under two runs are defined
};
// Mean and std over the runs defined at each of commonTimes (the others interpolated).
Curve meanCurve(const Runs& runs, VoxelSet set, MetricField field);

}  // namespace scx::experiments
