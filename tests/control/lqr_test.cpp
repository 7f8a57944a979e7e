// Finite-horizon LQR (paper eqs. 15-16): the long-horizon gains of a
// time-invariant system converge to the discrete algebraic Riccati solution
// computed independently (stable invariant subspace of the symplectic
// matrix), the cost-to-go equals the simulated closed-loop cost, and no
// other gains do better.
#include "../common/catmobile.h"
#include "../common/spectral.h"
#include "cartrailer/control/lqr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cartrailer/control/linearization.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/vehicle.h"

namespace cartrailer::lqr_test {
namespace {

constexpr double kInch = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

using test_support::Cond;
using test_support::Eig;

// The stabilizing solution of the DARE
//   P = A'PA - A'PB (B'PB + R)^-1 B'PA + Q
// from the n eigenvectors [U1; U2] of the symplectic matrix
//   Z = [[A + G A^-T Q, -G A^-T], [-A^-T Q, A^-T]],  G = B R^-1 B',
// whose eigenvalues lie inside the unit circle: P = U2 U1^-1 (Laub 1979).
// Needs A invertible (true for A = expm(.)). Shares no code with the
// recursion under test.
struct DareSolution {
  Eigen::MatrixXd P, K;
  double rho = 0;        // spectral radius of A - B K
  double cond_U1 = 0;    // conditioning of the eigenvector basis
  double cond_cl = 0;    // conditioning of the closed loop's eigenvectors
};

DareSolution SolveDareBySymplecticEigenvectors(const Eigen::MatrixXd& A,
                                               const Eigen::MatrixXd& B,
                                               const Eigen::MatrixXd& Q,
                                               const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows());
  const Eigen::MatrixXd AiT = A.inverse().transpose();
  const Eigen::MatrixXd G = B * R.inverse() * B.transpose();
  Eigen::MatrixXd Z(2 * n, 2 * n);
  Z << A + G * AiT * Q, -G * AiT, -AiT * Q, AiT;
  const test_support::ComplexEigen es = Eig(Z);
  Eigen::MatrixXcd U(2 * n, n);
  int found = 0;
  for (int i = 0; i < 2 * n; ++i) {
    if (std::abs(es.values[i]) < 1.0) {
      EXPECT_LT(found, n);
      if (found < n) U.col(found) = es.vectors.col(i);
      ++found;
    }
  }
  EXPECT_EQ(found, n) << "symplectic matrix has no n-dimensional stable subspace";
  DareSolution sol;
  const Eigen::MatrixXcd U1 = U.topRows(n), U2 = U.bottomRows(n);
  sol.cond_U1 = Cond(U1);
  const Eigen::MatrixXcd Pc = test_support::RightDivide(U2, U1);
  sol.P = 0.5 * (Pc.real() + Pc.real().transpose());
  sol.K = (B.transpose() * sol.P * B + R).ldlt().solve(B.transpose() * sol.P * A);
  // The eigenvectors lose accuracy when closed-loop eigenvalues cluster near
  // the unit circle (the car's integrator chain); polish with Hewer's Newton
  // iteration: solve the Stein equation P = Acl' P Acl + Q + K'RK by
  // Kronecker vectorization, update K, until P stops changing.
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(n * n, n * n);
  for (int iter = 0; iter < 20; ++iter) {
    const Eigen::MatrixXd Acl = A - B * sol.K;
    const Eigen::MatrixXd W = Q + sol.K.transpose() * R * sol.K;
    Eigen::MatrixXd kron(n * n, n * n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) kron.block(i * n, j * n, n, n) = Acl(j, i) * Acl.transpose();
    }
    const Eigen::VectorXd vecP =
        (I2 - kron).partialPivLu().solve(Eigen::Map<const Eigen::VectorXd>(W.data(), n * n));
    Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(vecP.data(), n, n);
    P = 0.5 * (P + P.transpose()).eval();
    const double change = (P - sol.P).norm();
    sol.P = P;
    sol.K = (B.transpose() * sol.P * B + R).ldlt().solve(B.transpose() * sol.P * A);
    if (change <= 4 * kEps * sol.P.norm()) break;
  }
  const test_support::ComplexEigen cl = Eig(A - B * sol.K);
  sol.rho = cl.values.cwiseAbs().maxCoeff();
  sol.cond_cl = Cond(cl.vectors);
  // The independent solver itself: the DARE residual is at roundoff level.
  const Eigen::MatrixXd residual = A.transpose() * sol.P * A - sol.P -
                                   A.transpose() * sol.P * B * sol.K + Q;
  EXPECT_LE(residual.norm(), 64 * n * kEps * (Q.norm() + sol.P.norm() * A.norm() * A.norm()));
  return sol;
}

