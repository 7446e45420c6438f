#pragma once
// The open asymmetric travelling salesman problem of FUEL's global tour: from node 0 (the robot),
// visit every other node once, minimising the sum of cost[i][j] along the order; no return.
// Up to kExactNodes nodes, Held-Karp dynamic programming (exact, O(2^n n^2)); beyond, a nearest-
// neighbour tour from each first leg, each improved by or-opt moves (a segment of 1 to 3 nodes moved
// elsewhere) and 2-opt moves (a segment reversed) until none improves or kMaxImprovements were made
// (the effort is a count, as every budget in a mission), the cheapest kept. Ties go to the lower
// index, so the answer is a function of the matrix.
#include <vector>

namespace scx::planners {

constexpr int kExactNodes = 13;
constexpr int kMaxImprovements = 1000;

// The visiting order: node 0 first, then every other node of the square matrix once.
std::vector<int> solveOpenAtsp(const std::vector<std::vector<double>>& cost);
// Its two solvers, whatever the size (the exact one needs memory 2^n n).
std::vector<int> exactOpenAtsp(const std::vector<std::vector<double>>& cost);
std::vector<int> heuristicOpenAtsp(const std::vector<std::vector<double>>& cost);
// The cost of an order under the matrix.
double tourCost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order);

}  // namespace scx::planners
