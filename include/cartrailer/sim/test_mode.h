#pragma once
// The test mode (paper III-B): a user-specified input function drives one of
// the lower level's two position loops (drive or steering), the other is
// held, and the response is logged and summarized (rise time, overshoot,
// steady-state error) for tuning the PID gains, as the paper tuned each
// motor controller. The input function is the upper level on the runtime
// (sim/runtime.h).
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/sim/runtime.h"

namespace cartrailer {

enum class TestChannel {
  kDrive,  // drive position set point: rear-wheel travel, m
  kSteer,  // steering set point: virtual steering angle, rad
};
enum class TestWaveform {
  kStep,    // r = A for t >= start_delay
  kRamp,    // r = A (t - start_delay) / period: A per period
  kSine,    // r = A sin(2 pi (t - start_delay) / period)
  kSquare,  // r = A on the first half of each period, 0 on the second
};
// "drive"/"steer" and "step"/"ramp"/"sine"/"square"; throw Error naming
// the choices otherwise.
TestChannel TestChannelByName(const std::string& name);
TestWaveform TestWaveformByName(const std::string& name);
const char* ToString(TestChannel channel);
const char* ToString(TestWaveform waveform);

struct TestModeOptions {
  LowerLevelConfig lower;
  RuntimeOptions runtime;
  TestChannel channel = TestChannel::kDrive;
  TestWaveform waveform = TestWaveform::kStep;
  // A: m for the drive, rad for the steering; != 0, finite. For the
  // steering |A| (|2A| for a sine's swing) must stay inside the hard stops
  // from the start angle. Default 6 in.
  double amplitude = 6.0 * 0.0254;
  // Period of the ramp, sine and square, s (> 0; default 2 s).
  double period = 2.0;
  // Length of the run, s (> start_delay; default 3 s).
  double duration = 3.0;
  // The input is 0 before this, s (>= 0; default 0.1 s, so that the log
  // shows the loop at rest first).
  double start_delay = 0.1;
  unsigned seed = 1;
  void Validate() const;
};

// r(t) relative to the start value, and dr/dt (the set-point rate fed
// forward; 0 across a step).
struct TestInput {
  double value = 0.0;
  double rate = 0.0;
};
TestInput EvaluateTestInput(const TestModeOptions& options, double t);

// The response's figures, in the channel's units (m or rad).
struct ResponseMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Step and square (the first edge, 0 -> A, over the window from
  // start_delay to the end of the run, or to the square's first half
  // period): the time from 10 % to 90 % of A (linear interpolation between
  // samples), s; NaN when 90 % is never reached. Ramp and sine: NaN.
  double rise_time = kNaN;
  // Step and square: how far the response goes beyond A, in percent of |A|
  // (>= 0). Ramp and sine: NaN.
  double overshoot = kNaN;
  // Step and square: A minus the mean response over the last 10 % of the
  // window. Ramp: set point minus response averaged over the last 10 % of
  // the run (the following error). Sine: RMS error over the last full period
  // (or the whole input when shorter).
  double steady_state_error = kNaN;
  // Over the whole run after start_delay: RMS and worst |set point - response|.
  double rms_error = 0.0;
  double max_abs_error = 0.0;
};

// t (s, increasing), setpoint and measured (relative to the start value,
// same sizes >= 2): the metrics above for the options' waveform.
ResponseMetrics AnalyzeResponse(const std::vector<double>& t, const std::vector<double>& setpoint,
                                const std::vector<double>& measured, const TestModeOptions& options);

// One entry per lower-level period.
struct TestModeLog {
  std::vector<double> t;         // s
  std::vector<double> setpoint;  // relative to the start, m or rad
  std::vector<double> measured;  // what the loop measures (encoder), relative to the start
  std::vector<double> truth;     // the simulator's true value, relative to the start
  std::vector<double> pwm;       // the loop's duty cycle, [-1, 1]
};

struct TestModeResult {
  TestModeLog log;
  ResponseMetrics metrics;
  RuntimeReport runtime;
};

// Runs the input on the simulated CATmobile from x0 (truth and belief; the
// profile's steering offset is added to the truth).
TestModeResult RunTestMode(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0,
                           const TestModeOptions& options);
// The same on any vehicle (`plant`): x0 is what dead reckoning starts from;
// the steering's hard stops are options.runtime.steer_limit; log.truth is the
// plant's simulator truth, NaN without one.
TestModeResult RunTestMode(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0,
                           const TestModeOptions& options);

}  // namespace cartrailer
