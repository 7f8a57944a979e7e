// Time-optimal retiming (issue 9, part 1): each test builds a synthetic path
// by integrating a known input u(s) with fine RK4 and checks the retimed set
// points against an analytic answer (trapezoid, steer-limited arc) or
// against the known path and limits.
#include "../common/catmobile.h"
#include "cartrailer/trajectory/time_optimal.h"
#include "cartrailer/trajectory/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "cartrailer/model/error.h"

namespace cartrailer::time_optimal_test {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kNodes = 400;  // the planner's default num_steps

struct Path {
  Eigen::MatrixXd nodes;   // n x (N+1)
  Eigen::MatrixXd inputs;  // 2 x (N+1)
};

// x(s_end) of x' = f(x) u(s) from x0 at s = 0, RK4 with `steps` steps.
Eigen::VectorXd Integrate(const Vehicle& vehicle, Eigen::VectorXd x,
                          const std::function<Eigen::Vector2d(double)>& u, double s0,
                          double s1, int steps) {
  const double h = (s1 - s0) / steps;
  for (int j = 0; j < steps; ++j) {
    const double s = s0 + j * h;
    const Eigen::VectorXd k1 = vehicle.Derivative(x, u(s));
    const Eigen::VectorXd k2 = vehicle.Derivative(x + 0.5 * h * k1, u(s + 0.5 * h));
    const Eigen::VectorXd k3 = vehicle.Derivative(x + 0.5 * h * k2, u(s + 0.5 * h));
    const Eigen::VectorXd k4 = vehicle.Derivative(x + h * k3, u(s + h));
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// N+1 nodes and inputs at s_k = k / N (the shape of a PlanResult).
Path IntegratePath(const Vehicle& vehicle, const Eigen::VectorXd& x0,
                   const std::function<Eigen::Vector2d(double)>& u, int N) {
  Path path;
  path.nodes.resize(vehicle.state_dim(), N + 1);
  path.inputs.resize(2, N + 1);
  Eigen::VectorXd x = x0;
  for (int k = 0; k <= N; ++k) {
    path.nodes.col(k) = x;
    path.inputs.col(k) = u(static_cast<double>(k) / N);
    if (k < N) x = Integrate(vehicle, x, u, static_cast<double>(k) / N, (k + 1.0) / N, 8);
  }
  return path;
}

Eigen::VectorXd Start(const Vehicle& vehicle) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(vehicle.state_dim());
  x0[StateIndex::kX] = 0.4;
  x0[StateIndex::kY] = -0.3;
  for (int b = 0; b < vehicle.num_bodies(); ++b) x0[StateIndex::Heading(b)] = 0.3;
  return x0;
}

// Forward then backward with one cusp at s = 1/2 while steering both ways.
Eigen::Vector2d CuspInput(double s) {
  return {3.0 * std::sin(2 * M_PI * s), 2.0 * M_PI * 10.0 * kDeg * std::sin(4 * M_PI * s)};
}

// Every limit at every set point, recomputed from the set points: the
// largest ratio of a rate to its limit.
struct Ratios {
  double speed = 0, steer_rate = 0, jackknife_rate = 0, acceleration = 0;
};
Ratios MeasureRatios(const Vehicle& vehicle, const Trajectory& traj,
                     const TrajectoryOptions& options) {
  Ratios r;
  for (int k = 0; k < traj.num_points(); ++k) {
    r.speed = std::max(r.speed, std::abs(traj.u_ff(InputIndex::kSpeed, k)) / options.max_speed);
    r.steer_rate = std::max(
        r.steer_rate, std::abs(traj.u_ff(InputIndex::kSteerRate, k)) / options.max_steer_rate);
    for (int i = 1; i <= vehicle.num_trailers(); ++i) {
      const double rate =
          traj.xdot_d(StateIndex::Heading(i - 1), k) - traj.xdot_d(StateIndex::Heading(i), k);
      r.jackknife_rate = std::max(r.jackknife_rate, std::abs(rate) / options.max_jackknife_rate);
    }
    if (k > 0) {
      const double dv = traj.u_ff(InputIndex::kSpeed, k) - traj.u_ff(InputIndex::kSpeed, k - 1);
      r.acceleration = std::max(r.acceleration, std::abs(dv) / traj.dt / options.max_acceleration);
    }
  }
  return r;
}

}  // namespace

TEST(TimeOptimalTest, StraightLineWithSpeedAndAccelerationLimitsIsTheTrapezoid) {
  // Accelerate at a to v, cruise, brake at a: T = L / v + v / a when the
  // line is long enough to reach v (L >= v^2 / a), else the triangle
  // T = 2 sqrt(L / a).
  const Vehicle vehicle = test_support::Catmobile(0);
  TrajectoryOptions options;
  ASSERT_EQ(options.retiming, Retiming::kTimeOptimal);
  for (const double length : {2.0, 0.1}) {
    const auto input = [&](double) -> Eigen::Vector2d { return {length, 0.0}; };
    const Path path = IntegratePath(vehicle, Start(vehicle), input, kNodes);
    const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
    const double v = options.max_speed, a = options.max_acceleration;
    const double expected = length >= v * v / a ? length / v + v / a : 2 * std::sqrt(length / a);
    // The answer is a lower bound; T is rounded up to whole set-point
    // intervals (< dt), and the grid (8 per node interval) switches from
    // accelerating to cruising inside one grid interval, which costs at most
    // that interval's length at the top speed, twice.
    const double grid = length / (8 * kNodes);
    EXPECT_GE(traj.duration, expected - 1e-9) << length;
    EXPECT_LE(traj.duration, expected + traj.dt + 2 * grid / v) << length;
    EXPECT_LE(traj.limit_ratio, 1.0);
    EXPECT_EQ(traj.u_ff(InputIndex::kSpeed, 0), 0.0);
    EXPECT_LE(std::abs(traj.u_ff(InputIndex::kSpeed, traj.num_points() - 1)), 1e-12);
  }
}

TEST(TimeOptimalTest, SteerRateLimitBindsOnlyWhileTheSteeringChanges) {
  // Steer by delta over the first sigma of the path (s <= sigma), then drive
  // the circle arc. While steering, ds/dt <= max_steer_rate / (delta /
  // sigma), i.e. the car's speed is at most v1 = c max_steer_rate sigma /
  // delta < max_speed; on the arc only the speed limit binds. Analytic time:
  // accelerate to v1, hold v1 to the arc, accelerate to v, cruise, brake.
  const Vehicle vehicle = test_support::Catmobile(0);
  TrajectoryOptions options;
  options.max_steer_rate = 10 * kDeg;
  const double c = 1.0, sigma = 0.1, delta = 0.2;
  const auto input = [&](double s) -> Eigen::Vector2d {
    return {c, s <= sigma ? delta / sigma : 0.0};
  };
  const Path path = IntegratePath(vehicle, Start(vehicle), input, kNodes);
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const double v = options.max_speed, a = options.max_acceleration;
  const double v1 = c * options.max_steer_rate * sigma / delta;
  const double d1 = c * sigma, d2 = c * (1 - sigma);
  ASSERT_LT(v1, v);
  ASSERT_GT(d1, v1 * v1 / (2 * a));
  ASSERT_GT(d2, (v * v - v1 * v1) / (2 * a) + v * v / (2 * a));
  const double expected = v1 / a + (d1 - v1 * v1 / (2 * a)) / v1 + (v - v1) / a +
                          (d2 - (v * v - v1 * v1) / (2 * a) - v * v / (2 * a)) / v + v / a;
  // Besides rounding (< dt) and the grid (2 intervals at top speed), the
  // steering stops inside the node interval after s = sigma, where the
  // interpolant's steering rate falls from delta / sigma to 0: at most that
  // interval (c / N) driven at v1 instead of accelerating.
  const double slack = traj.dt + 2 * c / (8 * kNodes) / v + c / kNodes / v1;
  EXPECT_GE(traj.duration, expected - 1e-9);
  EXPECT_LE(traj.duration, expected + slack);
  EXPECT_LE(traj.limit_ratio, 1.0);
  // Binding during the steering (after the first acceleration), and the
  // steering rate is zero on the arc. Rounding T up to whole set-point
  // intervals slows every rate by up to dt / T.
  const double loss = traj.dt / traj.duration + 1e-6;
  int steering = 0;
  for (int k = 0; k < traj.num_points(); ++k) {
    const double s = traj.s[k], t = traj.times[k];
    const double rate = std::abs(traj.u_ff(InputIndex::kSteerRate, k));
    if (t > v1 / a + traj.dt && s < sigma - 1.0 / kNodes) {
      EXPECT_LE(rate, options.max_steer_rate * (1 + 1e-12)) << k;
      EXPECT_GE(rate, options.max_steer_rate * (1 - loss)) << k;
      EXPECT_LE(traj.u_ff(InputIndex::kSpeed, k), v1 * (1 + 1e-9)) << k;
      EXPECT_GE(traj.u_ff(InputIndex::kSpeed, k), v1 * (1 - loss)) << k;
      ++steering;
    }
    if (s > sigma + 1.0 / kNodes) {
      EXPECT_LE(rate, 1e-9) << k;
    }
  }
  EXPECT_GT(steering, 10);
}

TEST(TimeOptimalTest, EveryLimitHoldsAtEverySetPoint) {
  // One trailer; once with the jackknife-rate limit binding. Every limit is
  // recomputed from the set points, and the profile is tight: some limit
  // is reached within 1% (time-optimal means no slack everywhere).
  const Vehicle vehicle = test_support::Catmobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  for (const double jackknife_rate : {30 * kDeg, 2 * kDeg}) {
    TrajectoryOptions options;
    options.max_jackknife_rate = jackknife_rate;
    const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
    const Ratios r = MeasureRatios(vehicle, traj, options);
    EXPECT_LE(r.speed, 1.0 + 1e-12);
    EXPECT_LE(r.steer_rate, 1.0 + 1e-12);
    EXPECT_LE(r.jackknife_rate, 1.0 + 1e-12);
    EXPECT_LE(r.acceleration, 1.0 + 1e-12);
    EXPECT_GE(std::max({r.speed, r.steer_rate, r.jackknife_rate, r.acceleration}), 0.99);
    EXPECT_LE(traj.limit_ratio, 1.0);
    if (jackknife_rate < 10 * kDeg) {
      EXPECT_GE(r.jackknife_rate, 0.99);
    }
    // Faster than the paper's uniform stretch under the same speed and
    // steering limits (which ignores the jackknife and acceleration limits,
    // so compared only where the jackknife limit is loose).
    if (jackknife_rate > 10 * kDeg) {
      TrajectoryOptions uniform = options;
      uniform.retiming = Retiming::kUniform;
      const Trajectory slow = GenerateTrajectory(vehicle, path.nodes, path.inputs, uniform);
      EXPECT_LT(traj.duration, slow.duration);
    }
  }
}

TEST(TimeOptimalTest, SetPointsLieOnThePlannedPath) {
  // x_d(t_k) against the path integrated directly from the start to s_k (an
  // independent answer): the Hermite interpolant's error at N = 400 is far
  // below 1e-6.
  const Vehicle vehicle = test_support::Catmobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, {});
  const int K = traj.num_points();
  ASSERT_GE(K, 10);
  for (int k = 0; k < K; k += 7) {
    const double s = traj.s[k];
    if (k > 0) {
      EXPECT_GE(s, traj.s[k - 1]);
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(s * 8 * kNodes)));
    const Eigen::VectorXd x = Integrate(vehicle, Start(vehicle), CuspInput, 0.0, s, steps);
    EXPECT_LE((traj.x_d.col(k) - x).cwiseAbs().maxCoeff(), 1e-6) << k << " s = " << s;
  }
  EXPECT_EQ(traj.s[0], 0.0);
  EXPECT_EQ(traj.s[K - 1], 1.0);
}

