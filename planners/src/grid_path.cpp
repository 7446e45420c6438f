#include "grid_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>

#include "scx/core/error.h"

namespace scx::planners {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();
// Lengths of the steps to the 26 neighbours, by the number of axes they change, in cells.
const double kStep[4] = {0.0, 1.0, std::sqrt(2.0), std::sqrt(3.0)};
// Where a cell's centre is not valid, the points tried next, in cells from the centre: with the
// centre they make a horizontal lattice a third of a cell apart across cells, so that a passage
// whose free band for the robot's centre is narrower than a cell (a door a little wider than the
// robot) is still found.
constexpr int kProbes = 9;
const double kProbe[kProbes][2] = {{0, 0},
                                   {-1.0 / 3, 0},
                                   {1.0 / 3, 0},
                                   {0, -1.0 / 3},
                                   {0, 1.0 / 3},
                                   {-1.0 / 3, -1.0 / 3},
                                   {1.0 / 3, -1.0 / 3},
                                   {-1.0 / 3, 1.0 / 3},
                                   {1.0 / 3, 1.0 / 3}};

}  // namespace

GridPathFinder::GridPathFinder(const PlanningMap& map, const CollisionChecker& checker, double resolution,
                               int max_expansions, double max_detour)
    : map_(map), checker_(checker) {
  configure(resolution, max_expansions, max_detour);
}

void GridPathFinder::configure(double resolution, int max_expansions, double max_detour) {
  core::require(resolution > 0.0, "grid path finder", "the resolution must be positive");
  resolution_ = resolution;
  max_expansions_ = max_expansions;
  max_detour_ = max_detour;
  const Eigen::Vector3d size = map_.bounds().max - map_.bounds().min;
  for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, static_cast<int>(std::ceil(size[k] / resolution)));
  clear();
}

void GridPathFinder::clear() {
  const size_t cells = static_cast<size_t>(dims_.x()) * static_cast<size_t>(dims_.y()) * static_cast<size_t>(dims_.z());
  open_.assign(cells, -1);
  if (stamp_.size() != cells) {
    stamp_.assign(cells, 0);
    cost_.assign(cells, kUnreached);
    parent_.assign(cells, -1);
    search_ = 0;
  }
}

Eigen::Vector3i GridPathFinder::coords(int cell) const {
  return {cell % dims_.x(), cell / dims_.x() % dims_.y(), cell / (dims_.x() * dims_.y())};
}

int GridPathFinder::cellAt(const Eigen::Vector3i& c) const { return c.x() + dims_.x() * (c.y() + dims_.y() * c.z()); }

template <typename Visit>
void GridPathFinder::forEachNeighbour(int cell, Visit&& visit) const {
  const Eigen::Vector3i c = coords(cell);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i offset(dx, dy, dz), n = c + offset;
        if (offset.isZero() || (n.array() < 0).any() || (n.array() >= dims_.array()).any()) continue;
        visit(cellAt(n), offset);
      }
}

Eigen::Vector3d GridPathFinder::centre(int cell) const {
  return map_.bounds().min + resolution_ * (coords(cell).cast<double>() + Eigen::Vector3d::Constant(0.5));
}

int GridPathFinder::cellOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(static_cast<int>(std::floor((p[k] - map_.bounds().min[k]) / resolution_)), 0, dims_[k] - 1);
  return cellAt(c);
}

void GridPathFinder::forget(const Eigen::AlignedBox3d& changed) {
  for (int k = 0; k < 3; ++k)
    if (changed.min()[k] > changed.max()[k]) return;
  // The cells whose probes lie in the region.
  const Eigen::AlignedBox3d region(changed.min() - probeReach(), changed.max() + probeReach());
  const int lo = cellOf(region.min()), hi = cellOf(region.max());
  const Eigen::Vector3i a = coords(lo), b = coords(hi);
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x) {
        const int cell = cellAt({x, y, z});
        if (region.contains(centre(cell))) open_[static_cast<size_t>(cell)] = -1;
      }
}

bool GridPathFinder::motionValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  searched_.extend(a);
  searched_.extend(b);
  return checker_.isMotionValid(a, b);
}

Eigen::Vector3d GridPathFinder::probe(int cell, int k) const {
  return centre(cell) + resolution_ * Eigen::Vector3d(kProbe[k][0], kProbe[k][1], 0.0);
}

Eigen::Vector3d GridPathFinder::probeReach() const { return {resolution_ / 3.0, resolution_ / 3.0, 0.0}; }

Eigen::Vector3d GridPathFinder::point(int cell) const {
  return probe(cell, std::max<int>(0, open_[static_cast<size_t>(cell)] - 1));
}

bool GridPathFinder::open(int cell) {
  searched_.extend(centre(cell) - probeReach());
  searched_.extend(centre(cell) + probeReach());
  int8_t& o = open_[static_cast<size_t>(cell)];
  if (o < 0) {
    o = 0;
    for (int k = 0; k < kProbes && o == 0; ++k)
      if (checker_.isValid(probe(cell, k))) o = static_cast<int8_t>(k + 1);
  }
  return o > 0;
}

