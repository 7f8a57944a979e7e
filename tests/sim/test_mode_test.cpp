// The test mode: the response figures against the closed forms of first-
// and second-order step responses, the input functions, and the lower
// level's loops on the realistic simulator reaching their set points.
#include "cartrailer/sim/test_mode.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"

namespace cartrailer::test_mode_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;
using test_support::kInch;

TestModeOptions StepOptions(double amplitude) {
  TestModeOptions o;
  o.waveform = TestWaveform::kStep;
  o.amplitude = amplitude;
  o.duration = 3.0;
  o.start_delay = 0.1;
  return o;
}

TEST(ResponseMetrics, AFirstOrderStepRisesInTauLnNineWithoutOvershoot) {
  const double tau = 0.1, a = 2.0;
  const TestModeOptions o = StepOptions(a);
  std::vector<double> t, r, y;
  for (int k = 0; k <= 600; ++k) {
    const double tk = 0.005 * k;
    t.push_back(tk);
    r.push_back(tk >= o.start_delay ? a : 0.0);
    y.push_back(tk >= o.start_delay ? a * (1 - std::exp(-(tk - o.start_delay) / tau)) : 0.0);
  }
  const ResponseMetrics m = AnalyzeResponse(t, r, y, o);
  // 10 % at tau ln(10/9), 90 % at tau ln 10.
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 2e-4);
  EXPECT_DOUBLE_EQ(m.overshoot, 0.0);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-9);
  EXPECT_NEAR(m.max_abs_error, a, 1e-12);  // the instant of the step
}

TEST(ResponseMetrics, AnUnderdampedSecondOrderStepOvershootsByTheClosedForm) {
  const double zeta = 0.3, wn = 12.0, a = -0.1;  // a negative step: figures are relative to A
  const TestModeOptions o = StepOptions(a);
  const double wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
  std::vector<double> t, r, y;
  for (int k = 0; k <= 600; ++k) {
    const double tk = 0.005 * k, s = tk - o.start_delay;
    t.push_back(tk);
    r.push_back(s >= 0 ? a : 0.0);
    y.push_back(s >= 0 ? a * (1 - std::exp(-zeta * wn * s) * std::sin(wd * s + phi) / std::sqrt(1 - zeta * zeta))
                       : 0.0);
  }
  const ResponseMetrics m = AnalyzeResponse(t, r, y, o);
  const double expected = 100 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));  // 37.2 %
  EXPECT_NEAR(m.overshoot, expected, 0.3);
  EXPECT_GT(m.rise_time, 0.0);
  EXPECT_LT(m.rise_time, M_PI / wd);  // before the peak
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-3 * std::abs(a));
}

TEST(TestInput, TheFourWaveformsHaveTheirDefinedValuesAndRates) {
  TestModeOptions o;
  o.amplitude = 3.0;
  o.period = 2.0;
  o.start_delay = 0.5;
  o.waveform = TestWaveform::kStep;
  EXPECT_EQ(EvaluateTestInput(o, 0.4).value, 0.0);
  EXPECT_EQ(EvaluateTestInput(o, 0.6).value, 3.0);
  o.waveform = TestWaveform::kRamp;
  EXPECT_DOUBLE_EQ(EvaluateTestInput(o, 1.5).value, 1.5);
  EXPECT_DOUBLE_EQ(EvaluateTestInput(o, 1.5).rate, 1.5);
  o.waveform = TestWaveform::kSine;
  EXPECT_NEAR(EvaluateTestInput(o, 1.0).value, 3.0, 1e-12);  // a quarter period in
  EXPECT_NEAR(EvaluateTestInput(o, 0.5).rate, 3.0 * M_PI, 1e-12);
  o.waveform = TestWaveform::kSquare;
  EXPECT_EQ(EvaluateTestInput(o, 1.4).value, 3.0);
  EXPECT_EQ(EvaluateTestInput(o, 1.6).value, 0.0);
  EXPECT_EQ(EvaluateTestInput(o, 2.6).value, 3.0);
}

TEST(TestMode, TheSteeringLoopOnTheRealisticServoReachesAStepWithinAnEncoderCount) {
  TestModeOptions o;
  o.channel = TestChannel::kSteer;
  o.amplitude = Deg(8);
  const TestModeResult r = RunTestMode(Catmobile(0), RealisticProfile(), Eigen::VectorXd::Zero(4), o);
  const ResponseMetrics& m = r.metrics;
  std::printf("steer step 8 deg: rise %.3f s, overshoot %.1f %%, steady-state error %.4f deg\n", m.rise_time,
              m.overshoot, m.steady_state_error * 180 / M_PI);
  const double count = 2 * M_PI / 4000;
  EXPECT_LT(std::abs(m.steady_state_error), 1.5 * count);
  EXPECT_GT(m.rise_time, 0.01);  // a servo, not a teleport
  EXPECT_LT(m.rise_time, 0.5);
  EXPECT_LT(m.overshoot, 20.0);
  // The log: one row per period, the measurement within a count of the truth.
  ASSERT_EQ(r.log.t.size(), 601u);
  for (std::size_t i = 0; i < r.log.t.size(); ++i) {
    EXPECT_LE(std::abs(r.log.measured[i] - r.log.truth[i]), count + 1e-12) << i;
  }
}

TEST(TestMode, TheDriveLoopFollowsASineWithSmallErrorAndItsStepSettles) {
  TestModeOptions o;
  o.channel = TestChannel::kDrive;
  o.waveform = TestWaveform::kSine;
  o.amplitude = 6 * kInch;
  o.period = 2.0;
  o.duration = 4.1;
  const TestModeResult sine = RunTestMode(Catmobile(0), RealisticProfile(), Eigen::VectorXd::Zero(4), o);
  std::printf("drive sine 6 in: steady-state rms %.4f in, worst %.4f in\n",
              sine.metrics.steady_state_error / kInch, sine.metrics.max_abs_error / kInch);
  EXPECT_LT(sine.metrics.steady_state_error, 0.1 * o.amplitude);
  EXPECT_TRUE(std::isnan(sine.metrics.rise_time));
  o.waveform = TestWaveform::kStep;
  o.duration = 3.0;
  const TestModeResult step = RunTestMode(Catmobile(0), RealisticProfile(), Eigen::VectorXd::Zero(4), o);
  std::printf("drive step 6 in: rise %.3f s, overshoot %.1f %%, steady-state error %.4f in\n",
              step.metrics.rise_time, step.metrics.overshoot, step.metrics.steady_state_error / kInch);
  // The wheel comes to rest inside the chain's backlash around the set
  // point (the motor side cannot push it further without crossing the play).
  const SimProfile realistic = RealisticProfile();
  EXPECT_LT(std::abs(step.metrics.steady_state_error),
            realistic.drive_backlash * realistic.wheel_radius + 2 * M_PI * 5.5 * kInch / 4000);
  EXPECT_GT(step.metrics.rise_time, 0.01);
}

TEST(TestMode, RejectsASteeringInputBeyondTheHardStopsNamingTheAmplitude) {
  TestModeOptions o;
  o.channel = TestChannel::kSteer;
  o.amplitude = Deg(20);
  try {
    RunTestMode(Catmobile(0), RealisticProfile(), Eigen::VectorXd::Zero(4), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--amplitude"), std::string::npos) << e.what();
  }
  o.amplitude = 0;
  EXPECT_THROW(RunTestMode(Catmobile(0), RealisticProfile(), Eigen::VectorXd::Zero(4), o), Error);
}

}  // namespace
}  // namespace cartrailer::test_mode_test
