#pragma once
// The autonomous mode (paper Fig. 3) in simulated time: the tracking
// controller (upper level, every set-point interval) computes
// u = u_ff - K_k (x_hat - x_d) (eq. 17) from the dead-reckoning estimate and
// turns it into drive and steering position set points for the lower level,
// which runs every 5 ms against the simulated CATmobile. Both run on the
// runtime (sim/runtime.h): in simulated time by default (deterministic), or
// in wall-clock time with the lower level on its own thread
// (options.runtime.clock), where a key on standard input is an e-stop.
#include <Eigen/Dense>
#include <vector>

#include "cartrailer/control/lqr.h"
#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/fault_injection.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/sim/runtime.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer {

struct AutonomousOptions {
  LowerLevelConfig lower;
  // Time the controller keeps regulating to the final set point after the
  // trajectory ends, s. >= 0.
  double settle_time = 1.0;
  // Track with u = u_ff alone (no feedback): for checking the feedforward.
  bool feedforward_only = false;
  // Truth starts here when set (size state_dim); else at the trajectory's
  // first set point. The controller always believes x_d(0) (plus
  // believed_steer_offset on the steering).
  Eigen::VectorXd true_start;
  // The steering angle the controller believes at start minus x_d(0)'s, rad
  // (a calibration result goes here).
  double believed_steer_offset = 0.0;
  // When set (size state_dim), dead reckoning starts here instead of at
  // x_d(0) (believed_steer_offset is still added).
  Eigen::VectorXd believed_start;
  unsigned seed = 1;
  // The clock, the e-stop (keys to watch; the controlled stop's
  // deceleration and hold) and the steering set-point limit (the smaller of
  // runtime.steer_limit and the profile's hard stops is used). After an
  // e-stop the run ends once the car has stopped, before or after the
  // trajectory's end.
  RuntimeOptions runtime;
  // Fault detection in the lower level (runtime.monitor is switched on
  // unless this is false): a fault stops the car (StopReason::kFault).
  bool detect_faults = true;
  // A fault to inject (none by default): kSetpointLate in the upper level;
  // the plant's faults by the simulator overload, which wraps the simulator
  // in a FaultInjectingPlant (the plant overload leaves them to its plant).
  FaultSpec fault;
};

// One row per lower-level period.
struct AutonomousLog {
  std::vector<double> t;
  Eigen::MatrixXd x_desired, x_estimated, x_true;  // state_dim x rows
  // Rows: drive_pwm, steer_pwm, drive_setpoint (m), steer_setpoint (rad), u1 (m/s), u2 (rad/s).
  Eigen::MatrixXd commands;
  // Rows: drive, steer, front_left, front_right, jackknife1.. counts.
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic> counts;
  // The runtime's account: ticks, the e-stop if any, and in wall-clock time
  // the jitter and deadline misses.
  RuntimeReport runtime;
  // Wall clock only: periods not logged because the log's preallocated
  // room (the run plus the longest controlled stop) was full. Normally 0.
  std::int64_t dropped_rows = 0;
  int rows() const { return static_cast<int>(t.size()); }
};

// Runs the closed loop over the trajectory (plus settle_time) on `plant`,
// whatever drives the vehicle (a driver of the real CATmobile, the
// simulator, a fault injector around either): the vehicle software sees only
// its encoder counts and PWM calls. x_true is the plant's simulator truth,
// NaN when it has none. true_start, seed and the profile are the
// simulator's business and are not used here; runtime.steer_limit is used
// as given.
AutonomousLog RunAutonomous(const Vehicle& vehicle, const Trajectory& trajectory,
                            const FiniteHorizonLqrResult& gains, RuntimePlant& plant,
                            const AutonomousOptions& options);

// On a simulated CATmobile built here from `profile`, options.true_start and
// options.seed (wrapped in a FaultInjectingPlant when options.fault is a
// plant fault). Deterministic for a given seed in simulated time.
AutonomousLog RunAutonomous(const Vehicle& vehicle, const Trajectory& trajectory,
                            const FiniteHorizonLqrResult& gains, const SimProfile& profile,
                            const AutonomousOptions& options);

}  // namespace cartrailer
