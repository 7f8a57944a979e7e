#pragma once
// The run-time structure of the CATmobile's operating software (paper
// III-B): an interrupt routine every 5 ms (the lower level: read the
// encoders, dead reckoning, the two PID loops, write the motors) and a main
// routine (the upper level of the mode: tracking controller, teleoperation or
// a test pattern) that sends set points to it through shared memory, reads
// the configuration back the same way, and watches standard input for an
// emergency stop. The design is in ../../docs/runtime.md.
//
// One loop, two clocks:
// - ClockMode::kSimulated: single-threaded and lock-stepped. Tick k runs at
//   exactly k * period of simulated time, the upper level runs before the
//   ticks that fall on its interval, and the simulator is advanced by exactly
//   one period after each tick. Deterministic; what the tests use.
// - ClockMode::kWallClock: the lower level runs on its own thread against
//   absolute deadlines (clock_nanosleep on CLOCK_MONOTONIC, TIMER_ABSTIME),
//   the upper level on the calling thread at its own interval; they share
//   only lock-free state (SeqLock, atomics). The simulator, standing in for
//   the hardware, is advanced by the lower-level thread after each tick.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <termios.h>
#include <thread>
#include <type_traits>
#include <vector>

#include "cartrailer/sim/catmobile.h"
#include "cartrailer/sim/fault_monitor.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/sim/vehicle_interface.h"

namespace cartrailer {

// Everything shared between the two levels is built on these; a lock (or a
// libatomic fallback) would let the upper level block the interrupt routine.
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "the seqlock needs lock-free 64-bit atomics");
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag needs a lock-free int");

// A single-writer, multi-reader sequence lock over a trivially copyable T.
// The writer never waits (wait-free); a reader retries only while a write is
// in progress. The payload is stored as relaxed atomic words, so concurrent
// access is free of data races in the C++ memory model (and under TSan); the
// sequence counter's release/acquire fences order the words (H.-J. Boehm,
// "Can seqlocks get along with programming language memory models?", 2012).
template <typename T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>, "SeqLock holds trivially copyable values only");
  static_assert(std::is_default_constructible_v<T>, "SeqLock values must be default constructible");
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  explicit SeqLock(const T& initial = T{}) { Write(initial); }
  SeqLock(const SeqLock&) = delete;
  SeqLock& operator=(const SeqLock&) = delete;

  // One writer at a time (the caller guarantees it).
  void Write(const T& value) {
    std::array<std::uint64_t, kWords> buffer{};
    std::memcpy(buffer.data(), &value, sizeof(T));
    const std::uint64_t s = sequence_.load(std::memory_order_relaxed);
    sequence_.store(s + 1, std::memory_order_relaxed);  // odd: write in progress
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(buffer[i], std::memory_order_relaxed);
    sequence_.store(s + 2, std::memory_order_release);
  }

  // One attempt: false (and *out untouched) when a write overlapped it.
  bool TryRead(T* out) const {
    const std::uint64_t s0 = sequence_.load(std::memory_order_acquire);
    if (s0 & 1u) return false;
    std::array<std::uint64_t, kWords> buffer;
    for (std::size_t i = 0; i < kWords; ++i) buffer[i] = words_[i].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) != s0) return false;
    std::memcpy(static_cast<void*>(out), buffer.data(), sizeof(T));
    return true;
  }

  // Retries until a consistent value is read (for the upper level, which may
  // wait; the lower level uses TryRead and keeps its last value instead).
  T Read() const {
    T value;
    while (!TryRead(&value)) std::this_thread::yield();
    return value;
  }

 private:
  std::atomic<std::uint64_t> sequence_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

// The largest state the shared snapshot carries: the car and 6 trailers.
inline constexpr int kMaxRuntimeStateDim = 10;

// Set points from the upper level. The lower level keeps its own position
// set points and moves them at the rates every period (as the paper's main
// routine ramps them between trajectory set points); a command replaces the
// rates, and replaces a position only when its flag is set (a step).
struct SetpointCommand {
  Setpoints setpoints;
  bool set_drive_position = false;  // setpoints.drive_position replaces the current one
  bool set_steer = false;           // setpoints.steer replaces the current one
};

