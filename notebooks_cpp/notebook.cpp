#include "notebook.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/core/data_files.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/report.h"
#include "scx/experiments/sweep.h"

namespace scx::notebook {
namespace {

constexpr const char* kSmokeOverrides[] = {"mission.budget_s=10", "mission.eval_period=5", "world.generator.size=6,5"};

void runSweepOf(const Args& args, const std::string& study) {
  const std::string file = core::findDataFile("experiments/sweeps/" + study + ".yaml");
  experiments::SweepSpec spec = experiments::selectRuns(experiments::loadSweep(file), args.worlds, args.seeds);
  experiments::SweepOptions options;
  options.jobs = args.jobs;
  options.scx_binary =
      (std::filesystem::path(std::filesystem::read_symlink("/proc/self/exe")).parent_path() / "scx").string();
  options.command = "notebook_" + study + " --run --jobs " + std::to_string(args.jobs);
  if (!args.worlds.empty()) options.command += " --worlds " + fmt::format("{}", fmt::join(args.worlds, ","));
  if (!args.seeds.empty()) options.command += " --seeds " + fmt::format("{}", fmt::join(args.seeds, ","));
  options.command += std::string(args.smoke ? " --smoke" : "") + " --in " + args.in + " --out " + args.out;
  if (args.smoke) {
    spec = experiments::selectRuns(spec, {spec.runs.front().world}, {spec.runs.front().seed});
    options.extra_overrides.assign(std::begin(kSmokeOverrides), std::end(kSmokeOverrides));
  }
  const auto outcome = experiments::runSweep(spec, options, args.in);
  if (!outcome.failed.empty())
    throw Error(std::to_string(outcome.failed.size()) + " run(s) of " + file + " failed, e.g. " +
                outcome.failed.front() + " (see " + args.in + "/runs/<id>/explore.log)");
}

// Adds the runs and groups of `more` to `into`; a group in both would mix two sweeps' runs.
void mergeRuns(SweepResults& into, const SweepResults& more) {
  for (const std::string& g : more.groups)
    if (std::find(into.groups.begin(), into.groups.end(), g) != into.groups.end())
      throw Error("--also " + more.dir + ": group " + g + " is in " + into.dir + " too");
  into.runs.insert(into.runs.end(), more.runs.begin(), more.runs.end());
  into.groups.insert(into.groups.end(), more.groups.begin(), more.groups.end());
  into.notes.insert(into.notes.end(), more.notes.begin(), more.notes.end());
}

// The commits that made the runs, with the runs of each ("" where a summary does not record it).
std::map<std::string, size_t> commitCounts(const SweepResults& results) {
  std::map<std::string, size_t> count;
  for (const auto& run : results.runs) ++count[run.commit];
  return count;
}

// "made at commit X" of the runs (each with its count where they are several).
std::string commitsText(const std::map<std::string, size_t>& count) {
  std::string out;
  for (const auto& [commit, n] : count)
    out += (out.empty() ? "" : ", ") + (commit.empty() ? std::string("(not recorded)") : commit) +
           (count.size() > 1 ? " (" + std::to_string(n) + " runs)" : "");
  return out;
}

// Whether the budget covered the exploration: the runs whose coverage C still grew by a point or
// more over the last minute of their mission.
std::string budgetCheck(const SweepResults& results) {
  size_t growing = 0, checked = 0;
  std::string example;
  for (const auto& run : results.runs) {
    if (run.metrics.empty() || run.budget_s < 120.0) continue;  // a smoke run has no last minute to read
    ++checked;
    const double late = experiments::valueAt(run, VoxelSet::All, &experiments::MapMetrics::C, run.budget_s) -
                        experiments::valueAt(run, VoxelSet::All, &experiments::MapMetrics::C, run.budget_s - 60.0);
    if (late >= 0.01) {
      ++growing;
      if (example.empty()) example = fmt::format(" (e.g. {}: +{:.1f} points)", run.id, 100.0 * late);
    }
  }
  if (checked == 0) return "";
  return fmt::format(
      "Budget: in {} of {} runs the coverage C grew by under one point over the mission's last minute{}.\n",
      checked - growing, checked, growing > 0 ? example : "");
}

// The claims first: a table of the paper's claim, scx's answer and the verdict, then the evidence.
std::string claimsMarkdown(const std::vector<Claim>& claims) {
  if (claims.empty()) return "";
  std::string md = "\n## The paper's claims and scx's answers\n\n" + std::string(kVerdictRule) + "\n\n";
  md += "| | the paper | scx | verdict |\n|---|---|---|---|\n";
  for (size_t k = 0; k < claims.size(); ++k)
    md += fmt::format("| {} | {} | {} | **{}** |\n", k + 1, claims[k].paper, claims[k].scx,
                      verdictName(claims[k].verdict));
  md += "\n";
  for (size_t k = 0; k < claims.size(); ++k) md += fmt::format("{}. {}\n", k + 1, claims[k].evidence);
  return md;
}

nlohmann::json claimsJson(const std::string& study, const std::string& title, const SweepResults& results,
                          const std::map<std::string, size_t>& commit_counts, const std::string& notebook_command,
                          const std::vector<Claim>& claims) {
  std::vector<std::string> commits;
  for (const auto& [commit, n] : commit_counts) commits.push_back(commit);
  nlohmann::json out = {{"study", study},
                        {"title", title},
                        {"sweep", results.name},
                        {"runs", results.runs.size()},
                        {"commits", commits},
                        {"sweep_command", results.command},
                        {"notebook_command", notebook_command},
                        {"claims", nlohmann::json::array()}};
  for (const auto& c : claims)
    out["claims"].push_back({{"id", c.id},
                             {"paper", c.paper},
                             {"scx", c.scx},
                             {"verdict", verdictName(c.verdict)},
                             {"evidence", c.evidence}});
  return out;
}

}  // namespace

void Notebook::section(const std::string& title) { md_ += "\n## " + title + "\n\n"; }

void Notebook::paragraph(const std::string& text) { md_ += text + "\n\n"; }

void Notebook::claim(const Claim& claim) {
  for (const auto& c : claims_)
    if (c.id == claim.id) throw Error("notebook: claim '" + claim.id + "' is made twice");
  claims_.push_back(claim);
}

void Notebook::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (const auto& c : cells) out += " " + c + " |";
    return out + "\n";
  };
  md_ += line(header);
  md_ += line(std::vector<std::string>(header.size(), "---"));
  for (const auto& r : rows) md_ += line(r);
  md_ += "\n";
}

