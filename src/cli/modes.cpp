// `cartrailer calibrate`, `cartrailer teleop` and `cartrailer test`: the
// calibration, teleoperation and test modes on the simulated CATmobile.
#include "cli/modes.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cartrailer/estimate/steering_calibration.h"
#include "cartrailer/io/limits.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/calibration_mode.h"
#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/runtime.h"
#include "cartrailer/sim/teleop.h"
#include "cartrailer/sim/test_mode.h"

namespace cartrailer::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The vehicle, start and units a mode runs with: a scenario's, or the
// CATmobile alone at the origin in inches (../../shared/paper-experiments.md).
struct Setup {
  std::optional<Vehicle> vehicle;
  Eigen::VectorXd start;
  double length = 0.0254;  // metres per output length unit
  std::string length_name = "inch";
};

Setup LoadSetup(const std::string& scenario_file) {
  Setup s;
  if (scenario_file.empty()) {
    constexpr double in = 0.0254;
    VehicleParams p;
    p.wheelbase = 26.5 * in;
    p.rear_overhang = 9.0 * in;
    p.front_overhang = 12.5 * in;
    p.width = 18.5 * in;
    s.vehicle.emplace(p);
    s.start = Eigen::VectorXd::Zero(s.vehicle->state_dim());
    return s;
  }
  const io::Scenario scenario = io::LoadScenario(scenario_file);
  s.vehicle.emplace(scenario.problem.vehicle);
  s.start = scenario.problem.start;
  s.length = scenario.units.length;
  s.length_name = scenario.units.length_name;
  return s;
}

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Writes `text` to `path` (throws Error naming it when it cannot).
void WriteFile(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  if (out) {
    out << text;
    out.close();
  }
  if (!out) {
    throw Error("cannot write '" + path + "' (" + (errno != 0 ? std::strerror(errno) : "unknown reason") +
                "); check that its directory exists and is writable");
  }
}

// --- calibrate -------------------------------------------------------------------

struct CalibrateArgs {
  std::string scenario, profile = "realistic", out_dir;
  unsigned seed = 1;
  std::optional<double> true_steer_deg;
  bool json = false, realtime = false;
};

int RunCalibrate(const CalibrateArgs& a) {
  const SimProfile profile = ProfileByName(a.profile);
  const Setup setup = LoadSetup(a.scenario);
  Eigen::VectorXd x0 = setup.start;
  if (a.true_steer_deg) {
    const double limit = profile.steer_hard_stop / kDeg;
    if (!(std::isfinite(*a.true_steer_deg) && std::abs(*a.true_steer_deg) < limit)) {
      std::ostringstream m;
      m << "--true-steer: " << *a.true_steer_deg << " deg is beyond the +-" << limit
        << " deg hard stops; give an angle strictly between them";
      throw Error(m.str());
    }
    // The simulator adds the profile's steering offset to what the
    // controller believes; the truth is what the flag says.
    x0[StateIndex::kSteer] = *a.true_steer_deg * kDeg - profile.steer_offset;
  }
  CalibrationOptions options;
  options.seed = a.seed;
  if (a.realtime) options.runtime.clock = ClockMode::kWallClock;
  const CalibrationRun run = RunCalibration(*setup.vehicle, profile, x0, options);
  const double drift = (run.end_truth.head(2) - run.start_truth.head(2)).norm();

  nlohmann::json j;
  j["estimate_deg"] = run.result.steer / kDeg;
  j["true_deg"] = run.true_steer / kDeg;
  j["error_deg"] = (run.result.steer - run.true_steer) / kDeg;
  j["ratio"] = run.result.ratio;
  j["inside_table"] = run.result.inside_table;
  j["profile"] = profile.name;
  j["seed"] = a.seed;
  j["unit"] = setup.length_name;
  j["distance_left"] = run.distances.left / setup.length;
  j["distance_right"] = run.distances.right / setup.length;
  j["end_drift"] = drift / setup.length;
  if (!a.out_dir.empty()) {
    SteeringGeometry geometry;
    geometry.wheelbase = setup.vehicle->params().wheelbase;
    std::string csv = "steer_deg,ratio\n";
    for (const SteeringRatioSample& s : SampleSteeringRatio(geometry, 181)) {
      csv += io::ExactNumber(s.x3 / kDeg) + "," + io::ExactNumber(s.ratio) + "\n";
    }
    io::OutputSet out;
    out.Add("calibration.json", j.dump(2) + "\n");
    out.Add("calibration.csv", csv);
    out.Commit(a.out_dir);
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "calibration (" << profile.name << ", seed " << a.seed << "): estimate "
              << Fixed(run.result.steer / kDeg, 4) << " deg, true " << Fixed(run.true_steer / kDeg, 4)
              << " deg, error " << Fixed((run.result.steer - run.true_steer) / kDeg, 4) << " deg (S_l/S_r = "
              << Fixed(run.result.ratio, 6) << (run.result.inside_table ? "" : ", OUTSIDE the table")
              << "); the car ended " << Fixed(drift / setup.length, 3) << " " << setup.length_name
              << " from where it started\n";
  }
  if (a.realtime) std::cerr << FormatRuntimeReport(run.runtime, options.lower.period) << "\n";
  return run.result.inside_table ? 0 : 1;
}

