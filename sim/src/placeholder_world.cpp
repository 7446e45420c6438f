namespace scx::sim {}
