#pragma once
// The fastest speeds along a sampled curve (the `ceres` trajectory back-end's timing): within a cap
// per sample, from a given speed to rest at the end, with |a| <= a_max at every sample. A sample's
// acceleration is its centripetal one, v^2 kappa, and the tangential one of the stretch to the next
// sample, which takes what a_max leaves beside the centripetal one at the larger curvature of the
// stretch's two ends: a forward pass from the start speed, then a backward pass to rest that solves
// for the speed at each sample (time-optimal path parameterisation within a friction circle).
#include <vector>

namespace scx::dynamics {

// ds[i]: the arc length from sample i - 1 to sample i (ds[0] is unused); kappa[i]: the curvature at
// sample i; cap[i]: the highest speed allowed there. The first speed of the result is below v0 when
// the curve leaves too little room to slow down from it.
std::vector<double> curveSpeeds(const std::vector<double>& ds, const std::vector<double>& kappa,
                                std::vector<double> cap, double v0, double a_max);

}  // namespace scx::dynamics