std::string fixed(double value, int digits) { return std::isnan(value) ? "-" : fmt::format("{:.{}f}", value, digits); }

bool hasRuns(const SweepResults& results, const std::vector<std::string>& groups) {
  return std::all_of(groups.begin(), groups.end(), [&](const std::string& g) { return !results.runsOf(g).empty(); });
}

double timeTo(const experiments::RunResult& run, MetricField field, double target) {
  return experiments::targetTime({&run}, VoxelSet::All, field, target).seconds.mean;
}

double earlyTime(const experiments::RunResult& run) { return std::min(60.0, run.budget_s / 2.0); }

double finalOf(const experiments::RunResult& run, VoxelSet set, MetricField field) {
  return experiments::finalValue({&run}, set, field).mean;
}

double expectedOf(const experiments::RunResult& run, VoxelSet set, MetricField field) {
  return experiments::expectedValue({&run}, set, field).mean;
}

std::vector<double> perPair(
    const SweepResults& results, const std::string& baseline, const std::string& group,
    const std::function<double(const experiments::RunResult&, const experiments::RunResult&)>& f) {
  std::map<std::pair<std::string, unsigned long long>, const experiments::RunResult*> base;
  for (const auto* run : results.runsOf(baseline)) base[{run->world, run->seed}] = run;
  std::vector<double> out;
  for (const auto* run : results.runsOf(group))
    if (const auto it = base.find({run->world, run->seed}); it != base.end()) out.push_back(f(*it->second, *run));
  return out;
}

std::string pairsAlike(const SweepResults& results, const std::string& baseline, const std::string& group,
                       const std::function<double(const experiments::RunResult&)>& value) {
  const std::vector<double> same = perPair(results, baseline, group, [&](const auto& base, const auto& run) {
    return value(base) == value(run) ? 1.0 : 0.0;
  });
  return std::to_string(static_cast<size_t>(std::count(same.begin(), same.end(), 1.0))) + " of " +
         std::to_string(same.size());
}

