#include "cartrailer/sim/test_mode.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

TestChannel TestChannelByName(const std::string& name) {
  if (name == "drive") return TestChannel::kDrive;
  if (name == "steer") return TestChannel::kSteer;
  throw Error("--channel: unknown channel '" + name + "'; use drive or steer");
}

TestWaveform TestWaveformByName(const std::string& name) {
  if (name == "step") return TestWaveform::kStep;
  if (name == "ramp") return TestWaveform::kRamp;
  if (name == "sine") return TestWaveform::kSine;
  if (name == "square") return TestWaveform::kSquare;
  throw Error("--input: unknown input '" + name + "'; use step, ramp, sine or square");
}

const char* ToString(TestChannel channel) { return channel == TestChannel::kDrive ? "drive" : "steer"; }

const char* ToString(TestWaveform waveform) {
  switch (waveform) {
    case TestWaveform::kStep: return "step";
    case TestWaveform::kRamp: return "ramp";
    case TestWaveform::kSine: return "sine";
    case TestWaveform::kSquare: return "square";
  }
  return "?";
}

void TestModeOptions::Validate() const {
  lower.Validate();
  runtime.Validate();
  auto fail = [](const char* field, double v, const char* rule) {
    std::ostringstream m;
    m << "test mode: " << field << " = " << v << " " << rule;
    throw Error(m.str());
  };
  if (!(std::isfinite(amplitude) && amplitude != 0)) fail("amplitude", amplitude, "must be finite and non-zero");
  if (!(std::isfinite(period) && period > 0)) fail("period", period, "must be > 0 s");
  if (!(std::isfinite(start_delay) && start_delay >= 0)) fail("start_delay", start_delay, "must be >= 0 s");
  if (!(std::isfinite(duration) && duration > start_delay)) {
    fail("duration", duration, "must be longer than start_delay (the input starts then)");
  }
}

TestInput EvaluateTestInput(const TestModeOptions& o, double t) {
  TestInput r;
  const double s = t - o.start_delay;
  if (s < 0) return r;
  const double w = 2 * M_PI / o.period;
  switch (o.waveform) {
    case TestWaveform::kStep:
      r.value = o.amplitude;
      break;
    case TestWaveform::kRamp:
      r.value = o.amplitude * s / o.period;
      r.rate = o.amplitude / o.period;
      break;
    case TestWaveform::kSine:
      r.value = o.amplitude * std::sin(w * s);
      r.rate = o.amplitude * w * std::cos(w * s);
      break;
    case TestWaveform::kSquare:
      r.value = std::fmod(s, o.period) < 0.5 * o.period ? o.amplitude : 0.0;
      break;
  }
  return r;
}

namespace {

// The first time `y` (normalized) reaches `level`, interpolated linearly
// between samples, at or after sample `from`; NaN when it never does.
double FirstCrossing(const std::vector<double>& t, const std::vector<double>& y, std::size_t from, std::size_t to,
                     double level) {
  for (std::size_t i = from; i < to; ++i) {
    if (y[i] >= level) {
      if (i == from || y[i - 1] >= level) return t[i];
      const double a = (level - y[i - 1]) / (y[i] - y[i - 1]);
      return t[i - 1] + a * (t[i] - t[i - 1]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double MeanOver(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += v[i];
  return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

}  // namespace

ResponseMetrics AnalyzeResponse(const std::vector<double>& t, const std::vector<double>& setpoint,
                                const std::vector<double>& measured, const TestModeOptions& options) {
  Require(t.size() >= 2 && setpoint.size() == t.size() && measured.size() == t.size(),
          "test mode: the response needs at least 2 samples of t, set point and measurement, of one size");
  const std::size_t size = t.size();
  ResponseMetrics m;
  const std::size_t begin =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), options.start_delay - 1e-9) - t.begin());
  double sum2 = 0.0;
  for (std::size_t i = begin; i < size; ++i) {
    const double e = setpoint[i] - measured[i];
    sum2 += e * e;
    m.max_abs_error = std::max(m.max_abs_error, std::abs(e));
  }
  m.rms_error = size > begin ? std::sqrt(sum2 / static_cast<double>(size - begin)) : 0.0;
  const double a = options.amplitude;
  auto index_at = [&](double time) {
    return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time - 1e-9) - t.begin());
  };
  switch (options.waveform) {
    case TestWaveform::kStep:
    case TestWaveform::kSquare: {
      const double window_end = options.waveform == TestWaveform::kStep
                                    ? t.back() + 1e-9
                                    : options.start_delay + 0.5 * options.period;
      const std::size_t end = std::min(size, index_at(window_end));
      std::vector<double> normalized(size);
      for (std::size_t i = 0; i < size; ++i) normalized[i] = measured[i] / a;
      const double t10 = FirstCrossing(t, normalized, begin, end, 0.1);
      const double t90 = FirstCrossing(t, normalized, begin, end, 0.9);
      m.rise_time = t90 - t10;
      double peak = 0.0;
      for (std::size_t i = begin; i < end; ++i) peak = std::max(peak, normalized[i]);
      m.overshoot = std::max(0.0, peak - 1.0) * 100.0;
      const std::size_t tail = end - std::max<std::size_t>(1, (end - begin) / 10);
      m.steady_state_error = a - MeanOver(measured, tail, end);
      break;
    }
    case TestWaveform::kRamp: {
      const std::size_t tail = size - std::max<std::size_t>(1, (size - begin) / 10);
      m.steady_state_error = MeanOver(setpoint, tail, size) - MeanOver(measured, tail, size);
      break;
    }
    case TestWaveform::kSine: {
      const std::size_t from = std::max(begin, index_at(t.back() - options.period));
      double s2 = 0.0;
      for (std::size_t i = from; i < size; ++i) s2 += std::pow(setpoint[i] - measured[i], 2);
      m.steady_state_error = std::sqrt(s2 / static_cast<double>(size - from));
      break;
    }
  }
  return m;
}

