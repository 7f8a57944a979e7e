#pragma once
// Trajectory generation, paper section IV-B: turns a planned path x(s),
// s in [0, 1], into set points (t_k, x_d(t_k), u_ff(t_k)) at a regular time
// interval, with a ramp-cruise-ramp velocity profile (eqs. 18-20).
//
// The paper's eight steps and where they happen:
//   1) read the time-normalized path          -> the `nodes`/`inputs` arguments
//   2) interpolate to the set-point count     -> cubic Hermite in s between
//                                                nodes, slopes x' = f(x) u
//   3) translate so the start is zero, and
//   4) scale positions by the wheelbase       -> NOT done here: Plan() plans
//      in world coordinates divided by L0 (positions and lengths scaled about
//      the world origin, angles unchanged) and returns its nodes multiplied
//      back, (x, y)_world = L0 (x, y)_normalized, with inputs whose speed is
//      L0 times the normalized one (metres per unit s). That is steps 3-4
//      done in reverse order of the paper, with the translation folded into
//      the scaling; this function takes the plan's output as it is.
//   5) path velocity                          -> x'(s) of the interpolant,
//                                                u(s) = f^+(x(s)) x'(s)
//   6) redistribute in time (eqs. 18-19)      -> one uniform stretch s(t) of
//                                                the whole path, below
//   7) resample at the regular interval       -> t_k = k * dt, x_d = x(s(t_k))
//   8) feedforward (eq. 20)                   -> u_ff = f^+(x_d) xdot_d
// (the LQR gains of step 8 are in control/tracking.h).
//
// Retiming (../docs/trajectory_and_lqr.md): the "path speed" of eq. (18) is
// generalized to the dimensionless rate
//   S(s) = max(|u_speed(s)| / max_speed, |u_steer_rate(s)| / max_steer_rate)
// in seconds per unit s; S_m = max_s S(s). The path is followed at
//   ds/dt = p(t / T) / S_m,
// p the normalized velocity profile: linear ramp from
// p0 = min_speed / max_speed up to 1 over the first ramp_fraction of the
// duration T, 1 in between, linear ramp back down to p0 over the last
// ramp_fraction. Then |speed| <= p max_speed and |steer_rate| <=
// p max_steer_rate everywhere, with equality where the path is fastest
// (eq. 18 with S_k = p max_speed). A direction change of the path (u_speed
// crosses zero) stays a zero crossing of the speed; a path that steers while
// standing gets its time from the steering-rate limit. p is an envelope:
// the speed at the last set point is min_speed only where the path itself
// is at its fastest there.
//
// That uniform stretch is `Retiming::kUniform`. The default,
// `Retiming::kTimeOptimal` (issue 9), replaces step 6 by the fastest s(t)
// under the speed, steering-rate, per-trailer jackknife-rate and car
// acceleration limits (trajectory/time_optimal.h, TOPP-RA on a grid of s):
// the car starts and ends at rest and stops at every cusp; the ramps are
// the acceleration limit's. Steps 7-8 are shared.
#include <Eigen/Dense>
#include <string>

#include "cartrailer/model/vehicle.h"
#include "cartrailer/plan/planner.h"

