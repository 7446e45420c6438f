#include "scx/experiments/top_view.h"

#include <filesystem>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/experiments/plot.h"
#include "scx/sim/top_down_image.h"

namespace scx::experiments {

void plotTopView(const std::string& stem, const core::GroundTruthGrid& grid, const std::string& title,
                 const std::vector<Eigen::Vector2d>& path) {
  sim::writeTopDownPng(grid, stem + "_image.png", 1);
  std::ostringstream dat;
  dat << "# x [m] y [m] of the flown path\n";
  for (const auto& p : path) dat << fmt::format("{:.3f} {:.3f}\n", p.x(), p.y());
  core::writeTextAtomic(stem + ".dat", dat.str());

  const std::string name = std::filesystem::path(stem).filename().string();
  const double v = grid.voxelSize();
  const Eigen::Vector3d lo = grid.origin().cast<double>() * v;
  const Eigen::Vector3d hi = (grid.origin() + grid.dims()).cast<double>() * v;
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,800 enhanced font 'sans,11'\nset output " << gnuplotQuoted(name + ".png")
     << "\n"
     << "set title " << gnuplotQuoted(title) << " noenhanced\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
     << "set size ratio -1\nset key outside right top\nset grid front lc rgb '#999999' dt 3\n"
     << fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", lo.x(), hi.x(), lo.y(), hi.y())
     // The picture's pixel centres: the voxel columns' centres (its first row is the largest y).
     << "plot " << gnuplotQuoted(name + "_image.png")
     << fmt::format(" binary filetype=png dx={0} dy={0} origin=({1},{2}) with rgbimage notitle", v, lo.x() + 0.5 * v,
                    lo.y() + 0.5 * v);
  std::set<uint8_t> shown;
  for (const uint8_t label : sim::topDownLabels(grid)) shown.insert(label);
  for (const uint8_t label : shown) {
    if (label == 0) continue;
    const auto c = sim::topDownColor(label);
    gp << fmt::format(", keyentry with boxes fs solid fc rgb '#{:02x}{:02x}{:02x}' title '{}'", c[0], c[1], c[2],
                      core::className(label));
  }
  if (!path.empty())
    gp << ", " << gnuplotQuoted(name + ".dat") << " using 1:2 with lines lw 2 lc rgb '#1f4fd0' title 'flown path'";
  gp << ", keyentry with points pt 2 ps 2 lw 2 lc rgb '#dc1414' title 'start'\n"
     << "set terminal pdfcairo size 7in,5.6in enhanced font 'sans,9'\nset output " << gnuplotQuoted(name + ".pdf")
     << "\nreplot\nset output\n";
  core::writeTextAtomic(stem + ".gp", gp.str());
  runGnuplot(stem);
}

}  // namespace scx::experiments
