#include "scx/core/depth_frame.h"

#include <cmath>

#include "scx/core/error.h"

namespace scx::core {

void DepthFrame::validate(const std::string& context) const {
  intrinsics.validate(context + ".intrinsics");
  const size_t n = static_cast<size_t>(intrinsics.width) * intrinsics.height;
  if (depth.size() != n)
    throw Error(context + ": depth has " + std::to_string(depth.size()) + " pixels, intrinsics say " +
                std::to_string(n));
  if (!labels.empty() && labels.size() != n)
    throw Error(context + ": labels have " + std::to_string(labels.size()) + " pixels, expected " + std::to_string(n));
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(depth[i]) || depth[i] < 0.0f)
      throw Error(context + ": invalid depth " + std::to_string(depth[i]) + " at pixel (" +
                  std::to_string(i % intrinsics.width) + ", " + std::to_string(i / intrinsics.width) +
                  "); use 0 for no return");
  if (!T_W_C.matrix().allFinite()) throw Error(context + ": pose is not finite");
}

}  // namespace scx::core
