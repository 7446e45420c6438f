#include "ceres_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "scx/dynamics/speed_profile.h"

namespace scx::planners {
namespace {

constexpr double kAtRest = 1e-6;      // [m/s] below which the robot counts as at rest
constexpr double kLimitSlack = 1e-9;  // rounding allowed on the limits of the samples
constexpr int kTimingAttempts = 32;   // retimings (lower speeds where a turn or a limit needs it)

// w (a - 2 b + c): the acceleration of the uniform B-spline at b, up to the knot interval.
struct SecondDifference {
  explicit SecondDifference(double w) : w(w) {}
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(w) * (a[i] - T(2) * b[i] + c[i]);
    return true;
  }
  double w;
};

// w (p - p0): stay near the path.
struct PathDistance {
  PathDistance(double w, const Eigen::Vector3d& p0) : w(w), p0(p0) {}
  template <class T>
  bool operator()(const T* p, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(w) * (p[i] - T(p0[i]));
    return true;
  }
  double w;
  Eigen::Vector3d p0;
};

// w ((a + 4 b + c) / 6 - q): the curve's knot at control point b passes near the viewpoint q.
struct KnotDistance {
  KnotDistance(double w, const Eigen::Vector3d& q) : w(w), q(q) {}
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(w) * ((a[i] + T(4) * b[i] + c[i]) / T(6) - T(q[i]));
    return true;
  }
  double w;
  Eigen::Vector3d q;
};

// w max(0, clearance - d(p)) with the ESDF distance d and its gradient; zero where unobserved.
class Clearance final : public ceres::SizedCostFunction<1, 3> {
 public:
  Clearance(const maps::Esdf& esdf, double w, double clearance) : esdf_(esdf), w_(w), clearance_(clearance) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::Vector3d p(parameters[0][0], parameters[0][1], parameters[0][2]);
    double d;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const bool known = esdf_.distance(p, d) && esdf_.gradient(p, g) && d < clearance_;
    residuals[0] = known ? w_ * (clearance_ - d) : 0.0;
    if (jacobians && jacobians[0])
      for (int i = 0; i < 3; ++i) jacobians[0][i] = known ? -w_ * g[i] : 0.0;
    return true;
  }

 private:
  const maps::Esdf& esdf_;
  double w_, clearance_;
};

// The polyline start -> path, every `spacing` metres at most, ends included; `views` receives the
// index of each of the path's viewpoints among the points.
std::vector<Eigen::Vector3d> resample(const Eigen::Vector3d& start, const std::vector<dynamics::Waypoint>& path,
                                      double spacing, std::vector<size_t>& views) {
  std::vector<Eigen::Vector3d> out{start};
  for (const dynamics::Waypoint& w : path) {
    const Eigen::Vector3d a = out.back(), b = w.position;
    const int n = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
    if (w.view) views.push_back(out.size() - 1);
  }
  return out;
}

Eigen::Vector3d bspline(const std::vector<Eigen::Vector3d>& c, size_t segment, double u) {
  const double u2 = u * u, u3 = u2 * u;
  const double b0 = (1 - u) * (1 - u) * (1 - u) / 6.0;
  const double b1 = (3 * u3 - 6 * u2 + 4) / 6.0;
  const double b2 = (-3 * u3 + 3 * u2 + 3 * u + 1) / 6.0;
  const double b3 = u3 / 6.0;
  return b0 * c[segment] + b1 * c[segment + 1] + b2 * c[segment + 2] + b3 * c[segment + 3];
}

// The curve of control points c at arc-length spacing (its first point is c's start knot).
std::vector<Eigen::Vector3d> sampleCurve(const std::vector<Eigen::Vector3d>& c, double control_spacing,
                                         double spacing) {
  std::vector<Eigen::Vector3d> curve;
  const size_t segments = c.size() - 3;
  const int per_segment = std::max(4, static_cast<int>(std::ceil(4.0 * control_spacing / spacing)));
  for (size_t s = 0; s < segments; ++s)
    for (int k = 0; k < per_segment; ++k) curve.push_back(bspline(c, s, static_cast<double>(k) / per_segment));
  curve.push_back(bspline(c, segments - 1, 1.0));
  std::vector<Eigen::Vector3d> p{curve.front()};
  double since = 0.0;
  for (size_t i = 1; i < curve.size(); ++i) {
    since += (curve[i] - curve[i - 1]).norm();
    if (since >= spacing || i + 1 == curve.size()) {
      if (i + 1 == curve.size() && since < 0.5 * spacing && p.size() > 1) p.pop_back();
      p.push_back(curve[i]);
      since = 0.0;
    }
  }
  return p;
}

