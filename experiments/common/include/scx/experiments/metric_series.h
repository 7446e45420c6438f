#pragma once
// Figures of one metric over a mission's evaluation times (pure functions of the series, no maps):
// what summary.json, the reports and the notebooks compute from metrics.csv.
#include <optional>
#include <vector>

namespace scx::experiments {

// eq:metric_time: the first evaluation time at which the metric reaches `target` (the time spent
// below it), or nothing when it never does.
std::optional<double> timeToReach(const std::vector<double>& times, const std::vector<double>& values, double target);

// A stall: a window of kStallWindowS seconds, before `until`, over which the metric grows by less
// than kStallGrowth. The count of disjoint stalls, scanning the evaluations in order (a stall's
// window runs from an evaluation to the first evaluation kStallWindowS later; the scan goes on there).
inline constexpr double kStallWindowS = 30.0;
inline constexpr double kStallGrowth = 0.001;  // 0.1 point of a share
int stallCount(const std::vector<double>& times, const std::vector<double>& values, double until);

// eq:metric_expected: the mean of the final performance F_f(T_max) over budgets T_max uniform in
// [times.front(), times.back()], with F_f interpolated linearly between evaluations (trapezoids).
double expectedPerformance(const std::vector<double>& times, const std::vector<double>& values);

}  // namespace scx::experiments