// --- teleop ----------------------------------------------------------------------

struct TeleopArgs {
  std::string scenario, profile = "nominal", log_file = "teleop.csv", script;
  unsigned seed = 1;
  bool sim_time = false;
  double duration = 300.0;
  std::string max_memory = "2G";
};

std::string StatusLine(const TeleopStatus& s, const Setup& setup) {
  std::ostringstream m;
  m << "t " << Fixed(s.t, 1) << " s  x " << Fixed(s.latest.estimate[StateIndex::kX] / setup.length, 1) << " y "
    << Fixed(s.latest.estimate[StateIndex::kY] / setup.length, 1) << " " << setup.length_name << "  heading "
    << Fixed(s.latest.estimate[StateIndex::Heading(0)] / kDeg, 1) << " deg  steer "
    << Fixed(s.latest.steer() / kDeg, 1) << " (set " << Fixed(s.target_steer / kDeg, 1) << ") deg  speed "
    << Fixed(s.speed / setup.length, 1) << " (set " << Fixed(s.target_speed / setup.length, 1) << ") "
    << setup.length_name << "/s";
  for (int i = 1; i < s.latest.state_dim - 3; ++i) {
    m << "  jackknife" << i << " "
      << Fixed((s.latest.estimate[StateIndex::Heading(i - 1)] - s.latest.estimate[StateIndex::Heading(i)]) / kDeg, 1)
      << " deg";
  }
  m << "  pwm " << Fixed(s.latest.command.drive, 2) << "/" << Fixed(s.latest.command.steer, 2);
  if (s.latest.stopping) m << "  STOPPING";
  return m.str();
}

std::string TeleopCsv(const TeleopResult& r, const Setup& setup, int num_trailers) {
  std::ostringstream out;
  out << "t";
  for (const char* which : {"est", "true"}) {
    out << ",x_" << which << ",y_" << which << ",steer_deg_" << which;
    for (int b = 0; b <= num_trailers; ++b) out << ",heading" << b << "_deg_" << which;
  }
  out << ",drive_setpoint,steer_setpoint_deg,speed,steer_rate_deg_s,drive_pwm,steer_pwm,key\n";
  std::size_t next_key = 0;
  const TeleopLog& log = r.log;
  for (int c = 0; c < log.rows(); ++c) {
    out << Fixed(log.t[c], 3);
    for (const Eigen::MatrixXd* x : {&log.x_estimated, &log.x_true}) {
      out << "," << Fixed((*x)(StateIndex::kX, c) / setup.length, 4) << ","
          << Fixed((*x)(StateIndex::kY, c) / setup.length, 4) << "," << Fixed((*x)(StateIndex::kSteer, c) / kDeg, 4);
      for (int b = 0; b <= num_trailers; ++b) out << "," << Fixed((*x)(StateIndex::Heading(b), c) / kDeg, 4);
    }
    out << "," << Fixed(log.commands(2, c) / setup.length, 4) << "," << Fixed(log.commands(3, c) / kDeg, 4) << ","
        << Fixed(log.commands(4, c) / setup.length, 4) << "," << Fixed(log.commands(5, c) / kDeg, 4) << ","
        << Fixed(log.commands(0, c), 5) << "," << Fixed(log.commands(1, c), 5) << ",";
    // The keys the upper level read at this period's time.
    bool first = true;
    while (next_key < r.keys.size() && r.keys[next_key].t <= log.t[c] + 1e-9) {
      out << (first ? "" : "+") << ToString(r.keys[next_key++].key);
      first = false;
    }
    out << "\n";
  }
  return out.str();
}

