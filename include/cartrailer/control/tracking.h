#pragma once
// Time-varying LQR tracking of a generated trajectory, paper section IV-A
// and IV-B step 8: gains from the linearization about every set point, and
// the tracking law u = u_ff - K_k (x - x_d) (eq. 17).
#include <Eigen/Dense>

#include "cartrailer/control/lqr.h"
#include "cartrailer/model/vehicle.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer {

// Time-invariant diagonal weights of eq. (15) (the paper's choice). SI: a
// position weight is per m^2, an angle weight per rad^2, a speed weight per
// (m/s)^2, a steer-rate weight per (rad/s)^2. No defaults: the paper tuned
// them by hand for each experiment.
struct LqrWeights {
  // Diagonal of Q, state_dim entries (StateIndex order), each >= 0.
  Eigen::VectorXd Q_diag;
  // Diagonal of R, 2 entries (InputIndex order), each > 0.
  Eigen::VectorXd R_diag;
  // Diagonal of P_N, state_dim entries, each >= 0.
  Eigen::VectorXd P_N_diag;
  // Checks sizes and signs; throws Error naming the field.
  void Validate(int state_dim) const;
};

// Linearizes about every set point (x_d(t_k), u_ff(t_k)) (eq. 12),
// discretizes each over the set-point interval dt (eq. 14) and runs
// FiniteHorizonLqr over the K-1 intervals: result.K[k], k = 0..K-2, is the
// 2 x state_dim gain of the interval [t_k, t_{k+1}), result.P[k], k =
// 0..K-1, the cost-to-go at t_k (P[K-1] = P_N). Throws Error for bad weights
// or a trajectory whose sizes do not match the vehicle.
FiniteHorizonLqrResult ComputeTrackingGains(const Vehicle& vehicle, const Trajectory& trajectory,
                                            const LqrWeights& weights,
                                            const FiniteHorizonLqrOptions& options = {});

// a wrapped to (-pi, pi].
double WrapToPi(double a);

// Eq. (17): u = u_ff - K (x - x_d), with the steer and heading components of
// x - x_d wrapped to (-pi, pi] (a heading that went once round still
// matches). x, x_d: state_dim; K: 2 x state_dim. Allocates nothing.
Eigen::Vector2d TrackingLaw(const Eigen::VectorXd& x, const Eigen::VectorXd& x_d,
                            const Eigen::Vector2d& u_ff, const Eigen::MatrixXd& K);

// Eq. (17) at time t (s): x_d(t) and u_ff(t) interpolated linearly between
// set points (EvaluateTrajectory), K_k of the interval containing t
// (SetPointInterval: the gain is held over its interval, as eq. 13 assumes).
// Allocates nothing.
Eigen::Vector2d TrackingLawAt(const Trajectory& trajectory, const FiniteHorizonLqrResult& gains,
                              double t, const Eigen::VectorXd& x);

}  // namespace cartrailer
