// Faults and Monte Carlo tracking on the paper's three experiments, driven as
// `cartrailer simulate --profile realistic` drives them (calibration drive,
// then the autonomous mode):
// - every injected fault is detected within its bound, stops the car (the
//   e-stop's deceleration) without collision, and says why;
// - fault-free runs on seeds 1-20 are never stopped (no false positive);
// - a few Monte Carlo seeds meet the tracking targets (no collision, final
//   error <= 1 in, largest <= 2 in; the 100-seed figures come from
//   bench/montecarlo_bench).
#include "cartrailer/io/montecarlo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace cartrailer::io::montecarlo_test {
namespace {

constexpr double kInch = 0.0254;
const char* kExperiments[] = {"parallel_park", "dock_trailer", "double_trailer_park"};

// Planned once per experiment for the whole test binary.
const PreparedExperiment& Experiment(const std::string& name) {
  static std::map<std::string, PreparedExperiment> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache.emplace(name, PrepareExperiment(LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name +
                                                            ".yaml")))
             .first;
  }
  return it->second;
}

// Distance the true rear axle moved over the last `seconds` of the log, m.
double MovedAtTheEnd(const AutonomousLog& log, double seconds) {
  const int last = log.rows() - 1;
  const int back = std::max(0, last - static_cast<int>(std::lround(seconds / 0.005)));
  return (log.x_true.col(last).head(2) - log.x_true.col(back).head(2)).norm();
}

struct FaultCase {
  const char* experiment;
  InjectedFault kind;
  bool realistic;
};

class FaultOnExperiment : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultOnExperiment, IsDetectedWithinItsBoundAndStopsTheCarWithoutCollisionSayingWhy) {
  const FaultCase c = GetParam();
  const PreparedExperiment& e = Experiment(c.experiment);
  const SimProfile profile = c.realistic ? RealisticProfile() : NominalProfile();
  FaultSpec fault;
  fault.kind = c.kind;
  // Mid-manoeuvre, where the car moves and steers.
  fault.time = std::round(0.4 * e.trajectory.duration / 0.005) * 0.005;
  const AutonomousLog log = DriveExperiment(e, profile, 1, fault);
  const SimulationSummary s = Summarize(e.scenario, log);
  std::printf("%s %s %s@%.2f: %s at +%.3f s: %s; stopped %.2f s later, min clearance %.2f in\n", c.experiment,
              profile.name.c_str(), ToString(c.kind), fault.time, s.fault.c_str(), log.runtime.fault_time - fault.time,
              s.fault_message.c_str(), log.runtime.duration - log.runtime.fault_time,
              s.clearance.min_clearance / kInch);
  ASSERT_EQ(log.runtime.stop, StopReason::kFault);
  EXPECT_EQ(s.stop, "fault");
  EXPECT_FALSE(s.fault_message.empty());
  const double delay = log.runtime.fault_time - fault.time;
  EXPECT_GE(delay, 0.0);
  if (c.kind == InjectedFault::kSetpointLate) {
    // The watchdog: 3 upper-level intervals and 2 periods after the last
    // set point, to within one interval.
    EXPECT_EQ(s.fault, "setpoint_timeout");
    EXPECT_LE(delay, 4 * e.trajectory.dt + 2 * 0.005 + 1e-9);
  } else {
    // A deviation grows only as the set point moves away from what the
    // failed part delivers: the bound (1-2.5 in, 3-5 deg at these rates)
    // plus the 0.25 s persistence is reached within 2.5 s of driving and
    // steering in these manoeuvres (measured 0.45-2.3 s).
    EXPECT_TRUE(s.fault == "drive_deviation" || s.fault == "steer_deviation") << s.fault;
    EXPECT_LE(delay, 2.5);
  }
  EXPECT_FALSE(s.clearance.collided);
  EXPECT_LT(MovedAtTheEnd(log, 0.3), 0.001);  // at rest
}