int RunTeleopCommand(const TeleopArgs& a) {
  const SimProfile profile = ProfileByName(a.profile);
  const Setup setup = LoadSetup(a.scenario);
  if (a.sim_time && a.script.empty()) {
    throw Error("--sim-time: simulated time needs a --script of keys (a person cannot type faster than the clock)");
  }
  std::unique_ptr<KeySource> keys;
  if (!a.script.empty()) {
    keys = std::make_unique<ScriptedKeys>(ParseKeyScript(a.script));
  } else {
    keys = std::make_unique<TerminalKeys>(STDIN_FILENO);
  }
  TeleopOptions options;
  options.seed = a.seed;
  options.max_duration = a.duration;
  // The log is preallocated for --duration: t, estimate and truth, 6 commands.
  io::CheckRunMemory("--duration", a.duration, options.lower.period, 1 + 2 * setup.vehicle->state_dim() + 6,
                     io::ParseByteSize(a.max_memory, "--max-memory"));
  options.runtime.clock = a.sim_time ? ClockMode::kSimulated : ClockMode::kWallClock;
  const bool live = !a.sim_time;
  const bool tty = ::isatty(STDERR_FILENO);
  double last_printed = -1e9;
  if (live) {
    options.on_status = [&](const TeleopStatus& s) {
      if (tty) {
        std::cerr << "\r\033[K" << StatusLine(s, setup) << std::flush;
      } else if (s.t - last_printed >= 1.0 - 1e-9) {  // a log, not a live view: one line a second
        last_printed = s.t;
        std::cerr << StatusLine(s, setup) << "\n";
      }
    };
    std::cerr << "teleop: w/s or up/down speed, a/d or left/right steering, space stop, q quit\n";
  }
  const TeleopResult r = RunTeleop(*setup.vehicle, profile, setup.start, *keys, options);
  keys.reset();  // restores the terminal
  if (live && tty) std::cerr << "\n";
  if (!a.log_file.empty()) WriteFile(a.log_file, TeleopCsv(r, setup, setup.vehicle->num_trailers()));
  const TeleopLog& log = r.log;
  const int last = log.rows() - 1;
  double travelled = 0.0;
  for (int c = 1; c <= last; ++c) {
    travelled += (log.x_true.col(c).head(2) - log.x_true.col(c - 1).head(2)).norm();
  }
  std::cout << "teleop (" << profile.name << "): " << Fixed(log.t[last], 2) << " s, " << r.keys.size()
            << " keys, travelled " << Fixed(travelled / setup.length, 2) << " " << setup.length_name
            << ", ended at x " << Fixed(log.x_true(StateIndex::kX, last) / setup.length, 2) << " y "
            << Fixed(log.x_true(StateIndex::kY, last) / setup.length, 2) << " " << setup.length_name << " heading "
            << Fixed(log.x_true(StateIndex::Heading(0), last) / kDeg, 2) << " deg ("
            << ToString(r.runtime.stop) << ")" << (a.log_file.empty() ? "" : "; log in " + a.log_file) << "\n";
  if (live) std::cerr << FormatRuntimeReport(r.runtime, options.lower.period) << "\n";
  return 0;
}

// --- test ------------------------------------------------------------------------

struct TestArgs {
  std::string scenario, profile = "realistic", channel = "drive", input = "step", log_file = "test_mode.csv";
  std::optional<double> amplitude;
  double period = 2.0, duration = 3.0, delay = 0.1;
  unsigned seed = 1;
  bool json = false, realtime = false;
  std::string max_memory = "2G";
};