// What the lower level publishes after every tick.
struct LowerSnapshot {
  std::int64_t tick = -1;  // the last period run; -1 before the first
  double t = 0.0;          // its scheduled time, s since the start of the run
  int state_dim = 0;
  // Dead-reckoning estimate after that tick (the first state_dim entries),
  // SI, named by StateIndex.
  std::array<double, kMaxRuntimeStateDim> estimate{};
  double drive_position = 0.0;  // measured rear-wheel travel since start, m
  Setpoints setpoints;          // the set points of that tick
  MotorCommand command;         // the duty cycles written
  bool stopping = false;        // a controlled stop is under way (or done)
  bool at_rest = false;         // ... and its drive set point has come to rest

  double steer() const { return estimate[StateIndex::kSteer]; }
  // Copies the estimate into *x (resized only when its size is wrong).
  void CopyEstimate(Eigen::VectorXd* x) const;
};

// Why a run stopped early. Both bring the car to a controlled stop: the drive
// set point decelerates at RuntimeOptions::stop_deceleration, the steering
// is held, and the run ends stop_hold after the drive set point is at rest.
enum class StopReason : int {
  kNone = 0,
  kEmergency = 1,  // the e-stop (a key on the watched input, or an upper level)
  kQuit = 2,       // the upper level asked to end the run (teleop 'q')
  kFault = 3,      // the lower level's fault monitor (RuntimeOptions::monitor) tripped
};
const char* ToString(StopReason reason);

// A command as shared: with its serial number (1, 2, ... per Send; 0 before
// the first), so that the lower level applies each command once.
struct SetpointPacket {
  SetpointCommand command;
  std::uint64_t serial = 0;
};

// The shared memory between the two levels: lock-free in both directions.
class SharedState {
 public:
  explicit SharedState(const LowerSnapshot& initial) : snapshot_(initial) {}

  // Upper level (one thread): sends a command; the lower level applies it at
  // its next tick.
  void Send(const SetpointCommand& command);
  // Upper level: the lower level's latest snapshot.
  LowerSnapshot Latest() const { return snapshot_.Read(); }
  // Any thread: requests a controlled stop; the first reason wins.
  void RequestStop(StopReason reason);
  StopReason stop_reason() const { return static_cast<StopReason>(stop_.load(std::memory_order_acquire)); }

  // Lower level: the latest command and its serial number. False when a
  // write was in progress.
  bool TryReceive(SetpointPacket* packet) const { return commands_.TryRead(packet); }
  void Publish(const LowerSnapshot& snapshot) { snapshot_.Write(snapshot); }

 private:
  SeqLock<SetpointPacket> commands_;
  SeqLock<LowerSnapshot> snapshot_;
  std::uint64_t next_serial_ = 1;  // touched by the single writer only
  std::atomic<int> stop_{0};
};

// --- Input: keys from a terminal or from a script ---------------------------

enum class Key { kNone, kUp, kDown, kLeft, kRight, kSpace, kEnter, kQuit, kOther };
// "up", "down", "left", "right", "space", "enter", "q", "other", "none".
const char* ToString(Key key);

// Where key presses come from. Polled by the upper level (teleoperation) or
// by the e-stop watcher; never blocks.
class KeySource {
 public:
  virtual ~KeySource() = default;
  // The next key pressed at or before t (s since the start of the run), or
  // Key::kNone when there is none (yet).
  virtual Key Poll(double t) = 0;
  // True once no key can ever come again (end of input): stop polling.
  virtual bool exhausted() const = 0;
};

struct ScriptedKey {
  double time = 0.0;  // s since the start of the run, >= 0
  Key key = Key::kNone;
};

// A key sequence with timings, for tests and demos. Never exhausted: after
// its last key the set points stay as they are.
class ScriptedKeys final : public KeySource {
 public:
  // events: times >= 0 and non-decreasing (Error otherwise).
  explicit ScriptedKeys(std::vector<ScriptedKey> events);
  Key Poll(double t) override;
  bool exhausted() const override { return false; }