experiments::MeanStd pairedDifference(const SweepResults& results, const std::string& baseline,
                                      const std::string& group,
                                      const std::function<double(const experiments::RunResult&)>& value) {
  return experiments::meanStd(
      perPair(results, baseline, group, [&](const auto& base, const auto& run) { return value(run) - value(base); }));
}

PairedSpeedUp pairedSpeedUp(const SweepResults& results, const std::string& baseline, const std::string& group,
                            MetricField field, double target) {
  const std::vector<double> ups = perPair(results, baseline, group, [&](const auto& base, const auto& run) {
    return experiments::speedUp(timeTo(base, field, target), timeTo(run, field, target));
  });
  PairedSpeedUp out;
  out.speed_up = experiments::meanStd(ups);
  out.pairs = ups.size();
  out.faster = static_cast<size_t>(std::count_if(ups.begin(), ups.end(), [](double u) { return u > 0.0; }));
  return out;
}

std::string FlightUntilM80::text() const { return fixed(path, 0) + " m at " + fixed(speed, 2) + " m/s"; }

FlightUntilM80 flightUntilM80(const SweepResults& results, const std::string& group) {
  std::vector<double> path, speed;
  for (const auto* run : results.runsOf(group))
    if (run->flight && std::isfinite(run->flight->exploring_speed_mps)) {
      speed.push_back(run->flight->exploring_speed_mps);
      path.push_back(run->flight->exploring_speed_mps * timeTo(*run, &experiments::MapMetrics::M, 0.8));
    }
  return {experiments::meanStd(path).mean, experiments::meanStd(speed).mean};
}

std::string pathOrSpeed(const FlightUntilM80& group, const FlightUntilM80& baseline) {
  const double path = std::abs(std::log(group.path / baseline.path)),
               speed = std::abs(std::log(group.speed / baseline.speed));
  if (!std::isfinite(path) || !std::isfinite(speed)) return "path and speed not recorded";
  return std::string("the ") + (path >= speed ? "path length" : "speed") + " differs more (path x" +
         fixed(group.path / baseline.path, 2) + ", speed x" + fixed(group.speed / baseline.speed, 2) + ")";
}

std::string describe(const PairedSpeedUp& p) {
  return (p.speed_up.mean > 0 ? "+" : "") + plusMinus(p.speed_up, 100, 0) + " % (" + std::to_string(p.faster) + " of " +
         std::to_string(p.pairs) + " pairs faster)";
}

std::string plusMinus(const experiments::MeanStd& m, double scale, int digits) {
  return fixed(scale * m.mean, digits) + " ± " + fixed(scale * m.std, digits);
}

double meanMinutesTo(const SweepResults& results, const std::string& group, MetricField field, double target) {
  return experiments::targetTime(results.runsOf(group), VoxelSet::All, field, target).seconds.mean / 60.0;
}

std::string minutesTo(const SweepResults& results, const std::string& group, MetricField field, double target) {
  const auto t = experiments::targetTime(results.runsOf(group), VoxelSet::All, field, target);
  return fixed(t.seconds.mean / 60.0, 2) + (t.allReached() ? "" : "*");
}

Column timeToColumn(const std::string& title, MetricField field, double target) {
  return {title, [=](const SweepResults& r, const std::string& g) { return minutesTo(r, g, field, target); }};
}

Column expectedColumn(const std::string& title, MetricField field, VoxelSet set) {
  return {title, [=](const SweepResults& r, const std::string& g) {
            return fixed(100.0 * experiments::expectedValue(r.runsOf(g), set, field).mean);
          }};
}

Column finalColumn(const std::string& title, MetricField field, VoxelSet set) {
  return {title, [=](const SweepResults& r, const std::string& g) {
            return fixed(100.0 * experiments::finalValue(r.runsOf(g), set, field).mean);
          }};
}

