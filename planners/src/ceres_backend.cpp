#include "scx/planners/ceres_backend.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>

namespace scx::planners {
namespace {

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

// Points along the polyline every `spacing` metres at most, ends included.
std::vector<Eigen::Vector3d> resample(const std::vector<dynamics::Waypoint>& path, double spacing) {
  std::vector<Eigen::Vector3d> out{path.front().position};
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d a = path[i - 1].position, b = path[i].position;
    const int n = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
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

}  // namespace

CeresBackend::CeresBackend(const CeresBackendOptions& options, const dynamics::RampLimits& limits)
    : options_(options), limits_(limits), fallback_(limits) {
  options.validate("planner.trajectory.ceres");
  limits.validate("planner.limits");
}

std::vector<Eigen::Vector3d> CeresBackend::refine(const std::vector<dynamics::Waypoint>& path,
                                                  const maps::Esdf* esdf) const {
  const std::vector<Eigen::Vector3d> points = resample(path, options_.control_spacing);
  // Tripled ends: the curve starts and ends there, at rest.
  std::vector<Eigen::Vector3d> c{points.front(), points.front()};
  c.insert(c.end(), points.begin(), points.end());
  c.push_back(points.back());
  c.push_back(points.back());
  if (points.size() < 3) return c;

  ceres::Problem problem;
  for (auto& p : c) problem.AddParameterBlock(p.data(), 3);
  for (size_t i = 1; i + 1 < c.size(); ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SecondDifference, 3, 3, 3, 3>(
                                 new SecondDifference(options_.smoothness_weight)),
                             nullptr, c[i - 1].data(), c[i].data(), c[i + 1].data());
  for (size_t i = 3; i + 3 < c.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PathDistance, 3, 3>(new PathDistance(options_.path_weight, c[i])), nullptr,
        c[i].data());
    if (esdf && options_.clearance_weight > 0.0)
      problem.AddResidualBlock(new Clearance(*esdf, options_.clearance_weight, options_.clearance), nullptr,
                               c[i].data());
  }
  for (size_t i = 0; i < 3; ++i) {
    problem.SetParameterBlockConstant(c[i].data());
    problem.SetParameterBlockConstant(c[c.size() - 1 - i].data());
  }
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

TimedPath CeresBackend::plan(const std::vector<dynamics::Waypoint>& path, double start_time,
                             const TrajectoryContext& context) const {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i].position - path[i - 1].position).norm();
  if (length < options_.sample_spacing) return fallback_.plan(path, start_time, context);  // a turn in place
  const std::vector<Eigen::Vector3d> c = refine(path, context.esdf);
  if (c.empty()) return fallback_.plan(path, start_time, context);

  // The curve, sampled densely enough for the spacing, then re-spaced by arc length.
  std::vector<Eigen::Vector3d> curve;
  const size_t segments = c.size() - 3;
  const int per_segment = std::max(
      4, static_cast<int>(std::ceil(4.0 * options_.control_spacing / options_.sample_spacing)));
  for (size_t s = 0; s < segments; ++s)
    for (int k = 0; k < per_segment; ++k) curve.push_back(bspline(c, s, static_cast<double>(k) / per_segment));
  curve.push_back(bspline(c, segments - 1, 1.0));
  std::vector<Eigen::Vector3d> p{curve.front()};
  double since = 0.0;
  for (size_t i = 1; i < curve.size(); ++i) {
    since += (curve[i] - curve[i - 1]).norm();
    if (since >= options_.sample_spacing || i + 1 == curve.size()) {
      if (i + 1 == curve.size() && since < 0.5 * options_.sample_spacing && p.size() > 1) p.pop_back();
      p.push_back(curve[i]);
      since = 0.0;
    }
  }
  const size_t n = p.size();
  if (n < 3) return fallback_.plan(path, start_time, context);

