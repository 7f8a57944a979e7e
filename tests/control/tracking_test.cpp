// ComputeTrackingGains (paper IV-B step 8) and the tracking law (eq. 17).
#include "../common/catmobile.h"
#include "cartrailer/control/tracking.h"

#include "../common/spectral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "cartrailer/control/linearization.h"
#include "cartrailer/model/error.h"

namespace cartrailer::tracking_test {
namespace {

constexpr double kInch = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

// A straight path of `length` m (negative: reversing) at heading 0.3 with
// every body aligned, as GenerateTrajectory's input.
Trajectory StraightTrajectory(const Vehicle& vehicle, double length) {
  const int N = 50;
  const int n = vehicle.state_dim();
  Eigen::MatrixXd nodes(n, N + 1), inputs(2, N + 1);
  const double heading = 0.3;
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    nodes.col(k).setZero();
    nodes(StateIndex::kX, k) = 0.5 + length * s * std::cos(heading);
    nodes(StateIndex::kY, k) = -0.2 + length * s * std::sin(heading);
    for (int b = 0; b < vehicle.num_bodies(); ++b) nodes(StateIndex::Heading(b), k) = heading;
    inputs.col(k) = Eigen::Vector2d(length, 0.0);
  }
  return GenerateTrajectory(vehicle, nodes, inputs, TrajectoryOptions{});
}

// Position errors of 2 cm, angle errors of 5 deg, a speed correction of
// 0.15 m/s and a steer-rate correction of 0.5 rad/s cost about the same.
LqrWeights Weights(int n) {
  LqrWeights w;
  w.Q_diag = Eigen::VectorXd::Constant(n, 1.0 / std::pow(5 * kDeg, 2));
  w.Q_diag[StateIndex::kX] = w.Q_diag[StateIndex::kY] = 1.0 / std::pow(0.02, 2);
  w.R_diag = Eigen::Vector2d(1.0 / std::pow(0.15, 2), 1.0 / std::pow(0.5, 2));
  w.P_N_diag = w.Q_diag;
  return w;
}

using test_support::Cond;

// Stabilizing DARE solution by the structured doubling algorithm (Chu, Fan,
// Lin 2005), independent of the Riccati recursion under test:
//   W = I + G_j H_j, A_{j+1} = A_j W^-1 A_j, G_{j+1} = G_j + A_j W^-1 G_j A_j',
//   H_{j+1} = H_j + A_j' H_j W^-1 A_j, from A_0 = A, G_0 = B R^-1 B', H_0 = Q;
// H_j -> P quadratically.
Eigen::MatrixXd SolveDareByDoubling(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd Aj = A, Gj = B * R.inverse() * B.transpose(), Hj = Q;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < 100; ++j) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gj * Hj);
    const Eigen::MatrixXd WA = W.solve(Aj);
    const Eigen::MatrixXd WG = W.solve(Gj);
    const Eigen::MatrixXd H_next = Hj + Aj.transpose() * Hj * WA;
    Gj = Gj + Aj * WG * Aj.transpose();
    Aj = Aj * WA;
    const double change = (H_next - Hj).norm();
    Hj = 0.5 * (H_next + H_next.transpose());
    if (change <= 4 * kEps * Hj.norm()) break;
  }
  return Hj;
}

}  // namespace

