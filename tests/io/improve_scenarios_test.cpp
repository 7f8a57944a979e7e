// Path improvement on the paper's experiments (issue 9, part 2): the
// improved plan is still converged and passes the exact check at every node
// and half-way point, and its cost is no higher than the planner's plan
// (lower where a trial was accepted).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/improve.h"

namespace cartrailer::io::improve_scenarios_test {
namespace {

class ImproveScenario : public ::testing::TestWithParam<const char*> {};

Scenario Paper(const std::string& name) {
  return LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// The scenario's plan from its own initial guess and stages (the paper's).
PlanResult PlanFromItsGuess(const Scenario& s) {
  return Plan(s.problem, s.stages, InitialCoefficients(s), s.planner);
}

}  // namespace

TEST_P(ImproveScenario, KeepsExactFeasibilityAndLowersTheCost) {
  Scenario s = Paper(GetParam());
  const PlanResult plan = PlanFromItsGuess(s);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  // A budget by iterations, not time, so the test does not depend on the
  // machine's speed.
  s.improve.time_limit = 1e3;
  s.improve.iterations = 12;
  ASSERT_EQ(s.improve.objective, PlanObjective::kLength);
  const ImproveResult r = ImproveScenarioPlan(s, plan);
  ASSERT_EQ(r.plan.status, PlanStatus::kConverged);
  // The exact check of the improved path, independent of the planner's.
  const PathCheck check = CheckPlan(s, r.plan);
  EXPECT_LE(check.steer_excess, 0.0);
  EXPECT_LE(check.jackknife_excess, 0.0);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
  EXPECT_FALSE(check.collided);
  EXPECT_LE((r.plan.nodes.col(r.plan.nodes.cols() - 1) - s.problem.goal).head(2).norm(),
            s.planner.goal_tolerance * s.problem.vehicle.params().wheelbase * 2);
  // Never more direction changes; the clean-up's entries (the merge of
  // every short run, then of single ones, when accepted) may cost up to
  // cusp_weight wheelbases per change they removed, and every later entry
  // (an accepted trial) is lower than the one before.
  ASSERT_FALSE(r.objective.empty());
  EXPECT_EQ(r.cusps_before, CountCusps(plan));
  EXPECT_EQ(r.cusps_after, CountCusps(r.plan));
  EXPECT_LE(r.cusps_after, r.cusps_before);
  const size_t cleanups = r.objective.size() - 1 - static_cast<size_t>(r.accepted);
  EXPECT_EQ(r.cleaned, cleanups > 0);
  EXPECT_GE(cleanups, static_cast<size_t>(r.merges_accepted));
  EXPECT_LE(r.merges_accepted, r.merges_tried);
  // The parts' times: each measured, and together the whole.
  EXPECT_GE(r.cleanup_ms, 0.0);
  EXPECT_GE(r.merges_ms, 0.0);
  EXPECT_GT(r.trials_ms, 0.0);
  EXPECT_NEAR(r.cleanup_ms + r.merges_ms + r.trials_ms, r.wall_time_ms, 1e-6 * r.wall_time_ms);
  const size_t first = 1 + cleanups;
  if (r.cleaned) {
    EXPECT_LT(r.cusps_after, r.cusps_before);
    EXPECT_LE(r.objective[cleanups],
              r.objective[0] + s.improve.cusp_weight * (r.cusps_before - r.cusps_after));
  }
  for (size_t i = first; i < r.objective.size(); ++i) EXPECT_LT(r.objective[i], r.objective[i - 1]);
  EXPECT_EQ(r.status, ImproveStatus::kImproved);
  // Lower in the cost with the direction changes counted.
  const double w = s.improve.cusp_weight;
  EXPECT_LT(r.objective.back() + w * r.cusps_after, r.objective.front() + w * r.cusps_before);
  // The length cost is the path length in wheelbases (smoothing aside).
  const double L0 = s.problem.vehicle.params().wheelbase;
  EXPECT_NEAR(r.objective.back() * L0, PathLength(r.plan), 0.01 * PathLength(r.plan));
  if (!r.cleaned) {
    EXPECT_LT(PathLength(r.plan), PathLength(plan));
  }
}

// ImproveOptions::trial_residual: with no bound no trial step is shortened;
// with a bound no trial point meets, every trial step is shortened the
// most times (3) before its correction. Either way the plan stays converged,
// exactly checked, and no worse.
TEST(ImproveScenarioTrialResidual, TrialStepsAboveTheBoundAreShortenedBeforeTheirCorrection) {
  Scenario s = Paper("parallel_park");
  const PlanResult plan = PlanFromItsGuess(s);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  s.improve.time_limit = 1e3;
  s.improve.iterations = 3;
  for (double bound : {std::numeric_limits<double>::infinity(), 1e-14}) {
    s.improve.trial_residual = bound;
    const ImproveResult r = ImproveScenarioPlan(s, plan);
    ASSERT_EQ(r.plan.status, PlanStatus::kConverged) << bound;
    ASSERT_GT(r.trials, 0) << bound;
    EXPECT_EQ(r.shortened, std::isfinite(bound) ? 3 * r.trials : 0) << bound;
    const PathCheck check = CheckPlan(s, r.plan);
    EXPECT_GE(check.min_clearance, s.problem.clearance_margin) << bound;
    EXPECT_FALSE(check.collided) << bound;
    EXPECT_LE(r.objective.back(), r.objective.front() + s.improve.cusp_weight * (r.cusps_before - r.cusps_after))
        << bound;
  }
}

TEST(ImproveScenarioCleanUp, ThePlannerHoldsTheMergedDirectionPattern) {
  // The paper's dock plan has a short run; corrected to the pattern with it
  // merged, the plan converges with every node of the pattern's sign, the
  // speed at rest at both ends, and exactly the pattern's direction changes.
  Scenario s = Paper("dock_trailer");
  const PlanResult plan = PlanFromItsGuess(s);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  const double L0 = s.problem.vehicle.params().wheelbase;
  PlanStage clean = s.stages.back();
  int changes = 0;
  clean.direction = MergeShortRuns(plan.inputs.row(InputIndex::kSpeed).transpose() / L0, 0.05, 4,
                                   &clean.rest_at_ends, &changes);
  ASSERT_LT(changes, CountCusps(plan)) << "no short run to merge";
  ASSERT_TRUE(clean.rest_at_ends);
  clean.max_iterations = 25;
  const PlanResult r = Plan(s.problem, {clean}, plan.coefficients, s.planner);
  ASSERT_EQ(r.status, PlanStatus::kConverged);
  const auto speed = r.inputs.row(InputIndex::kSpeed);
  const double top = speed.cwiseAbs().maxCoeff();
  for (int k = 0; k < speed.size(); ++k) {
    if (clean.direction[k] != 0) {
      EXPECT_GE(clean.direction[k] * speed[k], 0.0) << "node " << k;
    }
  }
  EXPECT_LE(std::abs(speed[0]), 1e-9 * top);
  EXPECT_EQ(CountCusps(r), changes);
  const PathCheck check = CheckPlan(s, r);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
}

// ImproveOptions::merge_run: the paper's double trailer plan reverses,
// drives forward, reverses and drives forward again (3 direction changes,
// the last run under a wheelbase). The clean-up of every run under 0.05
// wheelbases leaves it so; merged alone, from the plan with its speed
// clipped, the last run goes: back up, pull forward, back up, as the paper
// describes the maneuver. Exactly checked, and with the merges off the
// plan keeps its 3.
TEST(ImproveScenarioMerges, TheDoubleTrailersLastShortRunIsMergedAlone) {
  Scenario s = Paper("double_trailer_park");
  const PlanResult plan = PlanFromItsGuess(s);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  s.improve.time_limit = 1e3;
  s.improve.merge_run = 0;
  const ImproveResult off = ImproveScenarioPlan(s, plan);
  ASSERT_EQ(off.plan.status, PlanStatus::kConverged);
  EXPECT_EQ(off.merges_tried, 0);
  EXPECT_EQ(CountCusps(off.plan), 3);
  s.improve.merge_run = ImproveOptions().merge_run;
  const ImproveResult on = ImproveScenarioPlan(s, plan);
  ASSERT_EQ(on.plan.status, PlanStatus::kConverged);
  EXPECT_GE(on.merges_accepted, 1);
  EXPECT_EQ(CountCusps(on.plan), 2);
  const auto speed = on.plan.inputs.row(InputIndex::kSpeed);
  EXPECT_LT(speed[1], 0.0);                  // backs up first
  EXPECT_LT(speed[speed.size() - 2], 0.0);  // and last
  const PathCheck check = CheckPlan(s, on.plan);
  EXPECT_LE(check.steer_excess, 0.0);
  EXPECT_LE(check.jackknife_excess, 0.0);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
  EXPECT_FALSE(check.collided);
  // At most cusp_weight wheelbases longer per direction change removed.
  const double L0 = s.problem.vehicle.params().wheelbase;
  EXPECT_LE(PathLength(on.plan), PathLength(off.plan) + s.improve.cusp_weight * L0);
  // No tries allowed: none made.
  s.improve.merge_tries = 0;
  EXPECT_EQ(ImproveScenarioPlan(s, plan).merges_tried, 0);
}

// ImproveOptions::merge_start_residual: tests/data/generated/dock_0.yaml
// (instance 0 of `cartrailer generate dock --count 200 --seed 2026`) has one
// run to merge whose clipped start is over a wheelbase off the goal. It is
// refused without its correction; corrected (no bound), it is refused too,
// and the improved plan is the same to the last bit.
TEST(ImproveScenarioMerges, AMergeWhoseStartIsAWheelbaseOffIsRefusedWithoutItsCorrection) {
  Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_0.yaml");
  s.improve.objective = PlanObjective::kNone;
  PlanScenarioOptions o;
  o.time_limit = 900;  // the searches are bounded by expansions
  const PlanResult plan = PlanScenario(s, o).result;
  ASSERT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
  s.improve.objective = PlanObjective::kLength;
  s.improve.time_limit = 1e3;
  ASSERT_EQ(s.improve.merge_start_residual, 1.0);
  const ImproveResult screened = ImproveScenarioPlan(s, plan);
  ASSERT_GE(screened.merges_tried, 1);
  EXPECT_GE(screened.merges_screened, 1);
  EXPECT_LE(screened.merges_screened, screened.merges_tried);
  s.improve.merge_start_residual = std::numeric_limits<double>::infinity();
  const ImproveResult corrected = ImproveScenarioPlan(s, plan);
  EXPECT_EQ(corrected.merges_screened, 0);
  EXPECT_EQ(corrected.merges_tried, screened.merges_tried);
  EXPECT_EQ(corrected.merges_accepted, screened.merges_accepted);
  EXPECT_TRUE(corrected.plan.coefficients == screened.plan.coefficients);
  ASSERT_EQ(screened.plan.status, PlanStatus::kConverged);
  const PathCheck check = CheckPlan(s, screened.plan);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
}

// ImproveOptions::second_order_correction: where a correction's full
// Newton step meets its linear rows (the direction pattern's) but misses
// the nonlinear goal rows, the step corrected once more with the same
// Jacobian is tried before the step is cut. On the paper's double trailer
// park one such step is taken, and the improved path is shorter than with
// the paper's line search alone; both exactly checked; off, none is taken.
TEST(ImproveScenarioCorrections, TheDoubleTrailersImprovementTakesASecondOrderCorrectionAndEndsShorter) {
  Scenario s = Paper("double_trailer_park");
  const PlanResult plan = PlanFromItsGuess(s);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  s.improve.time_limit = 1e3;
  ASSERT_TRUE(s.improve.second_order_correction) << "on by default";
  const ImproveResult on = ImproveScenarioPlan(s, plan);
  s.improve.second_order_correction = false;
  const ImproveResult off = ImproveScenarioPlan(s, plan);
  EXPECT_EQ(off.corrections, 0);
  EXPECT_GE(on.corrections, 1);
  for (const ImproveResult* r : {&on, &off}) {
    ASSERT_EQ(r->plan.status, PlanStatus::kConverged);
    const PathCheck check = CheckPlan(s, r->plan);
    EXPECT_LE(check.steer_excess, 0.0);
    EXPECT_LE(check.jackknife_excess, 0.0);
    EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
    EXPECT_FALSE(check.collided);
    EXPECT_LE(CountCusps(r->plan), CountCusps(plan));
  }
  EXPECT_LE(CountCusps(on.plan), CountCusps(off.plan));
  EXPECT_LT(PathLength(on.plan), PathLength(off.plan));
  EXPECT_LT(on.objective.back(), off.objective.back());
}

INSTANTIATE_TEST_SUITE_P(Paper, ImproveScenario,
                         ::testing::Values("parallel_park", "dock_trailer", "double_trailer_park"));

}  // namespace cartrailer::io::improve_scenarios_test
