#pragma once
// Fault detection in the lower level (issue 11 item 7): every tick the
// commanded motion (the position set points the lower level is tracking) is
// compared with the measured motion (the drive encoder's travel, the steering
// encoder's angle). A healthy drive train follows its set points within the
// error the PID loops are expected to leave; a stuck or dropping encoder, a
// stuck steering servo or a dead or saturated drive motor make the deviation
// grow past that bound. A watchdog on the upper level's set points catches a
// late (or hung) main routine. The derivation of the bounds is in
// ../../docs/runtime.md ("Faults").
#include <cstdint>

#include "cartrailer/sim/lower_level.h"

namespace cartrailer {

// What the monitor detected.
enum class DetectedFault : int {
  kNone = 0,
  kDriveDeviation = 1,   // measured rear-wheel travel left its set point
  kSteerDeviation = 2,   // measured steering angle left its set point
  kSetpointTimeout = 3,  // no new set point from the upper level in time
};
// "none", "drive_deviation", "steer_deviation", "setpoint_timeout".
const char* ToString(DetectedFault fault);

struct FaultMonitorOptions {
  // Off by default: the operating modes that track a smooth trajectory
  // (autonomous) switch it on; step inputs (test mode, teleop's steering
  // steps) leave a transient error by design.
  bool enabled = false;
  // The deviation bound is this many times the loop's expected lag (below)
  // plus the fixed allowances. > 0.
  double lag_factor = 3.0;
  // A deviation counts as a fault once it has been beyond the bound for this
  // long, s (> 0): several time constants of both loops (about 60 and 30 ms
  // with the default gains), so that no transient trips it.
  double persistence = 0.25;
  // Drive allowance, m (>= 0): play between the motor and the wheel (chain
  // backlash; 0.14 in in the realistic profile) and the integral's slack.
  double drive_allowance = 0.01;
  // Steering allowance, rad (>= 0): the calibration's error on the initial
  // angle, which the hard stops expose (the set point may sit at a limit the
  // true steering cannot reach by that much).
  double steer_allowance = 1.0 * 3.14159265358979323846 / 180.0;
  // Watchdog: the longest gap between two new set points, s. 0 (the
  // default) takes 3 upper-level intervals plus 2 lower-level periods.
  double setpoint_timeout = 0.0;
  void Validate() const;
};

// Runs on the lower level's thread; allocates nothing.
class FaultMonitor {
 public:
  // config: the lower level's (its gains give the expected lag);
  // upper_interval: the upper level's interval, s.
  FaultMonitor(const FaultMonitorOptions& options, const LowerLevelConfig& config, double upper_interval);

  // The bounds for a set point moving at `rate` (m/s, rad/s): the expected
  // lag of each loop, rate times its closed-loop time constant tau = F / kp
  // (F: the feedforward, duty per unit rate, i.e. the plant's inverse gain as
  // the PID models it), times lag_factor, plus the allowance and two encoder
  // counts.
  double DriveBound(double rate) const;
  double SteerBound(double rate) const;

  // One tick at time t: the set points in effect, the measured drive travel
  // (m) and steering angle (rad), and whether a new command arrived this
  // tick. Returns the first fault detected (and keeps returning it).
  DetectedFault Check(double t, const Setpoints& setpoints, double measured_drive, double measured_steer,
                      bool new_command);

  DetectedFault fault() const { return fault_; }
  double fault_time() const { return fault_time_; }
  // The deviation (m or rad) or the gap (s) that tripped it, and its bound.
  double fault_value() const { return fault_value_; }
  double fault_bound() const { return fault_bound_; }
  // The largest ratio deviation / bound seen so far (drive, steering): how
  // close a healthy run came to a fault.
  double worst_drive_ratio() const { return worst_drive_ratio_; }
  double worst_steer_ratio() const { return worst_steer_ratio_; }

 private:
  void Trip(DetectedFault fault, double t, double value, double bound);

  FaultMonitorOptions options_;
  double drive_tau_, steer_tau_;
  double drive_count_, steer_count_;  // one encoder count, m and rad
  double timeout_;
  double drive_over_since_ = -1.0, steer_over_since_ = -1.0;
  double last_command_time_ = 0.0;
  bool have_command_ = false;
  DetectedFault fault_ = DetectedFault::kNone;
  double fault_time_ = 0.0, fault_value_ = 0.0, fault_bound_ = 0.0;
  double worst_drive_ratio_ = 0.0, worst_steer_ratio_ = 0.0;
};

}  // namespace cartrailer
