#pragma once
// The report's figures through gnuplot (plot.h), in the kinds of the paper's: metric curves over
// time with +-std bands (fig:full, fig:map_exp, fig:ig, fig:map_type, fig:fusion_quality,
// fig:fusion_coverage) and metrics at fixed times against a per-group parameter (fig:confidence).
#include <string>
#include <vector>

#include "scx/experiments/report_spec.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {

// Writes the PNGs of `figure` (one per metric; for at_times one per time) with their data and
// gnuplot scripts under out_dir; returns the PNG names relative to out_dir. An at_times time beyond
// some run's evaluations is skipped with a line in `notes`.
std::vector<std::string> writeFigure(const SweepResults& results, const ReportSpec& spec, const FigureSpec& figure,
                                     const std::string& out_dir, std::vector<std::string>& notes);
// The figure's statistics in words, with the number of runs behind each curve or point ("15 runs
// each" where all have the same), as the caption under it says.
std::string runsCaption(const SweepResults& results, const ReportSpec& spec, const FigureSpec& figure);

}  // namespace scx::experiments