// Runs the recursion on the time-invariant (A, B) for a horizon long enough
// that the transient of P_k - P_ss (which contracts like
// A_cl'^j (P_N - P_ss) A_cl^j, i.e. by cond_cl^2 rho^(2j)) is below 1e-16,
// and compares K_0 with the DARE gain. What remains is rounding: both
// solutions satisfy the DARE to a residual ~ n eps ||A||^2 ||P||, and the
// DARE's linearization X - Acl' X Acl has an inverse of norm at most
// cond_cl^2 / (1 - rho^2), which bounds how far apart that lets them be.
void ExpectConvergesToDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                           const Eigen::MatrixXd& P_N) {
  const DareSolution dare = SolveDareBySymplecticEigenvectors(A, B, Q, R);
  ASSERT_LT(dare.rho, 1.0);
  const double transient = 1e-16 / (dare.cond_cl * dare.cond_cl *
                                    (1 + (P_N - dare.P).norm() / dare.P.norm()));
  const int N = static_cast<int>(std::ceil(std::log(transient) / (2 * std::log(dare.rho)))) + 1;
  ASSERT_LT(N, 200000) << "closed loop too slow for this test (rho " << dare.rho << ")";
  const std::vector<Eigen::MatrixXd> As(N, A), Bs(N, B);
  const FiniteHorizonLqrResult lqr = FiniteHorizonLqr(As, Bs, Q, R, P_N);
  ASSERT_EQ(lqr.status, LqrStatus::kSuccess);
  ASSERT_EQ(static_cast<int>(lqr.K.size()), N);
  ASSERT_EQ(static_cast<int>(lqr.P.size()), N + 1);
  const int n = static_cast<int>(A.rows());
  const double rel_tol = 64 * n * kEps * A.norm() * A.norm() * dare.cond_cl * dare.cond_cl /
                         (1 - dare.rho * dare.rho);

  EXPECT_LE((lqr.K[0] - dare.K).norm(), rel_tol * dare.K.norm())
      << "N " << N << " rho " << dare.rho << "\nK0\n" << lqr.K[0] << "\nK_dare\n" << dare.K;
  EXPECT_LE((lqr.P[0] - dare.P).norm(), rel_tol * dare.P.norm());
  // And the gains of the far end have not converged (the test can fail):
  // the last gain sees only P_N.
  EXPECT_GT((lqr.K[N - 1] - dare.K).norm(), 1e3 * rel_tol * dare.K.norm());
}

}  // namespace

TEST(LqrTest, LongHorizonGainsConvergeToTheDareGainOfARandomSystem) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const int n = 4, m = 2;
  Eigen::MatrixXd A(n, n), B(n, m);
  for (int i = 0; i < A.size(); ++i) A.data()[i] = 0.6 * normal(rng);
  for (int i = 0; i < B.size(); ++i) B.data()[i] = normal(rng);
  const Eigen::MatrixXd Q = Eigen::Vector4d(1, 2, 0.5, 3).asDiagonal();
  const Eigen::MatrixXd R = Eigen::Vector2d(0.7, 1.3).asDiagonal();
  ExpectConvergesToDare(A, B, Q, R, Eigen::MatrixXd::Zero(n, n));
  ExpectConvergesToDare(A, B, Q, R, 10 * Q);
}

