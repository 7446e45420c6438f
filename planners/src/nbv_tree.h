#pragma once
// The tree of the next-best-view planner (Sec. IV-D) and its utility, eq:global_utility:
//   u(N) = max over M in subtree(N) of G(M) / C(M),  G(M) = sum of g along root..M, C likewise,
// with the root's own gain and cost zero (its own ratio counts as 0). Every operation keeps G, C and
// u of all nodes exact: inserting a leaf raises u along its ancestors; rewiring a node updates its
// subtree's sums and the utilities above its old and new parents; a root move recomputes all.
// Nodes are ids into a pool; removed ids are reused.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "scx/core/rng.h"

namespace scx::planners {

struct TreeNode {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  int parent = -1;
  std::vector<int> children;
  double gain = 0.0;       // g: of the view at this node
  double cost = 0.0;       // c: of the segment from the parent
  double path_gain = 0.0;  // G
  double path_cost = 0.0;  // C
  double utility = 0.0;    // u
  bool alive = false;
};

class NbvTree {
 public:
  // Clears the tree and plants the root.
  int reset(const Eigen::Vector3d& position, double yaw);

  int root() const { return root_; }
  const TreeNode& node(int id) const { return nodes_[static_cast<size_t>(id)]; }
  size_t size() const { return size_; }
  // Ids of all alive nodes, in id order.
  std::vector<int> ids() const;
  // G / C of the node (0 for the root).
  double ratio(int id) const;

  int insert(int parent, const Eigen::Vector3d& position, double yaw, double gain, double cost);
  // Whether `a` is `b` or one of its ancestors.
  bool isAncestor(int a, int b) const;
  // u of `id` if it hung from `parent` by a segment of cost `cost` (its subtree along).
  double utilityIfRewired(int id, int parent, double cost) const;
  void rewire(int id, int parent, double cost);
  // Changes a node's view (yaw and gain) and the cost of its segment without touching the sums;
  // recomputeAll() afterwards makes them exact again (for refreshing many nodes at once).
  void setView(int id, double yaw, double gain);
  void setCost(int id, double cost);
  void recomputeAll();
  // Removes the node and its subtree (not the root); returns the removed ids.
  std::vector<int> removeSubtree(int id);

  // The root's child of largest utility, ties broken at random; -1 without children.
  int bestChild(core::Rng& rng) const;
  // Makes `child` (a child of the root) the root. The old root's other children hang from the new
  // root where `attach(new_root, node)` gives a cost (>= 0), else they stay under the old root, which
  // then hangs from the new root at cost attach_back (the executed segment, flown backwards). The new
  // root's gain and cost become zero (it has been visited), and so does the old root's gain.
  void moveRoot(int child, const std::function<double(int, int)>& attach, double attach_back);

 private:
  int allocate();
  void recomputeSubtreeSums(int id);
  void recomputeSubtreeUtilities(int id);
  // u(id) from its own ratio and its children's u, then the same for every ancestor.
  void refreshUpwards(int id);

  std::vector<TreeNode> nodes_;
  std::vector<int> free_;
  int root_ = -1;
  size_t size_ = 0;
};

}  // namespace scx::planners
