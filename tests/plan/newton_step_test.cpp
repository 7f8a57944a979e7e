// NewtonStep (plan/planner.h): the paper's minimum-norm step against an SVD
// pseudo-inverse; the sign-preserving step against its definition, built
// here by another route (an explicit S, another quadrature, an SVD), and
// the property it exists for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "cartrailer/model/error.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/planner.h"

namespace cartrailer::newton_step_test {
namespace {

// The default number of terms: the product (u / max|u|) a is truncated to
// them, so the step keeps the speed's zeros better the more there are.
constexpr int kM = 51;

PlannerOptions Options(SpeedStep step, double blend = 0.3, InputBasis basis = InputBasis::kFourier) {
  PlannerOptions o;
  o.num_terms = kM;
  o.basis = basis;  // (kFourier: the basis of Speed() and the references below)
  o.speed_step = step;
  o.sign_preserving_blend = blend;
  return o;
}

Eigen::MatrixXd RandomMatrix(int rows, int cols, unsigned seed) {
  std::srand(seed);
  return Eigen::MatrixXd::Random(rows, cols);
}

// Speed sin(2 pi s) + 0.3 cos(4 pi s) (zeros inside (0, 1)), steering
// arbitrary.
Eigen::VectorXd Coefficients() {
  Eigen::VectorXd lambda = 0.2 * RandomMatrix(2 * kM, 1, 7);
  lambda.head(kM).setZero();
  lambda[2] = 1.0;  // sin 2 pi s (fourier_basis.h order)
  lambda[3] = 0.3;  // cos 4 pi s
  return lambda;
}

double Speed(const Eigen::VectorXd& speed_coefficients, double s) {
  return FourierBasis(kM).Evaluate(s).dot(speed_coefficients);
}

TEST(NewtonStep, MinimumNormIsThePseudoInverseStepAlsoForARankDeficientG) {
  Eigen::MatrixXd G = RandomMatrix(7, 2 * kM, 1);
  const Eigen::VectorXd t = RandomMatrix(7, 1, 2);
  const Eigen::VectorXd lambda = Coefficients();
  for (int deficient = 0; deficient < 2; ++deficient) {
    if (deficient) G.row(6) = G.row(0) + G.row(1);
    const Eigen::VectorXd reference = G.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(t);
    const Eigen::VectorXd delta = NewtonStep(G, t, lambda, Options(SpeedStep::kMinimumNorm));
    EXPECT_LT((delta - reference).norm(), 1e-10 * reference.norm()) << "rank deficient: " << deficient;
  }
}

TEST(NewtonStep, SignPreservingSolvesTheLinearizedEquationsWithLeastNormInItsOwnVariables) {
  const Eigen::MatrixXd G = RandomMatrix(9, 2 * kM, 3);
  const Eigen::VectorXd t = RandomMatrix(9, 1, 4);
  const Eigen::VectorXd lambda = Coefficients();
  const double b = 0.3;
  // In both bases (the cosine series' product has indices below 2M, also
  // resolved by the step's 4M points).
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
  SCOPED_TRACE(ToString(kind));
  const Eigen::VectorXd delta = NewtonStep(G, t, lambda, Options(SpeedStep::kSignPreserving, b, kind));
  EXPECT_LT((G * delta - t).norm(), 1e-10 * t.norm());
  // S = [T, b I, 0; 0, 0, I], T the least-squares projection of
  // (u / max|u|) a(s) onto the basis on a fine grid of 1000 points (exact:
  // the product's frequencies are below 1000), max|u| on the step's grid of
  // 4M points, delta = S (G S)^+ t.
  const FourierBasis basis(kM, kind);
  double u_max = 0;
  for (int q = 0; q < 4 * kM; ++q) {
    u_max = std::max(u_max, std::abs(basis.Evaluate((q + 0.5) / (4 * kM)).dot(lambda.head(kM))));
  }
  const int Q = 1000;
  Eigen::MatrixXd Phi(Q, kM);
  for (int q = 0; q < Q; ++q) Phi.row(q) = basis.Evaluate((q + 0.5) / Q).transpose();
  const Eigen::VectorXd u = Phi * lambda.head(kM) / u_max;
  const Eigen::MatrixXd T = (Phi.transpose() * Phi).ldlt().solve(Phi.transpose() * u.asDiagonal() * Phi);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2 * kM, 3 * kM);
  S.block(0, 0, kM, kM) = T;
  S.block(0, kM, kM, kM) = b * Eigen::MatrixXd::Identity(kM, kM);
  S.block(kM, 2 * kM, kM, kM) = Eigen::MatrixXd::Identity(kM, kM);
  const Eigen::VectorXd z = (G * S).jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(t);
  const Eigen::VectorXd reference = S * z;
  EXPECT_LT((delta - reference).norm(), 1e-9 * reference.norm());
  }
}

TEST(NewtonStep, SignPreservingLeavesTheSpeedAtItsZerosWhereTheMinimumNormStepMovesIt) {
  const Eigen::MatrixXd G = RandomMatrix(5, 2 * kM, 5);
  const Eigen::VectorXd t = RandomMatrix(5, 1, 6);
  const Eigen::VectorXd lambda = Coefficients();
  // The speed's zeros in (0, 1), by bisection on the sign changes of a grid.
  std::vector<double> zeros;
  const int grid = 400;
  for (int q = 0; q < grid; ++q) {
    double a = (q + 0.5) / grid, c = (q + 1.5) / grid;
    if (c >= 1 || Speed(lambda.head(kM), a) * Speed(lambda.head(kM), c) > 0) continue;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + c);
      (Speed(lambda.head(kM), a) * Speed(lambda.head(kM), m) <= 0 ? c : a) = m;
    }
    zeros.push_back(0.5 * (a + c));
  }
  ASSERT_GE(zeros.size(), 2u);
  auto largest_at_zeros_over_largest = [&](const Eigen::VectorXd& delta) {
    double at_zeros = 0, largest = 0;
    for (double s : zeros) at_zeros = std::max(at_zeros, std::abs(Speed(delta.head(kM), s)));
    for (int q = 0; q <= grid; ++q) largest = std::max(largest, std::abs(Speed(delta.head(kM), q / double(grid))));
    return at_zeros / largest;
  };
  const double sign_preserving =
      largest_at_zeros_over_largest(NewtonStep(G, t, lambda, Options(SpeedStep::kSignPreserving, 1e-4)));
  const double minimum_norm = largest_at_zeros_over_largest(NewtonStep(G, t, lambda, Options(SpeedStep::kMinimumNorm)));
  // Measured: 0.006 against 0.19 (at 11 terms 0.12 against 0.34).
  EXPECT_LT(sign_preserving, 0.02);
  EXPECT_GT(minimum_norm, 0.1);
}

TEST(NewtonStep, WrongSizesAndABadBlendAreRefusedNamingTheField) {
  const Eigen::MatrixXd G = RandomMatrix(5, 2 * kM, 8);
  const Eigen::VectorXd lambda = Coefficients();
  EXPECT_THROW(NewtonStep(G, Eigen::VectorXd::Zero(4), lambda, Options(SpeedStep::kSignPreserving)), Error);
  EXPECT_THROW(NewtonStep(G, Eigen::VectorXd::Zero(5), lambda.head(kM), Options(SpeedStep::kMinimumNorm)), Error);
  for (double blend : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    try {
      Options(SpeedStep::kSignPreserving, blend).Validate();
      ADD_FAILURE() << "blend " << blend << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("planner.sign_preserving_blend"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace cartrailer::newton_step_test
