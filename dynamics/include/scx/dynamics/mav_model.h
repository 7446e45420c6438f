#pragma once
// The simulated MAV: translational dynamics with a thrust limit, linear drag and a first-order lag
// between commanded and actual thrust, plus yaw with a rate lag, closed by the tracking controller and
// integrated with SUNDIALS CVODE (BDF, dense). The flown states, not the planned ones, drive the
// camera in a mission.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/dynamics/tracking_controller.h"
#include "scx/dynamics/trajectory.h"

namespace scx::dynamics {

struct MavState {
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d thrust = Eigen::Vector3d(0, 0, kGravity);  // specific thrust [m/s^2], world frame
  double yaw = 0.0;
  double yaw_rate = 0.0;
};

struct MavOptions : core::Options<MavOptions> {
  double max_thrust = 2.0 * kGravity;  // thrust-to-weight 2
  double min_thrust_z = 0.1 * kGravity;
  double drag = 0.3;
  double thrust_time_constant = 0.05;
  double yaw_time_constant = 0.1;
  double output_rate = 100.0;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  TrackingGains gains;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("max_thrust", max_thrust, Range{kGravity, Range::kInf, true}, "m/s^2",
             "specific thrust limit (above gravity, to hover)");
    v.number("min_thrust_z", min_thrust_z, Range::closedOpen(0, kGravity), "m/s^2",
             "least vertical thrust (rotors cannot pull down)");
    v.number("drag", drag, Range::nonNegative(), "1/s", "linear drag per unit mass");
    v.number("thrust_time_constant", thrust_time_constant, Range::positive(), "s", "lag of the thrust");
    v.number("yaw_time_constant", yaw_time_constant, Range::positive(), "s", "lag of the yaw rate");
    v.number("output_rate", output_rate, Range::closed(1, 10000), "Hz", "of the returned states");
    v.number("relative_tolerance", relative_tolerance, Range::positive(), "", "CVODE's");
    v.number("absolute_tolerance", absolute_tolerance, Range::positive(), "", "CVODE's");
    v.section("gains", gains);
  }
};

class MavSimulator {
 public:
  explicit MavSimulator(const MavOptions& options);
  ~MavSimulator();
  MavSimulator(const MavSimulator&) = delete;
  MavSimulator& operator=(const MavSimulator&) = delete;

  void reset(const MavState& state);
  const MavState& state() const { return state_; }
  // Tracks `reference` from the current time until t_end; returns the states at output_rate (and at
  // t_end), the last of which becomes the current state. Throws scx::Error if CVODE fails.
  std::vector<MavState> fly(const Trajectory& reference, double t_end);

  // d/dt of the packed state under the controller following `reference` (used by CVODE and tests).
  void derivative(double t, const double* y, double* dy) const;

 private:
  struct Solver;
  MavOptions options_;
  TrackingController controller_;
  MavState state_;
  const Trajectory* reference_ = nullptr;
  std::unique_ptr<Solver> solver_;
};

}  // namespace scx::dynamics
