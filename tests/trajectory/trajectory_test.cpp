// Trajectory generation (paper IV-B): each test builds a synthetic path by
// integrating a known input u(s) with fine RK4, and checks a property of the
// set points against that known path or against physics.
#include "../common/catmobile.h"
#include "cartrailer/trajectory/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "cartrailer/model/error.h"

namespace cartrailer::trajectory_test {
namespace {

constexpr double kInch = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

struct Path {
  Eigen::MatrixXd nodes;   // n x (N+1)
  Eigen::MatrixXd inputs;  // 2 x (N+1)
};

// Integrates x' = f(x) u(s) on s in [0, 1] with RK4, `substeps` per node
// interval, and keeps the N+1 nodes and inputs (the shape of a PlanResult).
Path IntegratePath(const Vehicle& vehicle, const Eigen::VectorXd& x0,
                   const std::function<Eigen::Vector2d(double)>& u, int N, int substeps = 8) {
  Path path;
  path.nodes.resize(vehicle.state_dim(), N + 1);
  path.inputs.resize(2, N + 1);
  Eigen::VectorXd x = x0;
  const double h = 1.0 / (N * substeps);
  for (int k = 0; k <= N; ++k) {
    path.nodes.col(k) = x;
    path.inputs.col(k) = u(static_cast<double>(k) / N);
    if (k == N) break;
    for (int j = 0; j < substeps; ++j) {
      const double s = static_cast<double>(k * substeps + j) * h;
      const Eigen::VectorXd k1 = vehicle.Derivative(x, u(s));
      const Eigen::VectorXd k2 = vehicle.Derivative(x + 0.5 * h * k1, u(s + 0.5 * h));
      const Eigen::VectorXd k3 = vehicle.Derivative(x + 0.5 * h * k2, u(s + 0.5 * h));
      const Eigen::VectorXd k4 = vehicle.Derivative(x + h * k3, u(s + h));
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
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

// Forward then backward with one cusp at s = 1/2: u_speed = a sin(2 pi s)
// (fastest at s = 1/4 and 3/4, inside the cruise), u_steer = b sin(4 pi s)
// (zero at the cusp; steer rises to b / (2 pi) = 10 deg and back twice).
constexpr double kCuspA = 3.0;                        // m per unit s
constexpr double kCuspB = 2.0 * M_PI * 10.0 * kDeg;   // rad per unit s
Eigen::Vector2d CuspInput(double s) {
  return {kCuspA * std::sin(2 * M_PI * s), kCuspB * std::sin(4 * M_PI * s)};
}

constexpr int kNodes = 400;  // the planner's default num_steps

// This file checks the paper's uniform stretch (eqs. 18-19); the
// time-optimal default has its own tests (time_optimal_test.cpp).
TrajectoryOptions UniformOptions() {
  TrajectoryOptions options;
  options.retiming = Retiming::kUniform;
  return options;
}

}  // namespace

TEST(TrajectoryTest, SetPointsAreUniformInTimeAndRunTheWholePath) {
  const Vehicle vehicle = CatMobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const TrajectoryOptions options = UniformOptions();
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const int K = traj.num_points();
  ASSERT_GE(K, 2);
  EXPECT_EQ(traj.dt, options.set_point_interval);
  EXPECT_EQ(traj.times[0], 0.0);
  EXPECT_NEAR(traj.duration, (K - 1) * traj.dt, 1e-12 * traj.duration);
  for (int k = 0; k < K; ++k) {
    EXPECT_NEAR(traj.times[k], k * traj.dt, 4 * kEps * traj.duration) << k;
    if (k > 0) {
      EXPECT_GE(traj.s[k], traj.s[k - 1]) << k;
    }
  }
  EXPECT_EQ(traj.s[0], 0.0);
  EXPECT_EQ(traj.s[K - 1], 1.0);
  // The interpolant passes through the nodes: the ends are the path's ends.
  const double scale = path.nodes.cwiseAbs().maxCoeff();
  EXPECT_LE((traj.x_d.col(0) - path.nodes.col(0)).cwiseAbs().maxCoeff(), 8 * kEps * scale);
  EXPECT_LE((traj.x_d.col(K - 1) - path.nodes.col(kNodes)).cwiseAbs().maxCoeff(),
            8 * kEps * scale);
}

TEST(TrajectoryTest, SpeedAndSteerRateStayWithinLimitsAndTheFastestPointReachesThem) {
  const Vehicle vehicle = CatMobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const TrajectoryOptions options = UniformOptions();
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const double v_max = traj.u_ff.row(InputIndex::kSpeed).cwiseAbs().maxCoeff();
  const double w_max = traj.u_ff.row(InputIndex::kSteerRate).cwiseAbs().maxCoeff();
  EXPECT_LE(v_max, options.max_speed * (1 + 1e-12));
  EXPECT_LE(w_max, options.max_steer_rate * (1 + 1e-12));
  // Tightness: the uniform stretch loses at most (a) the rounding of T up
  // to whole intervals, dt / T, and (b) the peak of |a sin 2 pi s| falling
  // between set points, 1/2 (2 pi ds)^2 with ds the largest step in s.
  double ds = 0;
  for (int k = 1; k < traj.num_points(); ++k) ds = std::max(ds, traj.s[k] - traj.s[k - 1]);
  const double loss = traj.dt / traj.duration + 0.5 * std::pow(2 * M_PI * ds, 2);
  // Speed dominates this path: a / max_speed > b / max_steer_rate.
  ASSERT_GT(kCuspA / options.max_speed, 2 * kCuspB / options.max_steer_rate);
  EXPECT_GE(v_max, options.max_speed * (1 - loss));
}

TEST(TrajectoryTest, FeedforwardIntegratesBackToTheDesiredStates) {
  // Integrating xdot = f(x) u_ff (u_ff linear between set points) over one
  // interval from x_d(t_k) must land on x_d(t_{k+1}). The only model error
  // is the linear interpolation of u_ff: |u_lin - u| <= |second difference|
  // / 8 where u is smooth, <= / 2 at a kink of the ramp inside the interval;
  // it moves the state by at most dt max||f|| that much (e^{L dt} ~ 1).
  for (int trailers = 0; trailers <= 2; ++trailers) {
    const Vehicle vehicle = CatMobile(trailers);
    const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
    const TrajectoryOptions options = UniformOptions();
    const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
    const int K = traj.num_points();
    const double dt = traj.dt;
    double f_norm = 0;
    for (int k = 0; k < K; ++k) {
      f_norm = std::max(f_norm, vehicle.InputMatrix(traj.x_d.col(k)).norm());
    }
    const auto second_diff = [&](int k) {
      if (k < 1 || k > K - 2) return 0.0;
      return (traj.u_ff.col(k + 1) - 2 * traj.u_ff.col(k) + traj.u_ff.col(k - 1)).norm();
    };
    constexpr int kSub = 50;
    double worst_ratio = 0;
    for (int k = 0; k + 1 < K; ++k) {
      Eigen::VectorXd x = traj.x_d.col(k);
      const double h = dt / kSub;
      const auto u = [&](double tau) -> Eigen::Vector2d {
        const double a = tau / dt;
        return (1 - a) * traj.u_ff.col(k) + a * traj.u_ff.col(k + 1);
      };
      for (int j = 0; j < kSub; ++j) {
        const double tau = j * h;
        const Eigen::VectorXd k1 = vehicle.Derivative(x, u(tau));
        const Eigen::VectorXd k2 = vehicle.Derivative(x + 0.5 * h * k1, u(tau + 0.5 * h));
        const Eigen::VectorXd k3 = vehicle.Derivative(x + 0.5 * h * k2, u(tau + 0.5 * h));
        const Eigen::VectorXd k4 = vehicle.Derivative(x + h * k3, u(tau + h));
        x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      const double err = (x - traj.x_d.col(k + 1)).norm();
      const double du = 0.5 * std::max({second_diff(k), second_diff(k + 1), second_diff(k - 1),
                                        second_diff(k + 2)});
      // Roundoff floor: a few eps of the state per RK4 substep.
      const double tol = dt * f_norm * du + kSub * 8 * kEps * traj.x_d.col(k).norm();
      EXPECT_LE(err, tol) << "trailers " << trailers << " interval " << k;
      worst_ratio = std::max(worst_ratio, err / tol);
    }
    RecordProperty("worst_ratio_" + std::to_string(trailers), std::to_string(worst_ratio));
  }
}

TEST(TrajectoryTest, FeedforwardIsThePseudoInverseOfTheInputMatrixTimesTheVelocity) {
  const Vehicle vehicle = CatMobile(2);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const TrajectoryOptions options = UniformOptions();
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const int K = traj.num_points();
  const double dt = traj.dt;
  // (a) eq. (20) with an independent pseudo-inverse (SVD).
  for (int k = 0; k < K; ++k) {
    const Eigen::MatrixXd f = vehicle.InputMatrix(traj.x_d.col(k));
    const Eigen::Vector2d u =
        f.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(traj.xdot_d.col(k));
    EXPECT_LE((u - traj.u_ff.col(k)).norm(), 16 * kEps * (1 + u.norm())) << k;
  }
  // (b) xdot_d is the time derivative of x_d: central differences agree to
  // dt^2 / 6 max|x'''| (x''' estimated by third differences), away from the
  // two ramp kinks where x'' jumps.
  const double ramp_end = options.ramp_fraction * traj.duration;
  double third = 0;
  for (int k = 0; k + 3 < K; ++k) {
    const double t = traj.times[k];
    if (std::abs(t - ramp_end) < 4 * dt || std::abs(traj.duration - t - ramp_end) < 4 * dt)
      continue;
    third = std::max(third, (traj.x_d.col(k + 3) - 3 * traj.x_d.col(k + 2) +
                             3 * traj.x_d.col(k + 1) - traj.x_d.col(k))
                                .norm() /
                                std::pow(dt, 3));
  }
  for (int k = 1; k + 1 < K; ++k) {
    const double t = traj.times[k];
    if (std::abs(t - ramp_end) < 2 * dt || std::abs(traj.duration - t - ramp_end) < 2 * dt)
      continue;
    const Eigen::VectorXd central = (traj.x_d.col(k + 1) - traj.x_d.col(k - 1)) / (2 * dt);
    const double tol = 2 * dt * dt / 6 * third + 8 * kEps * traj.x_d.col(k).norm() / dt;
    EXPECT_LE((central - traj.xdot_d.col(k)).norm(), tol) << k;
  }
}

TEST(TrajectoryTest, CuspStopsTheCarAndItDoesNotSteerThere) {
  const Vehicle vehicle = CatMobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, kNodes);
  const TrajectoryOptions options = UniformOptions();
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const int K = traj.num_points();
  int cusps = 0;
  for (int k = 0; k + 1 < K; ++k) {
    const double v0 = traj.u_ff(InputIndex::kSpeed, k);
    const double v1 = traj.u_ff(InputIndex::kSpeed, k + 1);
    if (!(v0 > 0 && v1 <= 0) && !(v0 < 0 && v1 >= 0)) continue;
    if (k + 1 == K - 1 && v1 == 0) continue;  // the path's end, not a cusp
    ++cusps;
    // The path reverses at s = 1/2: the speed's zero lies between the set
    // points around it.
    EXPECT_LE(traj.s[k], 0.5);
    EXPECT_GE(traj.s[k + 1], 0.5);
    for (int j : {k, k + 1}) {
      const double ds = std::abs(traj.s[j] - 0.5);
      // Near the cusp |u_speed(s)| <= 2 pi a |s - 1/2| and |u_steer(s)| <=
      // 4 pi b |s - 1/2| (slopes of the known inputs); times ds/dt, plus the
      // path interpolation's relative error (far below 1e-6 at N = 400).
      const double rate = traj.path_rate[j];
      EXPECT_LE(std::abs(traj.u_ff(InputIndex::kSpeed, j)),
                rate * 2 * M_PI * kCuspA * ds * (1 + 1e-6) + 1e-12);
      EXPECT_LE(std::abs(traj.u_ff(InputIndex::kSteerRate, j)),
                rate * 4 * M_PI * kCuspB * ds * (1 + 1e-6) + 1e-12);
    }
  }
  EXPECT_EQ(cusps, 1);
}

TEST(TrajectoryTest, SteeringAtACuspIsTimedByTheSteerRateLimit) {
  // A short forward-backward wiggle while steering all the way: steering
  // dominates the generalized path speed, so the cruise steers at
  // max_steer_rate throughout, through the stop at the cusp.
  const Vehicle vehicle = CatMobile(1);
  const TrajectoryOptions options = UniformOptions();
  const double b = 12.0 * kDeg;  // steer 0 -> 12 deg, rad per unit s
  const double a = 0.25 * b / options.max_steer_rate * options.max_speed;
  const auto input = [&](double s) -> Eigen::Vector2d { return {a * std::sin(2 * M_PI * s), b}; };
  const Path path = IntegratePath(vehicle, Start(vehicle), input, kNodes);
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const int K = traj.num_points();
  // Loss of the limit from rounding T up to whole intervals.
  const double loss = traj.dt / traj.duration;
  int cusp = -1;
  for (int k = 0; k + 1 < K; ++k) {
    if (traj.u_ff(InputIndex::kSpeed, k) > 0 && traj.u_ff(InputIndex::kSpeed, k + 1) <= 0) {
      cusp = k;
    }
  }
  ASSERT_GE(cusp, 0);
  for (int j : {cusp, cusp + 1}) {
    EXPECT_NEAR(std::abs(traj.u_ff(InputIndex::kSteerRate, j)), options.max_steer_rate,
                options.max_steer_rate * loss * (1 + 1e-9))
        << j;
  }
  // The steering the path asks for is all done: int steer_rate dt = b
  // (trapezoid rule, exact for the piecewise-linear profile apart from the
  // two kinks, each off by at most slope jump * dt^2 / 4).
  double turned = 0;
  for (int k = 0; k + 1 < K; ++k) {
    turned += 0.5 * traj.dt *
              (traj.u_ff(InputIndex::kSteerRate, k) + traj.u_ff(InputIndex::kSteerRate, k + 1));
  }
  const double slope = options.max_steer_rate / (options.ramp_fraction * traj.duration);
  EXPECT_NEAR(turned, b, 2 * slope * traj.dt * traj.dt / 4 + 1e-12);
  EXPECT_NEAR(traj.x_d(StateIndex::kSteer, K - 1), b, 1e-9);
}

TEST(TrajectoryTest, VelocityProfileRampsFromMinSpeedToMaxSpeedAndBack) {
  const Vehicle vehicle = CatMobile(1);
  const double length = 2.0;  // m, straight ahead
  const auto input = [&](double) -> Eigen::Vector2d { return {length, 0.0}; };
  const Path path = IntegratePath(vehicle, Start(vehicle), input, kNodes);
  const TrajectoryOptions options = UniformOptions();
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, options);
  const int K = traj.num_points();
  const Eigen::VectorXd v = traj.u_ff.row(InputIndex::kSpeed).transpose();
  // Rounding T up to whole intervals slows the profile by at most dt / T.
  const double loss = traj.dt / traj.duration;
  EXPECT_NEAR(v[0], options.min_speed, options.min_speed * loss);
  EXPECT_NEAR(v[K - 1], options.min_speed, options.min_speed * loss);
  const double ramp = options.ramp_fraction * traj.duration;
  // Roundoff floor of a set-point speed: the nodes hold positions to
  // eps |x|, the interpolant's slope divides node differences by 1/N
  // (times at most 3/2), and ds/dt scales it; a second difference adds 4.
  const double floor = 4 * 1.5 * kNodes * 4 * kEps * path.nodes.cwiseAbs().maxCoeff() *
                       traj.path_rate.maxCoeff();
  for (int k = 0; k < K; ++k) {
    const double t = traj.times[k];
    EXPECT_LE(v[k], options.max_speed * (1 + 1e-12));
    if (t >= ramp + 1e-9 && t <= traj.duration - ramp - 1e-9) {
      EXPECT_NEAR(v[k], options.max_speed, options.max_speed * loss) << k;
    }
    // Inside a ramp the speed is linear in time: zero second difference.
    if (k >= 1 && k + 1 < K) {
      const double t0 = traj.times[k - 1], t1 = traj.times[k + 1];
      const bool in_up = t1 <= ramp - 1e-9;
      const bool in_down = t0 >= traj.duration - ramp + 1e-9;
      if (in_up || in_down) {
        EXPECT_NEAR(v[k + 1] - 2 * v[k] + v[k - 1], 0.0, floor) << k;
      }
      if (in_up) {
        EXPECT_GT(v[k + 1], v[k]);
      }
      if (in_down) {
        EXPECT_LT(v[k + 1], v[k]);
      }
    }
  }
  // The car covers the path's length: int speed dt (trapezoid; each of the
  // two kinks costs at most slope jump * dt^2 / 4).
  double distance = 0;
  for (int k = 0; k + 1 < K; ++k) distance += 0.5 * traj.dt * (v[k] + v[k + 1]);
  const double slope = (options.max_speed - options.min_speed) / ramp;
  EXPECT_NEAR(distance, length, 2 * slope * traj.dt * traj.dt / 4 + 1e-12);
}

TEST(TrajectoryTest, OptionsRejectEachBadFieldByName) {
  const auto expect_throw_naming = [](TrajectoryOptions o, const std::string& field) {
    try {
      o.Validate();
      ADD_FAILURE() << field << " not rejected";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  TrajectoryOptions o;
  EXPECT_NO_THROW(o.Validate());
  o = {};
  o.max_speed = -1;
  expect_throw_naming(o, "max_speed");
  o = {};
  o.min_speed = 1.0;  // above max_speed
  expect_throw_naming(o, "min_speed");
  o = {};
  o.ramp_fraction = 0.6;
  expect_throw_naming(o, "ramp_fraction");
  o = {};
  o.set_point_interval = 0;
  expect_throw_naming(o, "set_point_interval");
  o = {};
  o.max_steer_rate = std::numeric_limits<double>::quiet_NaN();
  expect_throw_naming(o, "max_steer_rate");
  o = {};
  o.max_acceleration = 0;
  expect_throw_naming(o, "max_acceleration");
  o = {};
  o.max_jackknife_rate = -0.1;
  expect_throw_naming(o, "max_jackknife_rate");
}

TEST(TrajectoryTest, RejectsAPathOfTheWrongShapeOrThatDoesNotMove) {
  const Vehicle vehicle = CatMobile(1);
  const TrajectoryOptions options = UniformOptions();
  const Eigen::MatrixXd nodes = Eigen::MatrixXd::Zero(5, 11);
  const Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(2, 11);
  const auto message = [&](const Eigen::MatrixXd& x, const Eigen::MatrixXd& u) {
    try {
      GenerateTrajectory(vehicle, x, u, options);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(Eigen::MatrixXd::Zero(4, 11), inputs).find("nodes"), std::string::npos);
  EXPECT_NE(message(nodes, Eigen::MatrixXd::Zero(2, 10)).find("inputs"), std::string::npos);
  EXPECT_NE(message(nodes, inputs).find("does not move"), std::string::npos);
}

TEST(TrajectoryTest, EvaluateInterpolatesBetweenSetPointsAndHoldsOutside) {
  const Vehicle vehicle = CatMobile(1);
  const Path path = IntegratePath(vehicle, Start(vehicle), CuspInput, 50);
  const Trajectory traj = GenerateTrajectory(vehicle, path.nodes, path.inputs, {});
  const int K = traj.num_points();
  Eigen::VectorXd x;
  Eigen::Vector2d u;
  const int k = K / 3;
  EvaluateTrajectory(traj, traj.times[k], &x, &u);
  EXPECT_LE((x - traj.x_d.col(k)).norm(), 1e-12);
  EvaluateTrajectory(traj, traj.times[k] + 0.25 * traj.dt, &x, &u);
  EXPECT_LE((x - (0.75 * traj.x_d.col(k) + 0.25 * traj.x_d.col(k + 1))).norm(), 1e-12);
  EXPECT_LE((u - (0.75 * traj.u_ff.col(k) + 0.25 * traj.u_ff.col(k + 1))).norm(), 1e-12);
  EvaluateTrajectory(traj, -1.0, &x, &u);
  EXPECT_EQ(x, traj.x_d.col(0));
  EvaluateTrajectory(traj, traj.duration + 1.0, &x, &u);
  EXPECT_EQ(x, traj.x_d.col(K - 1));
  EXPECT_EQ(SetPointInterval(traj, traj.duration), K - 2);
  EXPECT_EQ(SetPointInterval(traj, traj.times[k] + 0.5 * traj.dt), k);
}

}  // namespace cartrailer::trajectory_test