TEST(TimeOptimalTest, CuspsAreStops) {
  // The path reverses at s = 1/2. The car's speed changes sign exactly once,
  // between the set points around s = 1/2, and passes zero there: both
  // speeds are within one interval's acceleration of zero.
  const Vehicle vehicle = test_support::Catmobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const TrajectoryOptions options;
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  int cusps = 0;
  for (int k = 0; k + 1 < traj.num_points(); ++k) {
    const double v0 = traj.u_ff(InputIndex::kSpeed, k), v1 = traj.u_ff(InputIndex::kSpeed, k + 1);
    if (!(v0 > 0 && v1 < 0) && !(v0 < 0 && v1 > 0)) continue;
    ++cusps;
    EXPECT_LE(traj.s[k], 0.5);
    EXPECT_GE(traj.s[k + 1], 0.5);
    EXPECT_LE(std::abs(v0) + std::abs(v1), options.max_acceleration * traj.dt * (1 + 1e-9));
  }
  EXPECT_EQ(cusps, 1);
  // Starts and ends at rest.
  EXPECT_EQ(traj.u_ff(InputIndex::kSpeed, 0), 0.0);
  EXPECT_LE(std::abs(traj.u_ff(InputIndex::kSpeed, traj.num_points() - 1)), 1e-12);
}

