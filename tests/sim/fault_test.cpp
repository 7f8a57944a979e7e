// Faults on the vehicle, at the level of the vehicle software: the fault
// monitor's bounds against the formula worked out by hand, its persistence
// and its watchdog; the fault syntax; and the modes running on a plant that
// is not the simulator (a blind wrapper that hides it), which must drive
// exactly as on the simulator itself: the modes depend only on
// VehicleInterface.
#include "cartrailer/sim/fault_injection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../common/catmobile.h"
#include "cartrailer/sim/calibration_mode.h"
#include "cartrailer/sim/fault_monitor.h"
#include "cartrailer/sim/teleop.h"
#include "cartrailer/sim/test_mode.h"

namespace cartrailer::fault_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

TEST(FaultMonitor, BoundsAreThreeTimesTheRateTimesTheLoopTimeConstantPlusTheAllowanceAndTwoCounts) {
  const LowerLevelConfig config;
  FaultMonitorOptions o;
  o.enabled = true;
  const FaultMonitor m(o, config, 0.05);
  // Drive: tau = F / kp with F = 1 / (8 rad/s * 5.5 in) duty per m/s, kp = 15.
  const double tau_drive = (1.0 / (8.0 * 5.5 * 0.0254)) / 15.0;
  const double count_drive = 2 * M_PI * 5.5 * 0.0254 / 4000;
  EXPECT_NEAR(m.DriveBound(0.15), 3 * 0.15 * tau_drive + 0.01 + 2 * count_drive, 1e-15);
  EXPECT_NEAR(m.DriveBound(-0.15), m.DriveBound(0.15), 1e-15);
  // Steering: F = 1 / (4 rad/s), kp = 8.
  const double tau_steer = 0.25 / 8.0;
  EXPECT_NEAR(m.SteerBound(0.3), 3 * 0.3 * tau_steer + Deg(1) + 2 * (2 * M_PI / 4000), 1e-15);
}

TEST(FaultMonitor, ADeviationTripsOnlyOnceItHasLastedThePersistence) {
  const LowerLevelConfig config;
  FaultMonitorOptions o;
  o.enabled = true;
  FaultMonitor m(o, config, 0.005);
  Setpoints sp;
  const double beyond = 1.5 * m.DriveBound(0.0);
  double t = 0.0;
  // Beyond the bound for less than the persistence, then back: no fault.
  for (; t < 0.2; t += 0.005) EXPECT_EQ(m.Check(t, sp, beyond, 0.0, true), DetectedFault::kNone);
  EXPECT_EQ(m.Check(t, sp, 0.0, 0.0, true), DetectedFault::kNone);
  t += 0.005;
  const double onset = t;
  DetectedFault f = DetectedFault::kNone;
  for (; f == DetectedFault::kNone && t < 2.0; t += 0.005) f = m.Check(t, sp, beyond, 0.0, true);
  EXPECT_EQ(f, DetectedFault::kDriveDeviation);
  EXPECT_NEAR(m.fault_time() - onset, o.persistence, 1e-9);
  EXPECT_NEAR(m.fault_value(), beyond, 1e-15);
  // Within the bound nothing trips, however long.
  FaultMonitor quiet(o, config, 0.005);
  for (double u = 0; u < 5.0; u += 0.005) {
    ASSERT_EQ(quiet.Check(u, sp, 0.99 * quiet.DriveBound(0.0), 0.99 * quiet.SteerBound(0.0), true),
              DetectedFault::kNone);
  }
  EXPECT_NEAR(quiet.worst_drive_ratio(), 0.99, 1e-12);
}

TEST(FaultMonitor, TheWatchdogTripsThreeIntervalsAndTwoPeriodsAfterTheLastSetPoint) {
  const LowerLevelConfig config;
  FaultMonitorOptions o;
  o.enabled = true;
  FaultMonitor m(o, config, 0.05);
  Setpoints sp;
  int k = 0;
  for (; k < 200; ++k) ASSERT_EQ(m.Check(k * 0.005, sp, 0, 0, k % 10 == 0), DetectedFault::kNone);
  const double last = 190 * 0.005;  // the last tick with a new command
  DetectedFault f = DetectedFault::kNone;
  for (; f == DetectedFault::kNone && k < 400; ++k) f = m.Check(k * 0.005, sp, 0, 0, false);
  EXPECT_EQ(f, DetectedFault::kSetpointTimeout);
  EXPECT_GT(m.fault_time() - last, 3 * 0.05 + 2 * 0.005);
  EXPECT_LE(m.fault_time() - last, 3 * 0.05 + 3 * 0.005 + 1e-9);
  // Off: nothing is ever detected.
  FaultMonitor off(FaultMonitorOptions{}, config, 0.05);
  for (int i = 0; i < 400; ++i) ASSERT_EQ(off.Check(i * 0.005, sp, 1.0, 1.0, false), DetectedFault::kNone);
}

