#include "cartrailer/sim/runtime.h"

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

void LowerSnapshot::CopyEstimate(Eigen::VectorXd* x) const {
  if (x->size() != state_dim) x->resize(state_dim);
  for (int i = 0; i < state_dim; ++i) (*x)[i] = estimate[i];
}

const char* ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return "none";
    case StopReason::kEmergency: return "emergency stop";
    case StopReason::kQuit: return "quit";
    case StopReason::kFault: return "fault";
  }
  return "?";
}

void SharedState::Send(const SetpointCommand& command) {
  SetpointPacket packet;
  packet.command = command;
  packet.serial = next_serial_++;
  commands_.Write(packet);
}

void SharedState::RequestStop(StopReason reason) {
  int expected = 0;
  stop_.compare_exchange_strong(expected, static_cast<int>(reason), std::memory_order_acq_rel);
}

// --- Keys ---------------------------------------------------------------------

const char* ToString(Key key) {
  switch (key) {
    case Key::kNone: return "none";
    case Key::kUp: return "up";
    case Key::kDown: return "down";
    case Key::kLeft: return "left";
    case Key::kRight: return "right";
    case Key::kSpace: return "space";
    case Key::kEnter: return "enter";
    case Key::kQuit: return "q";
    case Key::kOther: return "other";
  }
  return "?";
}

ScriptedKeys::ScriptedKeys(std::vector<ScriptedKey> events) : events_(std::move(events)) {
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const double t = events_[i].time;
    if (!(std::isfinite(t) && t >= 0) || (i > 0 && t < events_[i - 1].time)) {
      std::ostringstream m;
      m << "key script: event " << i + 1 << " at t = " << t
        << " s; times must be finite, >= 0 and in non-decreasing order";
      throw Error(m.str());
    }
  }
}

Key ScriptedKeys::Poll(double t) {
  if (next_ < events_.size() && events_[next_].time <= t) return events_[next_++].key;
  return Key::kNone;
}

namespace {

Key KeyFromName(const std::string& name) {
  if (name == "w" || name == "up") return Key::kUp;
  if (name == "s" || name == "down") return Key::kDown;
  if (name == "a" || name == "left") return Key::kLeft;
  if (name == "d" || name == "right") return Key::kRight;
  if (name == "space" || name == " ") return Key::kSpace;
  if (name == "enter") return Key::kEnter;
  if (name == "q" || name == "quit") return Key::kQuit;
  return Key::kNone;
}

}  // namespace

std::vector<ScriptedKey> ParseKeyScript(const std::string& script) {
  std::vector<ScriptedKey> events;
  std::string normalized = script;
  std::replace(normalized.begin(), normalized.end(), ',', ' ');
  std::istringstream in(normalized);
  std::string token;
  while (in >> token) {
    const std::size_t colon = token.find(':');
    auto fail = [&]() {
      throw Error("--script: bad token '" + token +
                  "'; write TIME:KEY tokens separated by spaces or commas, TIME in seconds and KEY one of "
                  "w a s d up down left right space enter q (e.g. \"0.5:w 1:w 3:space 4:q\")");
    };
    if (colon == std::string::npos || colon == 0 || colon + 1 == token.size()) fail();
    double time = 0.0;
    try {
      std::size_t used = 0;
      time = std::stod(token.substr(0, colon), &used);
      if (used != colon) fail();
    } catch (const std::logic_error&) {
      fail();
    }
    const Key key = KeyFromName(token.substr(colon + 1));
    if (key == Key::kNone) fail();
    events.push_back({time, key});
  }
  ScriptedKeys check(events);  // validates the times
  return events;
}

TerminalKeys::TerminalKeys(int fd) : fd_(fd) {
  if (::isatty(fd_) && ::tcgetattr(fd_, &saved_) == 0) {
    struct termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    raw_ = ::tcsetattr(fd_, TCSANOW, &raw) == 0;
  }
}

TerminalKeys::~TerminalKeys() {
  if (raw_) ::tcsetattr(fd_, TCSANOW, &saved_);
}