TEST(TrackingGainsTest, CruiseGainsOfAStraightPathMatchTheDareGainOfItsLinearization) {
  // In the cruise of a straight path every set point has the same steer,
  // headings and speed, so the linearization (eqs. 12, 14) is time
  // invariant there and, far enough from the end, the gains are the
  // infinite-horizon ones.
  const Vehicle vehicle = CatMobile(1);
  const int n = vehicle.state_dim();
  const Trajectory traj = StraightTrajectory(vehicle, 20.0);
  const LqrWeights w = Weights(n);
  const FiniteHorizonLqrResult gains = ComputeTrackingGains(vehicle, traj, w);
  ASSERT_EQ(gains.status, LqrStatus::kSuccess);
  const int K = traj.num_points();
  ASSERT_EQ(static_cast<int>(gains.K.size()), K - 1);
  ASSERT_EQ(static_cast<int>(gains.P.size()), K);
  const TrajectoryOptions options;
  const double ramp = options.ramp_fraction * traj.duration;
  const int k = static_cast<int>(std::ceil(ramp / traj.dt)) + 1;  // first cruise interval
  const int cruise_steps = static_cast<int>(std::floor((traj.duration - 2 * ramp) / traj.dt)) - 2;

  const LinearizedDynamics lin = Linearize(vehicle, traj.x_d.col(k), traj.u_ff.col(k));
  const DiscreteDynamics d = Discretize(lin.A, lin.B, traj.dt);
  const Eigen::MatrixXd Q = w.Q_diag.asDiagonal(), R = w.R_diag.asDiagonal();
  const Eigen::MatrixXd P = SolveDareByDoubling(d.A, d.B, Q, R);
  const Eigen::MatrixXd K_dare =
      (d.B.transpose() * P * d.B + R).ldlt().solve(d.B.transpose() * P * d.A);
  const test_support::ComplexEigen cl = test_support::Eig(d.A - d.B * K_dare);
  const double rho = cl.values.cwiseAbs().maxCoeff();
  const double cond_cl = Cond(cl.vectors);
  // Rounding (as in lqr_test.cpp) plus the transient left after the cruise
  // steps: cond_cl^2 rho^(2 j) relative to a cost-to-go difference at the
  // end of the cruise no larger than P itself (P_N = Q <= P, the ramp-down
  // only adds cost).
  const double rel_tol = 64 * n * kEps * d.A.norm() * d.A.norm() * cond_cl * cond_cl /
                             (1 - rho * rho) +
                         cond_cl * cond_cl * std::pow(rho, 2 * cruise_steps);
  ASSERT_LT(rel_tol, 1e-6) << "cruise too short for the closed loop's rate " << rho;
  EXPECT_LE((gains.K[k] - K_dare).norm(), rel_tol * K_dare.norm())
      << "K_k\n" << gains.K[k] << "\nK_dare\n" << K_dare;
  // The last interval's gain has not converged: it sees only P_N.
  EXPECT_GT((gains.K[K - 2] - K_dare).norm(), 1e-3 * K_dare.norm());
}

