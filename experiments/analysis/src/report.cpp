#include "scx/experiments/report.h"

#include <regex>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/group_stats.h"
#include "scx/experiments/report_figures.h"
#include "scx/experiments/report_tables.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {
namespace {

std::string defaultTitle(TableSpec::Kind kind) {
  switch (kind) {
    case TableSpec::Kind::Planning:
      return "Planning performance";
    case TableSpec::Kind::MapTypes:
      return "Mapping performance";
    case TableSpec::Kind::Gains:
      return "Information gains";
    case TableSpec::Kind::Ablation:
      return "Ablation";
    case TableSpec::Kind::Flight:
      return "Flight";
    case TableSpec::Kind::Safety:
      return "Safety";
  }
  return "";
}

// The sweep's report section, checked against the groups that have runs (or, skipping missing runs,
// without the groups that have none, noted); errors name sweep.json.
ReportSpec reportSpec(const SweepResults& results, bool skip_missing, std::vector<std::string>& notes) {
  const std::string where = results.dir + "/sweep.json: ";
  try {
    ReportSpec spec = readReportSpec(results.report, "report");
    if (skip_missing) spec = withoutMissingGroups(std::move(spec), results.groups, notes);
    checkReportGroups(spec, results.groups);
    return spec;
  } catch (const Error& e) {
    throw Error(where + e.what());
  }
}

std::string overview(const SweepResults& results, const ReportOptions& options) {
  Runs runs;
  for (const auto& r : results.runs) runs.push_back(&r);
  std::string out = fmt::format(
      "Sweep `{}` (`{}`): {} runs in {} groups; a group is a scenario and variant, "
      "pooled over its worlds and seeds.\n\n",
      results.name, results.dir, results.runs.size(), results.groups.size());
  if (!results.file.empty()) out += "- sweep file: `" + results.file + "`\n";
  out += "- sweep: " +
         (results.command.empty() ? std::string("command not recorded in sweep.json") : "`" + results.command + "`") +
         "\n";
  if (!options.command.empty()) out += "- report: `" + options.command + "`\n";
  out += "- worlds: " + fmt::format("{}", fmt::join(worldsOf(runs), ", ")) + "\n";
  out += "- seeds: " + fmt::format("{}", fmt::join(seedsOf(runs), ", ")) + "\n\n";
  return out;
}

}  // namespace

ReportOutcome writeReport(const std::string& in_dir, const std::string& out_dir, const ReportOptions& options) {
  const SweepResults results = loadSweepResults(in_dir, options.skip_missing);
  ReportOutcome outcome;
  outcome.notes = results.notes;
  const ReportSpec spec = reportSpec(results, options.skip_missing, outcome.notes);
  for (const auto& group : results.groups) {
    const std::string note = commonTimesNote(group, results.runsOf(group));
    if (!note.empty()) outcome.notes.push_back(note);
  }

  std::string md = "# " + (spec.title.empty() ? results.name : spec.title) + "\n\n" + overview(results, options);
  md += "## Runs\n\n" + runsMarkdown(results, spec) + "\n";
  core::makeDirectories(out_dir);
  int number = 0;
  for (const auto& table : spec.tables) {
    md += "## " + (table.title.empty() ? defaultTitle(table.kind) : table.title) + "\n\n";
    if (!table.caption.empty()) md += table.caption + "\n\n";
    std::string files;
    for (const TableText& t : tableTexts(results, spec, table)) {
      const std::string name = fmt::format("table{}", ++number);
      core::writeTextAtomic(out_dir + "/" + name + ".csv", t.csv);
      core::writeTextAtomic(out_dir + "/" + name + ".tex", t.latex);
      md += (files.empty() ? "" : "\n") + t.markdown;
      files += (files.empty() ? "" : ", ") + fmt::format("[{0}.csv]({0}.csv), [{0}.tex]({0}.tex)", name);
    }
    md += "\nAs files: " + files + ".\n\n";
  }
  for (const auto& figure : spec.figures) {
    md += "## Figure " + figure.name + "\n\n";
    if (!figure.caption.empty()) md += figure.caption + "\n\n";
    for (const auto& png : writeFigure(results, spec, figure, out_dir, outcome.notes)) {
      md += "![" + png + "](" + png + ")\n";
      outcome.figures.push_back(out_dir + "/" + png);
    }
    md += "\n" + runsCaption(results, spec, figure) + "\n\n";
  }
  if (!outcome.notes.empty()) {
    md += "## Notes\n\n";
    for (const auto& note : outcome.notes) md += "- " + note + "\n";
  }
  outcome.markdown = out_dir + "/report.md";
  core::writeTextAtomic(outcome.markdown, md);
  return outcome;
}

std::string withLinksUnder(const std::string& markdown, const std::string& folder) {
  // The report links its own files only, by bare name: "](table1.csv)", "](full_C.png)".
  static const std::regex bare_link(R"(\]\(([^/:()#\s]+)\))");
  return std::regex_replace(markdown, bare_link, "](" + folder + "/$1)");
}

}  // namespace scx::experiments