 private:
  std::vector<ScriptedKey> events_;
  std::size_t next_ = 0;
};

// Parses "TIME:KEY TIME:KEY ..." (separated by spaces or commas; TIME in s;
// KEY one of w a s d up down left right space enter q). Throws Error naming
// the token and the accepted syntax.
std::vector<ScriptedKey> ParseKeyScript(const std::string& script);

// Keys from a file descriptor (standard input by default). When it is a
// terminal it is put in raw mode (no echo, no line buffering, Ctrl-C read as
// a key) for the object's lifetime and restored by the destructor. Decodes
// WASD and the arrow keys' escape sequences; space, Enter; q, Ctrl-C and
// Ctrl-D quit. End of file (a closed pipe, /dev/null) makes it exhausted.
class TerminalKeys final : public KeySource {
 public:
  explicit TerminalKeys(int fd = 0);
  ~TerminalKeys() override;
  TerminalKeys(const TerminalKeys&) = delete;
  TerminalKeys& operator=(const TerminalKeys&) = delete;
  Key Poll(double t) override;
  bool exhausted() const override { return end_of_input_ && pending_.empty(); }
  bool is_terminal() const { return raw_; }

 private:
  int fd_;
  bool raw_ = false;
  struct termios saved_ {};
  std::string pending_;
  bool end_of_input_ = false;
};

// --- The runtime --------------------------------------------------------------

// What the runtime drives: the hardware's two calls, plus what happens between
// two ticks. Real hardware runs on its own; the simulator has to be advanced.
class RuntimePlant : public VehicleInterface {
 public:
  // Called on the lower level's thread after every tick with the set points
  // of the next period.
  virtual void AdvancePeriod(const Setpoints& next, double period) = 0;
  // The simulator behind the plant, when there is one (its truth is what
  // the modes log as x_true); null for real hardware, which has no truth.
  virtual const SimulatedCatmobile* simulator() const { return nullptr; }
};

// The simulated CATmobile as the runtime's hardware. With ideal actuators the
// wheel and the steering shaft are moved to the next set points (converted
// with the controller's nominal wheel radius and the steering angle it
// believed at power-up); otherwise the motors follow the PWM.
class SimulatedPlant final : public RuntimePlant {
 public:
  // car: outlives the plant. wheel_radius: the controller's K_drv radius, m.
  // believed_steer0: the steering angle the controller believed at power-up
  // (where the steering encoder reads zero), rad.
  SimulatedPlant(SimulatedCatmobile& car, double wheel_radius, double believed_steer0)
      : car_(car), wheel_radius_(wheel_radius), believed_steer0_(believed_steer0) {}
  EncoderCounts ReadEncoders() override { return car_.ReadEncoders(); }
  void WriteMotors(const MotorCommand& command) override { car_.WriteMotors(command); }
  void AdvancePeriod(const Setpoints& next, double period) override;
  SimulatedCatmobile& car() { return car_; }
  const SimulatedCatmobile* simulator() const override { return &car_; }

 private:
  SimulatedCatmobile& car_;
  double wheel_radius_;
  double believed_steer0_;
};

enum class ClockMode { kSimulated, kWallClock };
const char* ToString(ClockMode clock);

struct RuntimeOptions {
  // Simulated time (deterministic, as fast as it computes) or wall-clock time.
  ClockMode clock = ClockMode::kSimulated;
  // The steering set point is clamped to +-steer_limit, rad. > 0. Default
  // 15 deg, the CATmobile's hard stops.
  double steer_limit = 15.0 * M_PI / 180.0;
  // Controlled stop: the drive set point's rate decays to zero at this
  // deceleration, m/s^2 (> 0; default 0.25 m/s^2, about 10 in/s^2: from
  // the experiments' 6 in/s, 0.6 s and 1.8 in), and the run ends
  // stop_hold s (>= 0, default 0.5 s) after it reached zero.
  double stop_deceleration = 0.25;
  double stop_hold = 0.5;
  // Watched for an e-stop: any key triggers it. Not owned; may be null.
  // Polled before every tick in simulated time, every key_poll_interval s
  // (> 0, default 20 ms) in wall-clock time.
  KeySource* estop_keys = nullptr;
  double key_poll_interval = 0.02;
  // Wall clock only, when estop_keys is null: watch standard input instead
  // (a key when it is a terminal, a line or any byte when it is a pipe;
  // nothing once it is at end of file).
  bool watch_stdin = true;
  // Wall clock only: try SCHED_FIFO for the lower level's thread (needs
  // privileges; the run goes on at normal priority without them).
  bool realtime_priority = true;
  // Fault detection in the lower level (off by default; sim/fault_monitor.h).
  // A fault brings the car to the controlled stop above with
  // StopReason::kFault, the drive loop then open (feedforward only: the
  // measurement may be what failed).
  FaultMonitorOptions monitor;
  void Validate() const;
};