namespace cartrailer {

enum class Retiming {
  // Fastest profile under every limit (trajectory/time_optimal.h).
  kTimeOptimal,
  // The paper's one uniform stretch with a ramp-cruise-ramp envelope
  // (eqs. 18-19); ignores max_acceleration and max_jackknife_rate.
  kUniform,
};

// "time_optimal" / "uniform" (the scenario file's spelling).
std::string ToString(Retiming retiming);

struct TrajectoryOptions {
  // How step 6 times the path. Default time-optimal.
  Retiming retiming = Retiming::kTimeOptimal;
  // Largest |speed| of the car's rear-axle midpoint, m/s. > 0.
  // Default 6 in/s (../shared/paper-experiments.md).
  double max_speed = 6.0 * 0.0254;
  // Speed envelope at the first and last set point, m/s (uniform only; the
  // time-optimal profile starts and ends at rest).
  // 0 <= min_speed <= max_speed. Default 0.5 in/s.
  double min_speed = 0.5 * 0.0254;
  // Fraction of the duration spent ramping the envelope up at the start and
  // (the same again) down at the end (uniform only). [0, 0.5]. Default 0.1.
  double ramp_fraction = 0.1;
  // dt: time between set points, s. > 0. Default 0.05.
  double set_point_interval = 0.05;
  // Largest |steer_rate|, rad/s. > 0. Default 30 deg/s: a hobby servo
  // slews 60 deg in 0.1-0.2 s unloaded; under the car's load and with
  // margin for the feedback on top of the feedforward, half of the
  // servo's ~60 deg/s loaded rate.
  double max_steer_rate = 30.0 * M_PI / 180.0;
  // Largest |d speed / dt| of the car's rear-axle midpoint, m/s^2 (time
  // optimal only). > 0. Default 6 in/s^2: full speed in 1 s, which the
  // CATmobile's drive loop follows well within a set-point interval.
  double max_acceleration = 6.0 * 0.0254;
  // Largest |d jackknife_i / dt| of every trailer, rad/s (time optimal
  // only). > 0. Default 30 deg/s: the steering-rate limit's value, so that a
  // trailer does not swing faster than the car can steer against it.
  double max_jackknife_rate = 30.0 * M_PI / 180.0;
  // Checks every field; throws Error naming it.
  void Validate() const;
};

// K set points, uniform in time. Column k of every matrix belongs to t_k.
struct Trajectory {
  // dt, s (= TrajectoryOptions::set_point_interval).
  double dt = 0.0;
  // t_k = k dt, k = 0..K-1 (size K >= 2), s. times[K-1] = duration.
  Eigen::VectorXd times;
  // Path variable of each set point, non-decreasing, s[0] = 0, s[K-1] = 1.
  Eigen::VectorXd s;
  // ds/dt at each set point, 1/s.
  Eigen::VectorXd path_rate;
  // x_d: desired states, state_dim x K, SI (m, rad).
  Eigen::MatrixXd x_d;
  // xdot_d = x'(s) ds/dt: desired state velocities, state_dim x K, SI per s.
  Eigen::MatrixXd xdot_d;
  // u_ff = f^+(x_d) xdot_d (eq. 20): 2 x K, rows (speed m/s, steer_rate
  // rad/s) indexed by InputIndex.
  Eigen::MatrixXd u_ff;
  // T = t_{K-1}, s.
  double duration = 0.0;
  // Uniform: S' >= S_m, seconds per unit s at the top of the profile (the
  // stretch factor of eq. 19, after T is rounded up to a multiple of dt).
  // Time-optimal: there is no single stretch; T (the mean over s in [0, 1]).
  double seconds_per_unit_s = 0.0;
  // The retiming that made it.
  Retiming retiming = Retiming::kTimeOptimal;
  // Largest ratio over the set points of a rate to its limit: |speed| /
  // max_speed, |steer_rate| / max_steer_rate and, time-optimal only,
  // |d jackknife_i / dt| / max_jackknife_rate and |v_{k+1} - v_k| / dt /
  // max_acceleration. <= 1 when every limit holds at every set point
  // (GenerateTrajectory slows the profile until it does, in a few rounds).
  double limit_ratio = 0.0;

  int num_points() const { return static_cast<int>(times.size()); }
};

// Generates the trajectory of a planned path. `nodes`: state_dim x (N+1)
// states at s_k = k / N (N >= 1), SI world coordinates (PlanResult::nodes);
// `inputs`: 2 x (N+1) path inputs (speed in m per unit s, steer_rate in rad
// per unit s; PlanResult::inputs). Throws Error for wrong sizes, non-finite
// values, bad options or a path that does not move (S_m = 0).
Trajectory GenerateTrajectory(const Vehicle& vehicle, const Eigen::MatrixXd& nodes,
                              const Eigen::MatrixXd& inputs, const TrajectoryOptions& options);

// The same for a plan's result (its nodes and inputs; its status is not
// checked: the caller decides whether to drive an unconverged plan).
Trajectory GenerateTrajectory(const Vehicle& vehicle, const PlanResult& plan,
                              const TrajectoryOptions& options);

// The set-point interval containing t: k in [0, K-2] with t_k <= t < t_{k+1}
// (t < 0 gives 0, t >= T gives K-2).
int SetPointInterval(const Trajectory& trajectory, double t);

// x_d(t) and u_ff(t) by linear interpolation between set points, held at the
// ends outside [0, T]. `x_d` and `u_ff` are resized only when their size is
// wrong (no allocation in a loop).
void EvaluateTrajectory(const Trajectory& trajectory, double t, Eigen::VectorXd* x_d,
                        Eigen::Vector2d* u_ff);

}  // namespace cartrailer
