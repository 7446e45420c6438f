#include "nbv_tree.h"

#include <algorithm>

namespace scx::planners {

int NbvTree::allocate() {
  int id;
  if (!free_.empty()) {
    id = free_.back();
    free_.pop_back();
    nodes_[static_cast<size_t>(id)] = TreeNode{};
  } else {
    id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
  }
  nodes_[static_cast<size_t>(id)].alive = true;
  ++size_;
  return id;
}

int NbvTree::reset(const Eigen::Vector3d& position, double yaw) {
  nodes_.clear();
  free_.clear();
  size_ = 0;
  root_ = allocate();
  TreeNode& r = nodes_[static_cast<size_t>(root_)];
  r.position = position;
  r.yaw = yaw;
  return root_;
}

std::vector<int> NbvTree::ids() const {
  std::vector<int> out;
  out.reserve(size_);
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].alive) out.push_back(static_cast<int>(i));
  return out;
}

double NbvTree::ratio(int id) const {
  const TreeNode& n = node(id);
  return id == root_ || n.path_cost <= 0.0 ? 0.0 : n.path_gain / n.path_cost;
}

int NbvTree::insert(int parent, const Eigen::Vector3d& position, double yaw, double gain, double cost) {
  const int id = allocate();
  TreeNode& n = nodes_[static_cast<size_t>(id)];
  TreeNode& p = nodes_[static_cast<size_t>(parent)];
  n.position = position;
  n.yaw = yaw;
  n.parent = parent;
  n.gain = gain;
  n.cost = cost;
  n.path_gain = p.path_gain + gain;
  n.path_cost = p.path_cost + cost;
  n.utility = ratio(id);
  p.children.push_back(id);
  // A new leaf can only raise its ancestors' utilities.
  for (int a = parent; a != -1; a = node(a).parent) {
    TreeNode& an = nodes_[static_cast<size_t>(a)];
    if (an.utility >= n.utility) break;
    an.utility = n.utility;
  }
  return id;
}

bool NbvTree::isAncestor(int a, int b) const {
  for (int x = b; x != -1; x = node(x).parent)
    if (x == a) return true;
  return false;
}

double NbvTree::utilityIfRewired(int id, int parent, double cost) const {
  const TreeNode& n = node(id);
  const TreeNode& p = node(parent);
  // Every node of the subtree shifts its sums by the same amounts.
  const double d_gain = p.path_gain + n.gain - n.path_gain;
  const double d_cost = p.path_cost + cost - n.path_cost;
  double best = 0.0;
  std::vector<int> stack{id};
  while (!stack.empty()) {
    const TreeNode& m = node(stack.back());
    stack.pop_back();
    best = std::max(best, (m.path_gain + d_gain) / (m.path_cost + d_cost));
    stack.insert(stack.end(), m.children.begin(), m.children.end());
  }
  return best;
}

void NbvTree::recomputeSubtreeSums(int id) {
  std::vector<int> stack{id};
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    TreeNode& n = nodes_[static_cast<size_t>(x)];
    if (x == root_) {
      n.path_gain = n.path_cost = 0.0;
    } else {
      const TreeNode& p = node(n.parent);
      n.path_gain = p.path_gain + n.gain;
      n.path_cost = p.path_cost + n.cost;
    }
    stack.insert(stack.end(), n.children.begin(), n.children.end());
  }
}

void NbvTree::recomputeSubtreeUtilities(int id) {
  // Post-order: children before parents.
  std::vector<int> order{id};
  for (size_t i = 0; i < order.size(); ++i) {
    const TreeNode& n = node(order[i]);
    order.insert(order.end(), n.children.begin(), n.children.end());
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    TreeNode& n = nodes_[static_cast<size_t>(*it)];
    double u = ratio(*it);
    for (int c : n.children) u = std::max(u, node(c).utility);
    n.utility = u;
  }
}

void NbvTree::refreshUpwards(int id) {
  for (int a = id; a != -1; a = node(a).parent) {
    TreeNode& n = nodes_[static_cast<size_t>(a)];
    double u = ratio(a);
    for (int c : n.children) u = std::max(u, node(c).utility);
    n.utility = u;
  }
}

void NbvTree::rewire(int id, int parent, double cost) {
  TreeNode& n = nodes_[static_cast<size_t>(id)];
  const int old_parent = n.parent;
  auto& siblings = nodes_[static_cast<size_t>(old_parent)].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), id));
  n.parent = parent;
  n.cost = cost;
  nodes_[static_cast<size_t>(parent)].children.push_back(id);
  recomputeSubtreeSums(id);
  recomputeSubtreeUtilities(id);
  refreshUpwards(old_parent);
  refreshUpwards(parent);
}

void NbvTree::setView(int id, double yaw, double gain) {
  TreeNode& n = nodes_[static_cast<size_t>(id)];
  n.yaw = yaw;
  n.gain = id == root_ ? 0.0 : gain;
}

void NbvTree::setCost(int id, double cost) { nodes_[static_cast<size_t>(id)].cost = id == root_ ? 0.0 : cost; }

void NbvTree::recomputeAll() {
  recomputeSubtreeSums(root_);
  recomputeSubtreeUtilities(root_);
}

std::vector<int> NbvTree::removeSubtree(int id) {
  const int parent = node(id).parent;
  auto& siblings = nodes_[static_cast<size_t>(parent)].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), id));
  std::vector<int> removed{id};
  for (size_t i = 0; i < removed.size(); ++i) {
    const TreeNode& n = node(removed[i]);
    removed.insert(removed.end(), n.children.begin(), n.children.end());
  }
  for (int x : removed) {
    nodes_[static_cast<size_t>(x)].alive = false;
    nodes_[static_cast<size_t>(x)].children.clear();
    free_.push_back(x);
    --size_;
  }
  refreshUpwards(parent);
  return removed;
}

int NbvTree::bestChild(core::Rng& rng) const {
  const auto& children = node(root_).children;
  int best = -1, ties = 0;
  for (int c : children) {
    const double u = node(c).utility;
    if (best == -1 || u > node(best).utility) {
      best = c;
      ties = 1;
    } else if (u == node(best).utility && rng.uniformInt(0, ties++) == 0) {
      best = c;  // reservoir sampling: each of the tied children with equal probability
    }
  }
  return best;
}

void NbvTree::moveRoot(int child, const std::function<double(int, int)>& attach, double attach_back) {
  const int old_root = root_;
  std::vector<int> others;
  for (int c : node(old_root).children)
    if (c != child) others.push_back(c);
  nodes_[static_cast<size_t>(old_root)].children = {};
  nodes_[static_cast<size_t>(old_root)].gain = 0.0;
  root_ = child;
  TreeNode& r = nodes_[static_cast<size_t>(child)];
  r.parent = -1;
  r.gain = r.cost = 0.0;
  for (int c : others) {
    const double cost = attach(child, c);
    TreeNode& n = nodes_[static_cast<size_t>(c)];
    if (cost >= 0.0) {
      n.parent = child;
      n.cost = cost;
      nodes_[static_cast<size_t>(child)].children.push_back(c);
    } else {
      n.parent = old_root;
      nodes_[static_cast<size_t>(old_root)].children.push_back(c);
    }
  }
  if (node(old_root).children.empty()) {
    nodes_[static_cast<size_t>(old_root)].alive = false;
    free_.push_back(old_root);
    --size_;
  } else {
    TreeNode& o = nodes_[static_cast<size_t>(old_root)];
    o.parent = child;
    o.cost = attach_back;
    nodes_[static_cast<size_t>(child)].children.push_back(old_root);
  }
  recomputeAll();
}

}  // namespace scx::planners
