#include "cartrailer/sim/teleop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {

void TeleopOptions::Validate() const {
  lower.Validate();
  runtime.Validate();
  auto positive = [](double v, const char* field, const char* hint) {
    if (std::isfinite(v) && v > 0) return;
    std::ostringstream m;
    m << "teleop: " << field << " = " << v << " must be finite and > 0; " << hint;
    throw Error(m.str());
  };
  positive(speed_step, "speed_step", "give the speed change per key press in m/s");
  positive(max_speed, "max_speed", "give the speed bound in m/s");
  positive(acceleration, "acceleration", "give the speed slew rate in m/s^2");
  positive(steer_step, "steer_step", "give the steering change per key press in rad");
  positive(max_steer, "max_steer", "give the steering bound in rad");
  positive(update_interval, "update_interval", "give the upper level's interval in s");
  positive(status_interval, "status_interval", "give the status line's refresh interval in s");
  positive(max_duration, "max_duration", "give the longest run in s");
  Require(max_speed >= speed_step, "teleop: max_speed must be >= speed_step");
  Require(max_steer >= steer_step, "teleop: max_steer must be >= steer_step");
}

TeleopResult RunTeleop(const Vehicle& vehicle, const SimProfile& profile, const Eigen::VectorXd& x0, KeySource& keys,
                       const TeleopOptions& options) {
  options.Validate();
  SimulatedCatmobile car(vehicle, profile, options.lower.encoders, x0, options.seed);
  SimulatedPlant plant(car, options.lower.encoders.wheel_radius, x0[StateIndex::kSteer]);
  TeleopOptions on_car = options;
  on_car.runtime.steer_limit = std::min(options.runtime.steer_limit, profile.steer_hard_stop);
  return RunTeleop(vehicle, plant, x0, keys, on_car);
}

TeleopResult RunTeleop(const Vehicle& vehicle, RuntimePlant& plant, const Eigen::VectorXd& x0, KeySource& keys,
                       const TeleopOptions& options) {
  options.Validate();
  const int n = vehicle.state_dim();
  Require(x0.size() == n, "teleop: the start must be a state of the vehicle's size");
  LowerLevel lower(vehicle, options.lower, x0, plant.ReadEncoders());
  const double period = options.lower.period;
  RuntimeOptions runtime = options.runtime;
  runtime.estop_keys = nullptr;  // the keys are ours
  runtime.watch_stdin = false;
  const SimulatedCatmobile* simulator = plant.simulator();
  const double max_steer = std::min(options.max_steer, runtime.steer_limit);

  // The log is sized for the longest run: max_duration (when the upper level
  // asks for a controlled stop), then that stop and its hold.
  const auto max_ticks = static_cast<std::int64_t>(std::ceil(options.max_duration / period - 1e-9));
  const auto capacity = static_cast<Eigen::Index>(
      max_ticks + std::ceil((options.max_speed / runtime.stop_deceleration + runtime.stop_hold) / period) + 2);
  TeleopResult result;
  TeleopLog& log = result.log;
  log.t.reserve(capacity);
  log.x_estimated.resize(n, capacity);
  log.x_true.resize(n, capacity);
  log.commands.resize(6, capacity);
  result.keys.reserve(1024);

  // The upper level: keys -> targets; the speed slews to its target.
  TeleopStatus status;
  status.target_steer = x0[StateIndex::kSteer];
  double next_status = 0.0;
  UpperLevel upper;
  upper.interval = options.update_interval;
  upper.update = [&](double t, const LowerSnapshot& latest, SharedState& shared) {
    for (Key key = keys.Poll(t); key != Key::kNone; key = keys.Poll(t)) {
      result.keys.push_back({t, key});
      status.last_key = key;
      switch (key) {
        case Key::kUp: status.target_speed += options.speed_step; break;
        case Key::kDown: status.target_speed -= options.speed_step; break;
        case Key::kLeft: status.target_steer += options.steer_step; break;
        case Key::kRight: status.target_steer -= options.steer_step; break;
        case Key::kSpace: status.target_speed = 0.0; break;
        case Key::kQuit: shared.RequestStop(StopReason::kQuit); break;
        default: break;
      }
      status.target_speed = std::clamp(status.target_speed, -options.max_speed, options.max_speed);
      // Snap to whole steps: repeated presses must come back to exactly 0.
      status.target_speed = std::round(status.target_speed / options.speed_step) * options.speed_step;
      status.target_steer = std::clamp(status.target_steer, -max_steer, max_steer);
    }
    if (keys.exhausted() || t >= options.max_duration - 1e-9) shared.RequestStop(StopReason::kQuit);
    const double dv = options.acceleration * options.update_interval;
    status.speed += std::clamp(status.target_speed - status.speed, -dv, dv);
    SetpointCommand command;
    command.setpoints.drive_rate = status.speed;
    command.setpoints.steer = status.target_steer;
    command.set_steer = true;
    shared.Send(command);
    if (options.on_status && t >= next_status - 1e-9) {
      next_status += options.status_interval;
      status.t = t;
      status.latest = latest;
      options.on_status(status);
    }
  };
  auto observe = [&](const TickRecord& r) {
    const auto col = static_cast<Eigen::Index>(r.tick);
    if (col >= capacity) return;  // cannot happen: the run ends by then
    log.t.push_back(r.t);
    log.x_estimated.col(col) = r.lower->estimate();
    if (simulator) {
      log.x_true.col(col) = simulator->truth().x;
    } else {
      log.x_true.col(col).setConstant(std::numeric_limits<double>::quiet_NaN());  // no truth on real hardware
    }
    log.commands.col(col) << r.command.drive, r.command.steer, r.setpoints.drive_position, r.setpoints.steer,
        r.setpoints.drive_rate, r.setpoints.steer_rate;
  };
  Setpoints initial;
  initial.steer = x0[StateIndex::kSteer];
  result.runtime = RunRuntime(lower, plant, initial, upper, observe, capacity, runtime);
  const int rows = log.rows();
  log.x_estimated.conservativeResize(Eigen::NoChange, rows);
  log.x_true.conservativeResize(Eigen::NoChange, rows);
  log.commands.conservativeResize(Eigen::NoChange, rows);
  return result;
}

}  // namespace cartrailer
