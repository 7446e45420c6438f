#include "scx/sim/world_limits.h"

#include <cmath>

namespace scx::sim {

std::string limitKey(const char* field) { return std::string("world.limits.") + field; }

void requireWithinLimit(uint64_t value, uint64_t limit, const char* field, const std::string& what,
                        const std::string& noun) {
  if (value > limit)
    throw Error(what + ": " + std::to_string(value) + " " + noun + " exceed " + limitKey(field) + " = " +
                std::to_string(limit));
}

}  // namespace scx::sim