Key TerminalKeys::Poll(double /*t*/) {
  bool read_now = false;
  if (!end_of_input_) {
    struct pollfd p {fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0) {
      if (p.revents & (POLLIN | POLLHUP)) {
        char buffer[64];
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n > 0) {
          pending_.append(buffer, static_cast<std::size_t>(n));
          read_now = true;
        } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
          end_of_input_ = true;
        }
      } else if (p.revents & (POLLERR | POLLNVAL)) {
        end_of_input_ = true;
      }
    }
  }
  if (pending_.empty()) return Key::kNone;
  const unsigned char c = static_cast<unsigned char>(pending_[0]);
  if (c == 0x1b) {
    // An arrow key is ESC [ A..D (or ESC O A..D). An incomplete sequence is
    // kept for the next poll, unless nothing more arrived since (a lone ESC).
    if (pending_.size() >= 3 && (pending_[1] == '[' || pending_[1] == 'O')) {
      const char code = pending_[2];
      pending_.erase(0, 3);
      switch (code) {
        case 'A': return Key::kUp;
        case 'B': return Key::kDown;
        case 'C': return Key::kRight;
        case 'D': return Key::kLeft;
        default: return Key::kOther;
      }
    }
    if (pending_.size() >= 2 && pending_[1] != '[' && pending_[1] != 'O') {
      pending_.erase(0, 1);
      return Key::kOther;
    }
    if (read_now && !end_of_input_) return Key::kNone;
    pending_.erase(0, 1);
    return Key::kOther;
  }
  pending_.erase(0, 1);
  switch (c) {
    case 'w': case 'W': return Key::kUp;
    case 's': case 'S': return Key::kDown;
    case 'a': case 'A': return Key::kLeft;
    case 'd': case 'D': return Key::kRight;
    case ' ': return Key::kSpace;
    case '\n': case '\r': return Key::kEnter;
    case 'q': case 'Q': case 0x03: case 0x04: return Key::kQuit;
    default: return Key::kOther;
  }
}

// --- Plant ---------------------------------------------------------------------

void SimulatedPlant::AdvancePeriod(const Setpoints& next, double period) {
  if (car_.profile().ideal_actuators) {
    car_.SetIdealTargets(next.drive_position / wheel_radius_, next.steer - believed_steer0_);
  }
  car_.Advance(period);
}

// --- Runtime -------------------------------------------------------------------

const char* ToString(ClockMode clock) {
  return clock == ClockMode::kSimulated ? "simulated time" : "wall clock";
}

void RuntimeOptions::Validate() const {
  auto positive = [](double v, const char* field, const char* hint) {
    if (std::isfinite(v) && v > 0) return;
    std::ostringstream m;
    m << "runtime: " << field << " = " << v << " must be finite and > 0; " << hint;
    throw Error(m.str());
  };
  positive(steer_limit, "steer_limit", "give the steering hard stops in rad (15 deg = 0.2618)");
  positive(stop_deceleration, "stop_deceleration", "give the controlled stop's deceleration in m/s^2 (e.g. 0.25)");
  positive(key_poll_interval, "key_poll_interval", "give the key polling interval in s (e.g. 0.02)");
  if (!(std::isfinite(stop_hold) && stop_hold >= 0)) {
    std::ostringstream m;
    m << "runtime: stop_hold = " << stop_hold << " must be finite and >= 0 s";
    throw Error(m.str());
  }
  monitor.Validate();
}

std::string FormatRuntimeReport(const RuntimeReport& r, double period) {
  std::ostringstream m;
  m.setf(std::ios::fixed);
  m.precision(0);
  m << "runtime (" << ToString(r.clock) << "): " << r.ticks << " ticks of " << period * 1e3 << " ms";
  if (r.clock == ClockMode::kWallClock) {
    m << ", jitter median " << r.jitter_median * 1e6 << " us, p99 " << r.jitter_p99 * 1e6 << " us, worst "
      << r.jitter_max * 1e6 << " us, " << r.deadline_misses << " deadline misses, longest tick "
      << r.work_max * 1e6 << " us" << (r.realtime_priority ? ", SCHED_FIFO" : ", normal priority");
  }
  if (r.stop != StopReason::kNone) {
    m.precision(3);
    m << "; " << ToString(r.stop) << " at t = " << r.stop_time << " s from " << r.stop_speed << " m/s";
    if (!r.fault_message.empty()) m << " (" << r.fault_message << ")";
  }
  return m.str();
}

