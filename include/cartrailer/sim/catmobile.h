#pragma once
// A simulated CATmobile (paper section III) with the mismatches a real one
// has: the truth model that the control software drives through
// VehicleInterface. Its kinematics are the model's (rolling without slip,
// except for the seeded random slip), driven by the true rear-wheel rotation
// and the true virtual steering angle, and integrated in steps of at most
// `truth_step`; the actuators are a first-order DC drive motor behind a chain
// with backlash and a first-order steering servo against +-15 degree hard
// stops; the encoders quantize.
#include <Eigen/Dense>
#include <random>
#include <string>

#include "cartrailer/estimate/encoders.h"
#include "cartrailer/estimate/steering_calibration.h"
#include "cartrailer/model/vehicle.h"
#include "cartrailer/sim/vehicle_interface.h"

namespace cartrailer {

// Every mismatch between the simulator and the planning model, each a
// parameter (SI). RealisticProfile() documents the values used.
struct SimProfile {
  std::string name = "nominal";
  // True road-wheel radius, m. The drive constant K_drv of dead reckoning
  // uses EncoderSpec::wheel_radius (5.5 in); a different value here is a
  // wrong wheel radius in the drive constant.
  double wheel_radius = 5.5 * 0.0254;
  // Steering offset: the true virtual steering angle when the steering
  // encoder reads zero minus the angle the controller believes, rad.
  double steer_offset = 0.0;
  // Where the steering encoder's zero sits within its count at power-up, as
  // a fraction of a count in [0, 1): the count read is floor(shaft angle /
  // K_str + phase). 0.5 (nominal): mid-count, so that a reading is off by
  // at most half a count either way and, the steering varying, by nothing
  // on average. At 0 the shaft sits on an edge and every reading is up to a
  // count low, half a count (0.045 deg) on average: the heading integrated
  // from the steering then drifts, over 150 m backed with a 3.5 m wheelbase
  // by 2 deg and 2.7 m of position (hostile test, session 16). The
  // realistic profile keeps 0, its steering offset (5.56 counts) putting
  // the zero near mid-count anyway.
  double steer_encoder_phase = 0.5;
  // Ideal actuators: the wheel and the steering follow the lower level's
  // set points exactly (no motor dynamics). The nominal profile.
  bool ideal_actuators = true;
  // Drive: wheel-rate time constant (s) and wheel rate at full duty (rad/s).
  double drive_time_constant = 0.08;
  double drive_max_rate = 8.0;
  // Chain backlash: total play between motor and wheel, rad at the wheel.
  double drive_backlash = 0.0;
  // Steering servo: rate time constant (s) and rate at full duty (rad/s).
  double steer_time_constant = 0.03;
  double steer_max_rate = 4.0;
  // Mechanical hard stops of the virtual steering angle, rad.
  double steer_hard_stop = 15.0 * M_PI / 180.0;
  // Seeded random longitudinal wheel slip: the body moves ds (1 + e), e
  // normal with this standard deviation, redrawn every slip_period.
  double slip_stddev = 0.0;
  double slip_period = 0.05;
  // Truth integration step, s (<= 1 ms).
  double truth_step = 0.0005;
  // Validates every field; throws Error naming it.
  void Validate() const;
};

// The simulator is the planning model: exact radius, no offset, ideal
// actuators, no backlash, no slip. Encoders still quantize.
SimProfile NominalProfile();
// Every mismatch on at plausible values (docs/simulator.md).
SimProfile RealisticProfile();
// "nominal" or "realistic"; throws Error naming the choices otherwise.
SimProfile ProfileByName(const std::string& name);

// The truth state besides the configuration.
struct CatmobileTruth {
  Eigen::VectorXd x;             // configuration, state_dim (steer = true virtual angle)
  double wheel_angle = 0.0;      // rear road-wheel rotation since start, rad
  double motor_angle = 0.0;      // drive motor position at the wheel's scale, rad
  double wheel_rate = 0.0;       // motor rate at the wheel's scale, rad/s
  double shaft_angle = 0.0;      // steering servo output shaft since start, rad
  double shaft_rate = 0.0;       // rad/s
  double front_left = 0.0;       // signed distance rolled by each front wheel, m
  double front_right = 0.0;
  double time = 0.0;             // s
};

class SimulatedCatmobile : public VehicleInterface {
 public:
  // x0: the true initial configuration (its steer is the true angle at
  // power-up, where the steering encoder reads zero). seed: the slip noise.
  SimulatedCatmobile(const Vehicle& vehicle, const SimProfile& profile, const EncoderSpec& encoders,
                     const Eigen::VectorXd& x0, unsigned seed);

  EncoderCounts ReadEncoders() override;
  void WriteMotors(const MotorCommand& command) override;

  // Ideal actuators only: the wheel rotation (rad, since start) and shaft
  // angle (rad, since start) to reach by the end of the next Advance.
  void SetIdealTargets(double wheel_angle, double shaft_angle);

  // Integrates the truth for `dt` seconds under the last command.
  void Advance(double dt);

  const CatmobileTruth& truth() const { return truth_; }
  const SimProfile& profile() const { return profile_; }

 private:
  void Step(double h);
  void Roll(double ds, double steer);

  const Vehicle& vehicle_;
  SimProfile profile_;
  EncoderSpec encoders_;
  SteeringGeometry steering_;
  CatmobileTruth truth_;
  MotorCommand command_;
  double steer_at_zero_ = 0.0;  // true virtual angle when the shaft is at 0
  double ideal_wheel_target_ = 0.0, ideal_shaft_target_ = 0.0;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double slip_ = 0.0, slip_clock_ = 0.0;
  Eigen::VectorXd jackknife0_;
};

}  // namespace cartrailer
