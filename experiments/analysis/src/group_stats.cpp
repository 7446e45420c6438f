#include "scx/experiments/group_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/core/error.h"
#include "scx/experiments/metric_series.h"

namespace scx::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Evaluation times closer than this are the same time (metrics.csv keeps 3 decimals).
constexpr double kSameTime = 1e-6;

std::vector<double> timesOf(const RunResult& run) {
  std::vector<double> out;
  for (const auto& s : run.metrics) out.push_back(s.time);
  return out;
}

std::vector<double> zeroForUndefined(std::vector<double> values) {
  for (double& v : values)
    if (std::isnan(v)) v = 0.0;
  return values;
}

}  // namespace

MeanStd meanStd(const std::vector<double>& values) {
  MeanStd out;
  double sum = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) sum += v, ++out.n;
  out.mean = out.n ? sum / static_cast<double>(out.n) : kNaN;
  double squares = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) squares += (v - out.mean) * (v - out.mean);
  out.std = out.n > 1 ? std::sqrt(squares / static_cast<double>(out.n - 1)) : kNaN;
  return out;
}

std::vector<std::string> worldsOf(const Runs& runs) {
  std::vector<std::string> out;
  for (const RunResult* r : runs)
    if (std::find(out.begin(), out.end(), r->world) == out.end()) out.push_back(r->world);
  return out;
}

std::vector<unsigned long long> seedsOf(const Runs& runs) {
  std::vector<unsigned long long> out;
  for (const RunResult* r : runs) out.push_back(r->seed);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<double> seriesOf(const RunResult& run, VoxelSet set, MetricField field) {
  std::vector<double> out;
  for (const auto& s : run.metrics) out.push_back((set == VoxelSet::All ? s.all : s.unobserved).*field);
  return out;
}

TargetTime targetTime(const Runs& runs, VoxelSet set, MetricField field, double target) {
  TargetTime out;
  std::vector<double> seconds;
  for (const RunResult* r : runs) {
    const auto t = timeToReach(timesOf(*r), zeroForUndefined(seriesOf(*r, set, field)), target);
    seconds.push_back(t ? *t : r->budget_s);
    out.reached += t ? 1 : 0;
  }
  out.runs = runs.size();
  out.seconds = meanStd(seconds);
  return out;
}

MeanStd expectedValue(const Runs& runs, VoxelSet set, MetricField field) {
  std::vector<double> values;
  for (const RunResult* r : runs)
    values.push_back(expectedPerformance(timesOf(*r), zeroForUndefined(seriesOf(*r, set, field))));
  return meanStd(values);
}

MeanStd finalValue(const Runs& runs, VoxelSet set, MetricField field) {
  std::vector<double> values;
  for (const RunResult* r : runs) values.push_back(seriesOf(*r, set, field).back());
  return meanStd(values);
}

double speedUp(double baseline_time, double method_time) { return baseline_time / method_time - 1.0; }

double valueAt(const RunResult& run, VoxelSet set, MetricField field, double time) {
  const std::vector<double> t = timesOf(run);
  const std::vector<double> v = seriesOf(run, set, field);
  if (time < t.front() - kSameTime || time > t.back() + kSameTime)
    throw Error(fmt::format("run {}: t = {:g} s is outside its evaluations ({:g} to {:g} s)", run.id, time, t.front(),
                            t.back()));
  const size_t hi = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), time - kSameTime) - t.begin());
  if (std::abs(t[hi] - time) <= kSameTime) return v[hi];
  const double w = (time - t[hi - 1]) / (t[hi] - t[hi - 1]);
  return (1.0 - w) * v[hi - 1] + w * v[hi];
}

std::vector<double> commonTimes(const Runs& runs) {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (const RunResult* r : runs) {
    lo = std::max(lo, r->metrics.front().time);
    hi = std::min(hi, r->metrics.back().time);
  }
  std::vector<double> out;
  for (const RunResult* r : runs)
    for (const auto& s : r->metrics)
      if (s.time >= lo - kSameTime && s.time <= hi + kSameTime) out.push_back(s.time);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return b - a <= kSameTime; }), out.end());
  return out;
}

std::string commonTimesNote(const std::string& group, const Runs& runs) {
  const std::vector<double> common = commonTimes(runs);
  auto same = [](double a, double b) { return std::abs(a - b) <= kSameTime; };
  const RunResult* shortest = runs.front();
  const RunResult* longest = runs.front();
  bool interpolated = false;
  for (const RunResult* r : runs) {
    if (r->metrics.back().time < shortest->metrics.back().time) shortest = r;
    if (r->metrics.back().time > longest->metrics.back().time) longest = r;
    std::vector<double> own;  // the run's times on the curves' span
    for (const double t : timesOf(*r))
      if (t >= common.front() - kSameTime && t <= common.back() + kSameTime) own.push_back(t);
    interpolated =
        interpolated || own.size() != common.size() || !std::equal(own.begin(), own.end(), common.begin(), same);
  }
  std::vector<std::string> parts;
  if (interpolated)
    parts.push_back(fmt::format("its runs are evaluated at different times, interpolated linearly onto {} common times",
                                common.size()));
  if (longest->metrics.back().time > common.back() + kSameTime)
    parts.push_back(fmt::format("its curves end at {:g} s, where run {} ends (run {} goes on to {:g} s)", common.back(),
                                shortest->id, longest->id, longest->metrics.back().time));
  return parts.empty() ? "" : fmt::format("group {}: {}", group, fmt::join(parts, "; "));
}

Curve meanCurve(const Runs& runs, VoxelSet set, MetricField field) {
  Curve out;
  out.time = commonTimes(runs);
  for (const double t : out.time) {
    std::vector<double> values;
    for (const RunResult* r : runs) values.push_back(valueAt(*r, set, field, t));
    const MeanStd m = meanStd(values);
    out.mean.push_back(m.mean);
    out.std.push_back(m.std);
  }
  return out;
}

}  // namespace scx::experiments