TEST(FaultSpec, ParsesKindAndOnsetAndNamesTheChoicesOtherwise) {
  const FaultSpec s = ParseFaultSpec("steer_stuck@20");
  EXPECT_EQ(s.kind, InjectedFault::kSteerStuck);
  EXPECT_EQ(s.time, 20.0);
  EXPECT_EQ(ParseFaultSpec("drive_dead").time, 0.0);
  EXPECT_EQ(ParseFaultSpec("setpoint_late@1.5").kind, InjectedFault::kSetpointLate);
  for (const char* bad : {"", "steer", "steer_stuck@", "steer_stuck@x", "steer_stuck@-1", "steer_stuck@1s",
                          "none", "drive_dead@inf"}) {
    try {
      ParseFaultSpec(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--fault"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("steer_stuck@20"), std::string::npos) << e.what();
    }
  }
}

// A plant that forwards every call to another and hides the simulator: what
// the vehicle software sees of a real CATmobile driver.
class BlindPlant final : public RuntimePlant {
 public:
  explicit BlindPlant(RuntimePlant& inner) : inner_(inner) {}
  EncoderCounts ReadEncoders() override { return inner_.ReadEncoders(); }
  void WriteMotors(const MotorCommand& c) override { inner_.WriteMotors(c); }
  void AdvancePeriod(const Setpoints& next, double period) override { inner_.AdvancePeriod(next, period); }

 private:
  RuntimePlant& inner_;
};

TEST(VehicleSoftware, TeleopOnAPlantWithoutSimulatorDrivesExactlyAsOnTheSimulatorAndLogsNoTruth) {
  const Vehicle v = Catmobile(0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  TeleopOptions o;
  o.max_duration = 4.0;
  const std::string script = "0.2:w 0.5:w 1:a 2:d 3:space";
  ScriptedKeys keys_a(ParseKeyScript(script));
  const TeleopResult on_sim = RunTeleop(v, RealisticProfile(), x0, keys_a, o);
  SimulatedCatmobile car(v, RealisticProfile(), o.lower.encoders, x0, o.seed);
  SimulatedPlant simulated(car, o.lower.encoders.wheel_radius, 0.0);
  BlindPlant blind(simulated);
  ScriptedKeys keys_b(ParseKeyScript(script));
  const TeleopResult on_blind = RunTeleop(v, blind, x0, keys_b, o);
  ASSERT_EQ(on_blind.log.rows(), on_sim.log.rows());
  EXPECT_EQ(on_blind.log.x_estimated, on_sim.log.x_estimated);
  EXPECT_EQ(on_blind.log.commands, on_sim.log.commands);
  EXPECT_TRUE(on_blind.log.x_true.array().isNaN().all());
  // The car did move (the comparison is not of two idle runs).
  EXPECT_GT(on_sim.log.x_estimated.col(on_sim.log.rows() - 1).head(2).norm(), 0.1);
}

TEST(VehicleSoftware, TestModeAndCalibrationOnAPlantWithoutSimulatorGiveTheSimulatorsResults) {
  const Vehicle v = Catmobile(0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  TestModeOptions to;
  to.channel = TestChannel::kSteer;
  to.amplitude = Deg(5);
  const TestModeResult sim_test = RunTestMode(v, RealisticProfile(), x0, to);
  {
    SimulatedCatmobile car(v, RealisticProfile(), to.lower.encoders, x0, to.seed);
    SimulatedPlant simulated(car, to.lower.encoders.wheel_radius, 0.0);
    BlindPlant blind(simulated);
    TestModeOptions on_car = to;
    on_car.runtime.steer_limit = RealisticProfile().steer_hard_stop;
    const TestModeResult r = RunTestMode(v, blind, x0, on_car);
    EXPECT_EQ(r.log.measured, sim_test.log.measured);
    EXPECT_EQ(r.metrics.rise_time, sim_test.metrics.rise_time);
    ASSERT_FALSE(r.log.truth.empty());
    EXPECT_TRUE(std::isnan(r.log.truth.back()));
  }
  const CalibrationOptions co;
  const CalibrationRun sim_cal = RunCalibration(v, RealisticProfile(), x0, co);
  SimulatedCatmobile car(v, RealisticProfile(), co.lower.encoders, x0, co.seed);
  SimulatedPlant simulated(car, co.lower.encoders.wheel_radius, 0.0);
  BlindPlant blind(simulated);
  const CalibrationRun r = RunCalibration(v, blind, x0, co);
  EXPECT_EQ(r.result.steer, sim_cal.result.steer);
  EXPECT_TRUE(std::isnan(r.true_steer));
  EXPECT_FALSE(std::isnan(sim_cal.true_steer));
}

TEST(FaultInjectingPlant, CorruptsTheDriveCountOnlyFromTheOnset) {
  const Vehicle v = Catmobile(0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  SimulatedCatmobile car(v, NominalProfile(), EncoderSpec{}, x0, 1);
  SimulatedPlant simulated(car, EncoderSpec{}.wheel_radius, 0.0);
  FaultSpec stuck;
  stuck.kind = InjectedFault::kEncoderStuck;
  stuck.time = 0.1;
  FaultInjectingPlant plant(simulated, stuck, 0.005);
  Setpoints sp;
  std::int64_t at_onset = 0;
  for (int k = 0; k < 60; ++k) {
    const EncoderCounts c = plant.ReadEncoders();
    const EncoderCounts truth = car.ReadEncoders();
    if (k < 20) {
      EXPECT_EQ(c.drive, truth.drive) << k;
    }
    if (k == 20) at_onset = c.drive;
    if (k >= 20) {
      EXPECT_EQ(c.drive, at_onset) << k;
    }
    EXPECT_EQ(plant.active(), k >= 20);
    sp.drive_position += 0.1 * 0.005;  // 0.1 m/s on the ideal wheel
    plant.AdvancePeriod(sp, 0.005);
  }
  // The wheel went on turning: 40 periods of 0.5 mm, 91 counts of 0.219 mm.
  EXPECT_GT(car.ReadEncoders().drive, at_onset + 85);
}

}  // namespace
}  // namespace cartrailer::fault_test
