#include "cartrailer/trajectory/trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cartrailer/model/error.h"
#include "cartrailer/trajectory/time_optimal.h"

namespace cartrailer {
namespace {

std::string Num(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// Cubic Hermite interpolant of the path in s (IV-B step 2): node values x_k,
// node slopes x'_k = f(x_k) u_k (eq. 1), N intervals of length 1/N.
class HermitePath {
 public:
  HermitePath(const Vehicle& vehicle, const Eigen::MatrixXd& nodes, const Eigen::MatrixXd& inputs)
      : num_intervals_(static_cast<int>(nodes.cols()) - 1), nodes_(nodes) {
    slopes_.resize(nodes.rows(), nodes.cols());
    for (int k = 0; k < nodes.cols(); ++k) {
      slopes_.col(k) = vehicle.InputMatrix(nodes.col(k)) * inputs.col(k);
    }
  }

  // x(s) and x'(s) = dx/ds; s is clamped to [0, 1]. No allocation when `x`
  // and `dx` have the state's size.
  void Evaluate(double s, Eigen::VectorXd* x, Eigen::VectorXd* dx) const {
    const double scaled = std::clamp(s, 0.0, 1.0) * num_intervals_;
    const int j = std::min(static_cast<int>(std::floor(scaled)), num_intervals_ - 1);
    const double tau = scaled - j;
    const double h = 1.0 / num_intervals_;
    const double t2 = tau * tau, t3 = t2 * tau;
    // Hermite basis with h00 = 1 - h01 (so d00 = -d01) folded in: the node
    // difference keeps the roundoff of x' at eps |x_{j+1} - x_j| / h instead
    // of eps |x_j| / h.
    const double h10 = t3 - 2 * t2 + tau, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double d10 = 3 * t2 - 4 * tau + 1, d01 = -6 * t2 + 6 * tau, d11 = 3 * t2 - 2 * tau;
    x->noalias() = nodes_.col(j) + h01 * (nodes_.col(j + 1) - nodes_.col(j)) +
                   (h10 * h) * slopes_.col(j) + (h11 * h) * slopes_.col(j + 1);
    dx->noalias() = (d01 / h) * (nodes_.col(j + 1) - nodes_.col(j)) + d10 * slopes_.col(j) +
                    d11 * slopes_.col(j + 1);
  }

  int num_intervals() const { return num_intervals_; }

 private:
  int num_intervals_;
  const Eigen::MatrixXd& nodes_;
  Eigen::MatrixXd slopes_;
};

// u = f^+(x) xdot with f^+ = (f'f)^-1 f' the Moore-Penrose pseudo-inverse of
// the full-column-rank f(x) = [f1, e_steer] (eq. 20). `f1` is workspace.
Eigen::Vector2d PseudoInverseInput(const Vehicle& vehicle, const Eigen::VectorXd& x,
                                   const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                   Eigen::VectorXd* f1) {
  vehicle.DriveColumn(x, f1, nullptr);
  // Normal equations of the 2-column f: G = f'f, b = f' xdot.
  Eigen::Matrix2d G;
  G(0, 0) = f1->squaredNorm();
  G(0, 1) = G(1, 0) = (*f1)[StateIndex::kSteer];
  G(1, 1) = 1.0;
  const Eigen::Vector2d b(f1->dot(xdot), xdot[StateIndex::kSteer]);
  return G.inverse() * b;
}

// The normalized velocity profile p(theta), theta = t / T in [0, 1], and its
// integral: ramp p0 -> 1 over [0, r], 1, ramp 1 -> p0 over [1 - r, 1].
struct Profile {
  double p0 = 1.0;  // min_speed / max_speed
  double r = 0.0;   // ramp_fraction

  double Rate(double theta) const {
    if (theta < r) return p0 + (1.0 - p0) * theta / r;
    if (theta > 1.0 - r) return p0 + (1.0 - p0) * (1.0 - theta) / r;
    return 1.0;
  }
  // int_0^theta p.
  double Integral(double theta) const {
    if (r <= 0) return theta;
    const auto ramp = [this](double a) { return p0 * a + (1.0 - p0) * a * a / (2.0 * r); };
    if (theta <= r) return ramp(theta);
    if (theta >= 1.0 - r) return Total() - ramp(1.0 - theta);
    return ramp(r) + (theta - r);
  }
  // int_0^1 p = 1 - r (1 - p0).
  double Total() const { return 1.0 - r * (1.0 - p0); }
};

// Generalized path speed S = max(|u_speed| / max_speed, |u_steer_rate| /
// max_steer_rate) (eq. 18's ||xdot_k|| / S_k), seconds per unit s.
double GeneralizedRate(const Eigen::Vector2d& u, const TrajectoryOptions& options) {
  return std::max(std::abs(u[InputIndex::kSpeed]) / options.max_speed,
                  std::abs(u[InputIndex::kSteerRate]) / options.max_steer_rate);
}

constexpr double kMaxSetPoints = 1e7;

// Steps 6-8 for a given S_m: returns in `rho` the largest ratio of the
// generalized rate at a set point to the profile there (<= 1 is within the
// limits).
Trajectory Retime(const Vehicle& vehicle, const HermitePath& path, double S_m,
                  const TrajectoryOptions& options, double* rho) {
  Profile profile;
  profile.p0 = options.min_speed / options.max_speed;
  profile.r = options.ramp_fraction;
  const double dt = options.set_point_interval;
  // Eq. (19) summed over the path: T = S_m / int_0^1 p, rounded up to whole
  // set-point intervals; the stretch S' = T int p >= S_m then takes exactly T.
  const double T_min = S_m / profile.Total();
  const double steps = std::max(1.0, std::ceil(T_min / dt - 1e-9));
  Require(steps + 1 <= kMaxSetPoints,
          "trajectory: the path takes " + Num(T_min) + " s at max_speed = " +
              Num(options.max_speed) + " m/s and max_steer_rate = " +
              Num(options.max_steer_rate) + " rad/s, i.e. " + Num(steps + 1) +
              " set points; raise set_point_interval or the limits");
  const int K = static_cast<int>(steps) + 1;
  const double T = steps * dt;
  const double S_prime = T * profile.Total();

  const int n = vehicle.state_dim();
  Trajectory traj;
  traj.dt = dt;
  traj.duration = T;
  traj.seconds_per_unit_s = S_prime;
  traj.times.resize(K);
  traj.s.resize(K);
  traj.path_rate.resize(K);
  traj.x_d.resize(n, K);
  traj.xdot_d.resize(n, K);
  traj.u_ff.resize(kNumInputs, K);
  Eigen::VectorXd x(n), dx(n), f1(n);
  *rho = 0.0;
  for (int k = 0; k < K; ++k) {
    const double t = k * dt;
    const double theta = k == K - 1 ? 1.0 : t / T;
    const double p = profile.Rate(theta);
    traj.times[k] = t;
    traj.s[k] = k == K - 1 ? 1.0 : std::min(1.0, profile.Integral(theta) / profile.Total());
    traj.path_rate[k] = p / S_prime;  // ds/dt, eq. (18) with S_k = p max_speed
    path.Evaluate(traj.s[k], &x, &dx);
    traj.x_d.col(k) = x;
    traj.xdot_d.col(k) = dx * traj.path_rate[k];
    const Eigen::Vector2d u = PseudoInverseInput(vehicle, x, traj.xdot_d.col(k), &f1);
    traj.u_ff.col(k) = u;  // eq. (20)
    if (p > 0) *rho = std::max(*rho, GeneralizedRate(u, options) / p);
  }
  return traj;
}

// Grid points per node interval of the time-optimal profile: the Hermite
// interpolant's rates vary on the node scale, and 8 samples resolve their
// extremes to well under 1% (the set-point check below catches the rest).
constexpr int kGridPerInterval = 8;
// Cap on ds/dt where no limit binds (the whole path in 1 us), 1/s.
constexpr double kMaxPathRate = 1e6;

// Largest |d jackknife_i / ds| over the trailers of a path velocity dx.
double JackknifeSlope(const Vehicle& vehicle, const Eigen::VectorXd& dx) {
  double worst = 0.0;
  for (int i = 1; i <= vehicle.num_trailers(); ++i) {
    worst = std::max(worst, std::abs(dx[StateIndex::Heading(i - 1)] - dx[StateIndex::Heading(i)]));
  }
  return worst;
}

// Steps 7-8 on a time-optimal profile slowed by `slowdown` to `steps`
// set-point intervals; returns the trajectory with its limit_ratio and in
// `speedup_ratio` the factor by which the profile is too fast (the
// velocity ratios, and the square root of the acceleration ratio, since
// slowing by c divides rates by c and accelerations by c^2).
Trajectory SampleTimeOptimal(const Vehicle& vehicle, const HermitePath& path,
                             const SpeedProfileProblem& problem, const SpeedProfile& profile,
                             double slowdown, int steps, const TrajectoryOptions& options,
                             double* speedup_ratio) {
  const int n = vehicle.state_dim();
  const int K = steps + 1;
  const double dt = options.set_point_interval;
  Trajectory traj;
  traj.retiming = Retiming::kTimeOptimal;
  traj.dt = dt;
  traj.duration = steps * dt;
  traj.seconds_per_unit_s = traj.duration;
  traj.times.resize(K);
  traj.s.resize(K);
  traj.path_rate.resize(K);
  traj.x_d.resize(n, K);
  traj.xdot_d.resize(n, K);
  traj.u_ff.resize(kNumInputs, K);
  Eigen::VectorXd x(n), dx(n), f1(n);
  double rate_ratio = 0.0, accel_ratio = 0.0;
  for (int k = 0; k < K; ++k) {
    const double t = k * dt;
    double s = 0.0, rate = 0.0;
    EvaluateSpeedProfile(problem, profile, slowdown, t, &s, &rate);
    if (k == K - 1) {
      s = 1.0;
      rate = std::sqrt(profile.path_rate_squared[problem.s.size() - 1]) / slowdown;
    }
    traj.times[k] = t;
    traj.s[k] = s;
    traj.path_rate[k] = rate;
    path.Evaluate(s, &x, &dx);
    traj.x_d.col(k) = x;
    traj.xdot_d.col(k) = dx * rate;
    const Eigen::Vector2d u = PseudoInverseInput(vehicle, x, traj.xdot_d.col(k), &f1);
    traj.u_ff.col(k) = u;  // eq. (20)
    rate_ratio = std::max({rate_ratio, GeneralizedRate(u, options),
                           JackknifeSlope(vehicle, traj.xdot_d.col(k)) / options.max_jackknife_rate});
    if (k > 0) {
      const double dv = traj.u_ff(InputIndex::kSpeed, k) - traj.u_ff(InputIndex::kSpeed, k - 1);
      accel_ratio = std::max(accel_ratio, std::abs(dv) / dt / options.max_acceleration);
    }
  }
  traj.limit_ratio = std::max(rate_ratio, accel_ratio);
  *speedup_ratio = std::max(rate_ratio, std::sqrt(accel_ratio));
  return traj;
}

// Step 6, time-optimal (../docs/trajectory_and_lqr.md, "Time-optimal
// retiming"): the first-order limits give the largest ds/dt at each grid
// point,
//   ds/dt <= min(max_speed / |u1|, max_steer_rate / |u2|,
//                max_jackknife_rate / |d jackknife_i / ds|),
// and TimeOptimalSpeedProfile adds the car's acceleration bound. At a cusp
// u1 = 0 and the speed bound is void, but the steering rate is u2 ds/dt
// whatever the car's speed, so the steering-rate term keeps bounding ds/dt
// while the car stands; the acceleration term bounds it by a / |u1'|.
Trajectory TimeOptimalRetime(const Vehicle& vehicle, const HermitePath& path,
                             const TrajectoryOptions& options) {
  const int n = vehicle.state_dim();
  const int J = kGridPerInterval * path.num_intervals();
  SpeedProfileProblem problem;
  problem.s.resize(J + 1);
  problem.speed.resize(J + 1);
  problem.speed_slope.resize(J + 1);
  problem.max_path_rate.resize(J + 1);
  problem.max_acceleration = options.max_acceleration;
  Eigen::VectorXd x(n), dx(n), f1(n);
  const auto path_input = [&](double s) {
    path.Evaluate(s, &x, &dx);
    return PseudoInverseInput(vehicle, x, dx, &f1);
  };
  // u1' by a central difference over a thousandth of the grid spacing (one
  // sided at the ends): the interpolant is C^1, so u1' jumps at nodes and
  // the difference takes the mean there.
  const double h = 1e-3 / J;
  bool moves = false;
  for (int j = 0; j <= J; ++j) {
    const double s = j == J ? 1.0 : static_cast<double>(j) / J;
    const double lo = std::max(0.0, s - h), hi = std::min(1.0, s + h);
    problem.speed_slope[j] =
        (path_input(hi)[InputIndex::kSpeed] - path_input(lo)[InputIndex::kSpeed]) / (hi - lo);
    const Eigen::Vector2d u = path_input(s);
    const double jk = JackknifeSlope(vehicle, dx);
    problem.s[j] = s;
    problem.speed[j] = u[InputIndex::kSpeed];
    const double S = std::max(GeneralizedRate(u, options), jk / options.max_jackknife_rate);
    moves = moves || S > 0;
    problem.max_path_rate[j] = S > 1.0 / kMaxPathRate ? 1.0 / S : kMaxPathRate;
  }
  Require(moves,
          "trajectory: the path does not move (speed and steer_rate are zero at every "
          "sample); plan a path from start to a different goal");
  const SpeedProfile profile = TimeOptimalSpeedProfile(problem);
  Require(profile.status == SpeedProfileStatus::kSuccess && profile.duration > 0,
          "trajectory: the time-optimal profile " + ToString(profile.status) +
              " (no motion possible on some grid interval); check the path and the limits");

  // Steps 7-8; T rounded up to whole set-point intervals by a uniform
  // slowdown, and slowed further while a set point exceeds a limit (the
  // grid enforces the limits at its points, the set points fall between).
  const double dt = options.set_point_interval;
  double slowdown = 1.0, speedup = 0.0;
  Trajectory traj;
  for (int round = 0; round < 12; ++round) {
    const double steps = std::max(1.0, std::ceil(slowdown * profile.duration / dt - 1e-9));
    Require(steps + 1 <= kMaxSetPoints,
            "trajectory: the time-optimal path takes " + Num(slowdown * profile.duration) +
                " s, i.e. " + Num(steps + 1) +
                " set points; raise set_point_interval or the limits");
    slowdown = steps * dt / profile.duration;
    traj = SampleTimeOptimal(vehicle, path, problem, profile, slowdown, static_cast<int>(steps),
                             options, &speedup);
    if (traj.limit_ratio <= 1.0) break;
    slowdown *= speedup * (1.0 + 1e-9);
  }
  return traj;
}

}  // namespace

std::string ToString(Retiming retiming) {
  return retiming == Retiming::kUniform ? "uniform" : "time_optimal";
}

void TrajectoryOptions::Validate() const {
  const auto positive = [](double v, const std::string& field, const std::string& hint) {
    Require(std::isfinite(v) && v > 0,
            "trajectory." + field + " = " + Num(v) + " must be a finite number > 0; " + hint);
  };
  positive(max_speed, "max_speed", "give the car's top speed in m/s (paper: 6 in/s = 0.1524)");
  positive(set_point_interval, "set_point_interval",
           "give the time between set points in s (paper: 0.05)");
  positive(max_steer_rate, "max_steer_rate",
           "give the steering servo's rate limit in rad/s (default 30 deg/s = 0.5236)");
  positive(max_acceleration, "max_acceleration",
           "give the car's acceleration limit in m/s^2 (default 6 in/s^2 = 0.1524)");
  positive(max_jackknife_rate, "max_jackknife_rate",
           "give the trailers' jackknife-rate limit in rad/s (default 30 deg/s = 0.5236)");
  Require(std::isfinite(min_speed) && min_speed >= 0 && min_speed <= max_speed,
          "trajectory.min_speed = " + Num(min_speed) + " must lie in [0, max_speed = " +
              Num(max_speed) + "] m/s (paper: 0.5 in/s = 0.0127)");
  Require(std::isfinite(ramp_fraction) && ramp_fraction >= 0 && ramp_fraction <= 0.5,
          "trajectory.ramp_fraction = " + Num(ramp_fraction) +
              " must lie in [0, 0.5] (a fraction of the duration at each end; paper: 0.1)");
}

Trajectory GenerateTrajectory(const Vehicle& vehicle, const Eigen::MatrixXd& nodes,
                              const Eigen::MatrixXd& inputs, const TrajectoryOptions& options) {
  options.Validate();
  const int n = vehicle.state_dim();
  Require(nodes.rows() == n && nodes.cols() >= 2,
          "trajectory: nodes is " + std::to_string(nodes.rows()) + " x " +
              std::to_string(nodes.cols()) + "; expected state_dim = " + std::to_string(n) +
              " rows and N+1 >= 2 columns (PlanResult::nodes)");
  Require(inputs.rows() == kNumInputs && inputs.cols() == nodes.cols(),
          "trajectory: inputs is " + std::to_string(inputs.rows()) + " x " +
              std::to_string(inputs.cols()) + "; expected 2 x " + std::to_string(nodes.cols()) +
              " (one (speed, steer_rate) per node, PlanResult::inputs)");
  Require(nodes.allFinite() && inputs.allFinite(),
          "trajectory: nodes or inputs hold a non-finite value; pass a finished plan");

  const HermitePath path(vehicle, nodes, inputs);
  if (options.retiming == Retiming::kTimeOptimal) return TimeOptimalRetime(vehicle, path, options);
  // Step 5: the path velocity, sampled densely enough (8 per node interval)
  // that its maximum over the set points found later is close; Retime then
  // measures the set points themselves and stretches further if needed.
  constexpr int kSamplesPerInterval = 8;
  Eigen::VectorXd x(n), dx(n), f1(n);
  double S_m = 0.0;
  const int samples = kSamplesPerInterval * path.num_intervals();
  for (int i = 0; i <= samples; ++i) {
    path.Evaluate(static_cast<double>(i) / samples, &x, &dx);
    S_m = std::max(S_m, GeneralizedRate(PseudoInverseInput(vehicle, x, dx, &f1), options));
  }
  Require(S_m > 0,
          "trajectory: the path does not move (speed and steer_rate are zero at every "
          "sample); plan a path from start to a different goal");

  // Steps 6-8. The stretch is uniform, so a set point faster than the dense
  // samples (by the interpolant's curvature between them) only needs S_m
  // raised by that ratio; a few rounds settle it.
  double rho = 0.0;
  Trajectory traj = Retime(vehicle, path, S_m, options, &rho);
  for (int round = 0; round < 8 && rho > 1.0; ++round) {
    S_m = traj.seconds_per_unit_s * rho * (1.0 + 1e-12);
    traj = Retime(vehicle, path, S_m, options, &rho);
  }
  traj.retiming = Retiming::kUniform;
  traj.limit_ratio = rho;
  return traj;
}

Trajectory GenerateTrajectory(const Vehicle& vehicle, const PlanResult& plan,
                              const TrajectoryOptions& options) {
  return GenerateTrajectory(vehicle, plan.nodes, plan.inputs, options);
}

int SetPointInterval(const Trajectory& trajectory, double t) {
  const int K = trajectory.num_points();
  // Built only on failure: SetPointInterval and EvaluateTrajectory run every
  // controller tick and allocate nothing.
  Require(K >= 2 && trajectory.dt > 0, [&] {
    return "trajectory: " + std::to_string(K) + " set points with dt = " + Num(trajectory.dt) +
           "; pass a trajectory from GenerateTrajectory";
  });
  if (!(t > 0)) return 0;
  return std::min(static_cast<int>(std::floor(t / trajectory.dt)), K - 2);
}

void EvaluateTrajectory(const Trajectory& trajectory, double t, Eigen::VectorXd* x_d,
                        Eigen::Vector2d* u_ff) {
  const int k = SetPointInterval(trajectory, t);
  const double alpha = std::clamp((t - trajectory.times[k]) / trajectory.dt, 0.0, 1.0);
  if (x_d->size() != trajectory.x_d.rows()) x_d->resize(trajectory.x_d.rows());
  x_d->noalias() = (1.0 - alpha) * trajectory.x_d.col(k) + alpha * trajectory.x_d.col(k + 1);
  u_ff->noalias() = (1.0 - alpha) * trajectory.u_ff.col(k) + alpha * trajectory.u_ff.col(k + 1);
}

}  // namespace cartrailer
