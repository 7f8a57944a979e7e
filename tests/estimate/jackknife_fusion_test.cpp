// Dead reckoning that fuses the hitch encoders (issue 11 item 8,
// DeadReckoningOptions::jackknife_fusion):
// - the prediction's Jacobians (DeadReckoningStep) against central
//   differences, for 0..3 trailers at a zero, a near-singular and a random
//   point;
// - against exact motion with a known wheel-radius error: the car and its
//   trailers integrated finely (RK4 of the model's kinematics) while the
//   encoders count with a radius 1 % off and an arbitrary phase; the filter
//   recovers the travel scale and lands near the true pose, where the plain
//   dead reckoning is off by about the 1 %;
// - with no trailer it is the plain dead reckoning (at the midpoint
//   heading); its covariance stays
//   symmetric and positive semi-definite; bad options are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "../common/catmobile.h"
#include "cartrailer/estimate/dead_reckoning.h"
#include "cartrailer/estimate/steering_calibration.h"
#include "cartrailer/model/error.h"

namespace cartrailer::jackknife_fusion_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

struct Step {
  Eigen::VectorXd x_next, J_scale, J_steer;
  Eigen::MatrixXd J_x;
};

Step StepAt(const Vehicle& v, const Eigen::VectorXd& x, double scale, double ds) {
  Step s;
  DeadReckoningStepWorkspace w;
  DeadReckoningStep(v, x, scale, ds, &s.x_next, &s.J_x, &s.J_scale, &s.J_steer, &w);
  return s;
}

// Central differences of x_next with respect to x, the scale and the
// steering; the truncation error is O(h^2) and rounding O(eps / h): h = 1e-6
// gives about 1e-10 on entries of order 1, checked at 1e-7.
void ExpectJacobiansMatchCentralDifferences(const Vehicle& v, const Eigen::VectorXd& x, double scale, double ds) {
  const double h = 1e-6, tol = 1e-7;
  const Step s = StepAt(v, x, scale, ds);
  const int n = v.state_dim();
  for (int c = 0; c < n; ++c) {
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    Eigen::VectorXd fd = (StepAt(v, xp, scale, ds).x_next - StepAt(v, xm, scale, ds).x_next) / (2 * h);
    if (c == StateIndex::kSteer) {
      // The steering is not predicted: x_next's steer is x's, so the column
      // the filter uses is zero except (steer, steer), and the effect of the
      // steering on the rest is J_xnext_steer.
      Eigen::VectorXd rest = fd;
      rest[StateIndex::kSteer] = 0.0;
      EXPECT_LT((rest - s.J_steer).cwiseAbs().maxCoeff(), tol) << "d x_next / d steer";
      EXPECT_EQ(s.J_x(StateIndex::kSteer, c), 1.0);
      EXPECT_EQ(s.J_x.col(c).cwiseAbs().sum(), 1.0);
      continue;
    }
    EXPECT_LT((fd - s.J_x.col(c)).cwiseAbs().maxCoeff(), tol) << "column " << c << " of J_xnext_x";
  }
  const Eigen::VectorXd fd_scale =
      (StepAt(v, x, scale + h, ds).x_next - StepAt(v, x, scale - h, ds).x_next) / (2 * h);
  EXPECT_LT((fd_scale - s.J_scale).cwiseAbs().maxCoeff(), tol) << "J_xnext_scale";
}

TEST(DeadReckoningStep, JacobiansMatchCentralDifferencesAtZeroNearSingularAndRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    const int n = v.state_dim();
    // Zero: steering 0, every body aligned.
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    // Near singular: steering near the hard stop, hitches near 90 deg.
    Eigen::VectorXd near = Eigen::VectorXd::Zero(n);
    near[StateIndex::kSteer] = Deg(14.9);
    for (int i = 1; i <= trailers; ++i) near[StateIndex::Heading(i)] = near[StateIndex::Heading(i - 1)] - Deg(89.0);
    Eigen::VectorXd random(n);
    for (int i = 0; i < n; ++i) random[i] = angle(rng);
    random[StateIndex::kSteer] = 0.2 * angle(rng);
    for (const Eigen::VectorXd& x : {zero, near, random}) {
      for (double ds : {0.01, -0.03}) {
        SCOPED_TRACE(::testing::Message() << trailers << " trailers, ds " << ds << ", x " << x.transpose());
        ExpectJacobiansMatchCentralDifferences(v, x, 0.99, ds);
      }
    }
  }
}

