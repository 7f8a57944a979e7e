#pragma once
// Dead reckoning from encoder counts, paper IV-C: the forward-difference
// (explicit Euler) discretization of the car's kinematics (paper eq. 21) in
// terms of the drive and steering counts, with the trailers' headings taken
// from the measured jackknife angles.
//
// With dtheta = drive(k) - drive(k-1), per update:
//   x(k)       = x(k-1)       + cos(heading0(k-1)) K_drv dtheta
//   y(k)       = y(k-1)       + sin(heading0(k-1)) K_drv dtheta
//   steer(k)   = steer(0)     + K_str (phi(k) - phi(0))
//   heading0(k)= heading0(k-1)+ tan(steer(k-1)) K_drv dtheta / L0
//   heading_i(k) = heading_{i-1}(k) - jackknife_i(k),
//   jackknife_i(k) = jackknife_i(0) + K_jack (count_i(k) - count_i(0)).
// The paper writes steer(k) = K_str phi(k) with phi absolute; here the
// steering counter's zero is arbitrary and steer(0) comes from the initial
// configuration (e.g. from the steering calibration, steering_calibration.h).
//
// Model limits (paper IV-C, left as in the paper): the drive count of the
// *left rear* wheel is taken as the distance rolled by the rear-axle
// *midpoint*, which it is only when driving straight; point contact, no slip.
//
// With DeadReckoningOptions::front_wheel_distance the distance comes from the
// two free-rolling front wheels instead (issue 11 item 8): the driven rear
// wheel slips, the front wheels do not, and the Ackermann geometry (eqs.
// 22-24) says how far each rolls per unit of rear-midpoint travel at the
// steering angle x3, so ds = (dS_l + dS_r) / (rate_l(x3) + rate_r(x3)), with
// x3 the mean of the steering estimates before and after the step; the
// heading then advances with that same midpoint angle. Derivation in
// docs/simulator.md ("Dead reckoning from the front wheels").
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "cartrailer/estimate/encoders.h"
#include "cartrailer/estimate/steering_calibration.h"
#include "cartrailer/model/vehicle.h"

namespace cartrailer {

struct DeadReckoningOptions {
  // Distance from the front wheels' counts (above) rather than the drive
  // wheel's. Off: the paper's IV-C.
  bool front_wheel_distance = false;
  // The front axle's geometry (its wheelbase is the car's; validated when
  // front_wheel_distance is set).
  SteeringGeometry geometry;
};

class DeadReckoning {
 public:
  // vehicle: supplies the wheelbase L0 and the number of trailers n.
  // spec: encoder resolution and wheel radius (validated).
  // x0: the known initial configuration, size vehicle.state_dim(), finite
  //     (x, y in metres; steer and headings in radians).
  // counts0: the encoder readings at the instant x0 holds; its jackknife
  //     vector must have n entries.
  // Throws Error naming the field when an input is out of range.
  DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec, const Eigen::VectorXd& x0,
                const EncoderCounts& counts0);
  DeadReckoning(const Vehicle& vehicle, const EncoderSpec& spec, const Eigen::VectorXd& x0,
                const EncoderCounts& counts0, const DeadReckoningOptions& options);

  // One sample period (5 ms on the CATmobile): advances the estimate with
  // the new readings as in the file comment. Allocates nothing. Throws Error
  // when counts.jackknife does not have n entries.
  void Update(const EncoderCounts& counts);

  // The current estimate x_hat(k), size state_dim.
  const Eigen::VectorXd& estimate() const { return x_hat_; }
  // Number of updates since construction.
  std::int64_t num_updates() const { return num_updates_; }

 private:
  double wheelbase_;
  double K_drv_;
  double K_str_;
  double K_jack_;
  int num_trailers_;
  Eigen::VectorXd x_hat_;
  double steer0_;
  std::int64_t steer_count0_;
  std::int64_t last_drive_count_;
  DeadReckoningOptions options_;
  std::int64_t last_front_left_ = 0, last_front_right_ = 0;
  // Initial jackknife angles (rad) and counts, one per trailer.
  std::vector<double> jackknife0_;
  std::vector<std::int64_t> jackknife_count0_;
  std::int64_t num_updates_ = 0;
};

}  // namespace cartrailer