TEST(LqrTest, LongHorizonGainsConvergeToTheDareGainOfTheCarTrailerAtConstantSpeed) {
  // Driving straight at constant speed the linearization does not change
  // with time (A depends on steer and headings only): a time-invariant LQR.
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle vehicle = CatMobile(trailers);
    const int n = vehicle.state_dim();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int b = 0; b < vehicle.num_bodies(); ++b) x[StateIndex::Heading(b)] = 0.3;
    Eigen::VectorXd q(n);
    q.setConstant(1.0 / std::pow(5 * kDeg, 2));
    q[StateIndex::kX] = q[StateIndex::kY] = 1.0 / std::pow(0.02, 2);
    const Eigen::MatrixXd Q = q.asDiagonal();
    const Eigen::MatrixXd R = Eigen::Vector2d(1 / std::pow(0.15, 2), 1 / std::pow(0.5, 2)).asDiagonal();
    for (double speed : {0.1524, -0.1524}) {
      const LinearizedDynamics lin = Linearize(vehicle, x, Eigen::Vector2d(speed, 0));
      const DiscreteDynamics d = Discretize(lin.A, lin.B, 0.05);
      ExpectConvergesToDare(d.A, d.B, Q, R, Q);
    }
  }
}

namespace {

struct RandomLtv {
  std::vector<Eigen::MatrixXd> A, B;
  Eigen::MatrixXd Q, R, P_N;
};

RandomLtv MakeRandomLtv(int n, int m, int N, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  RandomLtv sys;
  for (int k = 0; k < N; ++k) {
    Eigen::MatrixXd A(n, n), B(n, m);
    for (int i = 0; i < A.size(); ++i) A.data()[i] = 0.5 * normal(rng);
    for (int i = 0; i < B.size(); ++i) B.data()[i] = normal(rng);
    sys.A.push_back(A);
    sys.B.push_back(B);
  }
  sys.Q = Eigen::VectorXd::LinSpaced(n, 0.5, 2.0).asDiagonal();
  sys.R = Eigen::VectorXd::LinSpaced(m, 1.0, 0.3).asDiagonal();
  sys.P_N = 3 * sys.Q;
  return sys;
}

// 2 J of eq. (15) along x_{k+1} = A_k x_k + B_k u_k, u_k = -K_k x_k.
double ClosedLoopCost(const RandomLtv& sys, const std::vector<Eigen::MatrixXd>& K,
                      const Eigen::VectorXd& x0) {
  Eigen::VectorXd x = x0;
  double cost = 0;
  for (size_t k = 0; k < sys.A.size(); ++k) {
    const Eigen::VectorXd u = -K[k] * x;
    cost += x.dot(sys.Q * x) + u.dot(sys.R * u);
    x = sys.A[k] * x + sys.B[k] * u;
  }
  return cost + x.dot(sys.P_N * x);
}

}  // namespace

TEST(LqrTest, CostToGoEqualsTheSimulatedClosedLoopCost) {
  const RandomLtv sys = MakeRandomLtv(5, 2, 40, 5);
  const FiniteHorizonLqrResult lqr = FiniteHorizonLqr(sys.A, sys.B, sys.Q, sys.R, sys.P_N);
  ASSERT_EQ(lqr.status, LqrStatus::kSuccess);
  std::mt19937 rng(9);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x0(5);
    for (int i = 0; i < 5; ++i) x0[i] = normal(rng);
    const double simulated = ClosedLoopCost(sys, lqr.K, x0);
    // Both sides sum O(N n^2) products of terms up to `simulated` in size.
    EXPECT_NEAR(x0.dot(lqr.P[0] * x0), simulated, 40 * 25 * 16 * kEps * simulated);
    // Each P_k is the cost-to-go from step k on: check one in the middle.
    RandomLtv tail = sys;
    tail.A.erase(tail.A.begin(), tail.A.begin() + 20);
    tail.B.erase(tail.B.begin(), tail.B.begin() + 20);
    const std::vector<Eigen::MatrixXd> K_tail(lqr.K.begin() + 20, lqr.K.end());
    const double tail_cost = ClosedLoopCost(tail, K_tail, x0);
    EXPECT_NEAR(x0.dot(lqr.P[20] * x0), tail_cost, 20 * 25 * 16 * kEps * tail_cost);
  }
}

