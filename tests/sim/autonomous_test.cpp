// The autonomous mode on the simulated CATmobile: the feedforward alone
// reproduces the plan on the nominal profile, the LQR removes an initial
// offset, and on the realistic profile (every mismatch on) the paper's three
// experiments are driven without collision within the error bounds.
#include "cartrailer/sim/autonomous.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/io/sim_io.h"
#include "cartrailer/sim/calibration_mode.h"

namespace cartrailer::autonomous_test {
namespace {

constexpr double kInch = 0.0254;

struct Prepared {
  io::Scenario scenario;
  PlanResult plan;
  Trajectory trajectory;
  FiniteHorizonLqrResult gains;
};

Prepared Prepare(const std::string& name) {
  Prepared p{io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml"), {}, {}, {}};
  p.plan = Plan(p.scenario.problem, p.scenario.stages, io::InitialCoefficients(p.scenario), p.scenario.planner);
  EXPECT_EQ(p.plan.status, PlanStatus::kConverged);
  p.trajectory = GenerateTrajectory(p.scenario.problem.vehicle, p.plan, p.scenario.trajectory);
  p.gains = ComputeTrackingGains(p.scenario.problem.vehicle, p.trajectory,
                                 p.scenario.tracking.Weights(p.scenario.problem.vehicle.state_dim()));
  EXPECT_EQ(p.gains.status, LqrStatus::kSuccess);
  return p;
}

TEST(Autonomous, FeedforwardAloneOnTheNominalProfileReproducesThePlannedPath) {
  const Prepared p = Prepare("dock_trailer");
  AutonomousOptions o;
  o.feedforward_only = true;
  const AutonomousLog log = RunAutonomous(p.scenario.problem.vehicle, p.trajectory, p.gains, NominalProfile(), o);
  const io::SimulationSummary s = io::Summarize(p.scenario, log);
  // The set points integrate the interval-midpoint u_ff over each 50 ms
  // interval (second order in the interval); the encoders quantize at
  // 0.009 in and the ideal actuators follow the set points exactly, so the
  // drift over the whole 5-minute run stays far under a tenth of an inch.
  std::printf("feedforward only: max error %.4f in, final %.4f in\n", s.max_position_error / kInch,
              s.final_position_error / kInch);
  EXPECT_LT(s.max_position_error, 0.1 * kInch);
  EXPECT_LT(s.max_heading_error, 0.2 * M_PI / 180);
  EXPECT_FALSE(s.clearance.collided);
  // The end of the log is the planned goal.
  EXPECT_LT((log.x_true.col(log.rows() - 1).head(2) - p.scenario.problem.goal.head(2)).norm(), 0.1 * kInch);
}

TEST(Autonomous, TheLqrRemovesAnInitialOffsetThatTheFeedforwardAloneKeeps) {
  const Prepared p = Prepare("parallel_park");
  const Vehicle& v = p.scenario.problem.vehicle;
  // The car is placed 1 in right, 1 in down and 2 deg off the plan's start,
  // and the controller knows where it is.
  AutonomousOptions o;
  o.true_start = p.trajectory.x_d.col(0);
  o.true_start[StateIndex::kX] += 1.0 * kInch;
  o.true_start[StateIndex::kY] -= 1.0 * kInch;
  o.true_start[StateIndex::Heading(0)] += 2.0 * M_PI / 180;
  o.believed_start = o.true_start;
  const AutonomousLog closed = RunAutonomous(v, p.trajectory, p.gains, NominalProfile(), o);
  o.feedforward_only = true;
  const AutonomousLog open = RunAutonomous(v, p.trajectory, p.gains, NominalProfile(), o);
  auto error = [](const AutonomousLog& log, int r) {
    return (log.x_true.col(r).head(2) - log.x_desired.col(r).head(2)).norm();
  };
  const double initial = error(closed, 0);
  const int quarter = closed.rows() / 4;
  double late_closed = 0, late_open = 0;
  for (int r = quarter; r < closed.rows(); ++r) late_closed = std::max(late_closed, error(closed, r));
  for (int r = quarter; r < open.rows(); ++r) late_open = std::max(late_open, error(open, r));
  std::printf("initial %.3f in; after the first quarter: closed loop <= %.3f in, open loop <= %.3f in; "
              "final %.4f in\n",
              initial / kInch, late_closed / kInch, late_open / kInch, error(closed, closed.rows() - 1) / kInch);
  EXPECT_NEAR(initial, std::sqrt(2.0) * kInch, 1e-9);
  EXPECT_LT(late_closed, 0.2 * initial);
  EXPECT_LT(error(closed, closed.rows() - 1), 0.05 * initial);
  // Without feedback the offset stays.
  EXPECT_GT(late_open, 0.5 * initial);
}

class RealisticExperiment : public ::testing::TestWithParam<const char*> {};

TEST_P(RealisticExperiment, CompletesWithoutCollisionWithinOneInchAtTheEndAndTwoOnTheWay) {
  const Prepared p = Prepare(GetParam());
  const Vehicle& v = p.scenario.problem.vehicle;
  const SimProfile profile = RealisticProfile();
  // As the simulate command does: the calibration drive first.
  CalibrationOptions co;
  const CalibrationRun cal = RunCalibration(v, profile, p.trajectory.x_d.col(0), co);
  AutonomousOptions o;
  o.believed_steer_offset = cal.result.steer - p.trajectory.x_d(StateIndex::kSteer, 0);
  o.true_start = cal.end_truth;
  o.true_start[StateIndex::kSteer] -= profile.steer_offset;
  const AutonomousLog log = RunAutonomous(v, p.trajectory, p.gains, profile, o);
  const io::SimulationSummary s = io::Summarize(p.scenario, log);
  std::printf("%s realistic: max error %.3f in, final %.3f in, heading %.2f deg, jackknife %.2f deg, min "
              "clearance %.2f in\n",
              GetParam(), s.max_position_error / kInch, s.final_position_error / kInch,
              s.max_heading_error * 180 / M_PI, s.max_jackknife_error * 180 / M_PI,
              s.clearance.min_clearance / kInch);
  EXPECT_FALSE(s.clearance.collided);
  EXPECT_GT(s.clearance.min_clearance, 0.0);
  EXPECT_LT(s.final_position_error, 1.0 * kInch);
  EXPECT_LT(s.max_position_error, 2.0 * kInch);
}

INSTANTIATE_TEST_SUITE_P(Paper, RealisticExperiment,
                         ::testing::Values("parallel_park", "dock_trailer", "double_trailer_park"));

}  // namespace
}  // namespace cartrailer::autonomous_test