  // Curvature (Menger, from neighbours), tangents and normals at the samples.
  std::vector<double> ds(n, 0.0), kappa(n, 0.0), v(n, 0.0);
  std::vector<Eigen::Vector3d> tangent(n), normal(n, Eigen::Vector3d::Zero());
  for (size_t i = 1; i < n; ++i) ds[i] = (p[i] - p[i - 1]).norm();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = p[i == 0 ? 0 : i - 1], b = p[i], d = p[i + 1 == n ? n - 1 : i + 1];
    tangent[i] = (d - a).normalized();
    if (i == 0 || i + 1 == n) continue;
    const Eigen::Vector3d ab = b - a, bd = d - b, ad = d - a;
    const double area2 = ab.cross(bd).norm();
    kappa[i] = 2.0 * area2 / (ab.norm() * bd.norm() * ad.norm());
    // Towards the centre of curvature, orthogonal to the tangent (so |a|^2 = a_t^2 + a_n^2).
    const Eigen::Vector3d toward = (a + d) * 0.5 - b;
    const Eigen::Vector3d across = toward - toward.dot(tangent[i]) * tangent[i];
    if (across.norm() > 0.0) normal[i] = across.normalized();
  }
  const double a_max = limits_.a_max;
  const double a_normal = options_.curvature_share * a_max;
  const double a_tangential = std::sqrt(1.0 - options_.curvature_share * options_.curvature_share) * a_max;
  for (size_t i = 1; i + 1 < n; ++i)
    v[i] = kappa[i] > 0.0 ? std::min(limits_.v_max, std::sqrt(a_normal / kappa[i])) : limits_.v_max;
  for (size_t i = 1; i < n; ++i) v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * a_tangential * ds[i]));
  v[n - 1] = 0.0;
  for (size_t i = n - 1; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * a_tangential * ds[i + 1]));

  std::vector<double> t(n, 0.0);
  for (size_t i = 1; i < n; ++i) t[i] = t[i - 1] + 2.0 * ds[i] / (v[i - 1] + v[i]);
  // The yaw's own ramp; stretching time by k divides speeds by k and accelerations by k^2.
  const double yaw0 = path.front().yaw;
  const double turn = dynamics::angleDifference(path.back().yaw, yaw0);
  const double yaw_time = dynamics::rampTime(std::abs(turn), limits_.yaw_rate_max, limits_.yaw_accel_max);
  const double stretch = std::max(1.0, yaw_time / t.back());

  std::vector<dynamics::TrajectoryPoint> samples(n);
  for (size_t i = 0; i < n; ++i) {
    dynamics::TrajectoryPoint& s = samples[i];
    s.time = start_time + t[i] * stretch;
    s.position = p[i];
    const double speed = v[i] / stretch;
    s.velocity = tangent[i] * speed;
    // Tangential acceleration of the stretch ahead (behind at the end), plus centripetal.
    const size_t j = i + 1 < n ? i + 1 : i;
    const size_t k = i + 1 < n ? i : i - 1;
    const double dv2 = v[j] * v[j] - v[k] * v[k];
    const double tangential = ds[j] > 0.0 ? dv2 / (2.0 * ds[j]) : 0.0;
    s.acceleration = (tangent[i] * tangential + normal[i] * v[i] * v[i] * kappa[i]) / (stretch * stretch);
    double yaw_s, yaw_v, yaw_a;
    const double tau = std::min(t[i] * stretch, yaw_time);
    dynamics::rampState(tau, std::abs(turn), limits_.yaw_rate_max, limits_.yaw_accel_max, yaw_s, yaw_v, yaw_a);
    const double sign = turn < 0.0 ? -1.0 : 1.0;
    s.yaw = dynamics::angleDifference(yaw0 + sign * yaw_s, 0.0);
    s.yaw_rate = t[i] * stretch < yaw_time ? sign * yaw_v : 0.0;
  }
  if (context.checker)
    for (const auto& s : samples)
      if (!context.checker->isValid(s.position)) return fallback_.plan(path, start_time, context);
  return {dynamics::Trajectory(std::move(samples)), name()};
}

}  // namespace scx::planners
