// Path improvement (issue 9, part 2): the cost's analytic gradient against
// central differences, at three kinds of point.
#include "cartrailer/plan/improve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "cartrailer/model/error.h"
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
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
  SCOPED_TRACE(ToString(kind));
  const FourierBasis basis(M, kind);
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


// A speed profile of runs, each `nodes` nodes of constant speed `value`.
Eigen::VectorXd Runs(const std::vector<std::pair<int, double>>& runs) {
  std::vector<double> v;
  for (const auto& [nodes, value] : runs) v.insert(v.end(), nodes, value);
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST(ImproveTest, MergeShortRunsJoinsAnInnerShortRunWithBothNeighbours) {
  // 101 nodes (N = 100, h = 0.01): +1 for 40 nodes (travel 0.4), -0.5 for
  // 4 (0.02), +1 for 57 (0.57).
  const Eigen::VectorXd u = Runs({{40, 1.0}, {4, -0.5}, {57, 1.0}});
  bool rest = true;
  int changes = -1;
  const std::vector<signed char> d = MergeShortRuns(u, 0.05, 2, &rest, &changes);
  EXPECT_EQ(changes, 0);
  EXPECT_FALSE(rest);
  ASSERT_EQ(d.size(), 101u);
  for (signed char x : d) EXPECT_EQ(x, 1);
  // Below the short run's travel nothing merges: two changes kept, each
  // with its window of 2 nodes either side free.
  const std::vector<signed char> kept = MergeShortRuns(u, 0.01, 2, &rest, &changes);
  EXPECT_EQ(changes, 2);
  for (int k = 0; k < 101; ++k) {
    const bool free = (k >= 38 && k <= 41) || (k >= 42 && k <= 45);
    const int expected = free ? 0 : (k < 40 || k >= 44 ? 1 : -1);
    EXPECT_EQ(kept[k], expected) << "node " << k;
  }
}

TEST(ImproveTest, MergeShortRunsMergesAnEndRunAndRestsTheEndsWhenTheDirectionsDiffer) {
  // Forward 0.48, reverse 0.45, then a forward wiggle of 0.004 at the end
  // (the periodic series' sign change next to s = 1) and zeros at the
  // start, which join the first run.
  const Eigen::VectorXd u = Runs({{2, 0.0}, {48, 1.0}, {45, -1.0}, {6, 0.07}});
  bool rest = false;
  int changes = -1;
  const std::vector<signed char> d = MergeShortRuns(u, 0.05, 3, &rest, &changes);
  EXPECT_EQ(changes, 1);
  EXPECT_TRUE(rest);
  EXPECT_EQ(d.front(), 0);
  EXPECT_EQ(d.back(), 0);
  for (int k = 1; k < 100; ++k) {
    const int expected = (k >= 47 && k <= 52) ? 0 : (k < 50 ? 1 : -1);
    EXPECT_EQ(d[k], expected) << "node " << k;
  }
  // Two short inner runs side by side (+0.02 between -0.03 and the long
  // reverse run): one merge leaves the other inside a long run, so both go.
  const Eigen::VectorXd two = Runs({{30, 1.0}, {3, -1.0}, {2, 1.0}, {3, -0.9}, {63, -1.0}});
  MergeShortRuns(two, 0.05, 2, nullptr, &changes);
  EXPECT_EQ(changes, 1);
}

TEST(ImproveTest, MergeShortRunsRefusesBadInput) {
  EXPECT_THROW(MergeShortRuns(Eigen::VectorXd::Ones(1), 0.05, 2, nullptr, nullptr), Error);
  EXPECT_THROW(MergeShortRuns(Eigen::VectorXd::Ones(5), -1.0, 2, nullptr, nullptr), Error);
  EXPECT_THROW(MergeShortRuns(Eigen::VectorXd::Ones(5), 0.05, -1, nullptr, nullptr), Error);
  ImproveOptions o;
  o.min_run = -0.1;
  EXPECT_THROW(o.Validate(), Error);
  o.min_run = 0.05;
  o.cleanup_iterations = 0;
  EXPECT_THROW(o.Validate(), Error);
  o.cleanup_iterations = 8;
  for (double bad : {0.0, -1e-3, std::nan("")}) {
    o.trial_residual = bad;
    EXPECT_THROW(o.Validate(), Error) << bad;
  }
  o.trial_residual = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(o.Validate());
  for (double bad : {-0.1, std::nan("")}) {
    o.merge_run = bad;
    EXPECT_THROW(o.Validate(), Error) << bad;
  }
  o.merge_run = 1.0;
  o.merge_tries = -1;
  EXPECT_THROW(o.Validate(), Error);
  o.merge_tries = 6;
  o.merge_iterations = 0;
  EXPECT_THROW(o.Validate(), Error);
  o.merge_iterations = 12;
  EXPECT_NO_THROW(o.Validate());
  for (double bad : {0.0, -1.0, std::nan("")}) {
    o.merge_start_residual = bad;
    EXPECT_THROW(o.Validate(), Error) << bad;
  }
  o.merge_start_residual = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(o.Validate());
}

TEST(ImproveTest, RunTravelsAndMergeRunMergeTheRunAskedFor) {
  // F 0.4, R 0.02, F 0.3, R 0.27 (N = 100, h = 0.01, by the rectangle rule).
  const Eigen::VectorXd u = Runs({{40, 1.0}, {4, -0.5}, {30, 1.0}, {27, -1.0}});
  const std::vector<double> travels = RunTravels(u);
  ASSERT_EQ(travels.size(), 4u);
  EXPECT_NEAR(travels[0], 0.40, 1e-12);
  EXPECT_NEAR(travels[1], 0.02, 1e-12);
  EXPECT_NEAR(travels[2], 0.30, 1e-12);
  EXPECT_NEAR(travels[3], 0.27, 1e-12);
  // The inner run 2 alone, though run 1 is shorter: runs 1-3 become one
  // reverse run; run 0 keeps its change, with 2 free nodes either side.
  bool rest = false;
  int changes = -1;
  std::vector<signed char> d = MergeRun(u, 2, 2, &rest, &changes);
  EXPECT_EQ(changes, 1);
  EXPECT_TRUE(rest);  // forward at the start, reverse at the end
  for (int k = 1; k < 100; ++k) {
    const int expected = (k >= 38 && k <= 41) ? 0 : (k < 40 ? 1 : -1);
    EXPECT_EQ(d[k], expected) << "node " << k;
  }
  // The end run 3: it joins run 2 (one change fewer); the ends' directions
  // are then the same, so no rest.
  d = MergeRun(u, 3, 0, &rest, &changes);
  EXPECT_EQ(changes, 2);
  EXPECT_FALSE(rest);
  for (int k = 0; k <= 100; ++k) EXPECT_EQ(d[k], (k < 40 || k >= 44) ? 1 : -1) << "node " << k;
  // MergeShortRuns with a bound between run 1 and the others is the same
  // as MergeRun of run 1.
  int short_changes = -1;
  EXPECT_EQ(MergeRun(u, 1, 2, &rest, &changes), MergeShortRuns(u, 0.1, 2, &rest, &short_changes));
  EXPECT_EQ(changes, short_changes);
  EXPECT_THROW(MergeRun(u, 4, 2, nullptr, nullptr), Error);
  EXPECT_THROW(MergeRun(u, -1, 2, nullptr, nullptr), Error);
  EXPECT_THROW(MergeRun(Eigen::VectorXd::Ones(5), 0, 2, nullptr, nullptr), Error);  // one run only
  EXPECT_THROW(RunTravels(Eigen::VectorXd::Ones(1)), Error);
}

TEST(ImproveTest, ClipSpeedToPatternIsTheLeastSquaresChangeOfTheSpeedAlone) {
  // A speed that goes forward, briefly back, then forward: the pattern
  // forward everywhere asks the reverse part to go.
  const int M = 11, N = 200;
  const FourierBasis basis(M);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * M);
  lambda[0] = 0.3;
  lambda[1] = 1.0;  // u = 0.3 + cos(2 pi s) (the basis' order: 1, cos, sin, ...)
  lambda[M + 2] = 0.7;  // some steering rate, which must stay
  std::vector<signed char> pattern(N + 1, 1);
  const Eigen::VectorXd clipped = ClipSpeedToPattern(basis, lambda, pattern);
  EXPECT_EQ(clipped.tail(M), lambda.tail(M));
  // The normal equations of the least-squares change: the residual of the
  // wanted change (minus the wrong-sign speed) is orthogonal to the basis.
  Eigen::MatrixXd Phi(N + 1, M);
  Eigen::VectorXd wanted = Eigen::VectorXd::Zero(N + 1);
  Eigen::VectorXd phi(M);
  int wrong_before = 0, wrong_after = 0;
  double worst_before = 0, worst_after = 0;
  for (int k = 0; k <= N; ++k) {
    basis.Evaluate(static_cast<double>(k) / N, phi);
    Phi.row(k) = phi.transpose();
    const double before = phi.dot(lambda.head(M)), after = phi.dot(clipped.head(M));
    if (before < 0) {
      wanted[k] = -before;
      ++wrong_before;
    }
    wrong_after += after < 0;
    worst_before = std::min(worst_before, before);
    worst_after = std::min(worst_after, after);
  }
  ASSERT_GT(wrong_before, 20);
  const Eigen::VectorXd residual = Phi * (clipped.head(M) - lambda.head(M)) - wanted;
  EXPECT_LT((Phi.transpose() * residual).norm(), 1e-10 * (Phi.transpose() * wanted).norm());
  // The truncated series cannot clip exactly, but most of the reverse goes.
  EXPECT_LT(-worst_after, 0.25 * -worst_before);
  EXPECT_LT(wrong_after, wrong_before);
  // A pattern the speed already holds (or free nodes) changes nothing.
  std::vector<signed char> held(N + 1, 0);
  EXPECT_EQ(ClipSpeedToPattern(basis, lambda, held), lambda);
  EXPECT_THROW(ClipSpeedToPattern(basis, lambda.head(M), pattern), Error);
  EXPECT_THROW(ClipSpeedToPattern(basis, lambda, std::vector<signed char>(1, 1)), Error);
}

}  // namespace cartrailer::improve_test