std::int64_t Quantize(double value, double resolution, double phase) {
  return static_cast<std::int64_t>(std::floor(value / resolution + phase));
}

struct Drive {
  Eigen::VectorXd truth, fused, plain;
  double scale = 1.0, scale_stddev = 0.0;
  std::int64_t edges = 0;
  double largest_jackknife = 0.0;
  Eigen::MatrixXd covariance;
};

// The truth: a car with `trailers` trailers drives forward 6 m, then back
// 0.5 m, its steering a sine of the travel; RK4 of the model's kinematics in
// steps of 0.5 mm. The encoders are those of the CATmobile on wheels of
// radius true_scale * 5.5 in (K_drv assumes 5.5 in), each with its own
// phase, read every 5 ms at 0.15 m/s.
Drive DriveWithRadiusError(int trailers, double true_scale) {
  const Vehicle v = Catmobile(trailers);
  const int n = v.state_dim();
  const EncoderSpec spec;
  SteeringGeometry geometry;
  geometry.wheelbase = v.params().wheelbase;
  const double metres_per_count = true_scale * spec.K_drv();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  double rolled_left = 0.0, rolled_right = 0.0;
  auto steer_at = [](double travel) { return Deg(12.0) * std::sin(2.0 * M_PI * travel / 2.5); };
  auto counts_of = [&]() {
    EncoderCounts c;
    c.drive = 0;
    c.steer = Quantize(x[StateIndex::kSteer], spec.K_str(), 0.5);
    c.front_left = Quantize(rolled_left, metres_per_count, 0.37);
    c.front_right = Quantize(rolled_right, metres_per_count, 0.83);
    for (int i = 1; i <= trailers; ++i) c.jackknife.push_back(Quantize(Vehicle::Jackknife(x, i), spec.K_jack(), 0.29));
    return c;
  };
  // The estimators start from the truth at rest and its counts.
  DeadReckoningOptions plain_options;
  plain_options.front_wheel_distance = true;
  plain_options.geometry = geometry;
  DeadReckoningOptions fused_options = plain_options;
  fused_options.jackknife_fusion = true;
  Eigen::VectorXd x0 = x;
  x0[StateIndex::kSteer] = spec.K_str() * static_cast<double>(counts_of().steer);  // what the counts say
  DeadReckoning plain(v, spec, x0, counts_of(), plain_options);
  DeadReckoning fused(v, spec, x0, counts_of(), fused_options);
  Drive out;
  const double speed = 0.15, period = 0.005, h = 0.0005;
  const int substeps = static_cast<int>(std::lround(speed * period / h));
  double travel = 0.0;
  auto rk4 = [&](double ds) {
    auto f = [&](const Eigen::VectorXd& y) {
      Eigen::VectorXd f1;
      v.DriveColumn(y, &f1, nullptr);
      return Eigen::VectorXd(f1);
    };
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * ds * k1), k3 = f(x + 0.5 * ds * k2), k4 = f(x + ds * k3);
    x += ds / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  };
  for (double leg : {6.0, -0.5}) {
    const double sign = leg > 0 ? 1.0 : -1.0;
    const int ticks = static_cast<int>(std::lround(std::abs(leg) / (speed * period)));
    for (int k = 0; k < ticks; ++k) {
      for (int j = 0; j < substeps; ++j) {
        const double ds = sign * h;
        const double steer = steer_at(travel + 0.5 * std::abs(ds));  // at the substep's midpoint
        x[StateIndex::kSteer] = steer;
        rk4(ds);
        const FrontWheelArcs arcs = FrontWheelArcLengths(geometry, steer, ds);
        rolled_left += arcs.left;
        rolled_right += arcs.right;
        travel += std::abs(ds);
        x[StateIndex::kSteer] = steer_at(travel);
      }
      for (int i = 1; i <= trailers; ++i) {
        out.largest_jackknife = std::max(out.largest_jackknife, std::abs(Vehicle::Jackknife(x, i)));
      }
      const EncoderCounts c = counts_of();
      plain.Update(c);
      fused.Update(c);
    }
  }
  out.truth = x;
  out.fused = fused.estimate();
  out.plain = plain.estimate();
  out.scale = fused.travel_scale();
  out.covariance = fused.covariance();
  out.scale_stddev = std::sqrt(out.covariance(n, n));
  out.edges = fused.num_edges();
  return out;
}