// The samples i whose step from sample i - 1 breaks a limit, from the samples' own values and
// finite differences.
std::vector<size_t> violations(const std::vector<dynamics::TrajectoryPoint>& s, const dynamics::RampLimits& limits) {
  std::vector<size_t> out;
  for (size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].time - s[i - 1].time;
    if (!(dt > 0.0) || s[i].velocity.norm() > limits.v_max + kLimitSlack ||
        (s[i].velocity - s[i - 1].velocity).norm() > limits.a_max * dt + kLimitSlack ||
        s[i - 1].acceleration.norm() > limits.a_max + kLimitSlack ||
        std::abs(s[i].yaw_rate) > limits.yaw_rate_max + kLimitSlack ||
        std::abs(s[i].yaw_rate - s[i - 1].yaw_rate) > limits.yaw_accel_max * dt + kLimitSlack)
      out.push_back(i);
  }
  return out;
}

}  // namespace

CeresBackend::CeresBackend(const CeresBackendOptions& options, const dynamics::RampLimits& limits)
    : options_(options), limits_(limits), ramp_(limits) {
  options.validate("planner.trajectory.ceres");
  limits.validate("planner.limits");
}

std::vector<Eigen::Vector3d> CeresBackend::refine(const dynamics::TrajectoryPoint& start,
                                                  const std::vector<dynamics::Waypoint>& path, const maps::Esdf* esdf,
                                                  int straight) const {
  // A moving robot may first go on straight along its velocity, `straight` control spacings (these
  // control points stay fixed, and the curve is straight only where four of them are).
  const double speed = start.velocity.norm();
  const Eigen::Vector3d along = speed > 0.0 ? Eigen::Vector3d(start.velocity / speed) : Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points{start.position};
  for (int k = 1; speed > 0.0 && k <= straight; ++k)
    points.push_back(start.position + along * (k * options_.control_spacing));
  std::vector<size_t> views;
  const std::vector<Eigen::Vector3d> rest = resample(points.back(), path, options_.control_spacing, views);
  for (size_t& v : views) v += points.size() - 1;
  points.insert(points.end(), rest.begin() + 1, rest.end());
  // The start knot is the current position; its neighbours lie along the current velocity (a
  // slower robot commits to its direction over a shorter stretch), or on it at rest.
  const Eigen::Vector3d lead = start.velocity * (options_.control_spacing / std::max(speed, limits_.v_max));
  std::vector<Eigen::Vector3d> c{points.front() - lead, points.front()};
  c.insert(c.end(), points.begin(), points.end());
  c[2] += lead;
  c.push_back(points.back());  // tripled end: at rest at the target
  c.push_back(points.back());
  const size_t fixed_start = 3 + (points.size() - rest.size());  // c[0..2] and the straight stretch
  if (c.size() < fixed_start + 4) return c;                      // no free control point

  ceres::Problem problem;
  for (auto& p : c) problem.AddParameterBlock(p.data(), 3);
  for (size_t i = 1; i + 1 < c.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<SecondDifference, 3, 3, 3, 3>(new SecondDifference(options_.smoothness_weight)),
        nullptr, c[i - 1].data(), c[i].data(), c[i + 1].data());
  for (size_t i = fixed_start; i + 3 < c.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PathDistance, 3, 3>(new PathDistance(options_.path_weight, c[i])), nullptr,
        c[i].data());
    if (esdf && options_.clearance_weight > 0.0)
      problem.AddResidualBlock(new Clearance(*esdf, options_.clearance_weight, options_.clearance), nullptr,
                               c[i].data());
  }
  if (options_.viewpoint_weight > 0.0)
    for (size_t r : views) {
      const size_t j = r + 2;                              // points[r] is control point r + 2
      if (j < fixed_start || j + 3 >= c.size()) continue;  // the fixed start, or the exact end
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<KnotDistance, 3, 3, 3, 3>(
                                   new KnotDistance(options_.viewpoint_weight, points[r])),
                               nullptr, c[j - 1].data(), c[j].data(), c[j + 1].data());
    }
  for (size_t i = 0; i < fixed_start; ++i) problem.SetParameterBlockConstant(c[i].data());
  for (size_t i = 0; i < 3; ++i) problem.SetParameterBlockConstant(c[c.size() - 1 - i].data());
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options_.max_iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) return {};
  return c;
}

