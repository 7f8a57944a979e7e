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
//
// With DeadReckoningOptions::jackknife_fusion (issue 11 item 8) the estimate
// is an extended Kalman filter whose state is the configuration (steering
// excluded: it is measured), the travel scale k (true travel = k times the
// wheels' K_drv travel: a wrong wheel radius, which no wheel encoder can see)
// and one phase b_i per hitch encoder. The prediction is the dead reckoning
// above, with ds scaled by k, integrated by the midpoint rule, and the
// trailers' headings integrated with the model (eq. 1,
// Vehicle::DriveColumn) instead of read from the encoders
// (DeadReckoningStep). The measurement is the hitch encoders' edges: when
// count i changes, the true jackknife angle has just crossed a known edge,
// jackknife_i(0) + b_i + K_jack * edge, to within the step's own swing. How
// fast the jackknife swings per unit of travel is fixed by the model, so the
// edges observe k, and through the filter's correlations the position and
// headings that k integrated. With no trailer it is the dead reckoning above
// at the step's midpoint heading (k stays 1).
// Derivation in docs/simulator.md ("Fusing the hitch encoders").
#include <Eigen/Dense>
#include <cstdint>
#include <numbers>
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
  // Extended Kalman filter on the hitch encoders' edges (file comment). Off:
  // the trailers' headings are read from the hitch encoders.
  bool jackknife_fusion = false;
  // Its priors and noises (validated when jackknife_fusion is set; every
  // value finite and >= 0, those marked > 0 strictly):
  // standard deviation of the travel scale k about 1 (a wheel radius off by
  // up to a few per cent: tyre wear, load, pressure). > 0.
  double scale_stddev = 0.02;
  // Initial jackknife angles' error (the start is believed, not measured), rad.
  double initial_jackknife_stddev = 0.25 * std::numbers::pi / 180.0;
  // Initial car heading's error, rad; and position's, m.
  double initial_heading_stddev = 0.2 * std::numbers::pi / 180.0;
  double initial_position_stddev = 0.01;
  // Travel noise per step, as a fraction of the step's travel (slip of the
  // drive wheel, or the front wheels' rolling). The lower level sets 0.5 %
  // for the front wheels, 5 % for the drive wheel.
  double travel_noise_fraction = 0.005;
  // Steering estimate's noise per step, rad (quantization, servo backlash). > 0.
  double steer_noise = 0.05 * std::numbers::pi / 180.0;
  // Edge timing: the edge lies somewhere in the step's swing (uniform, its
  // variance swing^2 / 12) plus this floor, rad. > 0.
  double edge_noise = 0.01 * std::numbers::pi / 180.0;
};

// Throws Error naming the field when an option is out of range.
void ValidateDeadReckoningOptions(const DeadReckoningOptions& options);

// The filter's prediction over one step (jackknife_fusion): from x (size
// vehicle.state_dim(); its steer is the steering the step is integrated
// with) the car travels h = scale * ds_measured (m) along the model's drive
// column f1 (eq. 1), by the explicit midpoint rule (the truth rolls with the
// curvature of the step's middle; an Euler step lags by h / 2, which a
// filter reads as a travel scale of 1 - h / (2 L)):
//   x_mid = x + (h / 2) f1(x),  x_next = x + h f1(x_mid), x_next's steer = x's;
//   J_xnext_x = I + h J_f1_x(x_mid) (I + (h / 2) J_f1_x(x)), its steer column
//     zero and (steer, steer) = 1 (the steering is measured, not predicted);
//   J_xnext_scale = d x_next / d scale;
//   J_xnext_steer = d x_next / d steer (the column J_xnext_x leaves out).
// The outputs and the workspace are resized when their size differs (so it
// allocates nothing once they have it); none may alias x.
struct DeadReckoningStepWorkspace {
  Eigen::VectorXd f1_x, x_mid;
  Eigen::MatrixXd J_f1_x, J_product;
};
void DeadReckoningStep(const Vehicle& vehicle, const Eigen::VectorXd& x, double scale, double ds_measured,
                       Eigen::VectorXd* x_next, Eigen::MatrixXd* J_xnext_x, Eigen::VectorXd* J_xnext_scale,
                       Eigen::VectorXd* J_xnext_steer, DeadReckoningStepWorkspace* workspace);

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
  // The travel scale k: true travel over the encoders' K_drv travel. 1
  // unless jackknife_fusion is set.
  double travel_scale() const { return scale_; }
  // The filter's covariance, (state_dim + 1 + n) square: the configuration
  // (the steering's row and column are 0), then k, then b_1..b_n. Empty
  // unless jackknife_fusion is set.
  const Eigen::MatrixXd& covariance() const { return P_; }
  // Hitch-encoder edges fused so far (0 unless jackknife_fusion is set).
  std::int64_t num_edges() const { return num_edges_; }

 private:
  Vehicle vehicle_;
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

  // jackknife_fusion: the filter (sized once in the constructor).
  void InitFilter(const EncoderCounts& counts0);
  void Predict(double ds_measured, double steer_step);
  void FuseEdge(int trailer, double measured, double swing);
  int KIndex() const { return static_cast<int>(x_hat_.size()); }
  int BIndex(int trailer) const { return KIndex() + trailer; }
  double scale_ = 1.0;
  std::vector<double> phase_;              // b_i, rad
  std::vector<std::int64_t> last_jackknife_count_;
  Eigen::MatrixXd P_, F_, FP_, J_;             // filter, N x N; J_ state_dim square
  Eigen::VectorXd f1_, x_step_, x_next_, PHt_, g_;  // scratch
  DeadReckoningStepWorkspace step_workspace_;
  std::int64_t num_edges_ = 0;
};

}  // namespace cartrailer
