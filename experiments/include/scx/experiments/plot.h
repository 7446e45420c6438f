#pragma once
// Line plots through gnuplot (PNG): the data and the script are written beside the picture, so a
// figure can be restyled without rerunning anything.
#include <string>
#include <vector>

namespace scx::experiments {

struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> y_std;  // optional: a shaded band of +- one standard deviation
};

struct PlotOptions {
  std::string title;
  std::string x_label = "time [min]";
  std::string y_label;
  double y_min = 0.0;
  double y_max = 1.0;
};

// Writes <stem>.dat, <stem>.gp and <stem>.png; throws scx::Error when gnuplot fails or is missing.
void plotLines(const std::string& stem, const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace scx::experiments
