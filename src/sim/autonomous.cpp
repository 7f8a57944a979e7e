#include "sim/autonomous.h"

#include <cmath>

#include "control/tracking.h"
#include "model/error.h"

namespace cartrailer {

AutonomousLog RunAutonomous(const Vehicle& vehicle, const Trajectory& trajectory,
                            const FiniteHorizonLqrResult& gains, const SimProfile& profile,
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

  const Eigen::VectorXd x_start = trajectory.x_d.col(0);
  const Eigen::VectorXd truth0 = options.true_start.size() == n ? options.true_start : x_start;
  SimulatedCatmobile car(vehicle, profile, options.lower.encoders, truth0, options.seed);
  Eigen::VectorXd believed = options.believed_start.size() == n ? options.believed_start : x_start;
  believed[StateIndex::kSteer] += options.believed_steer_offset;
  LowerLevel lower(vehicle, options.lower, believed, car.ReadEncoders());
  const double r_nominal = options.lower.encoders.wheel_radius;
  const double shaft0_belief = believed[StateIndex::kSteer];

  const int total_ticks =
      static_cast<int>(std::ceil((trajectory.duration + options.settle_time) / period - 1e-9));
  AutonomousLog log;
  log.t.reserve(total_ticks + 1);
  log.x_desired.resize(n, total_ticks + 1);
  log.x_estimated.resize(n, total_ticks + 1);
  log.x_true.resize(n, total_ticks + 1);
  log.commands.resize(6, total_ticks + 1);
  log.counts.resize(4 + vehicle.num_trailers(), total_ticks + 1);

  Setpoints sp;
  sp.steer = believed[StateIndex::kSteer];
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  Eigen::VectorXd x_d(n);
  Eigen::Vector2d u_ff;
  MotorCommand cmd;
  for (int tick = 0; tick <= total_ticks; ++tick) {
    const double t = tick * period;
    // Upper level, at each set point: eq. (17) from the estimate.
    if (tick % ticks_per_setpoint == 0) {
      if (t <= trajectory.duration + 1e-9) {
        const int k = std::min(tick / ticks_per_setpoint, trajectory.num_points() - 1);
        x_d = trajectory.x_d.col(k);
        // The set points move at u over the whole interval [t_k, t_k + dt]:
        // the feedforward of the interval is u_ff at its midpoint
        // (second-order accurate, where u_ff(t_k) would drift at first order).
        Eigen::VectorXd unused(n);
        EvaluateTrajectory(trajectory, t + 0.5 * dt_sp, &unused, &u_ff);
        const int kk = std::min(k, static_cast<int>(trajectory.num_points()) - 2);
        u = options.feedforward_only ? u_ff : TrackingLaw(lower.estimate(), x_d, u_ff, gains.K[kk]);
        if (k == trajectory.num_points() - 1) u.setZero();
      } else {
        u.setZero();  // settle: hold the final set points
      }
      sp.drive_rate = u[InputIndex::kSpeed];
      sp.steer_rate = u[InputIndex::kSteerRate];
    }
    EvaluateTrajectory(trajectory, t, &x_d, &u_ff);
    // Lower level: read, estimate, PID, write.
    const EncoderCounts counts = car.ReadEncoders();
    cmd = lower.Tick(counts, sp);
    car.WriteMotors(cmd);
    // Log this period.
    log.t.push_back(t);
    log.x_desired.col(tick) = x_d;
    log.x_estimated.col(tick) = lower.estimate();
    log.x_true.col(tick) = car.truth().x;
    log.commands.col(tick) << cmd.drive, cmd.steer, sp.drive_position, sp.steer, u[0], u[1];
    log.counts(0, tick) = counts.drive;
    log.counts(1, tick) = counts.steer;
    log.counts(2, tick) = counts.front_left;
    log.counts(3, tick) = counts.front_right;
    for (int i = 0; i < vehicle.num_trailers(); ++i) log.counts(4 + i, tick) = counts.jackknife[i];
    if (tick == total_ticks) break;
    // The set points move on at their rates over the next period; the
    // steering set point stays inside the hard stops.
    sp.drive_position += sp.drive_rate * period;
    sp.steer = std::clamp(sp.steer + sp.steer_rate * period, -profile.steer_hard_stop, profile.steer_hard_stop);
    if (profile.ideal_actuators) car.SetIdealTargets(sp.drive_position / r_nominal, sp.steer - shaft0_belief);
    car.Advance(period);
  }
  return log;
}

}  // namespace cartrailer