TEST(JackknifeFusion, OnExactMotionWithAOnePercentRadiusErrorRecoversTheScaleAndThePose) {
  for (int trailers = 1; trailers <= 3; ++trailers) {
    SCOPED_TRACE(::testing::Message() << trailers << " trailers");
    const double true_scale = 0.99;
    const Drive d = DriveWithRadiusError(trailers, true_scale);
    const double fused_error = (d.fused.head(2) - d.truth.head(2)).norm();
    const double plain_error = (d.plain.head(2) - d.truth.head(2)).norm();
    std::printf("%d trailers: scale %.5f (sd %.5f, true %.5f), %lld edges, largest jackknife %.1f deg; "
                "position error fused %.2f mm, plain %.2f mm; heading0 error fused %.4f deg, plain %.4f deg\n",
                trailers, d.scale, d.scale_stddev, true_scale, static_cast<long long>(d.edges),
                d.largest_jackknife * 180 / M_PI, fused_error * 1e3, plain_error * 1e3,
                (d.fused - d.truth)[StateIndex::Heading(0)] * 180 / M_PI,
                (d.plain - d.truth)[StateIndex::Heading(0)] * 180 / M_PI);
    ASSERT_LT(d.largest_jackknife, Deg(80.0));  // a drive the model holds (no jackknifing)
    EXPECT_GT(d.edges, 100);
    // The scale to within 0.02 % (its prior: 2 %; measured 0.006 %), and
    // inside 3 of its standard deviations.
    EXPECT_NEAR(d.scale, true_scale, 2e-4);
    EXPECT_LT(std::abs(d.scale - true_scale), 3.0 * d.scale_stddev);
    // The plain dead reckoning carries the 1 % over the ~5 m net
    // displacement (74 mm); the fused one removes nearly all of it (0.4 mm).
    EXPECT_GT(plain_error, 0.02);
    EXPECT_LT(fused_error, 0.05 * plain_error);
    for (int i = 1; i <= trailers; ++i) {
      EXPECT_NEAR(Vehicle::Jackknife(d.fused, i), Vehicle::Jackknife(d.truth, i), Deg(0.2)) << "jackknife " << i;
    }
    // The covariance stays symmetric and positive semi-definite.
    EXPECT_LT((d.covariance - d.covariance.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.covariance);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12);
  }
}

TEST(JackknifeFusion, WithTheTrueRadiusItStaysAtScaleOneAndAsGoodAsThePlainDeadReckoning) {
  const Drive d = DriveWithRadiusError(1, 1.0);
  EXPECT_NEAR(d.scale, 1.0, 1e-3);
  const double fused_error = (d.fused.head(2) - d.truth.head(2)).norm();
  const double plain_error = (d.plain.head(2) - d.truth.head(2)).norm();
  EXPECT_LT(fused_error, std::max(2.0 * plain_error, 5e-3)) << "plain " << plain_error;
}

TEST(JackknifeFusion, WithoutTrailersItIsThePlainDeadReckoningAtTheMidpointHeading) {
  const Drive d = DriveWithRadiusError(0, 1.0);
  EXPECT_EQ(d.edges, 0);
  EXPECT_EQ(d.scale, 1.0);  // nothing observes it
  // The plain dead reckoning's Euler step lags the heading by half a step:
  // over 6.5 m at a curvature up to 0.32 / m that is about a millimetre.
  EXPECT_LT((d.fused - d.plain).head(2).norm(), 2e-3);
  EXPECT_LE((d.fused - d.truth).head(2).norm(), (d.plain - d.truth).head(2).norm() + 1e-4);
}

TEST(JackknifeFusion, OptionsOutOfRangeAreRefusedNamingTheField) {
  const Vehicle v = Catmobile(1);
  EncoderCounts c;
  c.jackknife = {0};
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
  DeadReckoningOptions o;
  o.jackknife_fusion = true;
  o.scale_stddev = 0.0;
  try {
    DeadReckoning dr(v, EncoderSpec{}, x0, c, o);
    FAIL() << "accepted scale_stddev = 0";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scale_stddev"), std::string::npos) << e.what();
  }
  o.scale_stddev = 0.02;
  o.edge_noise = std::nan("");
  EXPECT_THROW(DeadReckoning(v, EncoderSpec{}, x0, c, o), Error);
  o.edge_noise = 1e-4;
  o.travel_noise_fraction = -1.0;
  EXPECT_THROW(DeadReckoning(v, EncoderSpec{}, x0, c, o), Error);
  o.travel_noise_fraction = 0.0;
  EXPECT_NO_THROW(DeadReckoning(v, EncoderSpec{}, x0, c, o));
}

}  // namespace
}  // namespace cartrailer::jackknife_fusion_test
