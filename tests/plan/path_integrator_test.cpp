// RK4 path integration: the sensitivities are the exact derivatives of the
// discretized map (central differences), the adjoint pass gives the same
// gradients, and the integration is 4th order.
#include "cartrailer/plan/path_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"

namespace cartrailer::path_integrator_test {
namespace {

using test_support::Catmobile;

Eigen::VectorXd RandomCoefficients(int M, std::mt19937* rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd l(2 * M);
  for (int i = 0; i < 2 * M; ++i) l[i] = scale * n(*rng) / (1 + i % M);
  return l;
}

TEST(PathIntegrator, NodeSensitivitiesMatchCentralDifferencesOfTheDiscreteMap) {
  std::mt19937 rng(21);
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle v = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
    const FourierBasis basis(7);
    PathIntegrator integ(v, basis, 50);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
    const Eigen::VectorXd lambda = RandomCoefficients(7, &rng, 0.8);
    std::vector<SensitivityMatrix> S(51);
    std::vector<Eigen::VectorXd> X(51);
    integ.IntegrateWithSensitivity(x0, lambda, [&](int k, const Eigen::VectorXd& x, const SensitivityMatrix& Sk) {
      S[k] = Sk;
      X[k] = x;
    });
    const double h = 1e-6;
    for (int j = 0; j < lambda.size(); ++j) {
      Eigen::VectorXd lp = lambda, lm = lambda;
      lp[j] += h;
      lm[j] -= h;
      Eigen::MatrixXd np, nm;
      integ.Integrate(x0, lp, &np);
      integ.Integrate(x0, lm, &nm);
      for (int k : {1, 17, 50}) {
        const Eigen::VectorXd fd = (np.col(k) - nm.col(k)) / (2 * h);
        EXPECT_LT((S[k].col(j) - fd).cwiseAbs().maxCoeff(), 1e-7) << "node " << k << " coefficient " << j;
      }
    }
    // The visitor sees the same nodes as Integrate.
    Eigen::MatrixXd nodes;
    integ.Integrate(x0, lambda, &nodes);
    EXPECT_LT((nodes.col(50) - X[50]).norm(), 1e-14);
  }
}

// The adjoint pass: for random seeds at random nodes (several on one row,
// several rows at one node), J = sum of w^T S_k with S_k the forward
// sensitivities, independently computed; the visitor sees Integrate's
// nodes; bad seeds are refused.
TEST(PathIntegrator, AdjointEqualsTheSeedsTimesTheForwardSensitivities) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> node(0, 50), row(0, 9);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
    const int n = v.state_dim();
    const FourierBasis basis(7);
    PathIntegrator integ(v, basis, 50);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd lambda = RandomCoefficients(7, &rng, 0.8);
    std::vector<SensitivityMatrix> S(51);
    integ.IntegrateWithSensitivity(x0, lambda, [&](int k, const Eigen::VectorXd&, const SensitivityMatrix& Sk) {
      S[k] = Sk;
    });
    std::vector<int> nodes(30);
    for (int& k : nodes) k = node(rng);
    nodes.push_back(50);
    nodes.push_back(0);
    std::sort(nodes.begin(), nodes.end());
    StateSeeds seeds;
    seeds.Clear(n);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(10, integ.num_coefficients());
    for (int k : nodes) {
      Eigen::RowVectorXd w(n);
      for (int i = 0; i < n; ++i) w[i] = g(rng);
      const int r = row(rng);
      seeds.Add(k, r, w);
      expected.row(r) += w * S[k];
    }
    Eigen::MatrixXd visited(n, 51);
    integ.IntegrateForAdjoint(x0, lambda, [&](int k, const Eigen::VectorXd& x) { visited.col(k) = x; });
    Eigen::MatrixXd J;
    std::vector<int> rows;
    integ.Adjoint(seeds, &J, &rows);
    ASSERT_EQ(J.rows(), static_cast<int>(rows.size()));
    std::vector<bool> seen(10, false);
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      seen[rows[i]] = true;
      EXPECT_LT((J.row(i) - expected.row(rows[i])).cwiseAbs().maxCoeff(),
                1e-12 * (1 + expected.cwiseAbs().maxCoeff()))
          << trailers << " trailers, row " << rows[i];
    }
    for (int r = 0; r < 10; ++r) {
      if (!seen[r]) {
        EXPECT_EQ(expected.row(r).cwiseAbs().maxCoeff(), 0.0) << "row " << r << " missing";
      }
    }
    Eigen::MatrixXd plain;
    integ.Integrate(x0, lambda, &plain);
    EXPECT_LT((plain - visited).cwiseAbs().maxCoeff(), 1e-14);
    // Seeds out of node order, of a node past N, or of the wrong size.
    StateSeeds bad = seeds;
    std::swap(bad.node.front(), bad.node.back());
    EXPECT_THROW(integ.Adjoint(bad, &J, &rows), Error);
    bad = seeds;
    bad.node.back() = 51;
    EXPECT_THROW(integ.Adjoint(bad, &J, &rows), Error);
    bad = seeds;
    bad.w.pop_back();
    EXPECT_THROW(integ.Adjoint(bad, &J, &rows), Error);
    // A gradient of the wrong size is refused where it is added.
    EXPECT_THROW(bad.Add(3, 0, Eigen::RowVectorXd::Zero(n + 1)), Error);
  }
}

