// Path improvement on the paper's experiments (issue 9, part 2): the
// improved plan is still converged and passes the exact check at every node
// and half-way point, and its cost is no higher than the planner's plan
// (lower where a trial was accepted).
#include <gtest/gtest.h>

#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/improve.h"

namespace cartrailer::io::improve_scenarios_test {
namespace {

class ImproveScenario : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(ImproveScenario, KeepsExactFeasibilityAndLowersTheCost) {
  Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const PlanResult plan = Plan(s.problem, s.stages, InitialCoefficients(s), s.planner);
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
  // Monotone history, and lower on the paper's scenarios.
  ASSERT_FALSE(r.objective.empty());
  for (size_t i = 1; i < r.objective.size(); ++i) EXPECT_LT(r.objective[i], r.objective[i - 1]);
  EXPECT_EQ(r.status, ImproveStatus::kImproved);
  EXPECT_LT(r.objective.back(), r.objective.front());
  // The length cost is the path length in wheelbases (smoothing aside).
  const double L0 = s.problem.vehicle.params().wheelbase;
  EXPECT_NEAR(r.objective.back() * L0, PathLength(r.plan), 0.01 * PathLength(r.plan));
  EXPECT_LT(PathLength(r.plan), PathLength(plan));
}

INSTANTIATE_TEST_SUITE_P(Paper, ImproveScenario,
                         ::testing::Values("parallel_park", "dock_trailer", "double_trailer_park"));

}  // namespace cartrailer::io::improve_scenarios_test
