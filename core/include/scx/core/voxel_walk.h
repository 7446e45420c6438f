#pragma once
// The voxels a segment passes through, in order (Amanatides & Woo's 3D DDA).
#include <cmath>
#include <cstdlib>
#include <type_traits>

#include <Eigen/Core>

#include "scx/core/voxel_index.h"

namespace scx::core {

// Calls visit(voxel_index) for every voxel from the one holding `a` to the one holding `b`; a visit
// that returns bool ends the walk by returning false.
template <class Visit>
void walkVoxels(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double voxel_size, Visit&& visit) {
  const Eigen::Vector3d pa = a / voxel_size, pb = b / voxel_size;
  VoxelIndex cur = voxelIndex(a, voxel_size);
  const VoxelIndex end = voxelIndex(b, voxel_size);
  const Eigen::Vector3d d = pb - pa;
  Eigen::Vector3i step;
  Eigen::Vector3d t_max, t_delta;
  for (int i = 0; i < 3; ++i) {
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    t_delta[i] = step[i] != 0 ? std::abs(1.0 / d[i]) : INFINITY;
    const double boundary = step[i] > 0 ? cur[i] + 1.0 : cur[i];
    t_max[i] = step[i] != 0 ? (boundary - pa[i]) / d[i] : INFINITY;
  }
  // The walk takes exactly the L1 distance between the end voxels in steps.
  const int steps = (end - cur).cwiseAbs().sum();
  const auto go_on = [&visit](const VoxelIndex& v) {
    if constexpr (std::is_same_v<decltype(visit(v)), bool>)
      return visit(v);
    else
      return visit(v), true;
  };
  if (!go_on(cur)) return;
  for (int n = 0; n < steps; ++n) {
    int axis = 0;
    if (t_max[1] < t_max[axis]) axis = 1;
    if (t_max[2] < t_max[axis]) axis = 2;
    // Never step past the end voxel on an axis (rounding at voxel faces).
    if (cur[axis] == end[axis]) {
      for (int i = 0; i < 3; ++i)
        if (cur[i] != end[i]) axis = i;
    }
    cur[axis] += step[axis] != 0 ? step[axis] : (end[axis] > cur[axis] ? 1 : -1);
    t_max[axis] += t_delta[axis];
    if (!go_on(cur)) return;
  }
}

}  // namespace scx::core
