#include "scx/dynamics/mav_model.h"

#include <cmath>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "scx/core/error.h"

namespace scx::dynamics {
namespace {

// Packed state: position (3), velocity (3), specific thrust (3), yaw, yaw rate.
constexpr int kStateSize = 11;

void pack(const MavState& s, double* y) {
  for (int i = 0; i < 3; ++i) {
    y[i] = s.position[i];
    y[3 + i] = s.velocity[i];
    y[6 + i] = s.thrust[i];
  }
  y[9] = s.yaw;
  y[10] = s.yaw_rate;
}

MavState unpack(double t, const double* y) {
  MavState s;
  s.time = t;
  for (int i = 0; i < 3; ++i) {
    s.position[i] = y[i];
    s.velocity[i] = y[3 + i];
    s.thrust[i] = y[6 + i];
  }
  s.yaw = std::remainder(y[9], 2.0 * M_PI);
  s.yaw_rate = y[10];
  return s;
}

}  // namespace

struct MavSimulator::Solver {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* cvode = nullptr;

  ~Solver() {
    if (cvode) CVodeFree(&cvode);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

MavSimulator::MavSimulator(const MavOptions& options)
    : options_(options),
      controller_(options.gains, options.drag, options.max_thrust, options.min_thrust_z),
      solver_(std::make_unique<Solver>()) {
  options_.validate("dynamics");
  Solver& s = *solver_;
  if (SUNContext_Create(nullptr, &s.context) != 0) throw Error("dynamics: cannot create a SUNDIALS context");
  s.y = N_VNew_Serial(kStateSize, s.context);
  pack(state_, N_VGetArrayPointer(s.y));
  s.cvode = CVodeCreate(CV_BDF, s.context);
  auto rhs = [](realtype t, N_Vector y, N_Vector dy, void* self) {
    static_cast<const MavSimulator*>(self)->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(dy));
    return 0;
  };
  s.matrix = SUNDenseMatrix(kStateSize, kStateSize, s.context);
  s.linear_solver = SUNLinSol_Dense(s.y, s.matrix, s.context);
  if (!s.cvode || !s.matrix || !s.linear_solver || CVodeInit(s.cvode, rhs, 0.0, s.y) != CV_SUCCESS ||
      CVodeSStolerances(s.cvode, options_.relative_tolerance, options_.absolute_tolerance) != CV_SUCCESS ||
      CVodeSetUserData(s.cvode, this) != CV_SUCCESS ||
      CVodeSetLinearSolver(s.cvode, s.linear_solver, s.matrix) != CV_SUCCESS ||
      CVodeSetMaxNumSteps(s.cvode, 100000) != CV_SUCCESS)
    throw Error("dynamics: cannot set up CVODE");
}

MavSimulator::~MavSimulator() = default;

void MavSimulator::reset(const MavState& state) { state_ = state; }

void MavSimulator::derivative(double t, const double* y, double* dy) const {
  const MavState s = unpack(t, y);
  const TrajectoryPoint ref = reference_ ? reference_->sample(t) : TrajectoryPoint{t, s.position};
  const ControlCommand u = controller_.command(s.position, s.velocity, y[9], ref);
  const Eigen::Vector3d accel = s.thrust - Eigen::Vector3d(0, 0, kGravity) - options_.drag * s.velocity;
  for (int i = 0; i < 3; ++i) {
    dy[i] = s.velocity[i];
    dy[3 + i] = accel[i];
    dy[6 + i] = (u.thrust[i] - s.thrust[i]) / options_.thrust_time_constant;
  }
  dy[9] = s.yaw_rate;
  dy[10] = (u.yaw_rate - s.yaw_rate) / options_.yaw_time_constant;
}

std::vector<MavState> MavSimulator::fly(const Trajectory& reference, double t_end) {
  std::vector<MavState> out;
  if (!(t_end > state_.time)) return out;
  Solver& s = *solver_;
  reference_ = &reference;
  double* y = N_VGetArrayPointer(s.y);
  pack(state_, y);
  // The reference interpolates its samples linearly, so the right-hand side has kinks at sample
  // times: steps no longer than the output period keep the error control honest there.
  const double dt = 1.0 / options_.output_rate;
  if (CVodeReInit(s.cvode, state_.time, s.y) != CV_SUCCESS || CVodeSetMaxStep(s.cvode, dt) != CV_SUCCESS ||
      CVodeSetStopTime(s.cvode, t_end) != CV_SUCCESS)
    throw Error("dynamics: cannot restart CVODE");
  const double t0 = state_.time;
  for (long k = 1;; ++k) {
    const double target = std::min(t_end, t0 + k * dt);
    double reached = 0.0;
    const int flag = CVode(s.cvode, target, s.y, &reached, CV_NORMAL);
    if (flag < 0)
      throw Error("dynamics: CVODE failed with flag " + std::to_string(flag) + " at t = " + std::to_string(reached));
    out.push_back(unpack(target, y));
    if (target >= t_end) break;
  }
  reference_ = nullptr;
  state_ = out.back();
  return out;
}

}  // namespace scx::dynamics
