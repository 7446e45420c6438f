#pragma once
// A test helper for options' field lists (core/options.h).
#include <cmath>
#include <string>

#include "scx/core/options.h"

namespace scx::test {

// A value of the key's type just outside its range (NaN where it has no bound).
inline std::string outOfRange(const core::OptionInfo& info) {
  const core::Range& r = info.range;
  if (std::isfinite(r.max)) return core::numberText(r.max + 1.0);
  if (std::isfinite(r.min)) return core::numberText(r.min_open ? r.min : r.min - 1.0);
  return ".nan";
}

}  // namespace scx::test
