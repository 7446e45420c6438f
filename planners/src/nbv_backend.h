#pragma once
// The `nbv` and `oracle` kinds' back-end: the NBV tree (nbv_planner.h), an OMPL planner whose budget
// is sampling attempts. next() refreshes the gains near the robot and moves the root to its best
// child; the path is that child's segment.
#include <memory>

#include "scx/planners/planner_backend.h"

namespace scx::planners {

std::unique_ptr<PlannerBackend> makeNbvBackend(const PlannerContext& context);

}  // namespace scx::planners
