// Constraint rows: Jacobians against central differences, and the sign
// convention (positive exactly when violated).
#include "cartrailer/plan/constraints.h"

#include <gtest/gtest.h>

#include <random>

#include "../common/catmobile.h"

namespace cartrailer::constraints_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;
using test_support::kInch;

PlanProblem DockProblem() {
  PlanProblem p;
  p.vehicle = Catmobile(2);
  p.start = Eigen::VectorXd::Zero(6);
  p.goal = Eigen::VectorXd::Zero(6);
  p.steer_limit = Deg(12);
  p.jackknife_limits = {Deg(70), Deg(60)};
  p.room = ConvexPolygon::Box(-122 * kInch, 90 * kInch, -64 * kInch, 110 * kInch, "room");
  p.obstacles = {{"left", {ConvexPolygon::Box(-39.25 * kInch, -15.25 * kInch, -64 * kInch, -40 * kInch, "l")}},
                 {"right", {ConvexPolygon::Box(15.25 * kInch, 39.25 * kInch, -64 * kInch, -40 * kInch, "r"),
                            ConvexPolygon({{0.5, 0.5}, {0.9, 0.6}, {0.6, 0.9}}, "tri")}}};
  p.clearance_margin = 0.5 * kInch;
  return p;
}

TEST(ConstraintSet, JacobianMatchesCentralDifferencesAtRandomAndNearLimitStates) {
  const PlanProblem p = DockProblem();
  const ConstraintSet set(p, 0.01, 0.002);
  EXPECT_EQ(set.size(), 1 + 2 + 3 + 2 * 3);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int violated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::VectorXd x(6);
    x << 2.0 * u(rng), 2.0 * u(rng) - 0.5, 0.3 * u(rng), 3 * u(rng), 0, 0;
    x[4] = x[3] + 1.3 * u(rng);
    x[5] = x[4] + 1.2 * u(rng);
    if (trial == 0) x << 0, -1.0, Deg(11.99), 1.2, 1.2 - Deg(69.9), 1.2 - Deg(69.9) + Deg(59.9);
    Eigen::VectorXd c;
    Eigen::MatrixXd J;
    set.Evaluate(x, &c, &J);
    violated += (c.array() > 0).count();
    const double h = 1e-7;
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd xp = x, xm = x, cp, cm;
      xp[j] += h;
      xm[j] -= h;
      set.Evaluate(xp, &cp, nullptr);
      set.Evaluate(xm, &cm, nullptr);
      EXPECT_LT((J.col(j) - (cp - cm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-6) << "column " << j;
    }
  }
  EXPECT_GT(violated, 20);  // the sample exercises the active side too
}

// Screening changes nothing the planner sees: a row > 0 is exact (value and
// Jacobian), a row <= 0 stays <= 0; and far pieces are indeed screened out
// (their rows then differ from the exact measure).
TEST(ConstraintSet, ScreeningKeepsEveryPositiveRowExactAndEveryOtherRowNonPositive) {
  const PlanProblem p = DockProblem();
  const ConstraintSet exact(p, 0.01, 0.002);
  ConstraintSet screened(p, 0.01, 0.002);
  screened.set_screening(true);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int positive = 0, screened_rows = 0;
  Eigen::VectorXd sweep(3);
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::VectorXd x(6);
    x << 2.0 * u(rng), 1.5 * u(rng) - 0.5, 0.3 * u(rng), 3 * u(rng), 0, 0;
    x[4] = x[3] + 1.3 * u(rng);
    x[5] = x[4] + 1.2 * u(rng);
    sweep << 0.02 * (1 + u(rng)), 0.02 * (1 + u(rng)), 0.0;
    Eigen::VectorXd ce, cs;
    Eigen::MatrixXd Je, Js;
    exact.Evaluate(x, &ce, &Je, &sweep);
    screened.Evaluate(x, &cs, &Js, &sweep);
    for (int r = 0; r < exact.size(); ++r) {
      if (ce[r] > 0) {
        ++positive;
        EXPECT_EQ(cs[r], ce[r]) << exact.rows()[r].name;
        EXPECT_EQ(Js.row(r), Je.row(r)) << exact.rows()[r].name;
      } else {
        EXPECT_LE(cs[r], 0.0) << exact.rows()[r].name << " exact " << ce[r];
        screened_rows += cs[r] != ce[r];
      }
    }
  }
  EXPECT_GT(positive, 50);
  EXPECT_GT(screened_rows, 200);
}

TEST(ConstraintSet, RowsArePositiveExactlyWhenTheTrueLimitIsBroken) {
  PlanProblem p = DockProblem();
  const ConstraintSet set(p, 0.0, 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  x[StateIndex::kY] = 1.5;  // clear of the boxes and the triangle, inside the room
  Eigen::VectorXd c;
  set.Evaluate(x, &c, nullptr);
  EXPECT_TRUE((c.array() <= 0).all()) << c.transpose();
  x[StateIndex::kSteer] = Deg(12.01);
  set.Evaluate(x, &c, nullptr);
  EXPECT_GT(c[0], 0);
  EXPECT_NEAR(c[0], Deg(0.01), 1e-12);
}

TEST(ConstraintSet, SweepAddsToTheMarginOfTheGeometricRowsOfItsBody) {
  const PlanProblem p = DockProblem();
  const ConstraintSet set(p, 0.0, 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd c0, c1;
  set.Evaluate(x, &c0, nullptr);
  Eigen::VectorXd sweep = Eigen::VectorXd::Zero(3);
  sweep[1] = 0.05;
  set.Evaluate(x, &c1, nullptr, &sweep);
  for (int r = 0; r < set.size(); ++r) {
    const ConstraintRow& row = set.rows()[r];
    const bool geometric = row.kind == ConstraintKind::kRoom || row.kind == ConstraintKind::kObstacle;
    EXPECT_NEAR(c1[r] - c0[r], geometric && row.body == 1 ? 0.05 : 0.0, 1e-15) << row.name;
  }
}

}  // namespace
}  // namespace cartrailer::constraints_test