int CeresBackend::longestStraight(double speed) const {
  if (speed <= 0.0) return 0;
  const double braking = speed * speed / (2.0 * limits_.a_max);
  return static_cast<int>(std::ceil(braking / options_.control_spacing)) + 2;
}

TimedPath CeresBackend::fallback(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                                 const TrajectoryContext& context, Fallback reason) const {
  TimedPath timed = ramp_.plan(start, path, context);
  timed.fallback = reason;
  return timed;
}

TimedPath CeresBackend::plan(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                             const TrajectoryContext& context) const {
  core::require(!path.empty(), "planner.trajectory", "a path needs at least one waypoint");
  double length = (path.front().position - start.position).norm();
  for (size_t i = 1; i < path.size(); ++i) length += (path[i].position - path[i - 1].position).norm();
  const double v0 = start.velocity.norm();
  if (length < options_.sample_spacing && v0 < kAtRest) return ramp_.plan(start, path, context);  // a turn in place
  // A moving robot turns as early as it can: the first straight stretch along its velocity, from
  // none up to its braking distance and two control spacings more, whose curve keeps the limits
  // and is free. A failure falls back for the reason of the longest stretch.
  TimedPath timed;
  for (int straight = 0; straight <= longestStraight(v0); ++straight) {
    const std::vector<Eigen::Vector3d> c = refine(start, path, context.esdf, straight);
    timed = c.empty() ? TimedPath{{}, name(), Fallback::Solver} : timeCurve(start, path, context, c);
    if (timed.fallback == Fallback::None) return timed;
  }
  return fallback(start, path, context, timed.fallback);
}

