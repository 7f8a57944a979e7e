// The polish's retries (docs/planner.md). Aimed at the exact check alone
// (AutoPlanOptions::exact_check_aim): tests/data/generated/dock_11.yaml is
// instance 11 of `cartrailer generate dock --count 200 --seed 2026`; its
// first rough path's polish stops next to a solution, held off it only by
// the sweep allowance (the dock is as tight as the margin). With the
// non-saturating penalty (AutoPlanOptions::deep_penalty_retry):
// tests/data/generated/corridor_147.yaml (instance 147 of the corridor
// family, same seed; two trailers) whose first rough path's fit cuts into
// a wall deeper than the paper's penalty sees; and without the sweep
// allowance as well: tests/data/generated/corridor_3.yaml (instance 3). And
// the first polish with the non-saturating penalty
// (AutoPlanOptions::quadratic_polish): tests/data/generated/dock_0.yaml.
#include <gtest/gtest.h>

#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/auto_plan.h"

namespace cartrailer::io::polish_retry_test {
namespace {

// These failures were found with the paper's series, the Fourier basis of
// 51 terms and 400 steps (the default until session 22; the basis until
// session 23): their scenarios keep it.
Scenario Load(const std::string& name) {
  Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/" + name + ".yaml");
  s.planner.num_terms = 51;
  s.planner.num_steps = 400;
  s.planner.basis = InputBasis::kFourier;
  return s;
}

const Scenario& Dock() {
  static const Scenario s = Load("dock_11");
  return s;
}

// The first front-end level alone, no named guesses: one rough path, as the
// front end found it when these failures were found: fitted by the
// projection of its inputs alone, ending at the search's steering (the
// fit by its states, plan/track_fit.h, starts corridor_3's polish clear of
// the walls, and it converges without the retries) and polished first with
// the paper's penalty (with the non-saturating one from the start, the
// retry that switches to it has nothing left to do), and without the Dubins
// shots of session 15 (FrontEndOptions::dubins_shots: with them
// corridor_3's first search ends in another rough path, whose polish
// converges with the first retry), searched in the scene's frame (the
// default until session 24; AutoPlanOptions::search_in_goal_frame).
AutoPlanOptions FirstSearchOnly(bool exact_check_aim, bool deep_penalty_retry = true) {
  AutoPlanOptions a;
  a.search_in_goal_frame = false;
  a.quadratic_polish = false;
  a.track_fit.max_iterations = 0;
  a.front_end_levels.resize(1);
  a.front_end_levels[0].steer_to_goal = false;
  a.front_end_levels[0].dubins_shots = false;
  a.named_guesses = false;
  a.time_limit = 900;  // bounded by expansions and iterations
  a.exact_check_aim = exact_check_aim;
  a.deep_penalty_retry = deep_penalty_retry;
  // The polish's own retries are under test here, not the search's again
  // in a tight goal region after they failed.
  a.tight_region = 0;
  return a;
}

void ExpectTheIndependentCheckPasses(const Scenario& s, const PlanResult& r) {
  const PathCheck c = CheckPlan(s, r);
  EXPECT_FALSE(c.collided);
  EXPECT_GE(c.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(c.steer_excess, 0.0);
  EXPECT_LE(c.jackknife_excess, 0.0);
}

// With both retries on: converged, through the retry whose words end the
// last attempt's detail, and (converged means the exact check passed) by
// the independent check too.
void ExpectConvergedThrough(const Scenario& s, const std::string& words) {
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, FirstSearchOnly(true));
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_NE(r.attempts.back().detail.find(words), std::string::npos) << r.attempts.back().detail;
  ExpectTheIndependentCheckPasses(s, r);
}

TEST(PolishRetry, NextToASolutionItConvergesAimingAtTheExactCheckAlone) {
  ExpectConvergedThrough(Dock(), "then converged aiming at the exact check alone");
}

TEST(PolishRetry, WithoutTheRetryTheSameRoughPathDoesNotConverge) {
  const Scenario& s = Dock();
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, FirstSearchOnly(false, false));
  EXPECT_NE(r.status, PlanStatus::kConverged);
}

const Scenario& Corridor() {
  static const Scenario s =
      Load("corridor_147");
  return s;
}

TEST(PolishRetry, FarFromASolutionItConvergesWithTheNonSaturatingPenalty) {
  ExpectConvergedThrough(Corridor(), "then converged with the non-saturating penalty");
}

TEST(PolishRetry, WithoutTheNonSaturatingPenaltyTheSameRoughPathsDoNotConverge) {
  const Scenario& s = Corridor();
  AutoPlanOptions o = FirstSearchOnly(true, false);
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, o);
  EXPECT_NE(r.status, PlanStatus::kConverged);
  // The search once more in a tight goal region (AutoPlanOptions::
  // tight_region) gives a rough path that ends nearer the goal, whose
  // polish converges without that retry.
  o.tight_region = AutoPlanOptions().tight_region;
  const PlanResult q = PlanAuto(s.problem, s.stages, nullptr, s.planner, o);
  ASSERT_EQ(q.status, PlanStatus::kConverged) << q.message;
  EXPECT_NE(q.attempts.back().detail.find("(tight goal region)"), std::string::npos) << q.attempts.back().detail;
  EXPECT_EQ(q.attempts.back().detail.find("non-saturating"), std::string::npos) << q.attempts.back().detail;
  ExpectTheIndependentCheckPasses(s, q);
}

