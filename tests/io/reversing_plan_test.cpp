// Plans integrated from the goal (PathOrigin::kGoal, docs/planner.md):
// backing three trailers down a corridor, the path the front end and the
// reversed polish find is a solution, but integrated from the start its
// inputs drift into a jackknife. tests/data/generated/corridor_128.yaml is
// instance 128 of `cartrailer generate corridor --count 200 --seed 2026`, one
// of the 23 scenarios of that benchmark that failed this way before.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/plan/path_check.h"

namespace cartrailer::io::reversing_plan_test {
namespace {

// Its rough path fitted by the projection of its inputs alone (planner:
// rough_path_fit: inputs), in the paper's Fourier basis, searched in the
// scene's frame: the fit by its states (plan/track_fit.h), the cosine basis
// (the default since session 23) or the search in the goal's frame (since
// session 24) plans this corridor from the start.
const Scenario& Corridor() {
  static const Scenario s = [] {
    Scenario c = LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/corridor_128.yaml");
    c.fit_states = false;
    c.planner.basis = InputBasis::kFourier;
    c.search_in_goal_frame = false;
    return c;
  }();
  return s;
}

// Planned once for every test (a few seconds under the sanitizers).
const ScenarioPlan& Planned() {
  static const ScenarioPlan plan = [] {
    PlanScenarioOptions o;
    o.time_limit = 900;  // the searches are bounded by expansions: the same plan on a sanitized build
    return PlanScenario(Corridor(), o);
  }();
  return plan;
}

TEST(ReversingPlan, BackingThreeTrailersIsKeptIntegratedFromTheGoalAndPassesTheExactCheck) {
  const Scenario& s = Corridor();
  const ScenarioPlan& plan = Planned();
  ASSERT_TRUE(plan.converged()) << ToString(plan.result.status) << ": " << plan.result.message;
  ASSERT_EQ(plan.result.origin, PathOrigin::kGoal);
  EXPECT_EQ(plan.json.at("integrated_from"), "goal");
  // The exact check of the path as written, by an independent measure.
  const PathCheck& c = plan.check;
  EXPECT_FALSE(c.collided);
  EXPECT_GE(c.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(c.steer_excess, 0.0);
  EXPECT_LE(c.jackknife_excess, 0.0);
  // The last node is the goal (to the round-off of the frame centred on the
  // start, in which the path is integrated); the first is within the goal
  // tolerance (per component: wheelbases and rad) of the start, which the
  // reported goal errors measure.
  const int N = static_cast<int>(plan.result.nodes.cols()) - 1;
  for (int i = 0; i < s.problem.goal.size(); ++i) {
    EXPECT_NEAR(plan.result.nodes(i, N), s.problem.goal[i], 1e-13 * (1.0 + std::abs(s.problem.goal[i]))) << i;
  }
  const double wheelbase = s.problem.vehicle.params().wheelbase;
  const Eigen::VectorXd start_error = plan.result.nodes.col(0) - s.problem.start;
  EXPECT_LE(start_error.head(2).cwiseAbs().maxCoeff(), s.planner.goal_tolerance * wheelbase);
  EXPECT_LE(start_error.tail(start_error.size() - 2).cwiseAbs().maxCoeff(), s.planner.goal_tolerance);
  EXPECT_NEAR(plan.result.goal_error_position, start_error.head(2).norm(), 1e-12 * wheelbase);
  // The plan backs the trailers: nearly all of its length is in reverse.
  const Eigen::ArrayXd speed = plan.result.inputs.row(InputIndex::kSpeed).array();
  const double reverse = (-speed).max(0.0).sum(), forward = speed.max(0.0).sum();
  EXPECT_GT(reverse, 20.0 * forward) << reverse << " " << forward;
}

TEST(ReversingPlan, TheSameInputsIntegratedFromTheStartJackknife) {
  // Why the plan is integrated from the goal: from the start, the path's
  // hitch angles run away from it (the last trailer is unstable in reverse).
  const Scenario& s = Corridor();
  const ScenarioPlan& plan = Planned();
  ASSERT_TRUE(plan.converged());
  PlanResult from_start = plan.result;
  from_start.origin = PathOrigin::kStart;
  FillPathCentred(s.problem, s.planner, &from_start);
  const int N = static_cast<int>(from_start.nodes.cols()) - 1;
  double largest_gap = 0;
  for (int k = 0; k <= N; ++k) {
    largest_gap = std::max(largest_gap, (from_start.nodes.col(k) - plan.result.nodes.col(k)).tail(4).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest_gap, 0.1) << "rad: the headings integrated from the start stay on the path";
  EXPECT_GT(from_start.goal_error_angle, 1e3 * s.planner.goal_tolerance);
}

TEST(ReversingPlan, ReversedPlanIsAnExactInvolutionAndFillPathFromTheGoalIsTheReversedProblemsPath) {
  const Scenario& s = Corridor();
  const PlanResult& r = Planned().result;
  const PlanResult twice = ReversedPlan(ReversedPlan(r));
  EXPECT_EQ(twice.origin, r.origin);
  EXPECT_TRUE(twice.coefficients == r.coefficients);
  EXPECT_TRUE(twice.nodes == r.nodes);
  EXPECT_TRUE(twice.midpoints == r.midpoints);
  EXPECT_TRUE(twice.inputs == r.inputs);
  // FillPath from the goal against the reversed problem's own path.
  PlanProblem reversed = s.problem;
  std::swap(reversed.start, reversed.goal);
  PlanResult other;
  other.coefficients = ReverseCoefficients(r.coefficients, r.basis);
  FillPath(reversed, s.planner, &other);
  PlanResult filled = r;
  FillPath(s.problem, s.planner, &filled);
  const PlanResult seen_back = ReversedPlan(other);
  EXPECT_TRUE(filled.nodes == seen_back.nodes);
  EXPECT_TRUE(filled.midpoints == seen_back.midpoints);
  EXPECT_TRUE(filled.inputs == seen_back.inputs);
  EXPECT_EQ(filled.goal_error_position, other.goal_error_position);
  // And the reversed problem's path starts at its start, our goal.
  EXPECT_TRUE(other.nodes.col(0) == s.problem.goal);
  // The same in the cosine basis, with the plan's coefficients read in it
  // (another path, from the goal too): FillPath reverses in the basis it
  // integrates in.
  PlannerOptions cosine = s.planner;
  cosine.basis = InputBasis::kCosine;
  PlanResult c = r;
  FillPath(s.problem, cosine, &c);
  EXPECT_EQ(c.basis, InputBasis::kCosine);
  EXPECT_FALSE(c.nodes == filled.nodes);
  PlanResult c_other;
  c_other.coefficients = ReverseCoefficients(c.coefficients, InputBasis::kCosine);
  FillPath(reversed, cosine, &c_other);
  const PlanResult c_back = ReversedPlan(c_other);
  EXPECT_TRUE(c.nodes == c_back.nodes);
  EXPECT_TRUE(c.inputs == c_back.inputs);
  EXPECT_TRUE(ReversedPlan(ReversedPlan(c)).coefficients == c.coefficients);
}

TEST(ReversingPlan, ReusedFromItsCoefficientsItIsTheSamePathToTheLastBit) {
  // As `simulate` reuses a run folder's plan: the coefficients (17 digits)
  // and plan.json's integrated_from.
  const Scenario& s = Corridor();
  const ScenarioPlan& plan = Planned();
  ASSERT_TRUE(plan.converged());
  AutoPlanOptions only_given;
  only_given.front_end_levels.clear();
  only_given.named_guesses = false;
  only_given.given_origin = PathOrigin::kGoal;
  const PlanResult again = PlanAuto(s.problem, s.stages, &plan.result.coefficients, s.planner, only_given);
  ASSERT_EQ(again.status, PlanStatus::kConverged) << again.message;
  EXPECT_EQ(again.origin, PathOrigin::kGoal);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_TRUE(again.coefficients == plan.result.coefficients);
  EXPECT_TRUE(again.nodes == plan.result.nodes);
  EXPECT_TRUE(again.inputs == plan.result.inputs);
  // Given as from the start instead, the same coefficients do not converge
  // (the drift above) within the few iterations they get.
  AutoPlanOptions as_start = only_given;
  as_start.given_origin = PathOrigin::kStart;
  PlannerOptions few = s.planner;
  few.max_iterations = 5;
  const PlanResult wrong = PlanAuto(s.problem, s.stages, &plan.result.coefficients, few, as_start);
  EXPECT_NE(wrong.status, PlanStatus::kConverged);
}

}  // namespace
}  // namespace cartrailer::io::reversing_plan_test
