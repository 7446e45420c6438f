#pragma once
// metrics.csv, defined once: the metrics of one evaluation (MapMetrics, over V and over the voxels the
// sensor has not observed) and the file that holds one row per evaluation time,
//   time_s,E,C,M,P,P_f,P_o,R_f,R_o,unobserved_E,...,unobserved_R_o
// time with 3 decimals, every metric with 6 ("nan": a ratio with an empty denominator). Written by
// `scx explore` at every evaluation, read by `scx report` and the notebooks. Needs no robotics
// library, so that the analysis reads runs without the maps.
#include <string>
#include <vector>

namespace scx::experiments {

struct MapMetrics {
  double E = 0, C = 0, M = 0, P = 0, P_f = 0, P_o = 0, R_f = 0, R_o = 0;
};

struct MetricsSample {
  double time = 0.0;
  MapMetrics all;         // over V
  MapMetrics unobserved;  // over the voxels of V the sensor has not observed
};

// The metrics of MapMetrics by their names in metrics.csv and summary.json, in column order.
struct MetricInfo {
  std::string name;         // "C"
  std::string description;  // "coverage"
  double MapMetrics::*field;
};
const std::vector<MetricInfo>& metricInfos();
// The metric named `name`; scx::Error "<path>: unknown metric ..." otherwise.
const MetricInfo& metricInfo(const std::string& name, const std::string& path);

// Writes the file atomically (a reader sees a whole one).
void writeMetricsCsv(const std::vector<MetricsSample>& metrics, const std::string& path);
// scx::Error "<path>[:line]: problem" for a missing column, a short row, a value that is no number,
// times out of order or no rows.
std::vector<MetricsSample> readMetricsCsv(const std::string& path);

}  // namespace scx::experiments
