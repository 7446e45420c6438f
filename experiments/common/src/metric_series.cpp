#include "scx/experiments/metric_series.h"

#include "scx/core/error.h"

namespace scx::experiments {

std::optional<double> timeToReach(const std::vector<double>& times, const std::vector<double>& values, double target) {
  if (times.size() != values.size()) throw Error("timeToReach: times and values differ in length");
  for (size_t i = 0; i < times.size(); ++i)
    if (values[i] >= target) return times[i];
  return std::nullopt;
}

int stallCount(const std::vector<double>& times, const std::vector<double>& values, double until) {
  if (times.size() != values.size()) throw Error("stallCount: times and values differ in length");
  constexpr double kEpsilon = 1e-9;
  int stalls = 0;
  size_t i = 0;
  while (i < times.size()) {
    size_t j = i;
    while (j < times.size() && times[j] < times[i] + kStallWindowS - kEpsilon) ++j;
    if (j == times.size() || times[j] > until + kEpsilon) break;
    if (values[j] - values[i] < kStallGrowth) {
      ++stalls;
      i = j;
    } else {
      ++i;
    }
  }
  return stalls;
}

double expectedPerformance(const std::vector<double>& times, const std::vector<double>& values) {
  if (times.size() != values.size() || times.empty())
    throw Error("expectedPerformance: needs equally long, non-empty series");
  if (times.size() == 1) return values.front();
  double area = 0.0;
  for (size_t i = 1; i < times.size(); ++i) area += 0.5 * (values[i] + values[i - 1]) * (times[i] - times[i - 1]);
  return area / (times.back() - times.front());
}

}  // namespace scx::experiments