TEST(LqrTest, NoPerturbationOfTheGainsLowersTheCost) {
  const RandomLtv sys = MakeRandomLtv(4, 2, 25, 13);
  const FiniteHorizonLqrResult lqr = FiniteHorizonLqr(sys.A, sys.B, sys.Q, sys.R, sys.P_N);
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x0(4);
    for (int i = 0; i < 4; ++i) x0[i] = normal(rng);
    std::vector<Eigen::MatrixXd> K = lqr.K;
    for (Eigen::MatrixXd& Kk : K) {
      for (int i = 0; i < Kk.size(); ++i) Kk.data()[i] += 1e-3 * normal(rng);
    }
    const double optimal = ClosedLoopCost(sys, lqr.K, x0);
    // The cost is quadratic in the gain perturbation with zero slope at the
    // optimum; a 1e-3 perturbation raises it by ~1e-6, far above roundoff.
    EXPECT_GT(ClosedLoopCost(sys, K, x0), optimal * (1 + 1e3 * kEps));
  }
}

TEST(LqrTest, CostToGoMatricesAreExactlySymmetricAndTheLastIsP_N) {
  const RandomLtv sys = MakeRandomLtv(6, 2, 30, 21);
  const FiniteHorizonLqrResult lqr = FiniteHorizonLqr(sys.A, sys.B, sys.Q, sys.R, sys.P_N);
  ASSERT_EQ(lqr.P.size(), 31u);
  EXPECT_EQ(lqr.P[30], sys.P_N);
  for (const Eigen::MatrixXd& P : lqr.P) EXPECT_EQ(P, P.transpose());
  for (const Eigen::MatrixXd& K : lqr.K) {
    EXPECT_EQ(K.rows(), 2);
    EXPECT_EQ(K.cols(), 6);
  }
}

TEST(LqrTest, DroppingTheCostToGoKeepsTheSameGainsAndP0) {
  const RandomLtv sys = MakeRandomLtv(4, 2, 30, 23);
  const FiniteHorizonLqrResult full = FiniteHorizonLqr(sys.A, sys.B, sys.Q, sys.R, sys.P_N);
  FiniteHorizonLqrOptions options;
  options.keep_cost_to_go = false;
  const FiniteHorizonLqrResult lean =
      FiniteHorizonLqr(sys.A, sys.B, sys.Q, sys.R, sys.P_N, options);
  ASSERT_EQ(lean.P.size(), 1u);
  EXPECT_EQ(lean.P[0], full.P[0]);
  for (size_t k = 0; k < full.K.size(); ++k) EXPECT_EQ(lean.K[k], full.K[k]);
}

TEST(LqrTest, RejectsBadWeightsAndShapesNamingThem) {
  const RandomLtv sys = MakeRandomLtv(3, 2, 4, 1);
  const auto message = [&](const RandomLtv& s) {
    try {
      FiniteHorizonLqr(s.A, s.B, s.Q, s.R, s.P_N);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RandomLtv bad = sys;
  bad.Q(1, 1) = -1;
  EXPECT_NE(message(bad).find("Q(1,1) = -1"), std::string::npos) << message(bad);
  bad = sys;
  bad.R(0, 0) = 0;
  EXPECT_NE(message(bad).find("R is not positive definite"), std::string::npos) << message(bad);
  bad = sys;
  bad.P_N = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_NE(message(bad).find("P_N is 2 x 2"), std::string::npos) << message(bad);
  bad = sys;
  bad.B.pop_back();
  EXPECT_NE(message(bad).find("A has 4 matrices and B 3"), std::string::npos) << message(bad);
  bad = sys;
  bad.A[2] = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_NE(message(bad).find("A[2] is 2 x 2"), std::string::npos) << message(bad);
  bad = sys;
  bad.Q(0, 1) = 0.5;
  EXPECT_NE(message(bad).find("Q is not symmetric"), std::string::npos) << message(bad);
}

}  // namespace cartrailer::lqr_test
