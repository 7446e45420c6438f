#pragma once
// The `nbv` and `oracle` kinds' strategy: the NBV tree (nbv_tree_search.h), an OMPL planner whose budget
// is sampling attempts. next() refreshes the gains near the robot and moves the root along the best
// branch, one child at a time, for tree.path_segments segments (the paper's: one); the path is those
// segments. From a moving state (a motion planned ahead) the root first moves to that state.
#include <memory>

#include "scx/planners/exploration_strategy.h"

namespace scx::planners {

std::unique_ptr<ExplorationStrategy> makeNbvStrategy(const StrategyContext& context);

}  // namespace scx::planners