TimedPath CeresBackend::timeCurve(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                                  const TrajectoryContext& context, const std::vector<Eigen::Vector3d>& c) const {
  const TimedPath limits{{}, name(), Fallback::Limits};
  const double v0 = start.velocity.norm();
  std::vector<Eigen::Vector3d> p = sampleCurve(c, options_.control_spacing, options_.sample_spacing);
  const size_t n = p.size();
  if (n < 3) return limits;
  p.front() = start.position;

  // Curvature (Menger, from neighbours), tangents and normals at the samples.
  std::vector<double> ds(n, 0.0), kappa(n, 0.0);
  std::vector<Eigen::Vector3d> tangent(n), normal(n, Eigen::Vector3d::Zero());
  for (size_t i = 1; i < n; ++i) ds[i] = (p[i] - p[i - 1]).norm();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = p[i == 0 ? 0 : i - 1], b = p[i], d = p[i + 1 == n ? n - 1 : i + 1];
    tangent[i] = (d - a).normalized();
    if (i == 0 || i + 1 == n) continue;
    const Eigen::Vector3d ab = b - a, bd = d - b, ad = d - a;
    kappa[i] = 2.0 * ab.cross(bd).norm() / (ab.norm() * bd.norm() * ad.norm());
    // Towards the centre of curvature, orthogonal to the tangent (so |a|^2 = a_t^2 + a_n^2).
    const Eigen::Vector3d toward = (a + d) * 0.5 - b;
    const Eigen::Vector3d across = toward - toward.dot(tangent[i]) * tangent[i];
    if (across.norm() > 0.0) normal[i] = across.normalized();
  }
  if (v0 >= kAtRest) tangent[0] = start.velocity / v0;  // the curve starts along the velocity

  // Yaw keys: the current yaw at the start, then each viewpoint's yaw at the sample nearest to it
  // (in path order), the target's at the end.
  struct Key {
    size_t sample;
    double yaw;
  };
  std::vector<Key> keys{{0, start.yaw}};
  for (size_t w = 0; w < path.size(); ++w) {
    if (!path[w].view && !path[w].aim && w + 1 < path.size()) continue;
    size_t best = keys.back().sample;
    if (w + 1 == path.size()) {
      best = n - 1;
    } else {
      for (size_t i = best; i < n; ++i)
        if ((p[i] - path[w].position).squaredNorm() < (p[best] - path[w].position).squaredNorm()) best = i;
    }
    if (best == 0) continue;                                             // passed at the start: the current yaw stands
    if (best == keys.back().sample && keys.size() > 1) keys.pop_back();  // the later view wins
    keys.push_back({best, path[w].yaw});
  }

  // Speed caps where a turn of the yaw or a limit of the samples needs the curve flown slower.
  std::vector<double> slower(n, std::numeric_limits<double>::infinity());
  const double a_max = limits_.a_max;
  for (int attempt = 0; attempt < kTimingAttempts; ++attempt) {
    std::vector<double> cap(n);
    for (size_t i = 0; i < n; ++i)
      cap[i] = std::min({limits_.v_max, slower[i],
                         kappa[i] > 0.0 ? std::sqrt(options_.curvature_share * a_max / kappa[i])
                                        : std::numeric_limits<double>::infinity()});
    const std::vector<double> v = dynamics::curveSpeeds(ds, kappa, cap, v0, a_max);
    if (v[0] < v0 - kLimitSlack) return limits;  // cannot slow down in time
    std::vector<double> t(n, 0.0);
    for (size_t i = 1; i < n; ++i) t[i] = t[i - 1] + 2.0 * ds[i] / (v[i - 1] + v[i]);

    // Each turn between keys on its own ramp (from the current yaw rate for the first); a turn that
    // needs longer than the curve takes there lowers the speeds of that stretch.
    std::vector<dynamics::RampProfile> turns;
    bool slowed = false;
    for (size_t k = 1; k < keys.size(); ++k) {
      turns.emplace_back(dynamics::angleDifference(keys[k].yaw, keys[k - 1].yaw), k == 1 ? start.yaw_rate : 0.0,
                         limits_.yaw_rate_max, limits_.yaw_accel_max);
      const double available = t[keys[k].sample] - t[keys[k - 1].sample], needed = turns.back().duration();
      if (needed <= available) continue;
      slowed = true;
      for (size_t i = keys[k - 1].sample + 1; i <= keys[k].sample; ++i)
        slower[i] = std::min(slower[i], 0.9 * v[i] * available / needed);
    }
    if (slowed) continue;

    std::vector<dynamics::TrajectoryPoint> samples(n);
    for (size_t i = 0; i < n; ++i) {
      dynamics::TrajectoryPoint& s = samples[i];
      s.time = start.time + t[i];
      s.position = p[i];
      s.velocity = tangent[i] * v[i];
      // Tangential acceleration of the stretch ahead (behind at the end), plus centripetal.
      const size_t j = i + 1 < n ? i + 1 : i;
      const size_t k = i + 1 < n ? i : i - 1;
      const double tangential = ds[j] > 0.0 ? (v[j] * v[j] - v[k] * v[k]) / (2.0 * ds[j]) : 0.0;
      s.acceleration = tangent[i] * tangential + normal[i] * v[i] * v[i] * kappa[i];
    }
    samples[0].velocity = start.velocity;
    for (size_t k = 1; k < keys.size(); ++k)
      for (size_t i = keys[k - 1].sample; i <= keys[k].sample; ++i) {
        double turned, rate, yaw_acc;
        turns[k - 1].state(t[i] - t[keys[k - 1].sample], turned, rate, yaw_acc);
        samples[i].yaw = dynamics::angleDifference(keys[k - 1].yaw + turned, 0.0);
        samples[i].yaw_rate = rate;
      }
    const std::vector<size_t> bad = violations(samples, limits_);
    if (!bad.empty()) {
      // Both ends of each step that breaks a limit (the start's speed is given).
      for (size_t i : bad)
        for (size_t j = std::max<size_t>(i - 1, 1); j <= i; ++j) slower[j] = std::min(slower[j], 0.95 * v[j]);
      continue;
    }
    if (context.checker && !context.checker->isTrajectoryValid(samples)) return {{}, name(), Fallback::Collision};
    return {dynamics::Trajectory(std::move(samples)), name()};
  }
  return limits;
}

}  // namespace scx::planners
