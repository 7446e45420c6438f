#pragma once
// The `nbv` and `oracle` kinds' back-end: the NBV tree (nbv_planner.h), an OMPL planner whose budget
// is sampling attempts. next() refreshes the gains near the robot and moves the root along the best
// branch, one child at a time, for tree.path_segments segments (the paper's: one); the path is those
// segments. From a moving state (a motion planned ahead) the root first moves to that state.
#include <memory>

#include "scx/planners/planner_backend.h"

namespace scx::planners {

std::unique_ptr<PlannerBackend> makeNbvBackend(const PlannerContext& context);

}  // namespace scx::planners
