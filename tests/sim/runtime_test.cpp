// The runtime: the shared state never tears, the lower level runs exactly
// every 5 ms of simulated time with the upper level lock-stepped at its
// interval, the controlled stop decelerates at its bounded rate whatever the
// upper level asks, an e-stop in the middle of an autonomous run stops the
// car within the distance that deceleration allows, the key sources decode
// and end, and a short wall-clock run reports its jitter.
#include "cartrailer/sim/runtime.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <thread>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::runtime_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;
using test_support::kInch;

struct Payload {
  std::int64_t a = 0, b = 0, c = 0, d = 0, e = 0;
};

TEST(SeqLock, AReaderNeverSeesAHalfWrittenValueWhileAWriterRuns) {
  SeqLock<Payload> lock;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    for (std::int64_t i = 1; i <= 200000; ++i) lock.Write(Payload{i, i, i, i, i});
    stop = true;
  });
  std::int64_t reads = 0, torn = 0, last = 0, backwards = 0;
  while (!stop) {
    const Payload p = lock.Read();
    ++reads;
    if (p.a != p.b || p.a != p.c || p.a != p.d || p.a != p.e) ++torn;
    if (p.a < last) ++backwards;
    last = p.a;
  }
  writer.join();
  EXPECT_EQ(torn, 0) << "of " << reads << " reads";
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(lock.Read().a, 200000);
}

// The car alone at the origin on the simulator, with its lower level.
struct Rig {
  Vehicle vehicle = Catmobile(0);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  SimulatedCatmobile car;
  LowerLevel lower;
  SimulatedPlant plant;
  explicit Rig(const SimProfile& profile)
      : car(vehicle, profile, LowerLevelConfig{}.encoders, x0, 1),
        lower(vehicle, LowerLevelConfig{}, x0, car.ReadEncoders()),
        plant(car, LowerLevelConfig{}.encoders.wheel_radius, 0.0) {}
};

TEST(Runtime, InSimulatedTimeTheLowerLevelRunsExactlyEveryFiveMillisecondsAndTheUpperLevelAtItsInterval) {
  Rig rig(RealisticProfile());
  std::vector<double> tick_times, truth_times;
  std::vector<std::int64_t> ticks;
  std::vector<std::pair<double, std::int64_t>> updates;  // (t, the snapshot's tick)
  UpperLevel upper;
  upper.interval = 0.02;
  upper.update = [&](double t, const LowerSnapshot& latest, SharedState& shared) {
    updates.emplace_back(t, latest.tick);
    SetpointCommand c;
    c.setpoints.drive_rate = 2 * kInch;
    shared.Send(c);
  };
  auto observe = [&](const TickRecord& r) {
    ticks.push_back(r.tick);
    tick_times.push_back(r.t);
    truth_times.push_back(rig.car.truth().time);
  };
  RuntimeOptions options;
  const RuntimeReport report = RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, observe, 400, options);
  ASSERT_EQ(report.ticks, 400);
  ASSERT_EQ(ticks.size(), 400u);
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    EXPECT_EQ(ticks[k], static_cast<std::int64_t>(k));
    // The simulator's own clock (advanced in its truth steps) agrees: the
    // k-th tick reads the hardware at exactly k * 5 ms.
    EXPECT_NEAR(truth_times[k], 0.005 * static_cast<double>(k), 1e-12 * static_cast<double>(k + 1));
    EXPECT_DOUBLE_EQ(tick_times[k], 0.005 * static_cast<double>(k));
  }
  ASSERT_EQ(updates.size(), 100u);  // every 4th tick
  for (std::size_t j = 0; j < updates.size(); ++j) {
    EXPECT_NEAR(updates[j].first, 0.02 * static_cast<double>(j), 1e-12);
    // Lock-stepped: the upper level sees the tick just before its own.
    EXPECT_EQ(updates[j].second, static_cast<std::int64_t>(4 * j) - 1);
  }
  EXPECT_EQ(report.upper_updates, 100);
  EXPECT_EQ(report.deadline_misses, 0);
  EXPECT_EQ(report.stop, StopReason::kNone);
  EXPECT_NEAR(report.duration, 2.0, 1e-12);
  // The drive set point ramped at 2 in/s for 2 s: the car moved about 4 in.
  EXPECT_NEAR(rig.car.truth().x[StateIndex::kX], 4 * kInch, 0.3 * kInch);
}

