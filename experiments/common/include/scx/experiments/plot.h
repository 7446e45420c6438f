#pragma once
// Line plots through gnuplot (PNG): the data and the script are written beside the picture, so a
// figure can be restyled without rerunning anything.
#include <string>
#include <vector>

namespace scx::experiments {

enum class Dash { Solid, Dashed, Dotted };

struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> y_std;  // optional: a shaded band (or error bars) of +- one standard deviation
  // Styles, for figures that pair series (the paper's network solid, oracle dashed, same colour):
  int color = 0;  // gnuplot line colour index from 1; 0: the series' position
  Dash dash = Dash::Solid;
  bool right_axis = false;  // on the second y axis (PlotOptions::y2_label)
  bool points = false;      // points with error bars instead of a line with a band
};

struct PlotOptions {
  std::string title;
  std::string x_label = "time [min]";
  std::string y_label;
  double y_min = 0.0;
  double y_max = 1.0;
  std::string y2_label{};  // the right axis, for series with right_axis (range [y2_min, y2_max])
  double y2_min = 0.0;
  double y2_max = 1.0;
};

// Writes <stem>.dat, <stem>.gp and <stem>.png; throws scx::Error when gnuplot fails or is missing.
// A NaN y is undefined for gnuplot: lines break there instead of dropping to 0.
void plotLines(const std::string& stem, const std::vector<PlotSeries>& series, const PlotOptions& options);

// For other figures: a gnuplot string literal, and running <stem>.gp in its own folder (scx::Error
// naming the figure when gnuplot fails or is missing).
std::string gnuplotQuoted(const std::string& s);
void runGnuplot(const std::string& stem);

}  // namespace scx::experiments