void compareWithPaper(Notebook& nb, const SweepResults& results, const std::vector<Column>& columns,
                      const std::vector<PaperRow>& rows) {
  std::vector<std::string> header = {"method (scx / paper)"};
  for (const auto& c : columns) header.push_back(c.title);
  std::vector<std::vector<std::string>> cells;
  for (const auto& row : rows) {
    const bool scx_only = row.paper.empty(), ran = !results.runsOf(row.group).empty();
    if (!scx_only && row.paper.size() != columns.size())
      throw Error("compareWithPaper: row " + row.label + " has the wrong width");
    if (scx_only && !ran) continue;
    std::vector<std::string> line = {row.label};
    for (size_t c = 0; c < columns.size(); ++c) {
      const std::string ours = ran ? columns[c].ours(results, row.group) : "(no runs)";
      line.push_back(ours + " / " + (scx_only ? "n/a" : row.paper[c]));
    }
    cells.push_back(line);
  }
  nb.table(header, cells);
}

int runNotebook(int argc, char** argv, const std::string& study, const std::string& title,
                const std::function<void(const SweepResults&, Notebook&)>& analyse) {
  Args args;
  CLI::App app("notebook " + study + ": " + title);
  app.add_flag("--run", args.run, "run experiments/sweeps/" + study + ".yaml into --in first (resumable)");
  app.add_option("--jobs", args.jobs, "missions at once with --run")->check(CLI::PositiveNumber);
  app.add_option("--worlds", args.worlds, "with --run: only these of the sweep's worlds")->delimiter(',');
  app.add_option("--seeds", args.seeds, "with --run: only these of the sweep's seeds")->delimiter(',');
  app.add_flag("--smoke", args.smoke, "with --run: first world and seed, 10-second missions in a small world");
  app.add_flag("--skip-missing", args.skip_missing,
               "read a sweep still running: leave out its unfinished runs (noted)");
  app.add_option("--in", args.in, "the sweep's output directory")->required();
  app.add_option("--also", args.also, "further finished sweep outputs to read beside --in (repeatable)");
  app.add_option("--out", args.out, "report directory")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (args.run) runSweepOf(args, study);
    SweepResults results = experiments::loadSweepResults(args.in, args.skip_missing);
    for (const std::string& dir : args.also) mergeRuns(results, experiments::loadSweepResults(dir, args.skip_missing));
    Notebook nb;
    analyse(results, nb);
    std::string command = "notebook_" + study + " --in " + args.in;
    for (const std::string& dir : args.also) command += " --also " + dir;
    command += " --out " + args.out;
    // Each sweep's own report: the first in REPORT_DIR, the others in subfolders named after them.
    std::string reports;
    size_t figures = 0;
    std::set<std::string> folders;
    std::vector<std::string> dirs{args.in};
    dirs.insert(dirs.end(), args.also.begin(), args.also.end());
    for (size_t k = 0; k < dirs.size(); ++k) {
      experiments::ReportOptions options;
      options.skip_missing = args.skip_missing;
      options.command = command;
      std::filesystem::path dir(dirs[k]);
      if (!dir.has_filename()) dir = dir.parent_path();  // "out/sweep/" names the folder "sweep"
      const std::string folder = dir.filename().string();
      if (k > 0 && !folders.insert(folder).second)
        throw Error("--also " + dirs[k] + ": another --also sweep's report is written to " + args.out + "/" + folder);
      const auto report = experiments::writeReport(dirs[k], k == 0 ? args.out : args.out + "/" + folder, options);
      const std::string md = core::readText(report.markdown);
      reports += "\n---\n\n" + (k == 0 ? md : experiments::withLinksUnder(md, folder));
      figures += report.figures.size();
    }
    const auto commits = commitCounts(results);
    const std::string made = fmt::format("\n{} runs of sweep `{}`, made at commit {}.\n", results.runs.size(),
                                         results.name, commitsText(commits)) +
                             budgetCheck(results);
    const std::string path = args.out + "/notebook.md";
    core::writeTextAtomic(path, "# " + title + "\n" + made + claimsMarkdown(nb.claims()) + nb.markdown() + reports);
    core::writeTextAtomic(args.out + "/claims.json",
                          claimsJson(study, title, results, commits, command, nb.claims()).dump(2) + "\n");
    std::cout << "wrote " << path << " (with " << figures << " figures)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "notebook_" << study << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace scx::notebook