// The upper level of a mode. update runs every `interval` s of the run's time
// (a multiple of the lower level's period, > 0) from t = 0 until a stop is
// requested, with the lower level's latest snapshot; it sends set points
// through `shared` and may request a stop. Runs on the calling thread.
struct UpperLevel {
  double interval = 0.005;
  std::function<void(double t, const LowerSnapshot& latest, SharedState& shared)> update;
};

// What the observer sees after each tick (on the lower level's thread,
// before the plant is advanced: a simulator's truth is still at time t).
struct TickRecord {
  std::int64_t tick = 0;
  double t = 0.0;                       // k * period, s
  const EncoderCounts* counts = nullptr;
  MotorCommand command;
  Setpoints setpoints;                  // in effect during the tick
  const LowerLevel* lower = nullptr;
  bool stopping = false;
};

struct RuntimeReport {
  ClockMode clock = ClockMode::kSimulated;
  std::int64_t ticks = 0;          // lower-level periods run
  std::int64_t upper_updates = 0;  // upper-level calls
  double duration = 0.0;           // ticks * period, s
  StopReason stop = StopReason::kNone;
  double stop_time = std::numeric_limits<double>::quiet_NaN();   // time of the first stopping tick, s
  double stop_speed = std::numeric_limits<double>::quiet_NaN();  // drive set-point rate then, m/s
  // Lower-level reads of the command that overlapped a write (the previous
  // command was kept for that tick).
  std::int64_t overlapped_reads = 0;
  // Wall clock only (zero in simulated time, where every tick starts on its
  // deadline): ticks whose work ended after the next tick's deadline, and
  // the lateness of each tick's start behind its absolute deadline, s
  // (median and 99th percentile to 1 us, worst exact).
  std::int64_t deadline_misses = 0;
  double jitter_median = 0.0;
  double jitter_p99 = 0.0;
  double jitter_max = 0.0;
  double work_max = 0.0;           // longest tick (lower level + plant), s
  bool realtime_priority = false;  // SCHED_FIFO was granted
  // The fault monitor's account (stop == kFault when it tripped): what it
  // detected, when (s), and one line saying why ("" when none).
  DetectedFault fault = DetectedFault::kNone;
  double fault_time = std::numeric_limits<double>::quiet_NaN();
  std::string fault_message;
  // The largest deviation / bound ratios of the run (drive, steering): how
  // close a healthy run came to tripping the monitor (0 when it is off).
  double worst_drive_ratio = 0.0;
  double worst_steer_ratio = 0.0;
};
// One line: "runtime (wall clock): 200 ticks of 5 ms, jitter median 62 us, ...".
std::string FormatRuntimeReport(const RuntimeReport& report, double period);

// Runs the loop: the lower level every lower.config().period against
// `plant`, starting from the position set points `initial`, the upper level
// every upper.interval, the observer (may be empty) after every tick. The run
// ends after max_ticks ticks (>= 1), or, once a stop has been requested,
// when the controlled stop is complete (which may be before or after).
// Exceptions thrown on the lower level's thread are rethrown here.
RuntimeReport RunRuntime(LowerLevel& lower, RuntimePlant& plant, const Setpoints& initial,
                         const UpperLevel& upper, const std::function<void(const TickRecord&)>& observer,
                         std::int64_t max_ticks, const RuntimeOptions& options);

}  // namespace cartrailer
