// A sample of generated scenarios planned with default settings (issue 8's
// "small sample in the test run"; the 200-per-family run is the benchmark,
// docs/planner.md). tests/data/generated/ holds, per family, the first
// instance of `cartrailer generate FAMILY --count 15 --seed 11` that
// converged in that benchmark (instance 0; for dock instance 1, dock_0 is
// one of the set's failures; for street, added later, instance 2 of
// `cartrailer generate street --count 200 --seed 2026`, a five-point turn
// in a 7.45 m dead end that plans in 0.2 s): a guard that they keep
// converging, not a success rate.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "../common/front_end_expect.h"
#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/plan/front_end.h"

namespace cartrailer::io::generated_sample_test {
namespace {

class GeneratedSample : public testing::TestWithParam<std::string> {};

TEST_P(GeneratedSample, ConvergesWithDefaultSettingsAndPassesTheExactCheck) {
  const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/" + GetParam() + ".yaml");
  PlanScenarioOptions o;
  o.time_limit = 900;  // the searches are bounded by expansions: the same plan on a loaded or sanitized build
  const ScenarioPlan plan = PlanScenario(s, o);
  ASSERT_TRUE(plan.converged()) << ToString(plan.result.status) << ": " << plan.result.message;
  EXPECT_FALSE(plan.check.collided);
  EXPECT_GE(plan.check.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(plan.check.steer_excess, 0.0);
  EXPECT_LE(plan.check.jackknife_excess, 0.0);
  // goal_tolerance bounds each component, in wheelbases and rad.
  const double wheelbase = s.problem.vehicle.params().wheelbase;
  EXPECT_LE(plan.result.goal_error_position, std::sqrt(2.0) * s.planner.goal_tolerance * wheelbase);
  EXPECT_LE(plan.result.goal_error_angle, s.planner.goal_tolerance);
  // Every rough path polished was fitted by its states first
  // (plan/track_fit.h), never further from it than its projection.
  const std::regex fit(R"(fit tracked in (\d+) iterations \(axles off the rough path by ([^ ]+) -> ([^ )]+)\))");
  int fitted = 0;
  for (const PlanAttempt& at : plan.result.attempts) {
    if (at.kind.rfind("front_end", 0) != 0 || at.detail.find(" found, ") == std::string::npos) {
      continue;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_search(at.detail, m, fit)) << at.detail;
    EXPECT_LE(std::stod(m[3].str()), std::stod(m[2].str())) << at.detail;
    ++fitted;
  }
  if (plan.result.attempts.back().kind.rfind("front_end", 0) == 0) {
    EXPECT_GE(fitted, 1);
  }
}

// tests/data/generated/dock_66.yaml (instance 66 of `cartrailer generate
// dock --count 200 --seed 2026`): without the trailers' heading term of the
// heuristic (FrontEndOptions::trailer_heading_weight), none of the searches
// at 15000 expansions finds a path; the coarse search with ten times the
// budget (the third front-end level) does, and the polish converges from
// it. (With the term, the first search finds one.)
TEST(GeneratedSampleLong, ADockThatNeedsTheLongCoarseSearchConverges) {
  const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_66.yaml");
  AutoPlanOptions a;
  a.time_limit = 900;  // bounded by expansions
  for (FrontEndOptions& level : a.front_end_levels) {
    level.trailer_heading_weight = 0;
    level.goal_shots = false;  // (with them the first search finds one: the long budget is what this tests)
  }
  // Without the levels of one cell size everywhere (the first finds this
  // dock at 2649 expansions), the long coarse search is the third.
  ASSERT_FALSE(a.front_end_levels[1].fine_near_obstacles);
  std::erase_if(a.front_end_levels, [](const FrontEndOptions& l) { return !l.fine_near_obstacles; });
  ASSERT_GE(a.front_end_levels.size(), 3u);
  ASSERT_EQ(a.front_end_levels[2].max_expansions, 150000);
  const PlanResult plan = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
  ASSERT_FALSE(plan.attempts.empty());
  const PlanAttempt& last = plan.attempts.back();
  EXPECT_EQ(last.detail.rfind("level 2, found", 0), 0u) << last.detail;
  for (const PlanAttempt& at : plan.attempts) {
    if (&at != &last && at.kind.rfind("front_end", 0) == 0) {
      EXPECT_NE(at.detail.find("no rough path"), std::string::npos) << at.detail;
    }
  }
  const PathCheck check = CheckPlan(s, plan);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(check.jackknife_excess, 0.0);
}

// With the term, the first search finds a path. The levels in turn, not
// raced (AutoPlanOptions::raced_levels 0): with the race, the second
// level's search finds its path first (at 1907 expansions, while the first
// needs 2531).
TEST(GeneratedSampleDock, TheTrailersHeadingTermFindsItsPathAtTheFirstLevel) {
  const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_66.yaml");
  AutoPlanOptions a;
  a.time_limit = 900;  // bounded by expansions
  a.raced_levels = 0;
  const PlanResult plan = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
  EXPECT_EQ(plan.attempts.back().detail.rfind("level 0, found", 0), 0u) << plan.attempts.back().detail;
  const PathCheck check = CheckPlan(s, plan);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
}

// tests/data/generated/open_19.yaml (instance 19 of `cartrailer generate
// open --count 200 --seed 2026`): three trailers, a U turn onto a goal line
// that passes between an obstacle and the yard; beside it a gap the car
// fits and the train does not. Before the Dubins shots
// (FrontEndOptions::dubins_shots) no search found a path in 150000
// expansions and the plan ended at the time limit; now a search's shot
// along a Dubins path, forward from the start, is polished to convergence.
TEST(GeneratedSampleOpen, AUTurnOfThreeTrailersBetweenObstaclesConvergesFromADubinsShot) {
  const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/open_19.yaml");
  AutoPlanOptions a;
  a.time_limit = 900;  // bounded by expansions
  const PlanResult plan = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
  const std::string& detail = plan.attempts.back().detail;
  // From the start (the search from the goal shoots no Dubins paths:
  // there they would back the train all the way).
  EXPECT_EQ(plan.attempts.back().kind, "front_end") << detail;
  EXPECT_NE(detail.find("ends with a goal shot along a Dubins path"), std::string::npos) << detail;
  const PathCheck check = CheckPlan(s, plan);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(check.jackknife_excess, 0.0);
}

// A search that found its path, repeated with a larger budget, finds the
// same path to the last bit (the skip in auto_plan.cpp rests on this), and
// the automatic planner does not run it again when the polish failed.
TEST(GeneratedSampleDock, ALongerRunOfASearchThatFoundItsPathIsTheSameAndIsSkipped) {
  const Scenario s = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_66.yaml");
  // The first level with 10000 expansions (it finds this dock's path from
  // the goal at 2531), so that the other end's searches, which find
  // nothing, cost less.
  FrontEndOptions coarse = AutoPlanOptions::DefaultFrontEndLevels().front();
  coarse.max_expansions = 10000;
  FrontEndOptions longer = coarse;
  longer.max_expansions = 2 * coarse.max_expansions;
  // As the automatic planner runs it: centred on the start, from the goal
  // (the tighter end here).
  const PlanProblem centred = Translated(s.problem, -s.problem.start.head<2>());
  const PlanProblem normalized = centred.Reversed().Scaled(1.0 / s.problem.vehicle.params().wheelbase);
  const FrontEndResult a = SearchPath(normalized, coarse), b = SearchPath(normalized, longer);
  ASSERT_EQ(a.status, FrontEndStatus::kFound);
  ASSERT_EQ(b.status, FrontEndStatus::kFound);
  EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
  test_support::ExpectSameSegments(a.segments, b.segments);
  // One Newton iteration per polish: the polish of the found path fails, and
  // the level that repeats the search with the larger budget is skipped from
  // that end, not from the other (where the first search found nothing).
  AutoPlanOptions o;
  o.time_limit = 900;
  o.max_iterations = 1;
  o.named_guesses = false;
  o.tight_region = 0;  // the skip is under test, not the search in a tight goal region
  o.front_end_levels = {coarse, longer};
  const PlanResult plan = PlanAuto(s.problem, s.stages, nullptr, s.planner, o);
  ASSERT_NE(plan.status, PlanStatus::kConverged) << "the polish converged in one iteration";
  // From the goal, level 1 runs only the plain goal region's search, and
  // only after a path into a widened region at level 0 (then level 0 ran
  // the plain region's search too, a second attempt) that found nothing.
  std::vector<const PlanAttempt*> from_goal_at_0;
  for (const PlanAttempt& at : plan.attempts) {
    if (at.kind == "front_end_reversed" && at.detail.rfind("level 0,", 0) == 0) from_goal_at_0.push_back(&at);
  }
  ASSERT_GE(from_goal_at_0.size(), 1u);
  const bool widened_at_0 = from_goal_at_0.size() == 2;
  const bool plain_found_at_0 = widened_at_0 && from_goal_at_0[1]->detail.rfind("level 0, found", 0) == 0;
  int skipped = 0, ran_from_start = 0, plain_from_goal = 0;
  for (const PlanAttempt& at : plan.attempts) {
    if (at.detail.rfind("level 1,", 0) != 0) continue;
    if (at.detail.find("skipped") != std::string::npos) {
      ++skipped;
      EXPECT_EQ(at.kind, "front_end_reversed");
      EXPECT_EQ(at.detail.rfind("level 1, skipped: the search of level 0", 0), 0u) << at.detail;
    } else if (at.kind == "front_end") {
      ++ran_from_start;
    } else {
      ++plain_from_goal;
      EXPECT_NE(at.detail.find("plain goal region"), std::string::npos) << at.detail;
    }
  }
  EXPECT_GE(skipped, 1);
  EXPECT_EQ(ran_from_start, 1);
  EXPECT_EQ(plain_from_goal, widened_at_0 && !plain_found_at_0 ? 1 : 0);
}

INSTANTIATE_TEST_SUITE_P(Families, GeneratedSample,
                         testing::Values("parallel_park_0", "dock_1", "corridor_0", "parking_lot_0", "cluttered_0",
                                         "mixed_0", "street_2"));

}  // namespace
}  // namespace cartrailer::io::generated_sample_test
