#include "scx/planners/collision_checker.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"

namespace scx::planners {

using core::Source;
using core::VoxelState;

const std::vector<std::string>& CollisionOptions::checks() {
  static const std::vector<std::string> names{"centre", "sphere"};
  return names;
}

CollisionChecker::CollisionChecker(const PlanningMap& map, const CollisionOptions& options)
    : map_(map), options_(options), centre_check_(options.check == "centre") {
  options.validate("planner.collision");
  const bool optimistic = collisionModeEntry(options.mode, "planner.collision.mode").predicted_free_traversable;
  for (int c = 0; c < kVoxelCodes; ++c) {
    const VoxelCode code = static_cast<VoxelCode>(c);
    const VoxelState state = codeState(code);
    const Source source = codeSource(code);
    if (state == VoxelState::Occupied)
      table_[c] = Traversal::Blocked;
    else if (state == VoxelState::Free && (source == Source::Measured || (optimistic && source == Source::Predicted)))
      table_[c] = Traversal::Free;
    else
      table_[c] = Traversal::FreeIfCleared;
  }
  std::array<uint8_t, kVoxelCodes> classes{};
  for (int c = 0; c < kVoxelCodes; ++c) {
    const bool measured = centre_check_ && codeSource(static_cast<VoxelCode>(c)) == Source::Measured;
    classes[static_cast<size_t>(c)] = static_cast<uint8_t>(2 * static_cast<int>(table_[c]) + (measured ? 1 : 0));
  }
  reads_ = {map.changes().track(transitionsBetween(classes)), false, true};
}

bool CollisionChecker::traversable(const core::VoxelIndex& v, const Eigen::Vector3d& robot) const {
  if (!map_.contains(v)) return false;
  switch (table_[map_.code(map_.linear(v))]) {
    case Traversal::Free:
      return true;
    case Traversal::Blocked:
      return false;
    default:
      return (core::voxelCenter(v, map_.voxelSize()) - robot).squaredNorm() <=
             options_.clearing_radius * options_.clearing_radius;
  }
}

bool CollisionChecker::isValid(const Eigen::Vector3d& p) const {
  if (!map_.bounds().box().contains(p)) return false;
  if (centre_check_) {
    const core::VoxelIndex centre = map_.index(p);
    if (map_.contains(centre)) {
      const size_t i = map_.linear(centre);
      const float d = map_.distance(i);
      if (codeSource(map_.code(i)) == Source::Measured && d != PlanningMap::kNoDistance) return d > options_.radius;
    }
  }
  const double v = map_.voxelSize();
  const double r = options_.radius;
  const double r2 = r * r;
  const double clear2 = options_.clearing_radius * options_.clearing_radius;
  const core::VoxelIndex lo = core::voxelIndex(p - Eigen::Vector3d::Constant(r), v);
  const core::VoxelIndex hi = core::voxelIndex(p + Eigen::Vector3d::Constant(r), v);
  const VoxelCode* codes = map_.codes();
  for (int z = lo.z(); z <= hi.z(); ++z) {
    const double dz = (z + 0.5) * v - p.z();
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const double dy = (y + 0.5) * v - p.y();
      const double rest = r2 - dy * dy - dz * dz;
      if (rest < 0.0) continue;
      // The voxels of this row whose centres lie in the sphere: |(x + 0.5) v - p.x| <= sqrt(rest).
      const double half = std::sqrt(rest);
      const int x0 = std::max(lo.x(), static_cast<int>(std::ceil((p.x() - half) / v - 0.5)));
      const int x1 = std::min(hi.x(), static_cast<int>(std::floor((p.x() + half) / v - 0.5)));
      if (x0 > x1) continue;
      // Voxels outside the planning bounds are blocked.
      if (!map_.contains({x0, y, z}) || !map_.contains({x1, y, z})) return false;
      size_t i = map_.linear({x0, y, z});
      for (int x = x0; x <= x1; ++x, ++i) {
        const double dx = (x + 0.5) * v - p.x();
        const Traversal t = table_[codes[i]];
        if (t == Traversal::Blocked) return false;
        const Eigen::Vector3d c(x + 0.5, y + 0.5, z + 0.5);
        if (t == Traversal::FreeIfCleared && (c * v - robot_).squaredNorm() > clear2) return false;
        const float d = map_.distance(i);
        if (d != PlanningMap::kNoDistance && d + std::sqrt(dx * dx + dy * dy + dz * dz) < r) return false;
      }
    }
  }
  return true;
}

int CollisionChecker::motionSteps(double length) const {
  return std::max(1, static_cast<int>(std::ceil(length / options_.motion_resolution)));
}

bool CollisionChecker::isMotionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const int steps = motionSteps((b - a).norm());
  // Ends first: most rejected motions end in a blocked place.
  return isValid(b) && isValid(a) && isBetweenValid(a, b, steps);
}

bool CollisionChecker::isBetweenValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int steps) const {
  for (int i = 1; i < steps; ++i)
    if (!isValid(a + (b - a) * (static_cast<double>(i) / steps))) return false;
  return true;
}

bool CollisionChecker::isTrajectoryValid(const std::vector<dynamics::TrajectoryPoint>& samples) const {
  const double step = 0.5 * voxelSize();
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!isValid(samples[i].position)) return false;
    if (i == 0) continue;
    const Eigen::Vector3d& a = samples[i - 1].position;
    const Eigen::Vector3d& b = samples[i].position;
    if (!isBetweenValid(a, b, static_cast<int>(std::ceil((b - a).norm() / step)))) return false;
  }
  return true;
}

bool CollisionChecker::stillPasses(const MotionCheck& check, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  if (check.a != a || check.b != b) return false;
  // Every sphere lies in the motion's bounding box grown by the radius; one voxel more covers the
  // rounding of the check points and the voxels' centres.
  const double v = voxelSize();
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(options_.radius + v);
  const Eigen::AlignedBox3d reach(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin);
  const core::VoxelIndex last = map_.origin() + map_.dims() - core::VoxelIndex::Ones();
  const core::VoxelIndex lo = map_.index(reach.min()).cwiseMax(map_.origin()),
                         hi = map_.index(reach.max()).cwiseMin(last);
  if ((lo.array() <= hi.array()).all() && map_.changes().changedSince(check.revision, reads_, lo, hi)) return false;
  if (check.robot == robot_) return true;
  // Unknown voxels pass within the clearing radius of the robot only.
  const double clear2 = options_.clearing_radius * options_.clearing_radius;
  return reach.squaredExteriorDistance(check.robot) > clear2 && reach.squaredExteriorDistance(robot_) > clear2;
}

std::optional<int> CollisionChecker::firstBlockedCheck(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const int steps = motionSteps((b - a).norm());
  for (int i = 0; i <= steps; ++i)
    if (!isValid(a + (b - a) * (static_cast<double>(i) / steps))) return i;
  return std::nullopt;
}

std::optional<double> CollisionChecker::blockedAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const std::optional<int> i = firstBlockedCheck(a, b);
  if (!i) return std::nullopt;
  const double length = (b - a).norm();
  return static_cast<double>(*i) / motionSteps(length) * length;
}

}  // namespace scx::planners