std::optional<std::vector<Eigen::Vector3d>> GridPathFinder::find(const Eigen::Vector3d& from,
                                                                 const Eigen::Vector3d& to) {
  searched_.setEmpty();
  if (motionValid(from, to)) return std::vector<Eigen::Vector3d>{from, to};
  // Steps between cells open at their centres are taken unchecked; one the path's final check finds
  // blocked (a diagonal cutting a corner) is replaced by two checked steps through a cell beside both
  // ends, or else barred and the search run again, a few times at most, so that one such step does
  // not leave a robot beside it with no path at all.
  untaken_.clear();
  std::vector<int> chain = search(from, to);
  for (int searches = 1; !chain.empty();) {
    std::vector<Eigen::Vector3d> points{from};
    for (int c : chain) points.push_back(point(c));
    points.push_back(to);
    const std::vector<size_t> kept = shorten(points);
    size_t failed = 0;
    for (size_t k = 1; k < kept.size() && failed == 0; ++k)
      if (!motionValid(points[kept[k - 1]], points[kept[k]])) failed = k;
    if (failed == 0) {
      std::vector<Eigen::Vector3d> path;
      for (size_t k : kept) path.push_back(points[k]);
      return path;
    }
    // Only a single unchecked step can fail (every other leg was checked): points i and i + 1 are
    // chain cells i - 1 and i.
    const size_t i = kept[failed - 1];
    if (kept[failed] != i + 1 || i == 0 || i + 1 >= points.size() - 1) return std::nullopt;
    if (const std::optional<int> beside = detour(chain[i - 1], chain[i])) {
      chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(i), *beside);
      continue;
    }
    if (searches++ == kSearches) return std::nullopt;
    untaken_.insert({chain[i - 1], chain[i]});
    chain = search(from, to);
  }
  return std::nullopt;
}

std::optional<int> GridPathFinder::detour(int a, int b) {
  const Eigen::Vector3i cb = coords(b);
  std::optional<int> found;
  forEachNeighbour(a, [&](int cell, const Eigen::Vector3i&) {
    if (found || cell == b || (coords(cell) - cb).cwiseAbs().maxCoeff() > 1) return;
    if (open(cell) && motionValid(point(a), point(cell)) && motionValid(point(cell), point(b))) found = cell;
  });
  return found;
}

std::vector<int> GridPathFinder::search(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const int start = cellOf(from), goal = cellOf(to);
  struct Entry {
    double f, g;
    int cell;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && cell > o.cell); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  // Costs and parents of this search: a cell's entries count only where its stamp is this search's.
  ++search_;
  const auto g = [&](int cell) {
    return stamp_[static_cast<size_t>(cell)] == search_ ? cost_[static_cast<size_t>(cell)] : kUnreached;
  };
  // The start is the robot's position, joined to the cells around it by valid motions.
  const auto neighbours = [&](int cell, auto&& visit) {
    forEachNeighbour(cell, [&](int n, const Eigen::Vector3i& offset) {
      visit(n, kStep[(offset.array() != 0).count()] * resolution_);
    });
  };
  const auto push = [&](int cell, double cost, int from_cell) {
    if (g(cell) <= cost) return;
    const size_t c = static_cast<size_t>(cell);
    stamp_[c] = search_;
    cost_[c] = cost;
    parent_[c] = from_cell;
    queue.push({cost + (point(cell) - to).norm(), cost, cell});
  };
  const auto seed = [&](int cell) {
    if (open(cell) && motionValid(from, point(cell))) push(cell, (point(cell) - from).norm(), -1);
  };
  seed(start);
  neighbours(start, [&](int cell, double) { seed(cell); });
  int reached = -1;
  int expanded = 0;
  const double longest = max_detour_ * (to - from).norm() + 2.0 * resolution_;
  while (!queue.empty() && expanded < max_expansions_ && queue.top().f <= longest) {
    const Entry e = queue.top();
    queue.pop();
    if (e.g > g(e.cell)) continue;  // stale entry
    ++expanded;
    if ((e.cell == goal || (point(e.cell) - to).norm() <= 1.5 * resolution_) && motionValid(point(e.cell), to)) {
      reached = e.cell;
      break;
    }
    const double base = e.g;
    // Between two cells open at their centres a step is taken as valid (unless barred); a step to or
    // from a point off its centre (beside a wall) is checked.
    const bool at_centre = open_[static_cast<size_t>(e.cell)] == 1;
    neighbours(e.cell, [&](int cell, double step) {
      if (!open(cell)) return;
      if (at_centre && open_[static_cast<size_t>(cell)] == 1) {
        if (!untaken_.count({e.cell, cell})) push(cell, base + step, e.cell);
      } else if (motionValid(point(e.cell), point(cell))) {
        push(cell, base + (point(cell) - point(e.cell)).norm(), e.cell);
      }
    });
  }
  expansions_ += static_cast<size_t>(expanded);
  std::vector<int> chain;
  for (int c = reached; c != -1; c = parent_[static_cast<size_t>(c)]) chain.push_back(c);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

std::vector<size_t> GridPathFinder::shorten(const std::vector<Eigen::Vector3d>& path) {
  std::vector<size_t> out{0};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t j = i + 1;
    while (j + 1 < path.size() && motionValid(path[i], path[j + 1])) ++j;
    out.push_back(j);
    i = j;
  }
  return out;
}

}  // namespace scx::planners
