#include "scx/dynamics/velocity_ramp.h"

#include <algorithm>
#include <cmath>

namespace scx::dynamics {

double rampTime(double distance, double v_max, double a_max) {
  if (distance <= 0.0) return 0.0;
  if (distance >= v_max * v_max / a_max) return distance / v_max + v_max / a_max;
  return 2.0 * std::sqrt(distance / a_max);
}

void rampState(double t, double distance, double v_max, double a_max, double& s, double& v, double& a) {
  const double total = rampTime(distance, v_max, a_max);
  t = std::clamp(t, 0.0, total);
  // Peak speed: v_max on a trapezoid, sqrt(a d) on a triangle; accelerate and decelerate for t_a each.
  const double peak = std::min(v_max, std::sqrt(a_max * distance));
  const double t_a = peak / a_max;
  if (t < t_a) {
    s = 0.5 * a_max * t * t;
    v = a_max * t;
    a = a_max;
  } else if (t <= total - t_a) {
    s = 0.5 * a_max * t_a * t_a + peak * (t - t_a);
    v = peak;
    a = 0.0;
  } else {
    const double r = total - t;
    s = distance - 0.5 * a_max * r * r;
    v = a_max * r;
    a = -a_max;
  }
}

RampProfile::RampProfile(double distance, double v0, double v_max, double a_max) : v0_(v0) {
  const double dir = distance > 0.0 ? 1.0 : distance < 0.0 ? -1.0 : (v0 < 0.0 ? -1.0 : 1.0);
  const double toward = dir * v0;  // speed towards the target
  if (toward >= 0.0 && toward <= v_max && toward * toward <= 2.0 * a_max * std::abs(distance)) {
    rampFrom(distance, v0, v_max, a_max);
    return;
  }
  const double braking = std::abs(v0) / a_max;
  phases_.push_back({braking, v0 > 0.0 ? -a_max : a_max});
  rampFrom(distance - 0.5 * v0 * braking, 0.0, v_max, a_max);
}

// Appends the phases from v0 (towards the target, able to stop before it) to rest at the target.
void RampProfile::rampFrom(double distance, double v0, double v_max, double a_max) {
  const double d = std::abs(distance), dir = distance < 0.0 ? -1.0 : 1.0, u = dir * v0;
  if (d <= 0.0) return;
  // Peak speed: v_max when there is room to cruise, else where the speed-up meets the braking.
  const double peak = std::min(v_max, std::sqrt(a_max * d + 0.5 * u * u));
  const double up = (peak - u) / a_max, down = peak / a_max;
  const double cruise = std::max(0.0, (d - (peak * peak - u * u) / (2.0 * a_max) - peak * peak / (2.0 * a_max)) / peak);
  if (up > 0.0) phases_.push_back({up, dir * a_max});
  if (cruise > 0.0) phases_.push_back({cruise, 0.0});
  phases_.push_back({down, -dir * a_max});
}

double RampProfile::duration() const {
  double t = 0.0;
  for (const Phase& p : phases_) t += p.duration;
  return t;
}

void RampProfile::state(double t, double& s, double& v, double& a) const {
  s = 0.0;
  v = v0_;
  a = 0.0;
  for (const Phase& p : phases_) {
    const double dt = std::min(std::max(t, 0.0), p.duration);
    s += v * dt + 0.5 * p.acceleration * dt * dt;
    v += p.acceleration * dt;
    if (t < p.duration) {
      a = p.acceleration;
      return;
    }
    t -= p.duration;
  }
  v = 0.0;  // at rest after the end (removes the rounding of the last phase)
}

double segmentTime(const Waypoint& from, const Waypoint& to, const RampLimits& limits) {
  const double translation = rampTime((to.position - from.position).norm(), limits.v_max, limits.a_max);
  const double rotation =
      rampTime(std::abs(angleDifference(to.yaw, from.yaw)), limits.yaw_rate_max, limits.yaw_accel_max);
  return std::max(translation, rotation);
}

double segmentTime(const TrajectoryPoint& from, const Waypoint& to, const RampLimits& limits) {
  const Eigen::Vector3d d = to.position - from.position;
  const double distance = d.norm();
  const Eigen::Vector3d u = distance > 0.0 ? Eigen::Vector3d(d / distance) : Eigen::Vector3d::Zero();
  const double along = from.velocity.dot(u);
  const double across = (from.velocity - along * u).norm();
  const double translation =
      std::max(RampProfile(distance, along, limits.v_max, limits.a_max).duration(), across / limits.a_max);
  const double rotation =
      RampProfile(angleDifference(to.yaw, from.yaw), from.yaw_rate, limits.yaw_rate_max, limits.yaw_accel_max)
          .duration();
  return std::max(translation, rotation);
}

Trajectory brakingTrajectory(const TrajectoryPoint& start, const RampLimits& limits) {
  const double speed = start.velocity.norm();
  const double duration = std::max(speed / limits.a_max, std::abs(start.yaw_rate) / limits.yaw_accel_max);
  const Eigen::Vector3d dir = speed > 0.0 ? Eigen::Vector3d(start.velocity / speed) : Eigen::Vector3d::Zero();
  std::vector<TrajectoryPoint> samples{start};
  samples.front().acceleration = -limits.a_max * dir;
  const double yaw_dir = start.yaw_rate < 0.0 ? -1.0 : 1.0, yaw_speed = std::abs(start.yaw_rate);
  const int steps = static_cast<int>(std::ceil(duration * limits.sample_rate - 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(duration, k / limits.sample_rate);
    const double tp = std::min(t, speed / limits.a_max), ty = std::min(t, yaw_speed / limits.yaw_accel_max);
    TrajectoryPoint p;
    p.time = start.time + t;
    p.position = start.position + dir * (speed * tp - 0.5 * limits.a_max * tp * tp);
    p.velocity = dir * (speed - limits.a_max * tp);
    p.acceleration = t < speed / limits.a_max ? Eigen::Vector3d(-limits.a_max * dir) : Eigen::Vector3d::Zero();
    p.yaw = angleDifference(start.yaw + yaw_dir * (yaw_speed * ty - 0.5 * limits.yaw_accel_max * ty * ty), 0.0);
    p.yaw_rate = yaw_dir * (yaw_speed - limits.yaw_accel_max * ty);
    samples.push_back(p);
  }
  return Trajectory(std::move(samples));
}

Trajectory rampTrajectory(const std::vector<Waypoint>& path, const RampLimits& limits, double start_time) {
  std::vector<TrajectoryPoint> samples;
  if (path.empty()) return Trajectory();
  double t0 = start_time;
  TrajectoryPoint first;
  first.time = t0;
  first.position = path.front().position;
  first.yaw = path.front().yaw;
  samples.push_back(first);
  for (size_t i = 1; i < path.size(); ++i) {
    const Waypoint& a = path[i - 1];
    const Waypoint& b = path[i];
    const Eigen::Vector3d delta = b.position - a.position;
    const double length = delta.norm();
    const Eigen::Vector3d dir = length > 0 ? Eigen::Vector3d(delta / length) : Eigen::Vector3d::Zero();
    const double turn = angleDifference(b.yaw, a.yaw);
    const double sign = turn < 0 ? -1.0 : 1.0;
    const double duration = segmentTime(a, b, limits);
    const int steps = std::max(1, static_cast<int>(std::ceil(duration * limits.sample_rate - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const double t = std::min(duration, k / limits.sample_rate);
      double s, v, acc, ys, yv, ya;
      rampState(t, length, limits.v_max, limits.a_max, s, v, acc);
      rampState(t, std::abs(turn), limits.yaw_rate_max, limits.yaw_accel_max, ys, yv, ya);
      TrajectoryPoint p;
      p.time = t0 + t;
      p.position = a.position + s * dir;
      p.velocity = v * dir;
      p.acceleration = acc * dir;
      p.yaw = a.yaw + sign * ys;
      p.yaw_rate = sign * yv;
      samples.push_back(p);
    }
    t0 += duration;
  }
  return Trajectory(std::move(samples));
}

}  // namespace scx::dynamics
