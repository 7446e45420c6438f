#include "atsp.h"

#include <cstddef>
#include <limits>

namespace scx::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> heldKarp(const std::vector<std::vector<double>>& c) {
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

std::vector<int> nearestNeighbourOrOpt(const std::vector<std::vector<double>>& c) {
  const size_t n = c.size();
  std::vector<int> order{0};
  std::vector<bool> used(n, false);
  used[0] = true;
  for (size_t k = 1; k < n; ++k) {
    int best = -1;
    for (size_t j = 0; j < n; ++j)
      if (!used[j] && (best == -1 || c[static_cast<size_t>(order.back())][j] < c[static_cast<size_t>(order.back())][static_cast<size_t>(best)]))
        best = static_cast<int>(j);
    used[static_cast<size_t>(best)] = true;
    order.push_back(best);
  }
  for (bool improved = true; improved;) {
    improved = false;
    const double current = tourCost(c, order);
    for (size_t len = 1; len <= 3 && !improved; ++len)
      for (size_t i = 1; i + len <= n && !improved; ++i)
        for (size_t at = 1; at + len <= n && !improved; ++at) {
          if (at == i) continue;
          std::vector<int> moved(order.begin(), order.begin() + static_cast<long>(i));
          moved.insert(moved.end(), order.begin() + static_cast<long>(i + len), order.end());
          const std::vector<int> segment(order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(i + len));
          moved.insert(moved.begin() + static_cast<long>(at), segment.begin(), segment.end());
          if (tourCost(c, moved) < current - 1e-12) {
            order = std::move(moved);
            improved = true;
          }
        }
  }
  return order;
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
  return static_cast<int>(cost.size()) <= kExactNodes ? heldKarp(cost) : nearestNeighbourOrOpt(cost);
}

}  // namespace scx::planners
