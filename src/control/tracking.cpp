#include "cartrailer/control/tracking.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cartrailer/control/linearization.h"
#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

void RequireDiagonal(const Eigen::VectorXd& d, int size, bool strict, const std::string& field) {
  Require(d.size() == size, "LqrWeights." + field + " has " + std::to_string(d.size()) +
                                " entries; expected " + std::to_string(size) +
                                (size == kNumInputs ? " (speed, steer_rate)"
                                                    : " (x, y, steer, heading0, ...)"));
  for (int i = 0; i < size; ++i) {
    std::ostringstream msg;
    msg << "LqrWeights." << field << "[" << i << "] = " << d[i] << " must be "
        << (strict ? "> 0 (R must be positive definite)" : ">= 0 (a weight is non-negative)");
    Require(std::isfinite(d[i]) && (strict ? d[i] > 0 : d[i] >= 0), msg.str());
  }
}

}  // namespace

void LqrWeights::Validate(int state_dim) const {
  RequireDiagonal(Q_diag, state_dim, false, "Q_diag");
  RequireDiagonal(R_diag, kNumInputs, true, "R_diag");
  RequireDiagonal(P_N_diag, state_dim, false, "P_N_diag");
}

FiniteHorizonLqrResult ComputeTrackingGains(const Vehicle& vehicle, const Trajectory& trajectory,
                                            const LqrWeights& weights,
                                            const FiniteHorizonLqrOptions& options) {
  const int n = vehicle.state_dim();
  weights.Validate(n);
  const int K = trajectory.num_points();
  Require(K >= 2 && trajectory.dt > 0,
          "ComputeTrackingGains: trajectory has " + std::to_string(K) +
              " set points; expected >= 2 from GenerateTrajectory");
  Require(trajectory.x_d.rows() == n && trajectory.x_d.cols() == K &&
              trajectory.u_ff.rows() == kNumInputs && trajectory.u_ff.cols() == K,
          "ComputeTrackingGains: trajectory.x_d is " + std::to_string(trajectory.x_d.rows()) +
              " x " + std::to_string(trajectory.x_d.cols()) + " and u_ff " +
              std::to_string(trajectory.u_ff.rows()) + " x " +
              std::to_string(trajectory.u_ff.cols()) + "; expected " + std::to_string(n) +
              " x K and 2 x K for this vehicle (K = " + std::to_string(K) + ")");
  std::vector<Eigen::MatrixXd> A(K - 1), B(K - 1);
  for (int k = 0; k + 1 < K; ++k) {
    // Eq. (12) about set point k, eq. (14) over [t_k, t_{k+1}].
    const LinearizedDynamics lin =
        Linearize(vehicle, trajectory.x_d.col(k), trajectory.u_ff.col(k));
    DiscreteDynamics d = Discretize(lin.A, lin.B, trajectory.dt);
    A[k] = std::move(d.A);
    B[k] = std::move(d.B);
  }
  const Eigen::MatrixXd Q = weights.Q_diag.asDiagonal();
  const Eigen::MatrixXd R = weights.R_diag.asDiagonal();
  const Eigen::MatrixXd P_N = weights.P_N_diag.asDiagonal();
  return FiniteHorizonLqr(A, B, Q, R, P_N, options);
}

double WrapToPi(double a) {
  // a - 2 pi ceil((a - pi) / (2 pi)) lies in (-pi, pi].
  return a - 2.0 * M_PI * std::ceil((a - M_PI) / (2.0 * M_PI));
}

Eigen::Vector2d TrackingLaw(const Eigen::VectorXd& x, const Eigen::VectorXd& x_d,
                            const Eigen::Vector2d& u_ff, const Eigen::MatrixXd& K) {
  const Eigen::Index n = x.size();
  // The message is built only on failure: TrackingLaw allocates nothing.
  Require(x_d.size() == n && K.rows() == kNumInputs && K.cols() == n, [&] {
    return "TrackingLaw: x has " + std::to_string(n) + " entries, x_d " +
              std::to_string(x_d.size()) + ", K is " + std::to_string(K.rows()) + " x " +
              std::to_string(K.cols()) + "; expected state_dim, state_dim and 2 x state_dim";
  });
  Eigen::Vector2d u = u_ff;
  for (Eigen::Index j = 0; j < n; ++j) {
    double e = x[j] - x_d[j];
    // Steer and headings are angles (StateIndex::kSteer, Heading(b) >= kSteer).
    if (j >= StateIndex::kSteer) e = WrapToPi(e);
    u.noalias() -= K.col(j) * e;  // eq. (17)
  }
  return u;
}

Eigen::Vector2d TrackingLawAt(const Trajectory& trajectory, const FiniteHorizonLqrResult& gains,
                              double t, const Eigen::VectorXd& x) {
  const int k = SetPointInterval(trajectory, t);
  Require(static_cast<int>(gains.K.size()) == trajectory.num_points() - 1, [&] {
    return "TrackingLawAt: " + std::to_string(gains.K.size()) + " gains for " +
           std::to_string(trajectory.num_points()) +
           " set points; expected K-1 (ComputeTrackingGains of this trajectory)";
  });
  const Eigen::MatrixXd& K = gains.K[k];
  const Eigen::Index n = trajectory.x_d.rows();
  Require(x.size() == n && K.cols() == n, [&] {
    return "TrackingLawAt: x has " + std::to_string(x.size()) + " entries; expected " +
           std::to_string(n) + " (the trajectory's state_dim)";
  });
  const double alpha = std::clamp((t - trajectory.times[k]) / trajectory.dt, 0.0, 1.0);
  Eigen::Vector2d u =
      (1.0 - alpha) * trajectory.u_ff.col(k) + alpha * trajectory.u_ff.col(k + 1);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double x_d = (1.0 - alpha) * trajectory.x_d(j, k) + alpha * trajectory.x_d(j, k + 1);
    double e = x[j] - x_d;
    if (j >= StateIndex::kSteer) e = WrapToPi(e);
    u.noalias() -= K.col(j) * e;  // eq. (17)
  }
  return u;
}

}  // namespace cartrailer
