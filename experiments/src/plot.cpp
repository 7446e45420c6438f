#include "scx/experiments/plot.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::experiments {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void plotLines(const std::string& stem, const std::vector<PlotSeries>& series, const PlotOptions& options) {
  // One data block per series (separated by two blank lines, gnuplot's "index").
  std::ostringstream data;
  for (const auto& s : series) {
    if (s.x.size() != s.y.size() || (!s.y_std.empty() && s.y_std.size() != s.y.size()))
      throw Error("plot " + stem + ": series '" + s.title + "' has mismatched lengths");
    data << "# " << s.title << "\n";
    for (size_t i = 0; i < s.x.size(); ++i) {
      const double sd = s.y_std.empty() ? 0.0 : s.y_std[i];
      data << fmt::format("{} {} {}\n", s.x[i], std::isnan(s.y[i]) ? 0.0 : s.y[i], std::isnan(sd) ? 0.0 : sd);
    }
    data << "\n\n";
  }
  core::writeTextAtomic(stem + ".dat", data.str());

  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600 enhanced font 'sans,11'\n"
     << "set output " << quoted(stem + ".png") << "\n"
     << "set title " << quoted(options.title) << "\n"
     << "set xlabel " << quoted(options.x_label) << "\nset ylabel " << quoted(options.y_label) << "\n"
     << fmt::format("set yrange [{}:{}]\n", options.y_min, options.y_max)
     << "set grid\nset key bottom right\nset style fill transparent solid 0.2 noborder\nplot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string file = quoted(stem + ".dat");
    if (i) gp << ", ";
    if (!series[i].y_std.empty())
      gp << file << " index " << i << " using 1:($2-$3):($2+$3) with filledcurves lc " << i + 1 << " notitle, ";
    gp << file << " index " << i << " using 1:2 with lines lw 2 lc " << i + 1 << " title " << quoted(series[i].title);
  }
  gp << "\n";
  core::writeTextAtomic(stem + ".gp", gp.str());
  const std::string command = "gnuplot " + quoted(stem + ".gp") + " 2>/dev/null";
  if (std::system(command.c_str()) != 0)
    throw Error("plot " + stem + ".png: gnuplot failed (is gnuplot-nox installed? scripts/install-deps.sh installs it)");
}

}  // namespace scx::experiments
