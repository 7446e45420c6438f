#include "atsp.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace scx::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> heldKarpOrder(const std::vector<std::vector<double>>& c) {
  const int n = static_cast<int>(c.size());
  const int m = n - 1;  // nodes 1..n-1 as bits 0..m-1
  const size_t subsets = size_t{1} << m;
  std::vector<double> best(subsets * static_cast<size_t>(m), kInf);
  std::vector<int> parent(subsets * static_cast<size_t>(m), -1);
  const auto at = [m](size_t set, int last) { return set * static_cast<size_t>(m) + static_cast<size_t>(last); };
  for (int j = 0; j < m; ++j) best[at(size_t{1} << j, j)] = c[0][static_cast<size_t>(j + 1)];
  for (size_t set = 1; set < subsets; ++set)
    for (int last = 0; last < m; ++last) {
      if (!(set >> last & 1) || best[at(set, last)] == kInf) continue;
      for (int next = 0; next < m; ++next) {
        if (set >> next & 1) continue;
        const size_t grown = set | size_t{1} << next;
        const double v = best[at(set, last)] + c[static_cast<size_t>(last + 1)][static_cast<size_t>(next + 1)];
        if (v < best[at(grown, next)]) {
          best[at(grown, next)] = v;
          parent[at(grown, next)] = last;
        }
      }
    }
  size_t set = subsets - 1;
  int last = 0;
  for (int j = 1; j < m; ++j)
    if (best[at(set, j)] < best[at(set, last)]) last = j;
  std::vector<int> reversed;
  while (last != -1) {
    reversed.push_back(last + 1);
    const int previous = parent[at(set, last)];
    set &= ~(size_t{1} << last);
    last = previous;
  }
  std::vector<int> order{0};
  order.insert(order.end(), reversed.rbegin(), reversed.rend());
  return order;
}

// From node 0 through `first`, then always to the nearest node not visited yet.
std::vector<int> nearestNeighbourFrom(const std::vector<std::vector<double>>& c, size_t first) {
  const size_t n = c.size();
  std::vector<int> order{0, static_cast<int>(first)};
  std::vector<bool> used(n, false);
  used[0] = used[first] = true;
  for (size_t k = 2; k < n; ++k) {
    int best = -1;
    for (size_t j = 0; j < n; ++j)
      if (!used[j] && (best == -1 || c[static_cast<size_t>(order.back())][j] <
                                         c[static_cast<size_t>(order.back())][static_cast<size_t>(best)]))
        best = static_cast<int>(j);
    used[static_cast<size_t>(best)] = true;
    order.push_back(best);
  }
  return order;
}

std::vector<int> localSearchOrder(const std::vector<std::vector<double>>& c) {
  const size_t n = c.size();
  // Local search: or-opt (a segment of 1 to 3 nodes moved elsewhere) and 2-opt (a segment reversed),
  // the first improving move kept, until none improves.
  const auto improve = [&](std::vector<int>& o) {
    const double current = tourCost(c, o);
    for (size_t len = 1; len <= 3; ++len)
      for (size_t i = 1; i + len <= n; ++i)
        for (size_t at = 1; at + len <= n; ++at) {
          if (at == i) continue;
          std::vector<int> moved(o.begin(), o.begin() + static_cast<long>(i));
          moved.insert(moved.end(), o.begin() + static_cast<long>(i + len), o.end());
          const std::vector<int> segment(o.begin() + static_cast<long>(i), o.begin() + static_cast<long>(i + len));
          moved.insert(moved.begin() + static_cast<long>(at), segment.begin(), segment.end());
          if (tourCost(c, moved) < current - 1e-12) {
            o = std::move(moved);
            return true;
          }
        }
    for (size_t i = 1; i + 1 < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        std::vector<int> reversed = o;
        std::reverse(reversed.begin() + static_cast<long>(i), reversed.begin() + static_cast<long>(j + 1));
        if (tourCost(c, reversed) < current - 1e-12) {
          o = std::move(reversed);
          return true;
        }
      }
    return false;
  };
  // Every first leg, each tour improved; the cheapest wins (the lowest first node on a tie).
  std::vector<int> best;
  for (size_t first = 1; first < n; ++first) {
    std::vector<int> order = nearestNeighbourFrom(c, first);
    for (int improvements = 0; improvements < kMaxImprovements && improve(order);) ++improvements;
    if (best.empty() || tourCost(c, order) < tourCost(c, best) - 1e-12) best = std::move(order);
  }
  return best;
}

}  // namespace

double tourCost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order) {
  double sum = 0.0;
  for (size_t k = 1; k < order.size(); ++k)
    sum += cost[static_cast<size_t>(order[k - 1])][static_cast<size_t>(order[k])];
  return sum;
}

std::vector<int> solveOpenAtsp(const std::vector<std::vector<double>>& cost) {
  if (cost.size() <= 2) {
    std::vector<int> order;
    for (size_t i = 0; i < cost.size(); ++i) order.push_back(static_cast<int>(i));
    return order;
  }
  return static_cast<int>(cost.size()) <= kExactNodes ? exactOpenAtsp(cost) : heuristicOpenAtsp(cost);
}

std::vector<int> exactOpenAtsp(const std::vector<std::vector<double>>& cost) {
  return cost.size() <= 2 ? solveOpenAtsp(cost) : heldKarpOrder(cost);
}

std::vector<int> heuristicOpenAtsp(const std::vector<std::vector<double>>& cost) {
  return cost.size() <= 2 ? solveOpenAtsp(cost) : localSearchOrder(cost);
}

}  // namespace scx::planners
