#include "scx/planners/gain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scx/core/error.h"
#include "scx/dynamics/trajectory.h"

namespace scx::planners {

using core::Source;
using core::VoxelState;

void GainOptions::check(const std::string& path) const {
  core::require(yaw_window != 0, path + ".yaw_window", "is not set (a scenario takes it from camera.hfov_deg)");
  core::require(yaw_window <= yaw_sections, path + ".yaw_window", "must be in [1, yaw_sections]");
}

void GainOptions::fitToCamera(const CameraLimits& camera, const std::string& path) {
  const auto fit = [](double& value, double limit, const std::string& key, const char* camera_key) {
    if (std::isnan(value)) {
      value = limit;
      return;
    }
    if (value > limit * (1.0 + 1e-9)) {
      std::ostringstream out;
      out << key << ": " << value << " exceeds " << camera_key << " " << limit
          << "; the planner cannot see farther or wider than the camera";
      throw Error(out.str());
    }
  };
  fit(ray_casting.range, camera.range, path + ".ray_casting.range", "camera.max_range");
  fit(ray_casting.vertical_fov_deg, camera.vertical_fov_deg, path + ".ray_casting.vertical_fov_deg",
      "the camera's vertical FoV (camera.width, camera.height, camera.hfov_deg)");
  core::require(yaw_sections >= 1, path + ".yaw_sections", "must be at least 1");
  const double section_deg = 360.0 / yaw_sections;
  const int camera_window = std::max(1, static_cast<int>(std::floor(camera.horizontal_fov_deg / section_deg + 1e-9)));
  if (yaw_window == 0) {
    yaw_window = camera_window;
  } else if (yaw_window > camera_window) {
    std::ostringstream out;
    out << path << ".yaw_window: " << yaw_window << " sections of " << section_deg << " deg exceed camera.hfov_deg "
        << camera.horizontal_fov_deg << " (at most " << camera_window << ")";
    throw Error(out.str());
  }
}

GainEvaluator::GainEvaluator(const PlanningMap& map, const GainOptions& options)
    : map_(map),
      options_(options),
      entry_(gainEntry(options.kind, "planner.gain.kind")),
      caster_(map, options.ray_casting, options.yaw_sections),
      sums_(static_cast<size_t>(options.yaw_sections), 0.0) {
  options.validate("planner.gain");
  for (int c = 0; c < kVoxelCodes; ++c) table_[c] = entry_.value(static_cast<VoxelCode>(c));
  CodeTransitions changed{}, revealing{}, blocking{};
  for (int a = 0; a < kVoxelCodes; ++a)
    for (int b = 0; b < kVoxelCodes; ++b) {
      const bool blocks_a = caster_.blocks(static_cast<VoxelCode>(a)),
                 blocks_b = caster_.blocks(static_cast<VoxelCode>(b));
      const uint16_t bit = static_cast<uint16_t>(1u << b);
      if (table_[a] != table_[b] || blocks_a != blocks_b) changed[static_cast<size_t>(a)] |= bit;
      if (table_[b] != 0.0f || (blocks_a && !blocks_b)) revealing[static_cast<size_t>(a)] |= bit;
      if (!blocks_a && blocks_b) blocking[static_cast<size_t>(a)] |= bit;
    }
  changed_ = {map.changes().track(changed), entry_.weight != nullptr, false};
  revealing_ = {map.changes().track(revealing), entry_.weight != nullptr, false};
  blocking_ = {map.changes().track(blocking), false, false};
}

double windowYaw(int first_section, int window, int sections) {
  const double width = 2.0 * M_PI / sections;
  return dynamics::angleDifference((first_section + 0.5 * window) * width, 0.0);
}

double GainEvaluator::windowYaw(int first_section) const {
  return planners::windowYaw(first_section, options_.yaw_window, options_.yaw_sections);
}

ViewGain GainEvaluator::evaluate(const Eigen::Vector3d& position, double travel_yaw) {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  caster_.cast(position, table_, entry_.weight, sums_.data(), nullptr);
  return bestWindow(sums_, options_.yaw_window, travel_yaw);
}

ViewGain GainEvaluator::evaluate(const Eigen::Vector3d& position, double travel_yaw,
                                 std::vector<VisibleVoxel>& visible) {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  caster_.cast(position, table_, entry_.weight, sums_.data(), &visible);
  return bestWindow(sums_, options_.yaw_window, travel_yaw);
}

void GainEvaluator::cast(const Eigen::Vector3d& position, ViewCast& cast) {
  cast.position = position;
  cast.revision = map_.revision();
  cast.sums.assign(sums_.size(), 0.0);
  caster_.cast(position, table_, entry_.weight, cast.sums.data(), nullptr, &cast.cells);
}

bool GainEvaluator::reuse(ViewCast& cast, const Eigen::Vector3d& position) {
  if (cast.position != position) return false;
  const auto zero = [](double s) { return s == 0.0; };
  const MapChanges& changes = map_.changes();
  const bool nothing = std::all_of(cast.sums.begin(), cast.sums.end(), zero);
  const bool same =
      !changes.changedSince(cast.revision, changed_, cast.cells.all) ||
      (nothing && !changes.changedSince(cast.revision, revealing_, cast.cells.all) &&
       !changes.changedSince(cast.revision, blocking_, cast.cells.coarse)) ||
      (nothing && caster_.castsNothing(position, table_, entry_.weight,
                                       changes.cellsChangedSince(cast.revision, changed_, cast.cells.all), cast.cells));
  // The cells listed hold what a cast now reads (the finest rays may stop earlier).
  if (same) cast.revision = map_.revision();
  return same;
}

ViewGain bestWindow(const std::vector<double>& sums, int window, double travel_yaw) {
  const int n = static_cast<int>(sums.size());
  ViewGain best;
  best.gain = -1.0;
  double best_turn = 0.0;
  for (int first = 0; first < n; ++first) {
    double sum = 0.0;
    for (int k = 0; k < window; ++k) sum += sums[static_cast<size_t>((first + k) % n)];
    const double yaw = windowYaw(first, window, n);
    const double turn = std::abs(dynamics::angleDifference(yaw, travel_yaw));
    // Sums of equal windows may differ by rounding only.
    const double tolerance = 1e-9 * std::max(1.0, std::abs(best.gain));
    if (sum > best.gain + tolerance || (sum >= best.gain - tolerance && turn < best_turn)) {
      best = {sum, yaw, first};
      best_turn = turn;
    }
  }
  return best;
}

}  // namespace scx::planners
