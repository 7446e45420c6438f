#pragma once
// `scx report`: a finished sweep (scx sweep's DIR) as REPORT_DIR/report.md with the tables and PNG
// figures its report section asks for (experiments/report_spec.h), or a planning table and C, M
// curves of every group without one. The report names the sweep's command, the runs per group,
// the worlds and seeds, and notes every run left out and every curve that had to be interpolated.
// Every table is also written as tableK.csv and tableK.tex (booktabs) beside report.md.
#include <string>
#include <vector>

namespace scx::experiments {

struct ReportOptions {
  bool skip_missing = false;  // report without the runs that are not finished (noted)
  std::string command;        // the command line that makes the report, recorded in it
};

struct ReportOutcome {
  std::string markdown;              // REPORT_DIR/report.md
  std::vector<std::string> figures;  // PNG paths
  std::vector<std::string> notes;
};

ReportOutcome writeReport(const std::string& in_dir, const std::string& out_dir, const ReportOptions& options);

// A report's markdown read from the folder above REPORT_DIR (a notebook appending the report of a
// further sweep written to its subfolder `folder`): each link to a file beside report.md goes
// through `folder`/.
std::string withLinksUnder(const std::string& markdown, const std::string& folder);

}  // namespace scx::experiments
