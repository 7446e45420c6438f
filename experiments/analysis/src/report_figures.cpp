#include "scx/experiments/report_figures.h"

#include <algorithm>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/experiments/group_stats.h"
#include "scx/experiments/plot.h"

namespace scx::experiments {
namespace {

std::string setWords(VoxelSet set) { return set == VoxelSet::All ? "" : " (voxels not observed)"; }

std::vector<double> scaled(std::vector<double> values, double factor) {
  for (double& v : values) v *= factor;
  return values;
}

PlotSeries curveSeries(const SweepResults& results, const std::string& group, const std::string& title, VoxelSet set,
                       const MetricInfo& metric, int color) {
  const Curve c = meanCurve(results.runsOf(group), set, metric.field);
  PlotSeries s{title, scaled(c.time, 1.0 / 60.0), scaled(c.mean, 100.0), scaled(c.std, 100.0)};
  s.color = color;
  return s;
}

// A curves figure's solid curves: its groups, or every group in the report's order.
std::vector<std::string> solidGroups(const SweepResults& results, const ReportSpec& spec, const FigureSpec& f) {
  return f.groups.empty() ? spec.ordered(results.groups) : f.groups;
}

// An at_times figure's groups along its parameter axis, by ascending parameter.
std::vector<std::pair<double, std::string>> groupsByX(const FigureSpec& f) {
  std::vector<std::pair<double, std::string>> by_x;
  for (const auto& [group, x] : f.x) by_x.push_back({x, group});
  std::sort(by_x.begin(), by_x.end());
  return by_x;
}

// The groups a figure draws: its curves (solid, then dashed) or its points along the parameter axis.
std::vector<std::string> drawnGroups(const SweepResults& results, const ReportSpec& spec, const FigureSpec& f) {
  std::vector<std::string> out;
  if (f.kind == FigureSpec::Kind::AtTimes) {
    for (const auto& [x, group] : groupsByX(f)) out.push_back(group);
    return out;
  }
  out = solidGroups(results, spec, f);
  out.insert(out.end(), f.dashed.begin(), f.dashed.end());
  return out;
}

// "15 runs each", or "A 15, B 14" where the groups differ.
std::string runCounts(const SweepResults& results, const ReportSpec& spec, const FigureSpec& f) {
  const std::vector<std::string> groups = drawnGroups(results, spec, f);
  std::string each;
  bool same = true;
  for (const auto& g : groups) {
    const size_t n = results.runsOf(g).size();
    same = same && n == results.runsOf(groups.front()).size();
    each += (each.empty() ? "" : ", ") + spec.label(g) + " " + std::to_string(n);
  }
  return same && !groups.empty() ? fmt::format("{} runs each", results.runsOf(groups.front()).size()) : each;
}

std::vector<std::string> curves(const SweepResults& results, const ReportSpec& spec, const FigureSpec& f,
                                const std::string& out_dir) {
  const std::vector<std::string> groups = solidGroups(results, spec, f);
  const std::string counts = runCounts(results, spec, f);
  std::vector<std::string> pngs;
  for (const auto& name : f.metrics) {
    const MetricInfo& metric = metricInfo(name, f.path);
    std::vector<PlotSeries> series;
    for (size_t i = 0; i < groups.size(); ++i)
      series.push_back(curveSeries(results, groups[i], spec.label(groups[i]), f.set, metric, static_cast<int>(i) + 1));
    for (size_t i = 0; i < f.dashed.size(); ++i) {
      series.push_back(
          curveSeries(results, f.dashed[i], spec.label(f.dashed[i]), f.set, metric, static_cast<int>(i) + 1));
      series.back().dash = Dash::Dashed;
    }
    PlotOptions options;
    options.title =
        (f.title.empty() ? metric.description + " " + metric.name + setWords(f.set) : f.title) + " (" + counts + ")";
    options.y_label = metric.description + " " + metric.name + " [%]";
    options.y_max = 100;
    if (!f.secondary.empty()) {
      const MetricInfo& secondary = metricInfo(f.secondary, f.path);
      for (size_t i = 0; i < groups.size(); ++i) {
        series.push_back(curveSeries(results, groups[i], spec.label(groups[i]) + " " + secondary.name, f.set, secondary,
                                     static_cast<int>(i) + 1));
        series.back().y_std.clear();  // a band on each axis would hide the curves
        series.back().dash = Dash::Dotted;
        series.back().right_axis = true;
      }
      options.y2_label = secondary.description + " " + secondary.name + " [%] (dotted)";
      options.y2_max = 100;
    }
    const std::string png = f.name + "_" + metric.name + ".png";
    plotLines(out_dir + "/" + f.name + "_" + metric.name, series, options);
    pngs.push_back(png);
  }
  return pngs;
}

std::vector<std::string> atTimes(const SweepResults& results, const ReportSpec& spec, const FigureSpec& f,
                                 const std::string& out_dir, std::vector<std::string>& notes) {
  const std::vector<std::pair<double, std::string>> by_x = groupsByX(f);
  const std::string counts = runCounts(results, spec, f);
  std::vector<std::string> pngs;
  for (const double time : f.times) {
    // A time beyond a run's evaluations (a short version of the study) gives no figure, and a note.
    std::string short_run;
    for (const auto& [x, group] : by_x)
      for (const RunResult* r : results.runsOf(group))
        if (short_run.empty() && !r->metrics.empty() && r->metrics.back().time < time - 1e-9)
          short_run = fmt::format("{} (evaluated to {:g} s)", r->id, r->metrics.back().time);
    if (!short_run.empty()) {
      notes.push_back(fmt::format("{}.times: no figure at t = {:g} s, beyond run {}", f.path, time, short_run));
      continue;
    }
    std::vector<PlotSeries> series;
    for (const auto& name : f.metrics) {
      const MetricInfo& metric = metricInfo(name, f.path);
      PlotSeries s;
      s.title = metric.name;
      s.points = true;
      for (const auto& [x, group] : by_x) {
        std::vector<double> values;
        for (const RunResult* r : results.runsOf(group)) {
          try {
            values.push_back(100.0 * valueAt(*r, f.set, metric.field, time));
          } catch (const Error& e) {
            throw Error(f.path + ".times: " + e.what());
          }
        }
        const MeanStd m = meanStd(values);
        s.x.push_back(x);
        s.y.push_back(m.mean);
        s.y_std.push_back(m.std);
      }
      series.push_back(s);
    }
    PlotOptions options;
    options.title = (f.title.empty() ? "metrics" : f.title) + fmt::format(" at t = {:g} min", time / 60.0) +
                    setWords(f.set) + " (" + counts + ")";
    options.x_label = f.x_label;
    options.y_label = "[%]";
    options.y_max = 100;
    const std::string stem = fmt::format("{}_t{:g}s", f.name, time);
    plotLines(out_dir + "/" + stem, series, options);
    pngs.push_back(stem + ".png");
  }
  return pngs;
}

}  // namespace

std::vector<std::string> writeFigure(const SweepResults& results, const ReportSpec& spec, const FigureSpec& figure,
                                     const std::string& out_dir, std::vector<std::string>& notes) {
  return figure.kind == FigureSpec::Kind::Curves ? curves(results, spec, figure, out_dir)
                                                 : atTimes(results, spec, figure, out_dir, notes);
}

std::string runsCaption(const SweepResults& results, const ReportSpec& spec, const FigureSpec& figure) {
  const std::string counts = runCounts(results, spec, figure);
  const std::string voxels = figure.set == VoxelSet::All ? "" : " of the voxels the sensor did not observe";
  return figure.kind == FigureSpec::Kind::Curves
             ? "Mean (line) and ± sample standard deviation (band) over the runs of each curve, pooled over worlds and "
               "seeds: " +
                   counts + ". Time in minutes, metrics in %" + voxels + "."
             : "Mean and ± sample standard deviation over the runs of each point, pooled over worlds and seeds: " +
                   counts + ". Metrics in %" + voxels + ".";
}

}  // namespace scx::experiments
