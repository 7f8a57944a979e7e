// The polish of a rough path with the sign-preserving Newton step
// (AutoPlanOptions::sign_preserving_polish, SpeedStep::kSignPreserving):
// tests/data/generated/dock_115.yaml and cluttered_105.yaml are instances
// 115 and 105 of `cartrailer generate dock|cluttered --count 200 --seed
// 2026`. Their rough paths have at most one direction change; the paper's
// minimum-norm step closes the goal gap with back-and-forth wiggles (18 and
// 10 direction changes), the sign-preserving one with at most half as many
// (2 and 2 when measured), and both plans pass the exact check.
#include <gtest/gtest.h>

#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/auto_plan.h"

namespace cartrailer::io::sign_preserving_polish_test {
namespace {

PlanResult PlanWith(const Scenario& s, bool sign_preserving) {
  AutoPlanOptions a;
  a.front_end_levels.resize(1);  // one rough path
  // The rough paths of the measurement (before the trailers' heading term
  // of the heuristic, which finds dock_115 another path): the comparison is
  // of the two steps from one rough path.
  a.front_end_levels[0].trailer_heading_weight = 0;
  a.front_end_levels[0].goal_shots = false;  // (nor the goal shots, which find dock_115 another path)
  a.named_guesses = false;
  a.time_limit = 900;  // bounded by expansions and iterations
  a.sign_preserving_polish = sign_preserving;
  return PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
}

class SignPreservingPolish : public testing::TestWithParam<std::string> {};

TEST_P(SignPreservingPolish, ConvergesWithFewerDirectionChangesThanTheMinimumNormStep) {
  Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/" + GetParam() + ".yaml");
  // (the comparison was made with the paper's series, the Fourier basis of
  // 51 terms and 400 steps: the default until session 22, the basis until
  // session 23)
  s.planner.num_terms = 51;
  s.planner.num_steps = 400;
  s.planner.basis = InputBasis::kFourier;
  const PlanResult kept = PlanWith(s, true);
  const PlanResult paper = PlanWith(s, false);
  ASSERT_EQ(kept.status, PlanStatus::kConverged) << kept.message;
  ASSERT_EQ(paper.status, PlanStatus::kConverged) << paper.message;
  ASSERT_EQ(kept.attempts.size(), 1u);
  EXPECT_EQ(kept.attempts[0].kind.rfind("front_end", 0), 0u) << kept.attempts[0].kind;
  EXPECT_LE(2 * CountCusps(kept), CountCusps(paper)) << CountCusps(kept) << " against " << CountCusps(paper);
  for (const PlanResult* r : {&kept, &paper}) {
    const PathCheck c = CheckPlan(s, *r);
    EXPECT_FALSE(c.collided);
    EXPECT_GE(c.min_clearance, s.problem.clearance_margin);
    EXPECT_LE(c.steer_excess, 0.0);
    EXPECT_LE(c.jackknife_excess, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Generated, SignPreservingPolish, testing::Values("dock_115", "cluttered_105"));

}  // namespace
}  // namespace cartrailer::io::sign_preserving_polish_test
