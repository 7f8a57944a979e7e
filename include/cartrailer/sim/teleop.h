#pragma once
// The teleoperation mode (paper III-B): a person drives the CATmobile. The
// paper's four-channel radio becomes the keyboard: keys set a target speed
// and a steering set point in steps, and the upper level hands them to the
// same lower level as every other mode, through the runtime (sim/runtime.h).
//
//   w / up      speed target + speed_step     s / down   speed target - speed_step
//   a / left    steering + steer_step (left)  d / right  steering - steer_step
//   space       speed target 0 (the car slows at `acceleration`)
//   q           controlled stop (RuntimeOptions::stop_deceleration), then end
//
// End of input (a closed stdin) is q.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/sim/runtime.h"

namespace cartrailer {

// What the live view shows, every status_interval.
struct TeleopStatus {
  double t = 0.0;               // s since the start
  LowerSnapshot latest;         // estimate, set points, PWM
  double target_speed = 0.0;    // m/s, set by the keys
  double speed = 0.0;           // m/s, the drive set point's rate (slewing to the target)
  double target_steer = 0.0;    // rad
  Key last_key = Key::kNone;
};

struct TeleopOptions {
  LowerLevelConfig lower;
  // Clock: kWallClock for a person at the keyboard, kSimulated for scripted
  // keys (tests, demos). watch_stdin and estop_keys are not used: the keys
  // are the teleoperation's own (q stops).
  RuntimeOptions runtime;
  // Speed target change per key press, m/s (> 0; default 2 in/s), and its
  // bound, m/s (>= speed_step; default 12 in/s, twice the experiments').
  double speed_step = 2.0 * 0.0254;
  double max_speed = 12.0 * 0.0254;
  // The drive set point's rate slews to the target at this rate, m/s^2 (> 0;
  // default 0.25 m/s^2).
  double acceleration = 0.25;
  // Steering set point change per key press, rad (> 0; default 1 deg), and
  // its bound, rad (default 14 deg, inside the 15 deg hard stops).
  double steer_step = 1.0 * M_PI / 180.0;
  double max_steer = 14.0 * M_PI / 180.0;
  // The upper level's interval (a multiple of lower.period), s; default 20 ms.
  double update_interval = 0.02;
  // on_status is called every status_interval s (> 0), on the upper level's
  // thread. May be empty.
  double status_interval = 0.1;
  std::function<void(const TeleopStatus&)> on_status;
  // At max_duration s (> 0; default 300 s) the car comes to a controlled
  // stop and the run ends, if q did not come first; the log is
  // preallocated for it.
  double max_duration = 300.0;
  unsigned seed = 1;
  void Validate() const;
};

// One column per lower-level period, as AutonomousLog.
struct TeleopLog {
  std::vector<double> t;
  Eigen::MatrixXd x_estimated, x_true;  // state_dim x rows
  // Rows: drive_pwm, steer_pwm, drive_setpoint (m), steer_setpoint (rad),
  // speed (drive set-point rate, m/s), steer_rate (rad/s).
  Eigen::MatrixXd commands;
  int rows() const { return static_cast<int>(t.size()); }
};

struct TeleopKeyEvent {
  double t = 0.0;  // when the upper level read it, s
  Key key = Key::kNone;
};

struct TeleopResult {
  TeleopLog log;
  std::vector<TeleopKeyEvent> keys;
  RuntimeReport runtime;
};

// Drives the simulated CATmobile from `keys`, starting (truth and belief) at
// x0 (size state_dim; the profile's steering offset is added to the truth).
TeleopResult RunTeleop(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0, KeySource& keys,
                       const TeleopOptions& options);
// The same on any vehicle (`plant`: a driver, the simulator, a fault
// injector): x0 is what dead reckoning starts from; x_true is the plant's
// simulator truth, NaN without one; runtime.steer_limit is used as given.
TeleopResult RunTeleop(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0, KeySource& keys,
                       const TeleopOptions& options);

}  // namespace cartrailer
