#include "cartrailer/sim/lower_level.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {

void PidGains::Validate(const char* which) const {
  for (double v : {kp, ki, kd, feedforward, integral_limit}) {
    Require(std::isfinite(v) && v >= 0, std::string("lower level: the ") + which +
                                            " PID gains must be finite and >= 0");
  }
}

double Pid::Update(double setpoint, double setpoint_rate, double measured, double dt) {
  const double error = setpoint - measured;
  const double rate = have_last_ ? (measured - last_measured_) / dt : 0.0;
  last_measured_ = measured;
  have_last_ = true;
  if (gains_.ki > 0) {
    integral_ += error * dt;
    const double cap = gains_.integral_limit / gains_.ki;
    integral_ = std::clamp(integral_, -cap, cap);
  }
  const double out = gains_.kp * error + gains_.ki * integral_ - gains_.kd * rate +
                     gains_.feedforward * setpoint_rate;
  return std::clamp(out, -1.0, 1.0);
}

namespace {

DeadReckoningOptions DeadReckoningFor(const Vehicle& vehicle, const LowerLevelConfig& config) {
  DeadReckoningOptions o;
  o.front_wheel_distance = config.front_wheel_distance;
  o.geometry.wheelbase = vehicle.params().wheelbase;  // the other dimensions: the CATmobile's
  o.jackknife_fusion = config.jackknife_fusion;
  // The drive wheel slips (a few per cent, correlated over tens of ms); the
  // front wheels roll free.
  o.travel_noise_fraction = config.front_wheel_distance ? 0.005 : 0.05;
  return o;
}

}  // namespace

void LowerLevelConfig::Validate() const {
  Require(std::isfinite(period) && period > 0, "lower level: period must be > 0 s");
  drive.Validate("drive");
  steer.Validate("steering");
  ValidateEncoderSpec(encoders);
}

LowerLevel::LowerLevel(const Vehicle& vehicle, const LowerLevelConfig& config,
                       const Eigen::VectorXd& x0, const EncoderCounts& counts0)
    : config_(config),
      dead_reckoning_(vehicle, config.encoders, x0, counts0, DeadReckoningFor(vehicle, config)),
      drive_(config.drive),
      steer_(config.steer),
      drive_count0_(counts0.drive) {
  config_.Validate();
}

MotorCommand LowerLevel::Tick(const EncoderCounts& counts, const Setpoints& sp) {
  dead_reckoning_.Update(counts);
  drive_position_ = config_.encoders.K_drv() * static_cast<double>(counts.drive - drive_count0_);
  MotorCommand cmd;
  if (drive_open_loop_) {
    cmd.drive = std::clamp(config_.drive.feedforward * sp.drive_rate, -1.0, 1.0);
  } else {
    cmd.drive = drive_.Update(sp.drive_position, sp.drive_rate, drive_position_, config_.period);
  }
  cmd.steer = steer_.Update(sp.steer, sp.steer_rate, estimate()[StateIndex::kSteer], config_.period);
  return cmd;
}

}  // namespace cartrailer
