// Linearize (paper eq. 12) against central differences of the model, and
// Discretize (eq. 14) against fine numerical integration.
#include "../common/catmobile.h"
#include "cartrailer/control/linearization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cartrailer/model/error.h"

namespace cartrailer::linearization_test {
namespace {

constexpr double kInch = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

// The three kinds of point (STYLE.md): zero (steer 0, trailers aligned),
// near the limits (steer 14 deg, every jackknife 65 deg, both signs) and
// random (steer within 15 deg, jackknives within 70 deg).
std::vector<Eigen::VectorXd> TestStates(const Vehicle& vehicle) {
  const int n = vehicle.state_dim();
  std::vector<Eigen::VectorXd> states;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x[StateIndex::kX] = 0.7;
  x[StateIndex::kY] = -0.4;
  for (int b = 0; b < vehicle.num_bodies(); ++b) x[StateIndex::Heading(b)] = 0.4;
  states.push_back(x);
  for (double sign : {1.0, -1.0}) {
    x[StateIndex::kSteer] = sign * 14.0 * kDeg;
    for (int i = 1; i <= vehicle.num_trailers(); ++i) {
      x[StateIndex::Heading(i)] = x[StateIndex::Heading(i - 1)] - sign * 65.0 * kDeg;
    }
    states.push_back(x);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    x[StateIndex::kX] = 2 * unit(rng);
    x[StateIndex::kY] = 2 * unit(rng);
    x[StateIndex::kSteer] = 15.0 * kDeg * unit(rng);
    x[StateIndex::Heading(0)] = M_PI * unit(rng);
    for (int i = 1; i <= vehicle.num_trailers(); ++i) {
      x[StateIndex::Heading(i)] = x[StateIndex::Heading(i - 1)] - 70.0 * kDeg * unit(rng);
    }
    states.push_back(x);
  }
  return states;
}

// Error of a central difference with step h = eps^(1/3) (the step that
// balances truncation h^2/6 |f'''| against roundoff eps |f| / h): about
// eps^(2/3) (|f'''| / 6 + |f|). For the CATmobile |f'''| is bounded by a few
// units of |u_speed| / m^2 (1/L0 = 1.5 /m, tan''' <= 2.3 at 15 deg, the
// trailer recursion adds (1 + M/L)^3 / L <= 2 /m); 100 covers it with room.
double CentralDifferenceTolerance(double scale) { return 100 * std::cbrt(kEps * kEps) * scale; }

}  // namespace

TEST(LinearizeTest, AMatchesCentralDifferencesOfTheDerivativeInTheState) {
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle vehicle = CatMobile(trailers);
    const int n = vehicle.state_dim();
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(0.15, 0.3), Eigen::Vector2d(-0.15, -0.2)}) {
      for (const Eigen::VectorXd& x : TestStates(vehicle)) {
        const LinearizedDynamics lin = Linearize(vehicle, x, u);
        ASSERT_EQ(lin.A.rows(), n);
        ASSERT_EQ(lin.A.cols(), n);
        Eigen::MatrixXd A_fd(n, n);
        for (int j = 0; j < n; ++j) {
          const double h = std::cbrt(kEps) * std::max(1.0, std::abs(x[j]));
          Eigen::VectorXd xp = x, xm = x;
          xp[j] += h;
          xm[j] -= h;
          A_fd.col(j) = (vehicle.Derivative(xp, u) - vehicle.Derivative(xm, u)) / (xp[j] - xm[j]);
        }
        const double tol = CentralDifferenceTolerance(u.norm());
        EXPECT_LE((lin.A - A_fd).cwiseAbs().maxCoeff(), tol)
            << "trailers " << trailers << " x " << x.transpose() << "\nA\n"
            << lin.A << "\nA_fd\n"
            << A_fd;
      }
    }
  }
}

TEST(LinearizeTest, BMatchesCentralDifferencesOfTheDerivativeInTheInput) {
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle vehicle = CatMobile(trailers);
    const int n = vehicle.state_dim();
    const Eigen::Vector2d u(0.15, 0.3);
    for (const Eigen::VectorXd& x : TestStates(vehicle)) {
      const LinearizedDynamics lin = Linearize(vehicle, x, u);
      ASSERT_EQ(lin.B.rows(), n);
      ASSERT_EQ(lin.B.cols(), 2);
      Eigen::MatrixXd B_fd(n, 2);
      for (int j = 0; j < 2; ++j) {
        // f(x) u is linear in u: the central difference is exact up to
        // roundoff, whatever the step.
        const double h = 0.1;
        Eigen::Vector2d up = u, um = u;
        up[j] += h;
        um[j] -= h;
        B_fd.col(j) = (vehicle.Derivative(x, up) - vehicle.Derivative(x, um)) / (2 * h);
      }
      const double scale = 1.0 + lin.B.cwiseAbs().maxCoeff();
      EXPECT_LE((lin.B - B_fd).cwiseAbs().maxCoeff(), 16 * kEps * scale / 0.1)
          << "trailers " << trailers;
    }
  }
}

TEST(LinearizeTest, RejectsAStateOfTheWrongSize) {
  const Vehicle vehicle = CatMobile(1);
  try {
    Linearize(vehicle, Eigen::VectorXd::Zero(4), Eigen::Vector2d::Zero());
    ADD_FAILURE() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("state_dim = 5"), std::string::npos) << e.what();
  }
}

