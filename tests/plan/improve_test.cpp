// Path improvement (issue 9, part 2): the cost's analytic gradient against
// central differences, at three kinds of point.
#include "cartrailer/plan/improve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cartrailer/plan/fourier_basis.h"

namespace cartrailer::improve_test {
namespace {

// Central difference of PlanCost along each coordinate.
Eigen::VectorXd NumericGradient(const ImproveOptions& o, const FourierBasis& basis, double L0, double scale,
                                const Eigen::VectorXd& lambda, double h) {
  Eigen::VectorXd g(lambda.size());
  for (int i = 0; i < lambda.size(); ++i) {
    Eigen::VectorXd a = lambda, b = lambda;
    a[i] += h;
    b[i] -= h;
    g[i] = (PlanCost(o, basis, L0, scale, a, nullptr) - PlanCost(o, basis, L0, scale, b, nullptr)) / (2 * h);
  }
  return g;
}

}  // namespace

TEST(ImproveTest, CostGradientMatchesCentralDifferencesForEveryObjective) {
  const int M = 11;
  const FourierBasis basis(M);
  const double L0 = 26.5 * 0.0254, scale = 0.5;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  // A forward-backward-forward speed (cusps: the smoothing matters), a
  // random point, and the near-singular zero point (u = 0 everywhere, where
  // |u| is at its smoothing).
  Eigen::VectorXd fbf = Eigen::VectorXd::Zero(2 * M);
  fbf[1] = 6.0;  // u1 = 6 cos 2 pi s
  fbf[M + 2] = 0.3;
  Eigen::VectorXd random(2 * M);
  for (int i = 0; i < 2 * M; ++i) random[i] = normal(rng) / (1 + i % M);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(2 * M);
  for (const PlanObjective objective : {PlanObjective::kLength, PlanObjective::kTime, PlanObjective::kCuspsAndLength}) {
    ImproveOptions o;
    o.objective = objective;
    for (const Eigen::VectorXd* lambda : {&fbf, &random, &zero}) {
      Eigen::VectorXd g;
      const double cost = PlanCost(o, basis, L0, scale, *lambda, &g);
      EXPECT_TRUE(std::isfinite(cost));
      // Truncation h^2 |f'''| / 6 with the smoothing's curvature scale
      // (1e-3) bounding |f'''| near u = 0: step 1e-6 leaves ~1e-7 relative
      // there; roundoff eps |f| / h ~ 1e-10.
      const double h = 1e-6;
      const Eigen::VectorXd num = NumericGradient(o, basis, L0, scale, *lambda, h);
      EXPECT_LE((g - num).norm(), 1e-5 * std::max(1.0, num.norm()))
          << ToString(objective) << "\nanalytic " << g.transpose() << "\nnumeric  " << num.transpose();
    }
  }
}

TEST(ImproveTest, LengthCostIsThePathLengthInWheelbases) {
  // u1 = c constant: length c; u1 = a cos 2 pi s: length 2a/pi (mean |cos|).
  const int M = 5;
  const FourierBasis basis(M);
  ImproveOptions o;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * M);
  lambda[0] = 7.0;
  EXPECT_NEAR(PlanCost(o, basis, 1.0, 0.1, lambda, nullptr), 7.0, 1e-6);
  lambda[0] = 0;
  lambda[1] = 3.0;
  // The midpoint rule (h = 1/512) meets two kinks of |u1| (the smoothing's
  // width, 1e-3 / |u1'|, is far below h): each costs at most |u1'| h^2 / 4.
  const double h = 1.0 / 512;
  EXPECT_NEAR(PlanCost(o, basis, 1.0, 0.1, lambda, nullptr), 6.0 / M_PI, 2 * (2 * M_PI * 3.0) * h * h / 4 + 1e-6);
  // Two direction changes (cos has 2 zeros in [0, 1]) cost 2 cusp weights.
  o.objective = PlanObjective::kCuspsAndLength;
  EXPECT_NEAR(PlanCost(o, basis, 1.0, 0.1, lambda, nullptr), 6.0 / M_PI + 2 * o.cusp_weight,
              0.02 * o.cusp_weight);
}

}  // namespace cartrailer::improve_test
