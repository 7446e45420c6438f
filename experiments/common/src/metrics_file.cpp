#include "scx/experiments/metrics_file.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::experiments {
namespace {

std::string cellText(double v) { return std::isnan(v) ? "nan" : fmt::format("{:.6f}", v); }

// "nan" is a ratio with an empty denominator (cellText); anything else must be a number.
double parseValue(const std::string& text, const std::string& where) {
  if (text == "nan") return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw Error(where + ": '" + text + "' is not a number");
  return v;
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t at; (at = line.find(',', start)) != std::string::npos; start = at + 1)
    out.push_back(line.substr(start, at - start));
  out.push_back(line.substr(start));
  return out;
}

}  // namespace

const std::vector<MetricInfo>& metricInfos() {
  static const std::vector<MetricInfo> infos = {
      {"E", "exploration", &MapMetrics::E},        {"C", "coverage", &MapMetrics::C},
      {"M", "measured volume", &MapMetrics::M},    {"P", "precision", &MapMetrics::P},
      {"P_f", "free precision", &MapMetrics::P_f}, {"P_o", "occupied precision", &MapMetrics::P_o},
      {"R_f", "free recall", &MapMetrics::R_f},    {"R_o", "occupied recall", &MapMetrics::R_o}};
  return infos;
}

const MetricInfo& metricInfo(const std::string& name, const std::string& path) {
  std::string names;
  for (const auto& m : metricInfos()) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw Error(path + ": unknown metric '" + name + "'; expected one of " + names);
}

void writeMetricsCsv(const std::vector<MetricsSample>& metrics, const std::string& path) {
  std::ostringstream csv;
  csv << "time_s";
  for (const char* prefix : {"", "unobserved_"})
    for (const MetricInfo& m : metricInfos()) csv << "," << prefix << m.name;
  csv << "\n";
  for (const auto& s : metrics) {
    csv << fmt::format("{:.3f}", s.time);
    for (const MapMetrics* sample : {&s.all, &s.unobserved})
      for (const MetricInfo& m : metricInfos()) csv << "," << cellText(sample->*m.field);
    csv << "\n";
  }
  core::writeTextAtomic(path, csv.str());
}

std::vector<MetricsSample> readMetricsCsv(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": missing");
  std::istringstream in(core::readText(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = splitCells(line);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto columnOf = [&](const std::string& name) {
    if (!column.count(name)) throw Error(path + ": no column '" + name + "' in the header");
    return column[name];
  };
  const size_t time_column = columnOf("time_s");
  std::vector<std::pair<double MapMetrics::*, size_t>> all, unobserved;
  for (const auto& m : metricInfos()) {
    all.push_back({m.field, columnOf(m.name)});
    unobserved.push_back({m.field, columnOf("unobserved_" + m.name)});
  }
  std::vector<MetricsSample> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != header.size())
      throw Error(where + ": " + std::to_string(cells.size()) + " values, the header has " +
                  std::to_string(header.size()));
    MetricsSample s;
    s.time = parseValue(cells[time_column], where);
    if (!out.empty() && s.time <= out.back().time)
      throw Error(where + ": time " + cells[time_column] + " does not follow the previous row's");
    for (const auto& [field, c] : all) s.all.*field = parseValue(cells[c], where);
    for (const auto& [field, c] : unobserved) s.unobserved.*field = parseValue(cells[c], where);
    out.push_back(s);
  }
  if (out.empty()) throw Error(path + ": no evaluation rows");
  return out;
}

}  // namespace scx::experiments