namespace {

// x(h) of xdot = A x + B u, u held, by RK4 with `steps` steps.
// Every column of x0 with the matching column of u held: column by column
// the same RK4 arithmetic as one vector at a time, in one pass.
Eigen::MatrixXd IntegrateHeld(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& x0, const Eigen::MatrixXd& u, double h,
                              int steps) {
  Eigen::MatrixXd x = x0;
  const double dt = h / steps;
  const Eigen::MatrixXd Bu = B * u;
  // (the stage points in one buffer: the same numbers as A * (x + c k),
  // without a temporary per product)
  Eigen::MatrixXd k1, k2, k3, k4, y;
  for (int i = 0; i < steps; ++i) {
    k1.noalias() = A * x;
    k1 += Bu;
    y = x + 0.5 * dt * k1;
    k2.noalias() = A * y;
    k2 += Bu;
    y = x + 0.5 * dt * k2;
    k3.noalias() = A * y;
    k3 += Bu;
    y = x + dt * k3;
    k4.noalias() = A * y;
    k4 += Bu;
    x += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// Checks every column of A_k (x0 = e_j, u = 0) and B_k (x0 = 0, u = e_i)
// against 1e4 RK4 steps. With z = (x, u), zdot = M z, mu = ||M||_2, the
// integration error is at most e^{mu h} n_s ((mu h / n_s)^5 / 120 + c eps)
// (local truncation plus roundoff per step, both grown by e^{mu h}).
void ExpectMatchesIntegration(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  const DiscreteDynamics d = Discretize(A, B, h);
  ASSERT_EQ(d.A.rows(), n);
  ASSERT_EQ(d.A.cols(), n);
  ASSERT_EQ(d.B.rows(), n);
  ASSERT_EQ(d.B.cols(), m);
  constexpr int kSteps = 10000;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, m) = B;
  const double mu = M.jacobiSvd().singularValues()[0];
  const double tol = std::exp(mu * h) * kSteps *
                     (std::pow(mu * h / kSteps, 5) / 120.0 + 16 * (n + m) * kEps);
  const Eigen::MatrixXd xa = IntegrateHeld(A, B, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(m, n), h, kSteps);
  for (int j = 0; j < n; ++j) {
    EXPECT_LE((xa.col(j) - d.A.col(j)).cwiseAbs().maxCoeff(), tol) << "A_k column " << j << " h " << h;
  }
  const Eigen::MatrixXd xb = IntegrateHeld(A, B, Eigen::MatrixXd::Zero(n, m), Eigen::MatrixXd::Identity(m, m), h, kSteps);
  for (int i = 0; i < m; ++i) {
    EXPECT_LE((xb.col(i) - d.B.col(i)).cwiseAbs().maxCoeff(), tol) << "B_k column " << i << " h " << h;
  }
}

}  // namespace

TEST(DiscretizeTest, MatchesFineIntegrationOfARandomSystemWithHeldInput) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(5, 5), B(5, 2);
  for (int i = 0; i < A.size(); ++i) A.data()[i] = normal(rng);
  for (int i = 0; i < B.size(); ++i) B.data()[i] = normal(rng);
  // A small step (the set-point interval) and one with ||A|| h > 1, where
  // the exponential needs its scaling and squaring.
  ExpectMatchesIntegration(A, B, 0.05);
  ExpectMatchesIntegration(A, B, 1.5);
}

TEST(DiscretizeTest, MatchesFineIntegrationOfTheCarTrailerLinearization) {
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle vehicle = CatMobile(trailers);
    for (const Eigen::VectorXd& x : TestStates(vehicle)) {
      for (double speed : {0.1524, -0.1524}) {
        const LinearizedDynamics lin = Linearize(vehicle, x, Eigen::Vector2d(speed, 0.2));
        ExpectMatchesIntegration(lin.A, lin.B, 0.05);
        ExpectMatchesIntegration(lin.A, lin.B, 5.0);
      }
    }
  }
}

TEST(DiscretizeTest, ZeroDynamicsGiveIdentityAndTheHeldInputTimesTheStep) {
  Eigen::MatrixXd B(3, 2);
  B << 1, 2, 3, 4, 5, 6;
  const DiscreteDynamics d = Discretize(Eigen::MatrixXd::Zero(3, 3), B, 0.05);
  EXPECT_LE((d.A - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff(), 4 * kEps);
  EXPECT_LE((d.B - 0.05 * B).cwiseAbs().maxCoeff(), 4 * kEps * 6 * 0.05);
}

TEST(DiscretizeTest, RejectsBadShapesAndStepsNamingThem) {
  const auto message = [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h) {
    try {
      Discretize(A, B, h);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(3, 2);
  EXPECT_NE(message(A, B, 0.0).find("h = 0"), std::string::npos);
  EXPECT_NE(message(Eigen::MatrixXd::Ones(3, 2), B, 0.1).find("A is 3 x 2"), std::string::npos);
  EXPECT_NE(message(A, Eigen::MatrixXd::Ones(2, 2), 0.1).find("B is 2 x 2"), std::string::npos);
}

}  // namespace cartrailer::linearization_test