namespace {

using Nanoseconds = std::int64_t;

Nanoseconds MonotonicNow() {
  struct timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanoseconds>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void SleepUntil(Nanoseconds deadline) {
  struct timespec ts;
  ts.tv_sec = static_cast<time_t>(deadline / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline % 1'000'000'000);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// The lower level's side of the loop, the same for both clocks: one call per
// tick. Allocates nothing (beyond what the plant and the lower level do).
class LowerLoop {
 public:
  LowerLoop(LowerLevel& lower, RuntimePlant& plant, SharedState& shared, const Setpoints& initial,
            const std::function<void(const TickRecord&)>& observer, std::int64_t max_ticks,
            const RuntimeOptions& options, int state_dim, double upper_interval, RuntimeReport* report)
      : lower_(lower), plant_(plant), shared_(shared), observer_(observer), options_(options),
        monitor_(options.monitor, lower.config(), upper_interval),
        report_(*report), setpoints_(initial), max_ticks_(max_ticks), state_dim_(state_dim),
        period_(lower.config().period),
        hold_ticks_(static_cast<std::int64_t>(std::ceil(options.stop_hold / period_ - 1e-9))) {}

  // Runs tick k at time k * period; false when the run is over after it.
  bool Tick(std::int64_t k) {
    const double t = static_cast<double>(k) * period_;
    const StopReason reason = shared_.stop_reason();
    bool new_command = false;
    if (reason == StopReason::kNone) {
      new_command = ApplyLatestCommand();
    } else {
      if (reason == StopReason::kFault) lower_.set_drive_open_loop(true);
      Decelerate(reason, t, k);
    }
    const EncoderCounts counts = plant_.ReadEncoders();
    const MotorCommand command = lower_.Tick(counts, setpoints_);
    if (!stopping_ && monitor_.Check(t, setpoints_, lower_.drive_position(), lower_.estimate()[StateIndex::kSteer],
                                     new_command) != DetectedFault::kNone) {
      shared_.RequestStop(StopReason::kFault);  // from the next tick on (unless another stop came first)
    }
    plant_.WriteMotors(command);
    Publish(k, t, command);
    if (observer_) {
      TickRecord record;
      record.tick = k;
      record.t = t;
      record.counts = &counts;
      record.command = command;
      record.setpoints = setpoints_;
      record.lower = &lower_;
      record.stopping = stopping_;
      observer_(record);
    }
    // The set points move on at their rates over the next period; the
    // steering set point stays inside the hard stops.
    setpoints_.drive_position += setpoints_.drive_rate * period_;
    setpoints_.steer = std::clamp(setpoints_.steer + setpoints_.steer_rate * period_, -options_.steer_limit,
                                  options_.steer_limit);
    plant_.AdvancePeriod(setpoints_, period_);
    report_.ticks = k + 1;
    if (stopping_) return !(rest_tick_ >= 0 && k - rest_tick_ >= hold_ticks_);
    return k + 1 < max_ticks_;
  }

  const FaultMonitor& monitor() const { return monitor_; }

 private:
  // True when a new command was applied.
  bool ApplyLatestCommand() {
    SetpointPacket packet;
    if (!shared_.TryReceive(&packet)) {
      ++report_.overlapped_reads;  // keep the previous command for this tick
      return false;
    }
    if (packet.serial == applied_serial_) return false;
    applied_serial_ = packet.serial;
    const SetpointCommand& c = packet.command;
    if (c.set_drive_position) setpoints_.drive_position = c.setpoints.drive_position;
    if (c.set_steer) setpoints_.steer = std::clamp(c.setpoints.steer, -options_.steer_limit, options_.steer_limit);
    setpoints_.drive_rate = c.setpoints.drive_rate;
    setpoints_.steer_rate = c.setpoints.steer_rate;
    return true;
  }

  // The controlled stop: whatever the upper level wants, the drive set
  // point's rate goes to zero at the bounded deceleration and the steering
  // set point is held.
  void Decelerate(StopReason reason, double t, std::int64_t k) {
    if (!stopping_) {
      stopping_ = true;
      report_.stop = reason;
      report_.stop_time = t;
      report_.stop_speed = setpoints_.drive_rate;
    }
    setpoints_.steer_rate = 0.0;
    const double dv = options_.stop_deceleration * period_;
    const double v = setpoints_.drive_rate;
    setpoints_.drive_rate = std::abs(v) <= dv ? 0.0 : v - std::copysign(dv, v);
    if (setpoints_.drive_rate == 0.0 && rest_tick_ < 0) rest_tick_ = k;
  }

  void Publish(std::int64_t k, double t, const MotorCommand& command) {
    LowerSnapshot s;
    s.tick = k;
    s.t = t;
    s.state_dim = state_dim_;
    const Eigen::VectorXd& x = lower_.estimate();
    for (int i = 0; i < state_dim_; ++i) s.estimate[i] = x[i];
    s.drive_position = lower_.drive_position();
    s.setpoints = setpoints_;
    s.command = command;
    s.stopping = stopping_;
    s.at_rest = rest_tick_ >= 0;
    shared_.Publish(s);
  }

  LowerLevel& lower_;
  RuntimePlant& plant_;
  SharedState& shared_;
  const std::function<void(const TickRecord&)>& observer_;
  const RuntimeOptions& options_;
  FaultMonitor monitor_;
  RuntimeReport& report_;
  Setpoints setpoints_;
  std::int64_t max_ticks_;
  int state_dim_;
  double period_;
  std::int64_t hold_ticks_;
  std::uint64_t applied_serial_ = 0;
  bool stopping_ = false;
  std::int64_t rest_tick_ = -1;
};

// Lateness histogram: 1 us bins up to 100 ms, then one overflow bin.
class JitterHistogram {
 public:
  static constexpr int kBins = 100'000;
  JitterHistogram() : counts_(kBins + 1, 0) {}
  void Add(Nanoseconds late) {
    const Nanoseconds us = std::max<Nanoseconds>(0, late) / 1000;
    ++counts_[static_cast<std::size_t>(std::min<Nanoseconds>(us, kBins))];
    ++total_;
  }
  // The q-quantile, s (the upper edge of its 1 us bin).
  double Quantile(double q) const {
    if (total_ == 0) return 0.0;
    const std::int64_t rank = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(total_)));
    std::int64_t seen = 0;
    for (int b = 0; b <= kBins; ++b) {
      seen += counts_[static_cast<std::size_t>(b)];
      if (seen >= std::max<std::int64_t>(rank, 1)) return (b + 1) * 1e-6;
    }
    return kBins * 1e-6;
  }

 private:
  std::vector<std::int64_t> counts_;
  std::int64_t total_ = 0;
};

void RequireIntervalMultiple(double interval, double period) {
  const double ratio = interval / period;
  if (std::isfinite(ratio) && interval > 0 && std::abs(ratio - std::round(ratio)) < 1e-6 && ratio >= 0.5) return;
  std::ostringstream m;
  m << "runtime: the upper level's interval " << interval << " s must be a positive multiple of the lower "
    << "level's period " << period << " s";
  throw Error(m.str());
}

// The monitor's account, once the lower level has finished (it allocates).
void ReportFault(const FaultMonitor& monitor, RuntimeReport* report) {
  report->worst_drive_ratio = monitor.worst_drive_ratio();
  report->worst_steer_ratio = monitor.worst_steer_ratio();
  report->fault = monitor.fault();
  if (monitor.fault() == DetectedFault::kNone) return;
  report->fault_time = monitor.fault_time();
  std::ostringstream m;
  m.precision(4);
  switch (monitor.fault()) {
    case DetectedFault::kDriveDeviation:
      m << "drive: measured travel " << monitor.fault_value() * 1e3 << " mm from its set point, beyond the bound "
        << monitor.fault_bound() * 1e3 << " mm (encoder or drive motor fault)";
      break;
    case DetectedFault::kSteerDeviation:
      m << "steering: measured angle " << monitor.fault_value() * 180 / M_PI << " deg from its set point, beyond "
        << "the bound " << monitor.fault_bound() * 180 / M_PI << " deg (steering servo or encoder fault)";
      break;
    case DetectedFault::kSetpointTimeout:
      m << "watchdog: no set point from the upper level for " << monitor.fault_value() << " s (timeout "
        << monitor.fault_bound() << " s)";
      break;
    case DetectedFault::kNone: break;
  }
  report->fault_message = m.str();
}

void RunSimulated(LowerLoop& loop, const UpperLevel& upper, SharedState& shared, const RuntimeOptions& options,
                  double period, RuntimeReport* report) {
  const std::int64_t every = std::lround(upper.interval / period);
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * period;
    if (options.estop_keys && !options.estop_keys->exhausted() && options.estop_keys->Poll(t) != Key::kNone) {
      shared.RequestStop(StopReason::kEmergency);
    }
    if (k % every == 0 && upper.update && shared.stop_reason() == StopReason::kNone) {
      upper.update(t, shared.Latest(), shared);
      ++report->upper_updates;
    }
    if (!loop.Tick(k)) break;
  }
}

}  // namespace

