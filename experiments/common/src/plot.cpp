#include "scx/experiments/plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/child_process.h"

namespace scx::experiments {
namespace {

std::string value(double v) { return std::isnan(v) ? "NaN" : fmt::format("{}", v); }

// The gnuplot plot clauses of series i (its data block is `index i`).
std::string clauses(const PlotSeries& s, size_t i, const std::string& file) {
  const int color = s.color > 0 ? s.color : static_cast<int>(i) + 1;
  const int dash = s.dash == Dash::Dashed ? 2 : s.dash == Dash::Dotted ? 3 : 1;
  const std::string axes = s.right_axis ? " axes x1y2" : "";
  const std::string data = fmt::format("{} index {}", file, i);
  const std::string title = " title " + gnuplotQuoted(s.title) + " noenhanced";  // names, not markup
  if (s.points)
    return fmt::format(
        "{} using 1:2:(valid(3) ? $3 : 0) with yerrorbars pt 7 lc {}{}{}, "  // one run: no bar
        "{} using 1:2 with lines dt {} lc {}{} notitle",
        data, color, axes, title, data, dash, color, axes);
  std::string out;
  if (!s.y_std.empty())
    out = fmt::format("{} using 1:($2-$3):($2+$3) with filledcurves lc {}{} notitle, ", data, color, axes);
  return out + fmt::format("{} using 1:2 with lines lw 2 dt {} lc {}{}{}", data, dash, color, axes, title);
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
      data << value(s.x[i]) << " " << value(s.y[i]) << " " << value(sd) << "\n";
    }
    data << "\n\n";
  }
  core::writeTextAtomic(stem + ".dat", data.str());

  // The script names its files relative to itself and runs in its own folder (the folder moves
  // with it); it draws the PNG, then the same plot as PDF.
  const std::string name = std::filesystem::path(stem).filename().string();
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600 enhanced font 'sans,11'\n"
     << "set output " << gnuplotQuoted(name + ".png") << "\n"
     << "set title " << gnuplotQuoted(options.title) << "\n"
     << "set xlabel " << gnuplotQuoted(options.x_label) << "\nset ylabel " << gnuplotQuoted(options.y_label) << "\n"
     << fmt::format("set yrange [{}:{}]\n", options.y_min, options.y_max);
  if (!options.y2_label.empty())
    gp << "set y2label " << gnuplotQuoted(options.y2_label) << "\n"
       << fmt::format("set y2range [{}:{}]\nset ytics nomirror\nset y2tics\n", options.y2_min, options.y2_max);
  if (std::any_of(series.begin(), series.end(), [](const PlotSeries& s) { return s.points; }))
    gp << "set offsets graph 0.05, graph 0.05, 0, 0\n";  // error bars clear of the frame
  gp << "set grid\nset key bottom right\nset style fill transparent solid 0.2 noborder\nplot ";
  for (size_t i = 0; i < series.size(); ++i)
    gp << (i ? ", " : "") << clauses(series[i], i, gnuplotQuoted(name + ".dat"));
  gp << "\nset terminal pdfcairo size 6in,4in enhanced font 'sans,9'\nset output " << gnuplotQuoted(name + ".pdf")
     << "\nreplot\nset output\n";
  core::writeTextAtomic(stem + ".gp", gp.str());
  runGnuplot(stem);
}

std::string gnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void runGnuplot(const std::string& stem) {
  const std::filesystem::path path(stem);
  const std::string name = path.filename().string();
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  // No shell between us and gnuplot: a path may hold any character.
  const CommandOutput gnuplot = runCommand({"gnuplot", "-e", "cd " + gnuplotQuoted(dir), name + ".gp"});
  if (gnuplot.exit_code < 0)
    throw Error("plot " + stem +
                ".png: cannot run gnuplot (is gnuplot-nox installed? scripts/install-deps.sh installs it)");
  if (gnuplot.exit_code != 0)
    throw Error("plot " + stem + ".png: gnuplot failed: " + gnuplot.output.substr(0, gnuplot.output.find('\n')));
}

}  // namespace scx::experiments
