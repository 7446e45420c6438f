#include "scx/dynamics/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace scx::dynamics {

std::vector<double> curveSpeeds(const std::vector<double>& ds, const std::vector<double>& kappa,
                                std::vector<double> cap, double v0, double a_max) {
  std::vector<double> v = std::move(cap);
  const size_t n = v.size();
  v[0] = v0;
  v[n - 1] = 0.0;
  for (size_t i = 1; i < n; ++i) {
    const double w = v[i - 1] * v[i - 1], centripetal = w * std::max(kappa[i - 1], kappa[i]);
    v[i] = std::min(v[i],
                    std::sqrt(w + 2.0 * ds[i] * std::sqrt(std::max(0.0, a_max * a_max - centripetal * centripetal))));
  }
  // x = v[i]^2 solves x - w = 2 ds sqrt(a_max^2 - kappa^2 x^2), w = v[i + 1]^2: the tangential
  // deceleration takes what the centripetal acceleration at the speed of sample i leaves.
  for (size_t i = n - 1; i-- > 0;) {
    const double kappa_ahead = std::max(kappa[i], kappa[i + 1]);
    const double w = v[i + 1] * v[i + 1], q = 4.0 * ds[i + 1] * ds[i + 1], k = 1.0 + q * kappa_ahead * kappa_ahead;
    const double x = (w + std::sqrt(std::max(0.0, w * w - k * (w * w - q * a_max * a_max)))) / k;
    v[i] = std::min(v[i], std::sqrt(x));
  }
  return v;
}

}  // namespace scx::dynamics