RuntimeReport RunRuntime(LowerLevel& lower, RuntimePlant& plant, const Setpoints& initial, const UpperLevel& upper,
                         const std::function<void(const TickRecord&)>& observer, std::int64_t max_ticks,
                         const RuntimeOptions& options) {
  options.Validate();
  const double period = lower.config().period;
  RequireIntervalMultiple(upper.interval, period);
  Require(max_ticks >= 1, "runtime: max_ticks must be >= 1");
  const int n = static_cast<int>(lower.estimate().size());
  if (n > kMaxRuntimeStateDim) {
    throw Error("runtime: the state has " + std::to_string(n) + " components; the shared snapshot holds at most " +
                std::to_string(kMaxRuntimeStateDim) + " (raise kMaxRuntimeStateDim)");
  }
  LowerSnapshot first;
  first.state_dim = n;
  for (int i = 0; i < n; ++i) first.estimate[i] = lower.estimate()[i];
  first.drive_position = lower.drive_position();
  first.setpoints = initial;
  SharedState shared(first);

  RuntimeReport report;
  report.clock = options.clock;
  LowerLoop loop(lower, plant, shared, initial, observer, max_ticks, options, n, upper.interval, &report);
  if (options.clock == ClockMode::kSimulated) {
    RunSimulated(loop, upper, shared, options, period, &report);
    report.duration = static_cast<double>(report.ticks) * period;
    ReportFault(loop.monitor(), &report);
    return report;
  }

  // Wall clock. The lower level's thread owns the loop, the plant and the
  // report's lower-level fields until it is joined.
  std::unique_ptr<TerminalKeys> stdin_keys;
  KeySource* keys = options.estop_keys;
  if (!keys && options.watch_stdin) {
    stdin_keys = std::make_unique<TerminalKeys>(STDIN_FILENO);
    keys = stdin_keys.get();
  }
  const Nanoseconds period_ns = std::llround(period * 1e9);
  const Nanoseconds start = MonotonicNow() + 2'000'000;  // 2 ms for the thread to start
  JitterHistogram histogram;
  std::atomic<bool> done{false};
  std::exception_ptr failure;
  Nanoseconds worst_late = 0, worst_work = 0;
  std::int64_t misses = 0;
  std::thread lower_thread([&]() {
    try {
      for (std::int64_t k = 0;; ++k) {
        const Nanoseconds deadline = start + k * period_ns;
        SleepUntil(deadline);
        const Nanoseconds began = MonotonicNow();
        const bool more = loop.Tick(k);
        const Nanoseconds ended = MonotonicNow();
        histogram.Add(began - deadline);
        worst_late = std::max(worst_late, began - deadline);
        worst_work = std::max(worst_work, ended - began);
        if (ended > deadline + period_ns) ++misses;
        if (!more) break;
      }
    } catch (...) {
      failure = std::current_exception();
    }
    done.store(true, std::memory_order_release);
  });
  if (options.realtime_priority) {
    struct sched_param param {};
    param.sched_priority = std::max(1, sched_get_priority_max(SCHED_FIFO) - 10);
    report.realtime_priority = pthread_setschedparam(lower_thread.native_handle(), SCHED_FIFO, &param) == 0;
  }
  // The main routine: the upper level at its interval and the e-stop watch.
  const Nanoseconds interval_ns = std::llround(upper.interval * 1e9);
  const Nanoseconds poll_ns = std::llround(options.key_poll_interval * 1e9);
  std::int64_t updates = 0;
  Nanoseconds next_update = start, next_poll = start;
  try {
    while (!done.load(std::memory_order_acquire)) {
      const bool watching = keys && !keys->exhausted();
      SleepUntil(watching ? std::min(next_update, next_poll) : next_update);
      if (done.load(std::memory_order_acquire)) break;
      const Nanoseconds now = MonotonicNow();
      if (watching && now >= next_poll) {
        while (next_poll <= now) next_poll += poll_ns;
        if (keys->Poll(static_cast<double>(now - start) * 1e-9) != Key::kNone) {
          shared.RequestStop(StopReason::kEmergency);
        }
      }
      if (now >= next_update) {
        const double t = static_cast<double>(next_update - start) * 1e-9;
        next_update += interval_ns;
        if (upper.update && shared.stop_reason() == StopReason::kNone) {
          upper.update(t, shared.Latest(), shared);
          ++updates;
        }
      }
    }
  } catch (...) {
    shared.RequestStop(StopReason::kEmergency);  // the upper level failed: stop the car, then rethrow
    lower_thread.join();
    throw;
  }
  lower_thread.join();
  if (failure) std::rethrow_exception(failure);
  report.upper_updates = updates;
  report.duration = static_cast<double>(report.ticks) * period;
  report.deadline_misses = misses;
  report.jitter_median = histogram.Quantile(0.5);
  report.jitter_p99 = histogram.Quantile(0.99);
  report.jitter_max = static_cast<double>(worst_late) * 1e-9;
  report.work_max = static_cast<double>(worst_work) * 1e-9;
  ReportFault(loop.monitor(), &report);
  return report;
}

}  // namespace cartrailer
