#pragma once
// A trajectory-tracking controller for the MAV model: feed-forward acceleration plus PD feedback on
// position and velocity, compensating gravity and drag, saturated to the thrust limits; yaw follows
// with a proportional term on the yaw error plus the reference yaw rate, saturated to the yaw rate.
#include <string>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/dynamics/trajectory.h"

namespace scx::dynamics {

constexpr double kGravity = 9.81;  // [m/s^2]

struct TrackingGains : core::Options<TrackingGains> {
  double position = 6.0;
  double velocity = 4.5;
  double yaw = 4.0;
  double max_yaw_rate = 2.0;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("position", position, Range::positive(), "1/s^2", "feedback gain on the position error");
    v.number("velocity", velocity, Range::positive(), "1/s", "feedback gain on the velocity error");
    v.number("yaw", yaw, Range::positive(), "1/s", "feedback gain on the yaw error");
    v.number("max_yaw_rate", max_yaw_rate, Range::positive(), "rad/s", "commanded yaw rate limit");
  }
};

struct ControlCommand {
  Eigen::Vector3d thrust;  // specific thrust [m/s^2], world frame
  double yaw_rate;         // [rad/s]
};

class TrackingController {
 public:
  TrackingController(const TrackingGains& gains, double drag, double max_thrust, double min_thrust_z)
      : gains_(gains), drag_(drag), max_thrust_(max_thrust), min_thrust_z_(min_thrust_z) {}

  ControlCommand command(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double yaw,
                         const TrajectoryPoint& reference) const;

 private:
  TrackingGains gains_;
  double drag_;
  double max_thrust_;
  double min_thrust_z_;
};

}  // namespace scx::dynamics