TEST(PolishRetry, InACorridorAMarginWideItConvergesWithTheNonSaturatingPenaltyAndNoSweepAllowance) {
  static const Scenario s = Load("corridor_3");
  ExpectConvergedThrough(s, "with the non-saturating penalty aiming at the exact check alone");
  EXPECT_NE(PlanAuto(s.problem, s.stages, nullptr, s.planner, FirstSearchOnly(true, false)).status,
            PlanStatus::kConverged);
}

// tests/data/generated/dock_0.yaml (instance 0 of the dock family, seed
// 2026): its first rough path, fitted by its states, cuts into the dock
// deeper than the paper's penalty sees. Polished with that penalty it stalls
// and the retry with the non-saturating one converges; polished with the
// non-saturating one from the start (AutoPlanOptions::quadratic_polish, the
// default) the first polish converges, in fewer iterations than the stalled
// run alone took.
TEST(PolishRetry, TheFirstPolishWithTheNonSaturatingPenaltyConvergesWhereThePapersStalls) {
  static const Scenario s = Load("dock_0");
  AutoPlanOptions a;
  a.front_end_levels.resize(1);
  a.named_guesses = false;
  a.time_limit = 900;  // bounded by expansions and iterations
  a.quadratic_polish = false;
  const PlanResult paper = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(paper.status, PlanStatus::kConverged) << paper.message;
  ASSERT_EQ(paper.attempts.size(), 1u);
  const std::string& d = paper.attempts[0].detail;
  const std::string stalled = "stalled after ";
  ASSERT_NE(d.find(stalled), std::string::npos) << d;
  EXPECT_NE(d.find("then converged with the non-saturating penalty"), std::string::npos) << d;
  const int stalled_after = std::stoi(d.substr(d.find(stalled) + stalled.size()));

  a.quadratic_polish = true;
  const PlanResult quadratic = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(quadratic.status, PlanStatus::kConverged) << quadratic.message;
  ASSERT_EQ(quadratic.attempts.size(), 1u);
  EXPECT_EQ(quadratic.attempts[0].detail.find("non-saturating"), std::string::npos) << quadratic.attempts[0].detail;
  EXPECT_LT(quadratic.attempts[0].iterations, stalled_after);
  ExpectTheIndependentCheckPasses(s, quadratic);
}

TEST(PolishRetry, TheDefaultPlanConverges) {
  const Scenario& s = Dock();
  PlanScenarioOptions o;
  o.time_limit = 900;
  const ScenarioPlan plan = PlanScenario(s, o);
  ASSERT_TRUE(plan.converged()) << plan.result.message;
  EXPECT_FALSE(plan.check.collided);
  EXPECT_GE(plan.check.min_clearance, s.problem.clearance_margin);
}

}  // namespace
}  // namespace cartrailer::io::polish_retry_test
