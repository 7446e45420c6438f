#include "scx/planners/frontier_options.h"

#include <cmath>

#include "scx/core/error.h"

namespace scx::planners {

const std::vector<std::string>& FrontierOptions::definitions() {
  static const std::vector<std::string> names{"measured", "predicted"};
  return names;
}

const std::vector<std::string>& FrontierOptions::orderings() {
  static const std::vector<std::string> names{"greedy", "tour"};
  return names;
}

void FrontierOptions::read(core::ConfigNode node) {
  node.getChoice("definition", definition, definitions());
  node.getChoice("ordering", ordering, orderings());
  forEachNumber(*this, [&](const char* name, auto& value) { node.get(name, value); });
  node.finish();
}

void FrontierOptions::validate(const std::string& path) const {
  using core::require;
  const auto in = [](const std::vector<std::string>& names, const std::string& v) {
    for (const auto& n : names)
      if (n == v) return true;
    return false;
  };
  require(in(definitions(), definition), path + ".definition", "must be measured or predicted");
  require(in(orderings(), ordering), path + ".ordering", "must be greedy or tour");
  require(evaluations_per_second > 0.0 && evaluations_per_second <= 1e5, path + ".evaluations_per_second",
          "must be in (0, 100000]");
  require(min_cluster_size >= 1, path + ".min_cluster_size", "must be at least 1");
  require(max_cluster_extent > 0.0 && max_cluster_extent <= 100.0, path + ".max_cluster_extent", "must be in (0, 100] m");
  require(viewpoint_samples >= 1 && viewpoint_samples <= 1000, path + ".viewpoint_samples", "must be in [1, 1000]");
  require(viewpoint_radius_min >= 0.0, path + ".viewpoint_radius_min", "must not be negative");
  require(viewpoint_radius_max >= viewpoint_radius_min && viewpoint_radius_max <= 20.0, path + ".viewpoint_radius_max",
          "must be in [viewpoint_radius_min, 20] m");
  require(min_coverage >= 1, path + ".min_coverage", "must be at least 1");
  require(max_visits >= 1 && max_visits <= 255, path + ".max_visits", "must be in [1, 255]");
  require(tour_size >= 1 && tour_size <= 64, path + ".tour_size", "must be in [1, 64]");
  require(path_resolution >= 0.05 && path_resolution <= 2.0, path + ".path_resolution", "must be in [0.05, 2] m");
  require(max_path_cells >= 1, path + ".max_path_cells", "must be at least 1");
  require(max_targets >= 1, path + ".max_targets", "must be at least 1");
  require(horizon >= 0.0 && std::isfinite(horizon), path + ".horizon", "must be finite and not negative (0: the whole path)");
}

}  // namespace scx::planners