TEST(TrackingGainsTest, RejectsWeightsOfTheWrongSizeOrSignNamingTheField) {
  const Vehicle vehicle = CatMobile(1);
  const Trajectory traj = StraightTrajectory(vehicle, 0.5);
  const auto message = [&](const LqrWeights& w) {
    try {
      ComputeTrackingGains(vehicle, traj, w);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  LqrWeights w = Weights(4);
  EXPECT_NE(message(w).find("LqrWeights.Q_diag has 4 entries; expected 5"), std::string::npos)
      << message(w);
  w = Weights(5);
  w.R_diag[1] = 0;
  EXPECT_NE(message(w).find("LqrWeights.R_diag[1] = 0 must be > 0"), std::string::npos)
      << message(w);
  w = Weights(5);
  w.P_N_diag[3] = -2;
  EXPECT_NE(message(w).find("LqrWeights.P_N_diag[3] = -2"), std::string::npos) << message(w);
  EXPECT_NE(message(Weights(6)).find("Q_diag"), std::string::npos);
  // A trajectory of another vehicle.
  try {
    ComputeTrackingGains(CatMobile(2), traj, Weights(6));
    ADD_FAILURE() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.x_d is 5 x"), std::string::npos) << e.what();
  }
}

TEST(TrackingLawTest, WrapToPiMapsIntoTheHalfOpenInterval) {
  EXPECT_EQ(WrapToPi(M_PI), M_PI);
  EXPECT_EQ(WrapToPi(-M_PI), M_PI);
  EXPECT_NEAR(WrapToPi(3 * M_PI), M_PI, 4 * kEps);
  EXPECT_NEAR(WrapToPi(2 * M_PI + 0.1), 0.1, 8 * kEps);
  EXPECT_NEAR(WrapToPi(-2 * M_PI - 0.1), -0.1, 8 * kEps);
  EXPECT_EQ(WrapToPi(0.5), 0.5);
  for (double a = -20; a <= 20; a += 0.37) {
    const double w = WrapToPi(a);
    EXPECT_GT(w, -M_PI);
    EXPECT_LE(w, M_PI);
    const double turns = (a - w) / (2 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-12);
  }
}

TEST(TrackingLawTest, GivesTheFeedforwardOnTheTrajectoryAndWrapsAngleErrors) {
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  const int n = 6;
  Eigen::MatrixXd K(2, n);
  for (int i = 0; i < K.size(); ++i) K.data()[i] = normal(rng);
  Eigen::VectorXd x_d(n);
  x_d << 1.0, -2.0, 0.1, M_PI - 0.01, 0.5, -3.0;
  const Eigen::Vector2d u_ff(0.12, -0.3);
  EXPECT_EQ(TrackingLaw(x_d, x_d, u_ff, K), u_ff);
  // Headings one turn away, or across the +-pi seam, are small errors;
  // positions are not angles and are not wrapped.
  Eigen::VectorXd x = x_d;
  x[StateIndex::kX] += 2 * M_PI;
  x[StateIndex::kSteer] += 2 * M_PI + 0.02;
  x[StateIndex::Heading(0)] = -M_PI + 0.01;  // +0.02 across the seam
  x[StateIndex::Heading(1)] -= 4 * M_PI;
  x[StateIndex::Heading(2)] += 0.3;
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(n);
  dx[StateIndex::kX] = 2 * M_PI;
  dx[StateIndex::kSteer] = 0.02;
  dx[StateIndex::Heading(0)] = 0.02;
  dx[StateIndex::Heading(2)] = 0.3;
  const Eigen::Vector2d expected = u_ff - K * dx;
  EXPECT_LE((TrackingLaw(x, x_d, u_ff, K) - expected).norm(), 64 * kEps * (1 + K.norm() * 7));
}

namespace {

// Simulates the nonlinear model from x0 over the whole trajectory with RK4
// steps of dt / 10 (the CATmobile's 5 ms loop at dt = 0.05 s), the input
// `control(t, x)` held over each step. Returns the state at the end.
Eigen::VectorXd Simulate(const Vehicle& vehicle, const Trajectory& traj, Eigen::VectorXd x,
                         const std::function<Eigen::Vector2d(double, const Eigen::VectorXd&)>&
                             control) {
  const int steps = 10 * (traj.num_points() - 1);
  const double h = traj.duration / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d u = control(i * h, x);
    const Eigen::VectorXd k1 = vehicle.Derivative(x, u);
    const Eigen::VectorXd k2 = vehicle.Derivative(x + 0.5 * h * k1, u);
    const Eigen::VectorXd k3 = vehicle.Derivative(x + 0.5 * h * k2, u);
    const Eigen::VectorXd k4 = vehicle.Derivative(x + h * k3, u);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// Largest angle error (rad) and position error (m) of x against x_d.
Eigen::Vector2d Errors(const Eigen::VectorXd& x, const Eigen::VectorXd& x_d) {
  double angle = 0;
  for (int j = StateIndex::kSteer; j < x.size(); ++j) {
    angle = std::max(angle, std::abs(WrapToPi(x[j] - x_d[j])));
  }
  return {angle, (x.head(2) - x_d.head(2)).norm()};
}

}  // namespace

TEST(TrackingLawTest, StabilizesAReversingTrailerThatJackknivesOpenLoop) {
  // Backing a trailer is unstable: an initial trailer heading error grows
  // under the feedforward alone. Eq. (17) with the LQR gains must shrink it.
  // 8 m of reversing: at 6 in/s the closed loop's time constant is ~6 s
  // (the trailer's L1 / v), and the gains fade over the last ~7 s of a
  // finite horizon with P_N = Q, so a short path would show nothing.
  const Vehicle vehicle = CatMobile(1);
  const Trajectory traj = StraightTrajectory(vehicle, -8.0);
  const FiniteHorizonLqrResult gains = ComputeTrackingGains(vehicle, traj, Weights(5));
  ASSERT_EQ(gains.status, LqrStatus::kSuccess);
  Eigen::VectorXd x0 = traj.x_d.col(0);
  x0[StateIndex::Heading(1)] += 3 * kDeg;
  x0[StateIndex::kY] += 0.02;
  const Eigen::Vector2d initial = Errors(x0, traj.x_d.col(0));
  const Eigen::VectorXd x_d_end = traj.x_d.col(traj.num_points() - 1);

  Eigen::VectorXd x_d;
  Eigen::Vector2d u_ff;
  const Eigen::VectorXd open = Simulate(vehicle, traj, x0, [&](double t, const Eigen::VectorXd&) {
    EvaluateTrajectory(traj, t, &x_d, &u_ff);
    return u_ff;
  });
  const Eigen::VectorXd closed = Simulate(
      vehicle, traj, x0,
      [&](double t, const Eigen::VectorXd& x) { return TrackingLawAt(traj, gains, t, x); });
  const Eigen::Vector2d open_err = Errors(open, x_d_end);
  const Eigen::Vector2d closed_err = Errors(closed, x_d_end);
  EXPECT_GT(open_err[0], initial[0]) << "open loop did not diverge: the test shows nothing";
  EXPECT_LT(closed_err[0], initial[0]);
  EXPECT_LT(closed_err[1], initial[1]);
  RecordProperty("initial_angle_position", std::to_string(initial[0]) + " " + std::to_string(initial[1]));
  RecordProperty("open_angle_position", std::to_string(open_err[0]) + " " + std::to_string(open_err[1]));
  RecordProperty("closed_angle_position", std::to_string(closed_err[0]) + " " + std::to_string(closed_err[1]));
}

}  // namespace cartrailer::tracking_test