TEST(Runtime, TheControlledStopDeceleratesAtItsBoundedRateWhateverTheUpperLevelSends) {
  Rig rig(NominalProfile());
  RuntimeOptions options;
  options.stop_deceleration = 0.2;
  options.stop_hold = 0.1;
  std::vector<double> rates;
  std::vector<bool> stopping;
  UpperLevel upper;
  upper.interval = 0.005;
  upper.update = [&](double t, const LowerSnapshot&, SharedState& shared) {
    SetpointCommand c;
    c.setpoints.drive_rate = 0.1;  // keeps asking for full speed
    shared.Send(c);
    if (t >= 0.5 - 1e-9) shared.RequestStop(StopReason::kEmergency);
  };
  auto observe = [&](const TickRecord& r) {
    rates.push_back(r.setpoints.drive_rate);
    stopping.push_back(r.stopping);
  };
  const RuntimeReport report = RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, observe, 100000, options);
  EXPECT_EQ(report.stop, StopReason::kEmergency);
  EXPECT_NEAR(report.stop_time, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(report.stop_speed, 0.1);
  // 0.1 m/s at 0.2 m/s^2: 0.5 s = 100 ticks of 1 mm/s each, then the hold.
  const std::size_t first = 100;
  ASSERT_TRUE(stopping[first]);
  ASSERT_FALSE(stopping[first - 1]);
  for (std::size_t k = first; k < rates.size(); ++k) {
    const double expected = std::max(0.0, 0.1 - 0.2 * 0.005 * static_cast<double>(k - first + 1));
    EXPECT_NEAR(rates[k], expected, 1e-12) << k;
  }
  // It ended by itself: at rest after 100 decelerating ticks (101 when the
  // last 1 mm/s step rounds to a hair above zero), then 0.1 s held.
  EXPECT_NEAR(static_cast<double>(report.ticks), static_cast<double>(first + 99 + 20 + 1), 1.0);
}

// A straight 60 in run of the car at the experiments' speed.
Trajectory StraightTrajectory(const Vehicle& vehicle, double length) {
  const int nodes = 11;
  Eigen::MatrixXd x(4, nodes), u(2, nodes);
  for (int k = 0; k < nodes; ++k) {
    x.col(k) << length * k / (nodes - 1), 0.0, 0.0, 0.0;
    u.col(k) << length, 0.0;
  }
  return GenerateTrajectory(vehicle, x, u, TrajectoryOptions{});
}

// margin: beyond the set point's stopping distance; rest: how still the car
// must be over the last 0.1 s.
void ExpectEmergencyStopWithinBound(const SimProfile& profile, double margin, double rest) {
  const Vehicle vehicle = Catmobile(0);
  const Trajectory trajectory = StraightTrajectory(vehicle, 60 * kInch);
  AutonomousOptions options;
  options.feedforward_only = true;
  ScriptedKeys keys({{6.0, Key::kOther}});  // in the middle of the cruise
  options.runtime.estop_keys = &keys;
  const AutonomousLog log = RunAutonomous(vehicle, trajectory, FiniteHorizonLqrResult{}, profile, options);
  ASSERT_EQ(log.runtime.stop, StopReason::kEmergency);
  ASSERT_NEAR(log.runtime.stop_time, 6.0, 0.006);
  const double v0 = log.runtime.stop_speed;
  EXPECT_GT(v0, 5 * kInch);  // it was cruising
  int r0 = 0;
  while (log.t[r0] < log.runtime.stop_time - 1e-9) ++r0;
  const int last = log.rows() - 1;
  const double after = log.x_true(StateIndex::kX, last) - log.x_true(StateIndex::kX, r0);
  // Kinematics: from v0 at a the set point travels v0^2 / (2 a) (plus one
  // period at v0, the tick the stop is noticed).
  const double a = options.runtime.stop_deceleration;
  const double bound = v0 * v0 / (2 * a) + v0 * 0.005;
  std::printf("%s: e-stop at %.3f s from %.2f in/s: stopped in %.3f in (set-point bound %.3f in), %.2f s\n",
              profile.name.c_str(), log.runtime.stop_time, v0 / kInch, after / kInch, bound / kInch,
              log.t[last] - log.t[r0]);
  EXPECT_LT(after, bound + margin);
  EXPECT_GT(after, 0.5 * v0 * v0 / (2 * a));  // a controlled stop, not a wall
  // At rest at the end, far short of the planned end of the run.
  EXPECT_NEAR(log.x_true(StateIndex::kX, last), log.x_true(StateIndex::kX, last - 20), rest);
  EXPECT_LT(log.x_true(StateIndex::kX, last), 50 * kInch);
  EXPECT_LT(log.t[last], trajectory.duration);
}

TEST(EmergencyStop, InTheMiddleOfAnAutonomousRunStopsTheIdealCarWithinTheDecelerationDistance) {
  ExpectEmergencyStopWithinBound(NominalProfile(), 0.02 * kInch, 0.001 * kInch);
}

TEST(EmergencyStop, InTheMiddleOfAnAutonomousRunStopsTheRealisticCarWithinTheDecelerationDistancePlusItsLag) {
  // Backlash, slip and the drive loop's lag: a quarter inch on top, and the
  // loop still settling back onto the set point at the end of the hold.
  ExpectEmergencyStopWithinBound(RealisticProfile(), 0.25 * kInch, 0.05 * kInch);
}