TestModeResult RunTestMode(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0,
                           const TestModeOptions& options) {
  options.Validate();
  SimulatedCatmobile car(vehicle, profile, options.lower.encoders, x0, options.seed);
  const double steer0 = x0.size() > StateIndex::kSteer ? x0[StateIndex::kSteer] : 0.0;
  SimulatedPlant plant(car, options.lower.encoders.wheel_radius, steer0);
  TestModeOptions on_car = options;
  on_car.runtime.steer_limit = std::min(options.runtime.steer_limit, profile.steer_hard_stop);
  return RunTestMode(vehicle, plant, x0, on_car);
}

TestModeResult RunTestMode(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0,
                           const TestModeOptions& options) {
  options.Validate();
  const bool drive = options.channel == TestChannel::kDrive;
  const double steer0 = x0.size() > StateIndex::kSteer ? x0[StateIndex::kSteer] : 0.0;
  const double hard_stop = options.runtime.steer_limit;
  if (!drive) {
    const double reach = options.waveform == TestWaveform::kRamp
                             ? std::abs(options.amplitude) * (options.duration - options.start_delay) / options.period
                             : std::abs(options.amplitude);
    const double lo = -hard_stop - steer0, hi = hard_stop - steer0;
    const bool sine = options.waveform == TestWaveform::kSine;
    if ((options.amplitude > 0 || sine) && reach >= hi) {
      std::ostringstream m;
      m << "--amplitude: the steering input reaches " << (steer0 + reach) * 180 / M_PI
        << " deg, beyond the " << hard_stop * 180 / M_PI
        << " deg hard stops; use a smaller amplitude (or a shorter ramp)";
      throw Error(m.str());
    }
    if ((options.amplitude < 0 || sine) && -reach <= lo) {
      std::ostringstream m;
      m << "--amplitude: the steering input reaches " << (steer0 - reach) * 180 / M_PI << " deg, beyond the -"
        << hard_stop * 180 / M_PI << " deg hard stops; use a smaller amplitude (or a shorter ramp)";
      throw Error(m.str());
    }
  }
  LowerLevel lower(vehicle, options.lower, x0, plant.ReadEncoders());
  const double period = options.lower.period;
  const auto ticks = static_cast<std::int64_t>(std::floor(options.duration / period + 1e-9)) + 1;
  TestModeResult result;
  TestModeLog& log = result.log;
  for (std::vector<double>* v : {&log.t, &log.setpoint, &log.measured, &log.truth, &log.pwm}) {
    v->reserve(static_cast<std::size_t>(ticks) + 1024);  // + room for a controlled stop
  }
  const SimulatedCatmobile* simulator = plant.simulator();
  const double truth_steer0 = simulator ? simulator->truth().x[StateIndex::kSteer] : 0.0;
  const double wheel0 = simulator ? simulator->truth().wheel_angle : 0.0;
  const double no_truth = std::numeric_limits<double>::quiet_NaN();  // real hardware

  // The upper level: the input function, every period; the other loop held.
  Setpoints initial;
  initial.steer = steer0;
  UpperLevel upper;
  upper.interval = period;
  upper.update = [&](double t, const LowerSnapshot&, SharedState& shared) {
    const TestInput r = EvaluateTestInput(options, t);
    SetpointCommand command;
    command.set_drive_position = true;
    command.set_steer = true;
    command.setpoints.steer = steer0;
    if (drive) {
      command.setpoints.drive_position = r.value;
      command.setpoints.drive_rate = r.rate;
    } else {
      command.setpoints.steer = steer0 + r.value;
      command.setpoints.steer_rate = r.rate;
    }
    shared.Send(command);
  };
  auto observe = [&](const TickRecord& rec) {
    if (log.t.size() == log.t.capacity()) return;  // no allocation on the lower level's thread
    log.t.push_back(rec.t);
    if (drive) {
      log.setpoint.push_back(rec.setpoints.drive_position);
      log.measured.push_back(rec.lower->drive_position());
      log.truth.push_back(simulator ? (simulator->truth().wheel_angle - wheel0) * simulator->profile().wheel_radius
                                    : no_truth);
      log.pwm.push_back(rec.command.drive);
    } else {
      log.setpoint.push_back(rec.setpoints.steer - steer0);
      log.measured.push_back(rec.lower->estimate()[StateIndex::kSteer] - steer0);
      log.truth.push_back(simulator ? simulator->truth().x[StateIndex::kSteer] - truth_steer0 : no_truth);
      log.pwm.push_back(rec.command.steer);
    }
  };
  result.runtime = RunRuntime(lower, plant, initial, upper, observe, ticks, options.runtime);
  result.metrics = AnalyzeResponse(log.t, log.setpoint, log.measured, options);
  return result;
}

}  // namespace cartrailer