int RunTestCommand(const TestArgs& a) {
  const SimProfile profile = ProfileByName(a.profile);
  const Setup setup = LoadSetup(a.scenario);
  TestModeOptions options;
  options.channel = TestChannelByName(a.channel);
  options.waveform = TestWaveformByName(a.input);
  const bool drive = options.channel == TestChannel::kDrive;
  const double unit = drive ? setup.length : kDeg;
  const std::string unit_name = drive ? setup.length_name : "deg";
  // Default 6 in or 5 deg, in the output unit (rounded: 6 in, not 5.999999999999999).
  const double amplitude =
      a.amplitude ? *a.amplitude : (drive ? std::round(6.0 * 0.0254 / setup.length * 1e9) / 1e9 : 5.0);
  if (!(std::isfinite(amplitude) && amplitude != 0)) {
    throw Error("--amplitude: " + std::to_string(amplitude) + " must be finite and non-zero (" + unit_name + ")");
  }
  options.amplitude = amplitude * unit;
  options.period = a.period;
  options.duration = a.duration;
  options.start_delay = a.delay;
  options.seed = a.seed;
  // Five numbers a period: t, set point, measured, pwm, truth.
  io::CheckRunMemory("--duration", a.duration, options.lower.period, 5,
                     io::ParseByteSize(a.max_memory, "--max-memory"));
  if (a.realtime) options.runtime.clock = ClockMode::kWallClock;
  const TestModeResult r = RunTestMode(*setup.vehicle, profile, setup.start, options);
  if (!a.log_file.empty()) {
    std::ostringstream csv;
    csv << "t,setpoint,measured,pwm,true\n";
    for (std::size_t i = 0; i < r.log.t.size(); ++i) {
      csv << Fixed(r.log.t[i], 3) << "," << Fixed(r.log.setpoint[i] / unit, 6) << ","
          << Fixed(r.log.measured[i] / unit, 6) << "," << Fixed(r.log.pwm[i], 5) << ","
          << Fixed(r.log.truth[i] / unit, 6) << "\n";
    }
    WriteFile(a.log_file, csv.str());
  }
  const ResponseMetrics& m = r.metrics;
  auto number_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json j;
  j["channel"] = ToString(options.channel);
  j["input"] = ToString(options.waveform);
  j["amplitude"] = amplitude;
  j["unit"] = unit_name;
  j["period_s"] = options.period;
  j["duration_s"] = options.duration;
  j["profile"] = profile.name;
  j["rise_time_s"] = number_or_null(m.rise_time);
  j["overshoot_percent"] = number_or_null(m.overshoot);
  j["steady_state_error"] = number_or_null(m.steady_state_error / unit);
  j["rms_error"] = m.rms_error / unit;
  j["max_abs_error"] = m.max_abs_error / unit;
  j["ticks"] = r.runtime.ticks;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    auto show = [](double v, int digits, const std::string& suffix) {
      return std::isfinite(v) ? Fixed(v, digits) + suffix : std::string("n/a");
    };
    std::cout << "test (" << profile.name << ", " << ToString(options.channel) << " " << ToString(options.waveform)
              << " " << Fixed(amplitude, 3) << " " << unit_name << "): rise time " << show(m.rise_time, 3, " s")
              << ", overshoot " << show(m.overshoot, 1, " %") << ", steady-state error "
              << show(m.steady_state_error / unit, 4, " " + unit_name) << ", rms error "
              << Fixed(m.rms_error / unit, 4) << " " << unit_name << ", worst " << Fixed(m.max_abs_error / unit, 4)
              << " " << unit_name << (a.log_file.empty() ? "" : "; log in " + a.log_file) << "\n";
  }
  if (a.realtime) std::cerr << FormatRuntimeReport(r.runtime, options.lower.period) << "\n";
  return 0;
}

}  // namespace

