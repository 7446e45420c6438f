// The speeds along a sampled curve against closed forms: on a straight line they are the velocity
// ramp's, on a circle the cap of its curvature, and wherever they speed up or slow down the
// acceleration takes all of a_max that the centripetal one leaves.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "scx/dynamics/speed_profile.h"
#include "scx/dynamics/velocity_ramp.h"

namespace {

constexpr double kStep = 0.01;  // [m] between samples

struct Curve {
  std::vector<double> ds, kappa, cap;
};

// n samples kStep apart with curvature kappa and speed cap v_max.
Curve uniform(size_t n, double kappa, double v_max) {
  return {std::vector<double>(n, kStep), std::vector<double>(n, kappa), std::vector<double>(n, v_max)};
}

}  // namespace

TEST(CurveSpeeds, OnAStraightLineAreTheVelocityRamp) {
  const double v_max = 1.0, a_max = 0.8, length = 4.0;
  const Curve c = uniform(401, 0.0, v_max);
  const std::vector<double> v = scx::dynamics::curveSpeeds(c.ds, c.kappa, c.cap, 0.0, a_max);
  for (size_t i = 0; i < v.size(); ++i) {
    const double s = static_cast<double>(i) * kStep;
    EXPECT_NEAR(v[i], std::min({v_max, std::sqrt(2.0 * a_max * s), std::sqrt(2.0 * a_max * (length - s))}), 1e-9) << i;
  }
  // Timed by its mean speeds between samples, the line takes the closed-form ramp's time.
  double t = 0.0;
  for (size_t i = 1; i < v.size(); ++i) t += 2.0 * kStep / (v[i - 1] + v[i]);
  EXPECT_NEAR(t, scx::dynamics::rampTime(length, v_max, a_max), 0.02);
}

TEST(CurveSpeeds, OnACircleKeepEveryAccelerationWithinAMax) {
  // Radius 0.5 m, capped where the centripetal acceleration is 0.8 a_max: sqrt(0.8 a_max R).
  const double a_max = 1.0, kappa = 2.0, cruise = std::sqrt(0.8 * a_max / kappa);
  const Curve c = uniform(600, kappa, cruise);
  const std::vector<double> v = scx::dynamics::curveSpeeds(c.ds, c.kappa, c.cap, 0.0, a_max);
  EXPECT_DOUBLE_EQ(v[300], cruise);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const double tangential = (v[i + 1] * v[i + 1] - v[i] * v[i]) / (2.0 * kStep);
    const double centripetal = v[i] * v[i] * kappa;
    EXPECT_LE(std::hypot(tangential, centripetal), a_max + 1e-9) << i;
    // Below the cap the speed changes as fast as the rest of a_max allows.
    if (v[i] < cruise - 1e-9 && v[i + 1] < cruise - 1e-9) {
      EXPECT_NEAR(std::hypot(tangential, centripetal), a_max, 1e-9) << i;
    }
  }
}

TEST(CurveSpeeds, AStartTooFastToStopIsReported) {
  // 1 m/s needs 0.5 m to stop at 1 m/s^2; the line is 0.3 m long.
  const Curve c = uniform(31, 0.0, 2.0);
  const std::vector<double> v = scx::dynamics::curveSpeeds(c.ds, c.kappa, c.cap, 1.0, 1.0);
  EXPECT_NEAR(v[0], std::sqrt(2.0 * 1.0 * 0.3), 1e-9);
  EXPECT_EQ(v.back(), 0.0);
}
