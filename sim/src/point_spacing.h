#pragma once
// The spacing of a point cloud's own samples, from which a cloud world without an explicit inflation
// gets the inflation that closes the gaps between its points. Internal to the world loader.
#include <vector>

#include <Eigen/Core>

namespace scx::sim::detail {

// The median distance from a point to its nearest other point, over an evenly strided sample of up
// to 4096 points (0 when no point has a neighbour within the cloud's mean volume per point, e.g.
// for a single point). Deterministic.
double medianPointSpacing(const std::vector<Eigen::Vector3d>& points);

// The inflation that closes the gaps of samples `spacing` apart on a surface: every point of a
// square lattice of that spacing lies within spacing / sqrt(2) of a sample, so every voxel the
// surface passes through lies within that distance of one.
double gapClosingInflation(double spacing);

}  // namespace scx::sim::detail