std::vector<FaultCase> AllCases() {
  std::vector<FaultCase> cases;
  for (const char* x : kExperiments) {
    for (InjectedFault f : {InjectedFault::kEncoderDropout, InjectedFault::kEncoderStuck, InjectedFault::kSteerStuck,
                            InjectedFault::kDriveSaturated, InjectedFault::kDriveDead, InjectedFault::kSetpointLate}) {
      // Not detected yet: an encoder dropout on the realistic drive, whose
      // PID then drives the wheel at twice the speed so that the half-counting
      // encoder follows its set point (the front wheels see it; a consistency
      // check between them and the drive encoder is still to come).
      if (f != InjectedFault::kEncoderDropout) cases.push_back({x, f, true});
      if (std::string(x) == "dock_trailer") cases.push_back({x, f, false});  // ideal actuators too
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Paper, FaultOnExperiment, ::testing::ValuesIn(AllCases()),
                         [](const ::testing::TestParamInfo<FaultCase>& i) {
                           return std::string(i.param.experiment) + "_" + ToString(i.param.kind) +
                                  (i.param.realistic ? "_realistic" : "_nominal");
                         });

class FaultFree : public ::testing::TestWithParam<const char*> {};

TEST_P(FaultFree, RealisticRunsOnSeedsOneToTwentyAreNeverStoppedAndKeepAMarginToTheBound) {
  const MonteCarloSummary m = RunMonteCarlo(Experiment(GetParam()), RealisticProfile(), 1, 20);
  std::printf("%s realistic seeds 1-20: %d collisions, %d stopped, final worst %.3f in (median %.3f), largest "
              "worst %.3f in (median %.3f), monitor ratio drive %.2f steer %.2f\n",
              GetParam(), m.collisions, m.stopped, m.worst_final_error / kInch, m.median_final_error / kInch,
              m.worst_max_error / kInch, m.median_max_error / kInch, m.worst_drive_ratio, m.worst_steer_ratio);
  EXPECT_EQ(m.stopped, 0);
  EXPECT_EQ(m.collisions, 0);
  for (const MonteCarloRun& r : m.runs) EXPECT_EQ(r.summary.stop, "none") << "seed " << r.seed;
  // The monitor was on and saw the healthy deviations, below its bound.
  EXPECT_GT(m.worst_drive_ratio, 0.0);
  EXPECT_LT(m.worst_drive_ratio, 1.0);
  EXPECT_LT(m.worst_steer_ratio, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, FaultFree, ::testing::ValuesIn(kExperiments));

class TrackingTarget : public ::testing::TestWithParam<const char*> {};

// Issue 11 item 8's target on a few seeds (the 100 are the benchmark's,
// docs/simulator.md): no collision, final error <= 1 in, largest <= 2 in.
// The dock trailer meets it only with the hitch encoders fused into dead
// reckoning (its 0.9 % wheel-radius error otherwise leaves it at 0.77-1.05 in
// on these seeds); the test of that is the second half.
TEST_P(TrackingTarget, RealisticRunsOnSeedsOneToThreeEndWithinOneInchAndNeverStrayTwo) {
  const MonteCarloSummary m = RunMonteCarlo(Experiment(GetParam()), RealisticProfile(), 1, 3);
  EXPECT_EQ(m.collisions, 0);
  for (const MonteCarloRun& r : m.runs) {
    EXPECT_LE(r.summary.final_position_error, 1.0 * kInch) << "seed " << r.seed;
    EXPECT_LE(r.summary.max_position_error, 2.0 * kInch) << "seed " << r.seed;
  }
  if (std::string(GetParam()) != "dock_trailer") return;
  LowerLevelConfig unfused;
  unfused.jackknife_fusion = false;
  const MonteCarloSummary without = RunMonteCarlo(Experiment(GetParam()), RealisticProfile(), 1, 3, unfused);
  EXPECT_GT(without.worst_final_error, 1.0 * kInch);  // seed 3: 1.05 in
  EXPECT_LT(m.worst_final_error, 0.5 * without.worst_final_error);
}

INSTANTIATE_TEST_SUITE_P(Paper, TrackingTarget, ::testing::ValuesIn(kExperiments));

TEST(MonteCarlo, TheMedianIsTheMiddleRunAndTheWorstTheLargest) {
  const MonteCarloSummary m = RunMonteCarlo(Experiment("parallel_park"), RealisticProfile(), 3, 3);
  ASSERT_EQ(m.runs.size(), 3u);
  std::vector<double> f;
  for (const MonteCarloRun& r : m.runs) f.push_back(r.summary.final_position_error);
  std::sort(f.begin(), f.end());
  EXPECT_EQ(m.median_final_error, f[1]);
  EXPECT_EQ(m.worst_final_error, f[2]);
  EXPECT_EQ(m.runs[0].seed, 3u);
  EXPECT_EQ(m.runs[2].seed, 5u);
}

}  // namespace
}  // namespace cartrailer::io::montecarlo_test
