#pragma once
// Markdown tables in the layouts of the paper's (Sec. VI): each cell the mean +- sample standard
// deviation over a group's runs (worlds x seeds), times in minutes, the rest in percent, the best
// number of a column in bold, and the paper's `*` where not every run reached a target.
#include <string>
#include <vector>

#include "scx/experiments/report_spec.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {

// One table three ways: as report.md shows it (with its footnote), as CSV (the unrounded numbers: per
// column its value, std and note) and as a LaTeX booktabs tabular with its footnote below.
struct TableText {
  std::string markdown, csv, latex;
};
// The tables of `table`: one, or for a planning table with a baseline also its speed-ups.
std::vector<TableText> tableTexts(const SweepResults& results, const ReportSpec& spec, const TableSpec& table);
// Their markdown, one after the other.
std::string tableMarkdown(const SweepResults& results, const ReportSpec& spec, const TableSpec& table);

// Per group: runs, worlds, seeds, collision rate (runs with a collision / runs) and how many runs
// reached C and M = 50 / 80 %.
std::string runsMarkdown(const SweepResults& results, const ReportSpec& spec);

}  // namespace scx::experiments
