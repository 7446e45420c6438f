#include "scx/planners/frontier_options.h"

#include "scx/core/error.h"

namespace scx::planners {

const core::ParameterTable<FrontierOptions>& FrontierOptions::parameters() {
  using O = FrontierOptions;
  static const core::ParameterTable<O> table{
      {"evaluations_per_second", &O::evaluations_per_second, 1.0, 1e5, 1.0},
      {"min_cluster_size", &O::min_cluster_size, 1, 10000, 1},
      {"max_cluster_extent", &O::max_cluster_extent, 0.1, 100.0, 0.1},
      {"viewpoint_radius_min", &O::viewpoint_radius_min, 0.0, 20.0, 0.1},
      {"viewpoint_radius_max", &O::viewpoint_radius_max, 0.0, 20.0, 0.1},
      {"viewpoint_rings", &O::viewpoint_rings, 1, 32, 1},
      {"viewpoint_angles", &O::viewpoint_angles, 1, 256, 1},
      {"viewpoint_levels", &O::viewpoint_levels, 1, 16, 1},
      {"viewpoint_level_spacing", &O::viewpoint_level_spacing, 0.0, 5.0, 0.1},
      {"viewpoint_clearance", &O::viewpoint_clearance, 0.0, 5.0, 0.05},
      {"coverage_samples", &O::coverage_samples, 1, 100000, 8},
      {"min_coverage", &O::min_coverage, 1, 100000, 1},
      {"viewpoints_kept", &O::viewpoints_kept, 1, 64, 1},
      {"max_visits", &O::max_visits, 1, 255, 1},
      {"visit_distance", &O::visit_distance, 0.0, 10.0, 0.1},
      {"max_looks", &O::max_looks, 1, 255, 1},
      {"look_range", &O::look_range, 0.0, 20.0, 0.1},
      {"max_unreachable", &O::max_unreachable, 1, 255, 1},
      {"unreachable_wait", &O::unreachable_wait, 0.0, 3600.0, 5.0},
      {"tour_size", &O::tour_size, 1, 64, 1},
      {"refine_clusters", &O::refine_clusters, 1, 16, 1},
      {"direction_weight", &O::direction_weight, 0.0, 100.0, 0.5},
      {"path_resolution", &O::path_resolution, 0.05, 2.0, 0.05},
      {"tour_path_resolution", &O::tour_path_resolution, 0.05, 2.0, 0.05},
      {"max_path_cells", &O::max_path_cells, 1, 10000000, 1000},
      {"max_detour", &O::max_detour, 1.0, 100.0, 0.5},
      {"max_targets", &O::max_targets, 1, 1000, 1},
      {"views_per_motion", &O::views_per_motion, 1, 16, 1},
      {"horizon", &O::horizon, 0.0, 100.0, 0.5},
  };
  return table;
}

const std::vector<std::string>& FrontierOptions::definitions() {
  static const std::vector<std::string> names{"measured", "predicted"};
  return names;
}

const std::vector<std::string>& FrontierOptions::orderings() {
  static const std::vector<std::string> names{"greedy", "tour", "rate"};
  return names;
}

void FrontierOptions::read(core::ConfigNode node) {
  node.getChoice("definition", definition, definitions());
  node.getChoice("ordering", ordering, orderings());
  core::readParameters(parameters(), node, *this);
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
  require(in(orderings(), ordering), path + ".ordering", "must be greedy, tour or rate");
  core::validateParameters(parameters(), *this, path);
  require(viewpoint_radius_max >= viewpoint_radius_min, path + ".viewpoint_radius_max", "must be at least viewpoint_radius_min");
}

}  // namespace scx::planners