TEST(KeyScript, ParsesTimedKeysAndRejectsBadTokensNamingTheSyntax) {
  const std::vector<ScriptedKey> keys = ParseKeyScript("0.5:w, 1:up 1.5:a 2:space 3.25:q");
  ASSERT_EQ(keys.size(), 5u);
  EXPECT_EQ(keys[0].key, Key::kUp);
  EXPECT_EQ(keys[1].key, Key::kUp);
  EXPECT_EQ(keys[2].key, Key::kLeft);
  EXPECT_EQ(keys[3].key, Key::kSpace);
  EXPECT_EQ(keys[4].key, Key::kQuit);
  EXPECT_DOUBLE_EQ(keys[4].time, 3.25);
  for (const char* bad : {"w", "1:x", "a:w", "2:w 1:w", "-1:w", "1.5s:w"}) {
    try {
      ParseKeyScript(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("script"), std::string::npos) << e.what();
    }
  }
  ScriptedKeys source(keys);
  EXPECT_EQ(source.Poll(0.4), Key::kNone);
  EXPECT_EQ(source.Poll(1.2), Key::kUp);
  EXPECT_EQ(source.Poll(1.2), Key::kUp);
  EXPECT_EQ(source.Poll(1.2), Key::kNone);
}

TEST(TerminalKeys, DecodesWasdArrowsAndControlKeysFromAPipeAndIsExhaustedAtEndOfFile) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string typed = "wasd\x1b[A\x1b[B\x1b[C\x1b[D q\nx\x03";
  ASSERT_EQ(::write(fds[1], typed.data(), typed.size()), static_cast<ssize_t>(typed.size()));
  ::close(fds[1]);
  TerminalKeys keys(fds[0]);
  EXPECT_FALSE(keys.is_terminal());
  std::vector<Key> got;
  for (int i = 0; i < 40 && !keys.exhausted(); ++i) {
    const Key k = keys.Poll(0.0);
    if (k != Key::kNone) got.push_back(k);
  }
  const std::vector<Key> expected{Key::kUp,    Key::kLeft,  Key::kDown, Key::kRight, Key::kUp,
                                  Key::kDown,  Key::kRight, Key::kLeft, Key::kSpace, Key::kQuit,
                                  Key::kEnter, Key::kOther, Key::kQuit};
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(keys.exhausted());
  ::close(fds[0]);
}

TEST(Runtime, AShortWallClockRunRunsEveryTickAndReportsItsJitter) {
  Rig rig(RealisticProfile());
  RuntimeOptions options;
  options.clock = ClockMode::kWallClock;
  options.watch_stdin = false;
  UpperLevel upper;
  upper.interval = 0.02;
  std::atomic<int> calls{0};
  upper.update = [&](double, const LowerSnapshot&, SharedState& shared) {
    ++calls;
    SetpointCommand c;
    c.setpoints.drive_rate = 2 * kInch;
    shared.Send(c);
  };
  std::int64_t expected_tick = 0, out_of_order = 0;
  auto observe = [&](const TickRecord& r) {
    if (r.tick != expected_tick++) ++out_of_order;
  };
  const RuntimeReport report = RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, observe, 100, options);
  std::printf("%s\n", FormatRuntimeReport(report, 0.005).c_str());
  EXPECT_EQ(report.clock, ClockMode::kWallClock);
  EXPECT_EQ(report.ticks, 100);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_GE(calls.load(), 1);
  EXPECT_EQ(report.upper_updates, calls.load());
  // Consistency of the statistics (no timing is asserted).
  EXPECT_GE(report.jitter_median, 0.0);
  EXPECT_LE(report.jitter_median, report.jitter_p99);
  EXPECT_LE(report.jitter_p99, report.jitter_max + 1e-6);
  EXPECT_GE(report.deadline_misses, 0);
  EXPECT_LE(report.deadline_misses, report.ticks);
  // The set points got through: the car moved forward.
  EXPECT_GT(rig.car.truth().x[StateIndex::kX], 0.5 * kInch);
}

TEST(Runtime, InWallClockTimeAWatchedKeyTriggersTheStopAndTheRunEndsByItself) {
  Rig rig(NominalProfile());
  RuntimeOptions options;
  options.clock = ClockMode::kWallClock;
  options.stop_hold = 0.05;
  ScriptedKeys keys({{0.1, Key::kEnter}});
  options.estop_keys = &keys;
  UpperLevel upper;
  upper.interval = 0.01;
  upper.update = [](double, const LowerSnapshot&, SharedState& shared) {
    SetpointCommand c;
    c.setpoints.drive_rate = 0.02;
    shared.Send(c);
  };
  const RuntimeReport report = RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, {}, 100000, options);
  EXPECT_EQ(report.stop, StopReason::kEmergency);
  EXPECT_GT(report.stop_time, 0.09);
  // 0.02 m/s at 0.25 m/s^2 stops in 0.08 s; with the hold the run is far
  // shorter than its 500 s limit.
  EXPECT_LT(report.duration, 2.0);
}

TEST(Runtime, RejectsAnUpperIntervalThatIsNotAMultipleOfThePeriodNamingBoth) {
  Rig rig(NominalProfile());
  UpperLevel upper;
  upper.interval = 0.0075;
  try {
    RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, {}, 10, RuntimeOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("0.0075"), std::string::npos) << e.what();
  }
  RuntimeOptions bad;
  bad.stop_deceleration = 0;
  upper.interval = 0.005;
  EXPECT_THROW(RunRuntime(rig.lower, rig.plant, Setpoints{}, upper, {}, 10, bad), Error);
}

}  // namespace
}  // namespace cartrailer::runtime_test