void AddModeCommands(CLI::App& app, std::function<int()>* run) {
  const std::vector<std::string> profiles{"nominal", "realistic"};
  {
    auto a = std::make_shared<CalibrateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate", "Calibration mode (paper IV-D) on the simulated CATmobile: drive back and forth with the "
                     "steering held and estimate the initial steering angle from the front wheels' encoders");
    cmd->add_option("--scenario", a->scenario, "Scenario file (YAML) for the vehicle and start; default the "
                                               "CATmobile alone at the origin, in inches");
    cmd->add_option("--profile", a->profile, "Simulator profile (default realistic)")->check(CLI::IsMember(profiles));
    cmd->add_option("--seed", a->seed, "Seed of the simulator's random slip");
    cmd->add_option_function<double>(
        "--true-steer", [a](double v) { a->true_steer_deg = v; },
        "The simulator's true initial steering angle, deg (default: the start's plus the profile's offset)");
    cmd->add_flag("--json", a->json, "Print {estimate_deg, true_deg, error_deg, ...} as JSON");
    cmd->add_option("-o,--output", a->out_dir,
                    "Also write DIR/calibration.json and DIR/calibration.csv (steer_deg,ratio: eq. 22 on "
                    "[-90, 90] deg, Fig. 5)");
    cmd->add_flag("--realtime", a->realtime, "Run in wall-clock time (the drive takes its 13 s)");
    cmd->callback([a, run] { *run = [a] { return RunCalibrate(*a); }; });
  }
  {
    auto a = std::make_shared<TeleopArgs>();
    CLI::App* cmd = app.add_subcommand(
        "teleop", "Teleoperation mode: drive the simulated CATmobile from the keyboard in real time (w/s or "
                  "up/down speed, a/d or left/right steering, space stop, q quit)");
    cmd->add_option("scenario", a->scenario, "Scenario file (YAML): the vehicle and where it starts")->required();
    cmd->add_option("--profile", a->profile, "Simulator profile (default nominal)")->check(CLI::IsMember(profiles));
    cmd->add_option("--seed", a->seed, "Seed of the simulator's random slip");
    cmd->add_option("--log", a->log_file, "CSV log of the run, one row per 5 ms (default teleop.csv; '' for none)");
    cmd->add_option("--script", a->script,
                    "Keys with timings instead of the keyboard: \"TIME:KEY ...\", e.g. \"0.5:w 1:w 3:a 5:space 6:q\"");
    cmd->add_flag("--sim-time", a->sim_time, "Run the script in simulated time (as fast as it computes)");
    cmd->add_option("--duration", a->duration, "Longest run, s (default 300); the car then stops");
    cmd->add_option("--max-memory", a->max_memory, "Refuse (exit 2) a --duration whose log would need more memory than this, e.g. 512M (default 2G)");
    cmd->callback([a, run] { *run = [a] { return RunTeleopCommand(*a); }; });
  }
  {
    auto a = std::make_shared<TestArgs>();
    CLI::App* cmd = app.add_subcommand(
        "test", "Test mode: drive one lower-level loop with an input function and report rise time, overshoot and "
                "steady-state error, for tuning the PID gains");
    cmd->add_option("--scenario", a->scenario, "Scenario file (YAML) for the vehicle and start; default the "
                                               "CATmobile alone at the origin, in inches");
    cmd->add_option("--profile", a->profile, "Simulator profile (default realistic)")->check(CLI::IsMember(profiles));
    cmd->add_option("--seed", a->seed, "Seed of the simulator's random slip");
    cmd->add_option("--channel", a->channel, "drive (position, length unit) or steer (angle, deg)")
        ->check(CLI::IsMember({"drive", "steer"}));
    cmd->add_option("--input", a->input, "step, ramp, sine or square")
        ->check(CLI::IsMember({"step", "ramp", "sine", "square"}));
    cmd->add_option_function<double>("--amplitude", [a](double v) { a->amplitude = v; },
                                     "Amplitude: length unit (drive, default 6 in) or deg (steer, default 5)");
    cmd->add_option("--period", a->period, "Period of ramp, sine and square, s (default 2)");
    cmd->add_option("--duration", a->duration, "Length of the run, s (default 3)");
    cmd->add_option("--max-memory", a->max_memory, "Refuse (exit 2) a --duration whose log would need more memory than this, e.g. 512M (default 2G)");
    cmd->add_option("--delay", a->delay, "The input starts after this, s (default 0.1)");
    cmd->add_option("--log", a->log_file, "CSV log t,setpoint,measured,pwm,true (default test_mode.csv; '' for none)");
    cmd->add_flag("--json", a->json, "Print the figures as JSON");
    cmd->add_flag("--realtime", a->realtime, "Run in wall-clock time");
    cmd->callback([a, run] { *run = [a] { return RunTestCommand(*a); }; });
  }
}

}  // namespace cartrailer::cli
