#include "cartrailer/sim/fault_monitor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

const char* ToString(DetectedFault fault) {
  switch (fault) {
    case DetectedFault::kNone: return "none";
    case DetectedFault::kDriveDeviation: return "drive_deviation";
    case DetectedFault::kSteerDeviation: return "steer_deviation";
    case DetectedFault::kSetpointTimeout: return "setpoint_timeout";
  }
  return "?";
}

void FaultMonitorOptions::Validate() const {
  auto check = [](double v, bool strictly, const char* field, const char* hint) {
    if (std::isfinite(v) && (strictly ? v > 0 : v >= 0)) return;
    std::ostringstream m;
    m << "fault monitor: " << field << " = " << v << " must be finite and " << (strictly ? "> 0" : ">= 0") << "; "
      << hint;
    throw Error(m.str());
  };
  check(lag_factor, true, "lag_factor", "give the bound as a multiple of the expected lag (e.g. 3)");
  check(persistence, true, "persistence", "give how long a deviation must last in s (e.g. 0.25)");
  check(drive_allowance, false, "drive_allowance", "give the drive's play in m (e.g. 0.01)");
  check(steer_allowance, false, "steer_allowance", "give the steering's allowance in rad (e.g. 0.0175)");
  check(setpoint_timeout, false, "setpoint_timeout", "give the watchdog's timeout in s, or 0 for automatic");
}

namespace {

// The closed-loop time constant of a P(ID) loop on a plant of gain 1 / F
// (units per second per unit duty) with proportional gain kp: tau = F / kp.
// Without a proportional gain the loop has no bandwidth to speak of; the
// monitor then allows one second of lag.
double LoopTimeConstant(const PidGains& g) { return g.kp > 0 && g.feedforward > 0 ? g.feedforward / g.kp : 1.0; }

}  // namespace

FaultMonitor::FaultMonitor(const FaultMonitorOptions& options, const LowerLevelConfig& config,
                           double upper_interval)
    : options_(options),
      drive_tau_(LoopTimeConstant(config.drive)),
      steer_tau_(LoopTimeConstant(config.steer)),
      drive_count_(config.encoders.K_drv()),
      steer_count_(config.encoders.K_str()),
      timeout_(options.setpoint_timeout > 0 ? options.setpoint_timeout : 3.0 * upper_interval + 2.0 * config.period) {
  options_.Validate();
}

double FaultMonitor::DriveBound(double rate) const {
  return options_.lag_factor * std::abs(rate) * drive_tau_ + options_.drive_allowance + 2.0 * drive_count_;
}

double FaultMonitor::SteerBound(double rate) const {
  return options_.lag_factor * std::abs(rate) * steer_tau_ + options_.steer_allowance + 2.0 * steer_count_;
}

void FaultMonitor::Trip(DetectedFault fault, double t, double value, double bound) {
  if (fault_ != DetectedFault::kNone) return;
  fault_ = fault;
  fault_time_ = t;
  fault_value_ = value;
  fault_bound_ = bound;
}

DetectedFault FaultMonitor::Check(double t, const Setpoints& sp, double measured_drive, double measured_steer,
                                  bool new_command) {
  if (!options_.enabled || fault_ != DetectedFault::kNone) return fault_;
  // Watchdog: the upper level sends a command every interval.
  if (new_command || !have_command_) {
    if (new_command) have_command_ = true;
    last_command_time_ = t;
  } else if (t - last_command_time_ > timeout_ + 1e-9) {
    Trip(DetectedFault::kSetpointTimeout, t, t - last_command_time_, timeout_);
    return fault_;
  }
  // Deviations, each tripping once it has lasted `persistence`.
  auto watch = [&](double deviation, double bound, double* since, double* worst, DetectedFault kind) {
    *worst = std::max(*worst, deviation / bound);
    if (deviation <= bound) {
      *since = -1.0;
      return;
    }
    if (*since < 0) *since = t;
    if (t - *since >= options_.persistence - 1e-9) Trip(kind, t, deviation, bound);
  };
  watch(std::abs(sp.drive_position - measured_drive), DriveBound(sp.drive_rate), &drive_over_since_,
        &worst_drive_ratio_, DetectedFault::kDriveDeviation);
  watch(std::abs(sp.steer - measured_steer), SteerBound(sp.steer_rate), &steer_over_since_, &worst_steer_ratio_,
        DetectedFault::kSteerDeviation);
  return fault_;
}

}  // namespace cartrailer
