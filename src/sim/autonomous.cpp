#include "cartrailer/sim/autonomous.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cartrailer/control/tracking.h"
#include "cartrailer/model/error.h"

namespace cartrailer {

namespace {

// The configuration dead reckoning starts from: x_d(0) or believed_start,
// plus the believed steering offset.
Eigen::VectorXd BelievedStart(const Trajectory& trajectory, const AutonomousOptions& options, int n) {
  Eigen::VectorXd believed = options.believed_start.size() == n ? options.believed_start
                                                                : Eigen::VectorXd(trajectory.x_d.col(0));
  believed[StateIndex::kSteer] += options.believed_steer_offset;
  return believed;
}

}  // namespace

AutonomousLog RunAutonomous(const Vehicle& vehicle, const Trajectory& trajectory,
                            const FiniteHorizonLqrResult& gains, const SimProfile& profile,
                            const AutonomousOptions& options) {
  const int n = vehicle.state_dim();
  Require(trajectory.num_points() >= 2 && trajectory.x_d.rows() == n,
          "autonomous mode: the trajectory does not match the vehicle");
  const Eigen::VectorXd truth0 = options.true_start.size() == n ? options.true_start
                                                                 : Eigen::VectorXd(trajectory.x_d.col(0));
  SimulatedCatmobile car(vehicle, profile, options.lower.encoders, truth0, options.seed);
  SimulatedPlant simulated(car, options.lower.encoders.wheel_radius,
                           BelievedStart(trajectory, options, n)[StateIndex::kSteer]);
  AutonomousOptions on_car = options;
  on_car.runtime.steer_limit = std::min(options.runtime.steer_limit, profile.steer_hard_stop);
  if (!options.fault.on_plant()) return RunAutonomous(vehicle, trajectory, gains, simulated, on_car);
  FaultInjectingPlant faulty(simulated, options.fault, options.lower.period);
  return RunAutonomous(vehicle, trajectory, gains, faulty, on_car);
}

AutonomousLog RunAutonomous(const Vehicle& vehicle, const Trajectory& trajectory,
                            const FiniteHorizonLqrResult& gains, RuntimePlant& plant,
                            const AutonomousOptions& options) {
  const int n = vehicle.state_dim();
  Require(trajectory.num_points() >= 2 && trajectory.x_d.rows() == n,
          "autonomous mode: the trajectory does not match the vehicle");
  Require(options.feedforward_only || static_cast<int>(gains.K.size()) == trajectory.num_points() - 1,
          "autonomous mode: need one gain per set-point interval");
  Require(options.settle_time >= 0, "autonomous mode: settle_time must be >= 0");
  const double period = options.lower.period;
  const double dt_sp = trajectory.dt;
  const int ticks_per_setpoint = static_cast<int>(std::lround(dt_sp / period));
  Require(ticks_per_setpoint >= 1 && std::abs(ticks_per_setpoint * period - dt_sp) < 1e-9,
          "autonomous mode: the set-point interval must be a multiple of the lower level's period");

  const Eigen::VectorXd believed = BelievedStart(trajectory, options, n);
  LowerLevel lower(vehicle, options.lower, believed, plant.ReadEncoders());

  const int total_ticks =
      static_cast<int>(std::ceil((trajectory.duration + options.settle_time) / period - 1e-9));
  RuntimeOptions runtime = options.runtime;
  if (options.detect_faults) runtime.monitor.enabled = true;
  runtime.Validate();
  // Room for the run and, after an e-stop late in it, the longest controlled
  // stop (from twice the fastest feedforward speed, plus the hold).
  const double fastest = 2.0 * trajectory.u_ff.row(InputIndex::kSpeed).cwiseAbs().maxCoeff() + 0.05;
  const int capacity =
      total_ticks + 1 + static_cast<int>(std::ceil((fastest / runtime.stop_deceleration + runtime.stop_hold) / period)) + 2;
  AutonomousLog log;
  log.t.reserve(capacity);
  log.x_estimated.resize(n, capacity);
  log.x_true.resize(n, capacity);
  log.commands.resize(6, capacity);
  log.counts.resize(4 + vehicle.num_trailers(), capacity);

  // Upper level, at each set point: eq. (17) from the estimate the lower
  // level published at its last tick.
  Setpoints initial;
  initial.steer = believed[StateIndex::kSteer];
  Eigen::VectorXd x_hat(n), x_d(n), unused(n);
  Eigen::Vector2d u_ff;
  UpperLevel upper;
  upper.interval = ticks_per_setpoint * period;
  const SimulatedCatmobile* simulator = plant.simulator();
  upper.update = [&](double t, const LowerSnapshot& latest, SharedState& shared) {
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    if (t <= trajectory.duration + 1e-9) {
      const int k = std::min(static_cast<int>(std::lround(t / dt_sp)), trajectory.num_points() - 1);
      x_d = trajectory.x_d.col(k);
      // The set points move at u over the whole interval [t_k, t_k + dt]:
      // the feedforward of the interval is u_ff at its midpoint
      // (second-order accurate, where u_ff(t_k) would drift at first order).
      EvaluateTrajectory(trajectory, t + 0.5 * dt_sp, &unused, &u_ff);
      const int kk = std::min(k, static_cast<int>(trajectory.num_points()) - 2);
      latest.CopyEstimate(&x_hat);
      u = options.feedforward_only ? u_ff : TrackingLaw(x_hat, x_d, u_ff, gains.K[kk]);
      if (k == trajectory.num_points() - 1) u.setZero();
    }  // else settle: hold the final set points
    SetpointCommand command;
    command.setpoints.drive_rate = u[InputIndex::kSpeed];
    command.setpoints.steer_rate = u[InputIndex::kSteerRate];
    shared.Send(command);
  };
  const bool growable = runtime.clock == ClockMode::kSimulated;
  auto observe = [&](const TickRecord& r) {
    const int col = static_cast<int>(r.tick);
    if (col >= log.x_true.cols()) {
      if (!growable) {
        ++log.dropped_rows;  // never allocate on the lower level's thread
        return;
      }
      const int more = 2 * static_cast<int>(log.x_true.cols());
      log.x_estimated.conservativeResize(Eigen::NoChange, more);
      log.x_true.conservativeResize(Eigen::NoChange, more);
      log.commands.conservativeResize(Eigen::NoChange, more);
      log.counts.conservativeResize(Eigen::NoChange, more);
    }
    log.t.push_back(r.t);
    log.x_estimated.col(col) = r.lower->estimate();
    if (simulator) {
      log.x_true.col(col) = simulator->truth().x;
    } else {
      log.x_true.col(col).setConstant(std::numeric_limits<double>::quiet_NaN());  // no truth on real hardware
    }
    log.commands.col(col) << r.command.drive, r.command.steer, r.setpoints.drive_position, r.setpoints.steer,
        r.setpoints.drive_rate, r.setpoints.steer_rate;
    const EncoderCounts& counts = *r.counts;
    log.counts(0, col) = counts.drive;
    log.counts(1, col) = counts.steer;
    log.counts(2, col) = counts.front_left;
    log.counts(3, col) = counts.front_right;
    for (int i = 0; i < vehicle.num_trailers(); ++i) log.counts(4 + i, col) = counts.jackknife[i];
  };
  log.runtime =
      RunRuntime(lower, plant, initial, InjectUpperLevelFault(upper, options.fault), observe, total_ticks + 1, runtime);

  const int rows = log.rows();
  log.x_estimated.conservativeResize(Eigen::NoChange, rows);
  log.x_true.conservativeResize(Eigen::NoChange, rows);
  log.commands.conservativeResize(Eigen::NoChange, rows);
  log.counts.conservativeResize(Eigen::NoChange, rows);
  log.x_desired.resize(n, rows);
  for (int r = 0; r < rows; ++r) {
    EvaluateTrajectory(trajectory, log.t[r], &x_d, &u_ff);
    log.x_desired.col(r) = x_d;
  }
  return log;
}

}  // namespace cartrailer
