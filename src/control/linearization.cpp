#include "cartrailer/control/linearization.h"

#include <cmath>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

std::string Size(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

}  // namespace

LinearizedDynamics Linearize(const Vehicle& vehicle, const Eigen::VectorXd& x,
                             const Eigen::Vector2d& u) {
  const int n = vehicle.state_dim();
  Require(x.size() == n, "Linearize: x has " + std::to_string(x.size()) +
                             " entries; expected state_dim = " + std::to_string(n) +
                             " (x, y, steer, heading0..heading" +
                             std::to_string(vehicle.num_trailers()) + ")");
  Require(x.allFinite() && u.allFinite(),
          "Linearize: x or u holds a non-finite value; linearize about a finite point");
  LinearizedDynamics lin;
  Eigen::VectorXd f1;
  vehicle.DriveColumn(x, &f1, &lin.A);
  // Eq. (12): column j of A is (df/dx_j) u = u_speed df1/dx_j (+ u_steer_rate
  // d e_steer/dx_j = 0).
  lin.A *= u[InputIndex::kSpeed];
  lin.B = Eigen::MatrixXd::Zero(n, kNumInputs);
  lin.B.col(InputIndex::kSpeed) = f1;
  lin.B(StateIndex::kSteer, InputIndex::kSteerRate) = 1.0;
  return lin;
}

DiscreteDynamics Discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  Require(n >= 1 && A.cols() == n,
          "Discretize: A is " + Size(A) + "; expected a square n x n matrix, n >= 1");
  Require(B.rows() == n && m >= 1,
          "Discretize: B is " + Size(B) + "; expected " + std::to_string(n) +
              " rows (as A) and m >= 1 columns");
  std::ostringstream hs;
  hs << h;
  Require(std::isfinite(h) && h > 0,
          "Discretize: h = " + hs.str() + " must be a finite step > 0 (s)");
  Require(A.allFinite() && B.allFinite(), "Discretize: A or B holds a non-finite value");
  // Eq. (14) from one exponential: with z = (x, u) and udot = 0,
  // zdot = [[A, B], [0, 0]] z, so expm(. h) maps (x_k, u_k) to
  // (A_k x_k + B_k u_k, u_k).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * h;
  M.topRightCorner(n, m) = B * h;
  const Eigen::MatrixXd E = M.exp();
  DiscreteDynamics d;
  d.A = E.topLeftCorner(n, n);
  d.B = E.topRightCorner(n, m);
  return d;
}

}  // namespace cartrailer
