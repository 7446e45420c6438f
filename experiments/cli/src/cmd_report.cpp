// scx report --in DIR --out REPORT_DIR [--skip-missing]
// A finished sweep as a Markdown report with the paper's tables and figures (experiments/report.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "scx/experiments/report.h"

namespace scx::experiments {
namespace {

struct ReportArgs {
  std::string in;
  std::string out;
  bool skip_missing = false;
};

void runReportCommand(const ReportArgs& args) {
  ReportOptions options;
  options.skip_missing = args.skip_missing;
  options.command = "scx report --in " + args.in + " --out " + args.out + (args.skip_missing ? " --skip-missing" : "");
  const ReportOutcome outcome = writeReport(args.in, args.out, options);
  for (const auto& note : outcome.notes) std::cerr << "note: " << note << "\n";
  std::cout << "report: wrote " << outcome.markdown << " and " << outcome.figures.size() << " figure(s) in " << args.out
            << (outcome.notes.empty() ? "" : " (" + std::to_string(outcome.notes.size()) + " note(s), listed in it)")
            << "\n";
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "tables and figures of a finished sweep, as Markdown and PNG");
  cmd->add_option("--in", args->in, "the sweep's output directory (scx sweep --out)")->required();
  cmd->add_option("--out", args->out, "report directory")->required();
  cmd->add_flag("--skip-missing", args->skip_missing, "report without the runs that are not finished (noted)");
  cmd->callback([args] { runReportCommand(*args); });
}

}  // namespace scx::experiments
