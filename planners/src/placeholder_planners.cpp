namespace scx::planners {}
