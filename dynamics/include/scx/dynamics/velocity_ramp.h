#pragma once
// Velocity-ramp timing of straight segments (the paper's segment cost, Sec. IV-D, as in Active3D):
// position and yaw each follow a trapezoidal velocity profile from rest to rest, concurrently; the
// segment takes as long as the slower of the two.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/dynamics/trajectory.h"

namespace scx::dynamics {

struct RampLimits : core::Options<RampLimits> {
  double v_max = 1.0;                 // [m/s]
  double a_max = 1.0;                 // [m/s^2]
  double yaw_rate_max = 0.5 * M_PI;   // [rad/s] (90 deg/s)
  double yaw_accel_max = 0.5 * M_PI;  // [rad/s^2]
  double sample_rate = 20.0;          // [Hz] of the sampled trajectory

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("v_max", v_max, Range::positive(), "m/s", "speed limit");
    v.number("a_max", a_max, Range::positive(), "m/s^2", "acceleration limit");
    v.degrees("yaw_rate_deg", yaw_rate_max, Range::positive(), "yaw rate limit [deg/s]");
    v.degrees("yaw_accel_deg", yaw_accel_max, Range::positive(), "yaw acceleration limit [deg/s^2]");
    v.number("sample_rate", sample_rate, Range::closed(1, 1000), "Hz", "of the sampled trajectory");
  }
};

// Time to travel `distance` from rest to rest with speed limit v and acceleration limit a:
// d / v + v / a when the cruise speed is reached (d >= v^2 / a), else 2 sqrt(d / a).
double rampTime(double distance, double v_max, double a_max);
// Distance and speed after time t along that profile (0 <= t <= rampTime).
void rampState(double t, double distance, double v_max, double a_max, double& s, double& v, double& a);

// A 1-D motion from position 0 with velocity v0 to rest at `distance` (either sign) within
// |v| <= v_max and |a| <= a_max. When v0 points away from the target, exceeds v_max or cannot stop
// before the target, it first brakes to rest and then ramps from rest; otherwise it accelerates (or
// keeps its speed), cruises and decelerates. With v0 = 0 it is the rest-to-rest ramp of rampTime.
class RampProfile {
 public:
  RampProfile(double distance, double v0, double v_max, double a_max);
  double duration() const;
  // Position, velocity and acceleration at time t (held at rest after the end).
  void state(double t, double& s, double& v, double& a) const;

 private:
  struct Phase {
    double duration, acceleration;
  };
  void rampFrom(double distance, double v0, double v_max, double a_max);
  double v0_;
  std::vector<Phase> phases_;
};

struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  bool view = true;  // a viewpoint (the camera should face `yaw` there); false for a pass-through point
  // A pass-through point where the camera should face `yaw` by the time the robot passes (a yaw key
  // that, unlike a view, does not draw a refined curve through the point itself).
  bool aim = false;
};

// Execution time of the straight segment from -> to (position and yaw concurrently).
double segmentTime(const Waypoint& from, const Waypoint& to, const RampLimits& limits);
// The same from a moving state: the velocity along the segment starts its ramp (RampProfile), the
// velocity across it must be braked meanwhile (|v_across| / a_max), and the yaw turns from its rate.
// Equal to segmentTime at rest.
double segmentTime(const TrajectoryPoint& from, const Waypoint& to, const RampLimits& limits);

// From `start` (possibly moving) to rest: the position brakes along its velocity at a_max and the yaw
// at yaw_accel_max, concurrently, sampled at limits.sample_rate; only `start` when it is at rest.
Trajectory brakingTrajectory(const TrajectoryPoint& start, const RampLimits& limits);

// The path through the waypoints, each segment timed by its ramps and sampled at limits.sample_rate
// (plus the exact segment ends), starting at time `start_time`.
Trajectory rampTrajectory(const std::vector<Waypoint>& path, const RampLimits& limits, double start_time = 0.0);

}  // namespace scx::dynamics
