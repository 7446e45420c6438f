// The NBV tree's utilities (eq:global_utility) against brute-force recomputation on random trees,
// after every insertion, rewiring and root move.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "../../planners/src/nbv_tree.h"
#include "scx/core/rng.h"

using scx::planners::NbvTree;

namespace {

// G, C by walking to the root; u as the max of G / C over the subtree (the root's ratio is 0).
void expectExact(const NbvTree& tree) {
  std::map<int, double> ratio;
  for (int id : tree.ids()) {
    double g = 0.0, c = 0.0;
    for (int x = id; x != tree.root(); x = tree.node(x).parent) {
      g += tree.node(x).gain;
      c += tree.node(x).cost;
    }
    EXPECT_NEAR(tree.node(id).path_gain, g, 1e-9 * (1.0 + g));
    EXPECT_NEAR(tree.node(id).path_cost, c, 1e-9 * (1.0 + c));
    ratio[id] = id == tree.root() ? 0.0 : g / c;
  }
  size_t reached = 0;
  for (int id : tree.ids()) {
    double u = 0.0;
    std::vector<int> stack{id};
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      u = std::max(u, ratio.at(x));
      for (int c : tree.node(x).children) stack.push_back(c);
    }
    EXPECT_NEAR(tree.node(id).utility, u, 1e-9 * (1.0 + u)) << "node " << id;
    if (tree.isAncestor(tree.root(), id)) ++reached;
  }
  EXPECT_EQ(reached, tree.size());  // every node hangs from the root
}

int randomNode(const NbvTree& tree, scx::core::Rng& rng) {
  const std::vector<int> ids = tree.ids();
  return ids[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(ids.size()) - 1))];
}

Eigen::Vector3d randomPosition(scx::core::Rng& rng) {
  return {rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 3)};
}

}  // namespace

TEST(NbvTree, InsertionsKeepUtilitiesExact) {
  scx::core::Rng rng(1);
  NbvTree tree;
  tree.reset({0, 0, 1}, 0.0);
  expectExact(tree);
  for (int i = 0; i < 150; ++i) {
    tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
    expectExact(tree);
  }
}

TEST(NbvTree, RewiringRaisesTheNodeAndNeverLowersTheRoot) {
  scx::core::Rng rng(2);
  int rewired = 0;
  for (int trial = 0; trial < 10; ++trial) {
    NbvTree tree;
    tree.reset({0, 0, 1}, 0.0);
    for (int i = 0; i < 60; ++i)
      tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
    for (int k = 0; k < 200; ++k) {
      const int x = randomNode(tree, rng), p = randomNode(tree, rng);
      if (x == tree.root() || tree.isAncestor(x, p) || tree.node(x).parent == p) continue;
      const double cost = rng.uniform(0.5, 5);
      const double predicted = tree.utilityIfRewired(x, p, cost);
      const double before = tree.node(x).utility, root_before = tree.node(tree.root()).utility;
      if (!(predicted > before)) continue;  // the planner's rule
      tree.rewire(x, p, cost);
      ++rewired;
      EXPECT_GT(tree.node(x).utility, before);
      EXPECT_NEAR(tree.node(x).utility, predicted, 1e-12 * (1.0 + predicted));
      EXPECT_GE(tree.node(tree.root()).utility, root_before - 1e-12);
      expectExact(tree);
    }
  }
  EXPECT_GT(rewired, 50);
}

TEST(NbvTree, AnyRewiringKeepsUtilitiesExact) {
  scx::core::Rng rng(3);
  NbvTree tree;
  tree.reset({0, 0, 1}, 0.0);
  for (int i = 0; i < 80; ++i)
    tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
  for (int k = 0; k < 100; ++k) {
    const int x = randomNode(tree, rng), p = randomNode(tree, rng);
    if (x == tree.root() || tree.isAncestor(x, p)) continue;
    tree.rewire(x, p, rng.uniform(0.5, 5));
    expectExact(tree);
  }
}

TEST(NbvTree, RootMovesExecuteTheArgmaxAndKeepUtilitiesExact) {
  scx::core::Rng rng(4);
  NbvTree tree;
  tree.reset({0, 0, 1}, 0.0);
  for (int move = 0; move < 20; ++move) {
    for (int i = 0; i < 30; ++i)
      tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
    const int best = tree.bestChild(rng);
    ASSERT_NE(best, -1);
    double max_child = 0.0;
    for (int c : tree.node(tree.root()).children) max_child = std::max(max_child, tree.node(c).utility);
    EXPECT_EQ(tree.node(best).utility, max_child);
    EXPECT_EQ(tree.node(tree.root()).utility, max_child);  // the root's own ratio is 0
    const size_t before = tree.size();
    const int old_root = tree.root();
    // Some of the other root children cannot be reached from the new root: they stay under the old one.
    tree.moveRoot(
        best, [&](int, int) { return rng.bernoulli(0.5) ? rng.uniform(0.5, 5) : -1.0; }, 1.5);
    EXPECT_EQ(tree.root(), best);
    EXPECT_EQ(tree.node(best).gain, 0.0);
    EXPECT_EQ(tree.node(best).cost, 0.0);
    const bool kept_old_root = tree.node(old_root).alive;
    EXPECT_EQ(tree.size(), before - (kept_old_root ? 0 : 1));
    if (kept_old_root) {
      EXPECT_EQ(tree.node(old_root).parent, best);
      EXPECT_EQ(tree.node(old_root).gain, 0.0);
    }
    expectExact(tree);
  }
}

TEST(NbvTree, TiesBetweenChildrenAreBrokenAtRandom) {
  scx::core::Rng rng(5);
  NbvTree tree;
  tree.reset({0, 0, 1}, 0.0);
  const int a = tree.insert(tree.root(), {1, 0, 1}, 0.0, 2.0, 1.0);
  const int b = tree.insert(tree.root(), {0, 1, 1}, 0.0, 4.0, 2.0);
  tree.insert(tree.root(), {0, 0, 2}, 0.0, 1.0, 1.0);
  int picked_a = 0, picked_b = 0;
  for (int i = 0; i < 200; ++i) {
    const int best = tree.bestChild(rng);
    picked_a += best == a;
    picked_b += best == b;
  }
  EXPECT_EQ(picked_a + picked_b, 200);
  EXPECT_GT(picked_a, 50);
  EXPECT_GT(picked_b, 50);
}

TEST(NbvTree, RemovingASubtreeKeepsUtilitiesExact) {
  scx::core::Rng rng(6);
  NbvTree tree;
  tree.reset({0, 0, 1}, 0.0);
  for (int i = 0; i < 100; ++i)
    tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
  for (int k = 0; k < 10 && tree.size() > 1; ++k) {
    int x = randomNode(tree, rng);
    if (x == tree.root()) continue;
    tree.removeSubtree(x);
    expectExact(tree);
    // Reused ids come back alive and exact.
    tree.insert(randomNode(tree, rng), randomPosition(rng), 0.0, rng.uniform(0, 10), rng.uniform(0.5, 5));
    expectExact(tree);
  }
}
