#pragma once
// The lower level of the CATmobile's two-level control (paper Fig. 3): every
// period (5 ms) it reads the encoders, runs dead reckoning (section IV-C) and
// the two PID position loops (drive and steering), and writes the motors.
// It is the same in every operating mode; only the source of its set points
// (the upper level) differs.
#include <Eigen/Dense>

#include "cartrailer/estimate/dead_reckoning.h"
#include "cartrailer/estimate/encoders.h"
#include "cartrailer/model/vehicle.h"
#include "cartrailer/sim/vehicle_interface.h"

namespace cartrailer {

struct PidGains {
  double kp = 0.0;            // duty per unit error
  double ki = 0.0;            // duty per unit error-second
  double kd = 0.0;            // duty per unit error-rate
  double feedforward = 0.0;   // duty per unit set-point rate
  double integral_limit = 0.2;  // |ki * integral| <= this (anti-windup), duty
  void Validate(const char* which) const;
};

// A discrete PID on position error with set-point-rate feedforward,
// derivative on the measurement (no kick on set-point steps) and a clamped
// integral. Output clamped to [-1, 1].
class Pid {
 public:
  explicit Pid(const PidGains& gains) : gains_(gains) {}
  double Update(double setpoint, double setpoint_rate, double measured, double dt);
  void Reset() { integral_ = 0.0; have_last_ = false; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double last_measured_ = 0.0;
  bool have_last_ = false;
};

struct LowerLevelConfig {
  // Sample period of the interrupt routine, s. The paper's is 5 ms.
  double period = 0.005;
  // Drive loop on the measured rear-wheel travel K_drv * counts (m).
  PidGains drive{15.0, 5.0, 0.5, 1.0 / 8.0 / (5.5 * 0.0254), 0.2};
  // Steering loop on the measured steering angle (rad).
  PidGains steer{8.0, 2.0, 0.05, 1.0 / 4.0, 0.1};
  EncoderSpec encoders;
  // Dead reckoning's distance from the free-rolling front wheels (immune to
  // the drive wheel's slip) rather than the drive wheel (the paper's IV-C).
  // On by default: issue 11 item 8 (docs/simulator.md).
  bool front_wheel_distance = true;
  // Dead reckoning fuses the hitch encoders (an extended Kalman filter that
  // also estimates the travel scale, DeadReckoningOptions::jackknife_fusion);
  // off: the trailers' headings are read from them. On by default: issue 11
  // item 8 (docs/simulator.md).
  bool jackknife_fusion = true;
  void Validate() const;
};

// Set points from the upper level: positions and their rates.
struct Setpoints {
  double drive_position = 0.0;  // rear-wheel travel since start, m (K_drv * counts)
  double drive_rate = 0.0;      // m/s
  double steer = 0.0;           // virtual steering angle, rad
  double steer_rate = 0.0;      // rad/s
};

class LowerLevel {
 public:
  // x0: the configuration the controller believes at start (dead reckoning's
  // initial value); counts0: the encoders then.
  LowerLevel(const Vehicle& vehicle, const LowerLevelConfig& config, const Eigen::VectorXd& x0,
             const EncoderCounts& counts0);

  // One period: dead reckoning from `counts`, then the two PID loops.
  MotorCommand Tick(const EncoderCounts& counts, const Setpoints& setpoints);

  const Eigen::VectorXd& estimate() const { return dead_reckoning_.estimate(); }
  // Measured rear-wheel travel since start, m.
  double drive_position() const { return drive_position_; }
  const LowerLevelConfig& config() const { return config_; }
  // Open drive loop: the drive duty is the feedforward of the set-point rate
  // alone (no position feedback). For a stop after a fault, when the drive
  // measurement itself may be wrong.
  void set_drive_open_loop(bool open) { drive_open_loop_ = open; }

 private:
  LowerLevelConfig config_;
  DeadReckoning dead_reckoning_;
  Pid drive_, steer_;
  std::int64_t drive_count0_;
  double drive_position_ = 0.0;
  bool drive_open_loop_ = false;
};

}  // namespace cartrailer
