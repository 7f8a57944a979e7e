#pragma once
// The linearization of xdot = f(x) u about a path (paper eq. 12) and its
// exact zero-order-hold discretization (eqs. 13-14).
#include <Eigen/Dense>

#include "cartrailer/model/vehicle.h"

namespace cartrailer {

// delta xdot = A delta x + B delta u about (x, u), paper eq. (12).
struct LinearizedDynamics {
  // A = d(f(x) u)/dx = u_speed * J_f1_x (the steering column e_steer of f is
  // constant), state_dim x state_dim; per second when u is in SI per second
  // (m/s, rad/s), per unit s when u is a path input.
  Eigen::MatrixXd A;
  // B = f(x), state_dim x 2, columns indexed by InputIndex.
  Eigen::MatrixXd B;
};

// Linearizes the vehicle about state x (state_dim, SI) and input u (speed,
// steer_rate). Throws Error when x has the wrong size or a non-finite entry.
LinearizedDynamics Linearize(const Vehicle& vehicle, const Eigen::VectorXd& x,
                             const Eigen::Vector2d& u);

// delta x_{k+1} = A_k delta x_k + B_k delta u_k, paper eqs. (13)-(14).
struct DiscreteDynamics {
  // A_k = expm(A h), n x n.
  Eigen::MatrixXd A;
  // B_k = int_0^h expm(A tau) dtau B, n x m (input held over the step).
  Eigen::MatrixXd B;
};

// Discretizes (A, B) over a step h > 0 (s) with u held constant, from one
// matrix exponential of the augmented (n+m) x (n+m) matrix
//   expm([[A, B], [0, 0]] h) = [[A_k, B_k], [0, I]]
// (../docs/trajectory_and_lqr.md). A: n x n; B: n x m, m >= 1. Throws Error
// for wrong sizes, non-finite entries or h <= 0.
DiscreteDynamics Discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h);

}  // namespace cartrailer