TEST(PathIntegrator, GlobalErrorShrinksAtFourthOrder) {
  std::mt19937 rng(2);
  const Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const FourierBasis basis(5);
  const Eigen::VectorXd lambda = RandomCoefficients(5, &rng, 1.0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
  Eigen::MatrixXd ref, a, b;
  PathIntegrator(v, basis, 6400).Integrate(x0, lambda, &ref);
  PathIntegrator(v, basis, 40).Integrate(x0, lambda, &a);
  PathIntegrator(v, basis, 80).Integrate(x0, lambda, &b);
  const double ea = (a.col(40) - ref.col(6400)).norm();
  const double eb = (b.col(80) - ref.col(6400)).norm();
  // Halving the step divides the error by 2^4 = 16 asymptotically.
  EXPECT_GT(ea / eb, 12.0);
  EXPECT_LT(ea / eb, 20.0);
}

TEST(PathIntegrator, SteerHalfStepAgreesWithTheRk4HalfStepAndItsGradient) {
  std::mt19937 rng(4);
  const Vehicle v = Catmobile(0);
  const FourierBasis basis(9);
  PathIntegrator integ(v, basis, 30);
  const Eigen::VectorXd lambda = RandomCoefficients(9, &rng, 1.0);
  Eigen::MatrixXd nodes;
  integ.Integrate(Eigen::VectorXd::Zero(4), lambda, &nodes);
  for (int k : {0, 11, 29}) {
    Eigen::VectorXd J;
    const double s = integ.SteerHalfStep(nodes(StateIndex::kSteer, k), lambda, k, &J);
    EXPECT_NEAR(s, integ.HalfStep(nodes.col(k), lambda, k)[StateIndex::kSteer], 1e-13);
    for (int j = 0; j < 9; ++j) {
      Eigen::VectorXd lp = lambda, lm = lambda;
      lp[9 + j] += 1e-6;
      lm[9 + j] -= 1e-6;
      const double fd = (integ.SteerHalfStep(0, lp, k, nullptr) - integ.SteerHalfStep(0, lm, k, nullptr)) / 2e-6;
      EXPECT_NEAR(J[j], fd, 1e-8);
    }
  }
}

TEST(PathIntegrator, StepIsIntegratesOwnStepFromAnyState) {
  std::mt19937 rng(9);
  const Vehicle v = Catmobile(2).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const FourierBasis basis(7);
  PathIntegrator integ(v, basis, 40);
  const Eigen::VectorXd lambda = RandomCoefficients(7, &rng, 1.0);
  Eigen::MatrixXd nodes;
  integ.Integrate(Eigen::VectorXd::Zero(v.state_dim()), lambda, &nodes);
  for (int k : {0, 13, 39}) {
    EXPECT_TRUE(integ.Step(nodes.col(k), lambda, k) == nodes.col(k + 1)) << k;  // the same arithmetic
  }
  // From another state: the step of a path that passes through it at s_k.
  Eigen::VectorXd other = nodes.col(13);
  other[StateIndex::kSteer] += 0.1;
  const Eigen::VectorXd stepped = integ.Step(other, lambda, 13);
  EXPECT_GT((stepped - nodes.col(14)).norm(), 1e-4);
  EXPECT_THROW(integ.Step(other, lambda, 40), Error);
  EXPECT_THROW(integ.Step(other, lambda, -1), Error);
}

TEST(FourierBasis, RejectsEvenOrNonPositiveTermCounts) {
  EXPECT_THROW(FourierBasis(50), Error);
  EXPECT_THROW(FourierBasis(0), Error);
  const FourierBasis b(5);
  const Eigen::VectorXd phi = b.Evaluate(0.1);
  EXPECT_NEAR(phi[3], std::cos(4 * M_PI * 0.1), 1e-15);
  EXPECT_NEAR(phi[4], std::sin(4 * M_PI * 0.1), 1e-15);
  // The cosine series takes any M >= 1.
  EXPECT_THROW(FourierBasis(0, InputBasis::kCosine), Error);
  EXPECT_EQ(FourierBasis(50, InputBasis::kCosine).num_terms(), 50);
  EXPECT_EQ(FourierBasis(1, InputBasis::kCosine).Evaluate(0.3)[0], 1.0);
}

TEST(FourierBasis, CosineSeriesIsCosPiKSByItsRecurrence) {
  // Against cos(pi k s) computed directly, over s in [0, 1] and 101 terms
  // (the recurrence's rounding grows with k: about 1e-13 at k = 100).
  const FourierBasis b(101, InputBasis::kCosine);
  EXPECT_EQ(b.kind(), InputBasis::kCosine);
  for (const double s : {0.0, 1e-3, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    const Eigen::VectorXd phi = b.Evaluate(s);
    for (int k = 0; k < 101; ++k) EXPECT_NEAR(phi[k], std::cos(M_PI * k * s), 1e-12) << "k " << k << ", s " << s;
  }
}

TEST(FourierBasis, DerivativesMatchCentralDifferencesInBothBases) {
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
    const FourierBasis b(31, kind);
    Eigen::VectorXd d(31);
    for (const double s : {0.0, 0.013, 0.25, 0.61, 1.0}) {
      b.EvaluateDerivative(s, d);
      const double h = 1e-6;
      const Eigen::VectorXd numeric = (b.Evaluate(s + h) - b.Evaluate(s - h)) / (2 * h);
      // truncation: h^2 max|phi'''| / 6, at most (30 pi)^3 1e-12 / 6, about 1e-7
      EXPECT_LT((d - numeric).cwiseAbs().maxCoeff(), 1e-6) << ToString(kind) << ", s " << s;
    }
  }
}

TEST(FourierBasis, BothBasesAreOrthogonalOnTheMidpointGrid) {
  // The least-squares fits (FitCoefficients, InitialGuess) divide by the
  // squared norms alone: the Gram matrix on the midpoint grid is diagonal.
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
    const int M = 21, Q = 400;
    const FourierBasis b(M, kind);
    Eigen::MatrixXd Phi(Q, M);
    for (int q = 0; q < Q; ++q) Phi.row(q) = b.Evaluate((q + 0.5) / Q).transpose();
    Eigen::MatrixXd gram = Phi.transpose() * Phi / Q;
    const Eigen::VectorXd diag = gram.diagonal();
    gram.diagonal().setZero();
    EXPECT_LT(gram.cwiseAbs().maxCoeff(), 1e-12) << ToString(kind);
    EXPECT_NEAR(diag[0], 1.0, 1e-12);
    for (int k = 1; k < M; ++k) EXPECT_NEAR(diag[k], 0.5, 1e-12) << ToString(kind) << ", term " << k;
  }
}

TEST(FourierBasis, TheCosineSeriesHasBothEndsFree) {
  // The periodic series' u(1) is u(0) whatever the coefficients; the
  // cosine series' is not: a speed + at the start and - at the end.
  const FourierBasis fourier(5), cosine(5, InputBasis::kCosine);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(5);
  c[1] = 2.0;  // Fourier: 2 cos 2 pi s; cosine: 2 cos pi s
  EXPECT_NEAR(fourier.Evaluate(0.0).dot(c), fourier.Evaluate(1.0).dot(c), 1e-15);
  EXPECT_NEAR(cosine.Evaluate(0.0).dot(c), 2.0, 1e-15);
  EXPECT_NEAR(cosine.Evaluate(1.0).dot(c), -2.0, 1e-15);
  EXPECT_EQ(ToString(InputBasis::kCosine), "cosine");
  EXPECT_EQ(ToString(InputBasis::kFourier), "fourier");
}

}  // namespace
}  // namespace cartrailer::path_integrator_test
