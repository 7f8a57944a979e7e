// Teleoperation driven by scripted keys through the same KeySource the
// terminal uses: the car moves as the keys say, checked against the
// kinematics worked out by hand (distance = speed x time for the symmetric
// speed slews; heading change = tan(steer) d / L0 for a constant steering).
#include "cartrailer/sim/teleop.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../common/catmobile.h"

namespace cartrailer::teleop_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;
using test_support::kInch;

TeleopResult Drive(const std::string& script, const SimProfile& profile = NominalProfile()) {
  const Vehicle vehicle = Catmobile(0);
  ScriptedKeys keys(ParseKeyScript(script));
  TeleopOptions options;
  options.max_duration = 10.0;
  return RunTeleop(vehicle, profile, Eigen::VectorXd::Zero(4), keys, options);
}

double Final(const TeleopResult& r, int index) { return r.log.x_true(index, r.log.rows() - 1); }

TEST(Teleop, TwoSpeedKeysThenSpaceDriveStraightAheadSpeedTimesTheTimeBetween) {
  // Keys are read at the 20 ms updates: w w at 0.12 s, space at 2.12 s. The
  // speed slews to 4 in/s and back at the same rate, so the distance is
  // 4 in/s x 2 s.
  const TeleopResult r = Drive("0.11:w 0.11:w 2.11:space 3.01:q");
  std::printf("straight: x %.4f in, y %.4f in, heading %.4f deg\n", Final(r, StateIndex::kX) / kInch,
              Final(r, StateIndex::kY) / kInch, Final(r, StateIndex::Heading(0)) * 180 / M_PI);
  EXPECT_NEAR(Final(r, StateIndex::kX), 8.0 * kInch, 0.05 * kInch);
  EXPECT_NEAR(Final(r, StateIndex::kY), 0.0, 1e-9);
  EXPECT_NEAR(Final(r, StateIndex::Heading(0)), 0.0, 1e-9);
  EXPECT_EQ(r.runtime.stop, StopReason::kQuit);
  ASSERT_EQ(r.keys.size(), 4u);
  EXPECT_EQ(r.keys[0].key, Key::kUp);
  EXPECT_NEAR(r.keys[0].t, 0.12, 1e-9);
}

TEST(Teleop, SteeringLeftThenDrivingTurnsTheCarCounterClockwiseByTanSteerTimesDistanceOverWheelbase) {
  const TeleopResult r = Drive("0.11:a 0.11:a 0.11:a 0.11:a 0.11:a 0.51:w 0.51:w 2.51:space 3.5:q");
  const double d = 8.0 * kInch;  // as above
  const double wheelbase = 26.5 * kInch;
  const double dtheta = std::tan(Deg(5)) * d / wheelbase;
  std::printf("left turn: heading %.4f deg (expected %.4f), x %.3f in, y %.3f in\n",
              Final(r, StateIndex::Heading(0)) * 180 / M_PI, dtheta * 180 / M_PI, Final(r, StateIndex::kX) / kInch,
              Final(r, StateIndex::kY) / kInch);
  EXPECT_NEAR(Final(r, StateIndex::kSteer), Deg(5), 1e-9);
  EXPECT_NEAR(Final(r, StateIndex::Heading(0)), dtheta, 0.01 * dtheta);
  // On the arc of radius R = L0 / tan(steer): x = R sin(dtheta), y = R (1 - cos).
  const double radius = wheelbase / std::tan(Deg(5));
  EXPECT_NEAR(Final(r, StateIndex::kX), radius * std::sin(dtheta), 0.05 * kInch);
  EXPECT_NEAR(Final(r, StateIndex::kY), radius * (1 - std::cos(dtheta)), 0.01 * kInch);
}

TEST(Teleop, SpeedKeysAreBoundedAndReverseDrivesBackward) {
  // Ten 'down' presses ask for -20 in/s; the bound is 12 in/s.
  std::string script;
  for (int i = 0; i < 10; ++i) script += "0.11:s ";
  script += "2.11:space 4:q";
  const TeleopResult r = Drive(script);
  double fastest = 0;
  for (int c = 0; c < r.log.rows(); ++c) fastest = std::min(fastest, r.log.commands(4, c));
  EXPECT_NEAR(fastest, -12 * kInch, 1e-9);
  EXPECT_LT(Final(r, StateIndex::kX), -20 * kInch);  // 2 s near 12 in/s backward
}

TEST(Teleop, QuitWhileMovingBringsTheCarToAControlledStopAndEndsTheRun) {
  const TeleopResult r = Drive("0.11:w 0.11:w 0.11:w 1.51:q");
  EXPECT_EQ(r.runtime.stop, StopReason::kQuit);
  EXPECT_NEAR(r.runtime.stop_time, 1.52, 0.006);
  EXPECT_NEAR(r.runtime.stop_speed, 6 * kInch, 1e-9);
  const int last = r.log.rows() - 1;
  // Stopped (the last hold is at rest) well before the 10 s limit.
  EXPECT_NEAR(r.log.x_true(StateIndex::kX, last), r.log.x_true(StateIndex::kX, last - 50), 1e-6);
  EXPECT_LT(r.log.t[last], 3.0);
  // 6 in/s slewed up and stopped at the same 0.25 m/s^2: 6 in/s x 1.4 s.
  EXPECT_NEAR(Final(r, StateIndex::kX), 6 * kInch * 1.4, 0.1 * kInch);
}

TEST(Teleop, OnTheRealisticCarTheSameKeysMoveItTheSameWayWithinItsMismatches) {
  const TeleopResult r = Drive("0.11:w 0.11:w 2.11:space 3.01:q", RealisticProfile());
  // 0.9 % smaller wheel, 2 % slip noise, backlash: within a few percent.
  EXPECT_NEAR(Final(r, StateIndex::kX), 8.0 * kInch, 0.3 * kInch);
  EXPECT_EQ(r.runtime.stop, StopReason::kQuit);
}

}  // namespace
}  // namespace cartrailer::teleop_test
