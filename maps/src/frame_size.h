#pragma once
// Internal: the one check the layers make on a frame before reading it pixel by pixel (the full
// core::DepthFrame::validate reads every depth, which costs as much as a small integration).
#include <string>

#include "scx/core/depth_frame.h"
#include "scx/core/error.h"

namespace scx::maps::internal {

inline void requireFrameSize(const core::DepthFrame& frame, const char* who) {
  const size_t pixels = static_cast<size_t>(frame.intrinsics.width) * frame.intrinsics.height;
  if (frame.intrinsics.width <= 0 || frame.intrinsics.height <= 0 || frame.depth.size() != pixels)
    throw Error(std::string(who) + ": depth image of " + std::to_string(frame.depth.size()) + " pixels for " +
                std::to_string(frame.intrinsics.width) + " x " + std::to_string(frame.intrinsics.height) +
                " intrinsics");
}

}  // namespace scx::maps::internal
