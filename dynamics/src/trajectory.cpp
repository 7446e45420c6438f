#include "scx/dynamics/trajectory.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"

namespace scx::dynamics {
namespace {

// The first of `samples` later than t.
std::vector<TrajectoryPoint>::const_iterator firstAfter(const std::vector<TrajectoryPoint>& samples, double t) {
  return std::upper_bound(samples.begin(), samples.end(), t,
                          [](double time, const TrajectoryPoint& p) { return time < p.time; });
}

}  // namespace

double angleDifference(double a, double b) {
  double d = std::fmod(a - b, 2.0 * M_PI);
  if (d <= -M_PI) d += 2.0 * M_PI;
  if (d > M_PI) d -= 2.0 * M_PI;
  return d;
}

Trajectory::Trajectory(std::vector<TrajectoryPoint> samples) : samples_(std::move(samples)) {
  for (size_t i = 1; i < samples_.size(); ++i)
    if (!(samples_[i].time >= samples_[i - 1].time))
      throw Error("trajectory: sample times must not decrease (sample " + std::to_string(i) + ")");
}

TrajectoryPoint Trajectory::sample(double t) const {
  if (samples_.empty()) return TrajectoryPoint{t};
  auto at_rest = [t](TrajectoryPoint p) {
    p.time = t;
    p.velocity.setZero();
    p.acceleration.setZero();
    p.yaw_rate = 0.0;
    return p;
  };
  if (t <= samples_.front().time) return at_rest(samples_.front());
  if (t >= samples_.back().time) return at_rest(samples_.back());
  const auto it = firstAfter(samples_, t);
  const TrajectoryPoint& b = *it;
  const TrajectoryPoint& a = *(it - 1);
  const double span = b.time - a.time;
  const double w = span > 0 ? (t - a.time) / span : 1.0;
  TrajectoryPoint p;
  p.time = t;
  p.position = (1 - w) * a.position + w * b.position;
  p.velocity = (1 - w) * a.velocity + w * b.velocity;
  p.acceleration = (1 - w) * a.acceleration + w * b.acceleration;
  p.yaw = a.yaw + w * angleDifference(b.yaw, a.yaw);
  p.yaw_rate = (1 - w) * a.yaw_rate + w * b.yaw_rate;
  return p;
}

Trajectory Trajectory::after(double t) const {
  if (samples_.empty()) return {};
  std::vector<TrajectoryPoint> rest{sample(t)};
  rest.insert(rest.end(), firstAfter(samples_, t), samples_.end());
  return Trajectory(std::move(rest));
}

void Trajectory::append(const Trajectory& next) {
  if (next.empty()) return;
  const double shift = empty() ? 0.0 : endTime() - next.startTime();
  for (size_t i = empty() ? 0 : 1; i < next.samples_.size(); ++i) {
    TrajectoryPoint p = next.samples_[i];
    p.time += shift;
    samples_.push_back(p);
  }
}

}  // namespace scx::dynamics
