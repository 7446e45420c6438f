#include "scx/planners/frontier_options.h"

#include "scx/core/error.h"

namespace scx::planners {

const std::vector<std::string>& FrontierOptions::definitions() {
  static const std::vector<std::string> names{"measured", "predicted"};
  return names;
}

const std::vector<std::string>& FrontierOptions::orderings() {
  static const std::vector<std::string> names{"greedy", "tour", "rate"};
  return names;
}

void FrontierOptions::check(const std::string& path) const {
  core::require(viewpoint_radius_max >= viewpoint_radius_min, path + ".viewpoint_radius_max",
                "must be at least viewpoint_radius_min");
}

}  // namespace scx::planners