TEST(TimeOptimalTest, ProfileOnAGridMatchesTheClosedFormBangBang) {
  // The grid solver alone: u1 = 1, no velocity limit that binds before
  // v = sqrt(a L): the triangle, T = 2 sqrt(L / a) exactly (q linear in s
  // is exactly constant acceleration).
  SpeedProfileProblem p;
  const int J = 100;
  p.s = Eigen::VectorXd::LinSpaced(J + 1, 0.0, 1.0);
  p.speed = Eigen::VectorXd::Ones(J + 1);
  p.speed_slope = Eigen::VectorXd::Zero(J + 1);
  p.max_path_rate = Eigen::VectorXd::Constant(J + 1, 1e3);
  p.max_acceleration = 0.5;
  const SpeedProfile prof = TimeOptimalSpeedProfile(p);
  ASSERT_EQ(prof.status, SpeedProfileStatus::kSuccess);
  EXPECT_NEAR(prof.duration, 2 * std::sqrt(1.0 / 0.5), 1e-12);
  // Bad input names the field.
  SpeedProfileProblem bad = p;
  bad.max_path_rate[3] = 0;
  EXPECT_THROW(TimeOptimalSpeedProfile(bad), Error);
  bad = p;
  bad.s[5] = bad.s[4];
  EXPECT_THROW(TimeOptimalSpeedProfile(bad), Error);
}

}  // namespace cartrailer::time_optimal_test
