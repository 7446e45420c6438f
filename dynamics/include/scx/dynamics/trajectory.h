#pragma once
// A time-parametrised MAV trajectory: position, velocity, acceleration and yaw over time. Trajectory
// back-ends (planners/) produce it; the tracking controller and the mission's dynamics consume it.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scx::dynamics {

struct TrajectoryPoint {
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double yaw_rate = 0.0;

  static TrajectoryPoint atRest(double time, const Eigen::Vector3d& position, double yaw) {
    TrajectoryPoint p;
    p.time = time;
    p.position = position;
    p.yaw = yaw;
    return p;
  }
};

// Samples in increasing time; sample(t) interpolates linearly between them and holds the end points
// (at rest) outside [startTime, endTime].
class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<TrajectoryPoint> samples);  // throws scx::Error if times decrease

  bool empty() const { return samples_.empty(); }
  double startTime() const { return samples_.empty() ? 0.0 : samples_.front().time; }
  double endTime() const { return samples_.empty() ? 0.0 : samples_.back().time; }
  double duration() const { return endTime() - startTime(); }
  const std::vector<TrajectoryPoint>& samples() const { return samples_; }

  TrajectoryPoint sample(double t) const;
  // The part from t on: sample(t), then the samples after t (the end point alone from endTime()).
  Trajectory after(double t) const;
  // Appends another trajectory that starts where this one ends (times are shifted to follow on).
  void append(const Trajectory& next);

 private:
  std::vector<TrajectoryPoint> samples_;
};

// Smallest signed angle a - b in (-pi, pi].
double angleDifference(double a, double b);

}  // namespace scx::dynamics
