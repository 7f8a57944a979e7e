#include "cartrailer/estimate/steering_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "cartrailer/estimate/encoders.h"
#include "cartrailer/model/error.h"

namespace cartrailer::steering_calibration_test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInch = 0.0254;
constexpr double kEps = std::numeric_limits<double>::epsilon();
double Deg(double degrees) { return degrees * kPi / 180.0; }

// The CATmobile, typed in from paper-experiments.md (not the defaults).
SteeringGeometry CatMobile() {
  SteeringGeometry g;
  g.wheelbase = 26.5 * kInch;
  g.kingpin_offset = 5.9375 * kInch;
  g.wheel_offset = 1.75 * kInch;
  return g;
}

// Independent geometry, from explicit 2-D coordinates in the car frame
// (rear-axle midpoint at the origin, x forward, y left): the ICR on the rear
// axle line at (0, l1 / tan x3); each kingpin at (l1, +-d1); each wheel's
// axle is the line from its kingpin to the ICR, and the contact point sits d2
// outward along it (to +y for the left wheel, -y for the right one). Valid
// while neither kingpin passes the ICR laterally, |x3| < atan(l1/d1).
struct ExplicitWheels {
  Eigen::Vector2d icr;
  Eigen::Vector2d contact_left, contact_right;
};
ExplicitWheels ExplicitGeometry(const SteeringGeometry& g, double x3) {
  ExplicitWheels w;
  w.icr = Eigen::Vector2d(0.0, g.wheelbase / std::tan(x3));
  const Eigen::Vector2d kl(g.wheelbase, g.kingpin_offset), kr(g.wheelbase, -g.kingpin_offset);
  Eigen::Vector2d axle_l = (w.icr - kl).normalized();
  Eigen::Vector2d axle_r = (w.icr - kr).normalized();
  if (axle_l.y() < 0.0) axle_l = -axle_l;  // outward = to the left
  if (axle_r.y() > 0.0) axle_r = -axle_r;  // outward = to the right
  w.contact_left = kl + g.wheel_offset * axle_l;
  w.contact_right = kr + g.wheel_offset * axle_r;
  return w;
}
double ExplicitRatio(const SteeringGeometry& g, double x3) {
  const ExplicitWheels w = ExplicitGeometry(g, x3);
  return (w.contact_left - w.icr).norm() / (w.contact_right - w.icr).norm();
}

// Eqs. (22)-(24) typed in literally from the paper, x3 != 0.
double LiteralEquation22(const SteeringGeometry& g, double x3) {
  const double l1 = g.wheelbase, d1 = g.kingpin_offset, d2 = g.wheel_offset;
  const double sg = x3 > 0 ? 1.0 : -1.0, a = std::abs(x3);
  const double x3l = sg * std::atan(l1 * std::sin(a) / (l1 * std::cos(a) - sg * d1 * std::sin(a)));
  const double x3r = sg * std::atan(l1 * std::sin(a) / (l1 * std::cos(a) + sg * d1 * std::sin(a)));
  return (l1 - sg * d2 * std::sin(std::abs(x3l))) * std::sin(std::abs(x3r)) /
         ((l1 + sg * d2 * std::sin(std::abs(x3r))) * std::sin(std::abs(x3l)));
}

const std::vector<double> kTestAnglesDeg = {-75, -60, -45, -30, -15, -12, -7, -3, -0.5, -1e-3,
                                            1e-3, 0.5, 3, 7, 12, 15, 30, 45, 60, 75};

TEST(SteeringCalibration, RatioEqualsDistanceRatioFromIcrToContactPoints) {
  const SteeringGeometry g = CatMobile();
  for (double deg : kTestAnglesDeg) {
    // Both sides are a few dozen flops on well-conditioned quantities: the
    // ICR-to-contact distances are huge near x3 = 0 but each is accurate to
    // a few eps relative, and so is their ratio; 100 eps leaves a margin.
    const double x3 = Deg(deg);
    const double tol = 100.0 * kEps;
    EXPECT_NEAR(SteeringRatio(g, x3), ExplicitRatio(g, x3), tol) << "x3 = " << deg << " deg";
  }
}

TEST(SteeringCalibration, KinematicsContactPointsMatchExplicitGeometry) {
  const SteeringGeometry g = CatMobile();
  for (double deg : kTestAnglesDeg) {
    const double x3 = Deg(deg);
    const ExplicitWheels w = ExplicitGeometry(g, x3);
    const FrontWheelKinematics k = ComputeFrontWheelKinematics(g, x3);
    // Coordinates of O(l1): absolute roundoff a few eps * l1.
    const double tol = 100.0 * kEps * g.wheelbase;
    EXPECT_NEAR((k.contact_left - w.contact_left).norm(), 0.0, tol) << deg;
    EXPECT_NEAR((k.contact_right - w.contact_right).norm(), 0.0, tol) << deg;
  }
}

TEST(SteeringCalibration, RatioEqualsLiteralEquation22) {
  const SteeringGeometry g = CatMobile();
  for (double deg : kTestAnglesDeg) {
    const double x3 = Deg(deg);
    // The literal form divides sin|x3r| by sin|x3l|, both ~|x3|: relative
    // roundoff a few eps / |x3| at worst near 0.
    const double tol = 100.0 * kEps / std::abs(x3);
    EXPECT_NEAR(SteeringRatio(g, x3), LiteralEquation22(g, x3), tol) << deg;
  }
}

TEST(SteeringCalibration, WheelAnglesAreEquations23And24) {
  const SteeringGeometry g = CatMobile();
  const double l1 = g.wheelbase, d1 = g.kingpin_offset;
  for (double deg : kTestAnglesDeg) {
    const double x3 = Deg(deg), sg = x3 > 0 ? 1.0 : -1.0, a = std::abs(x3);
    const FrontWheelKinematics k = ComputeFrontWheelKinematics(g, x3);
    EXPECT_NEAR(k.steer_left,
                sg * std::atan(l1 * std::sin(a) / (l1 * std::cos(a) - sg * d1 * std::sin(a))),
                10 * kEps) << deg;
    EXPECT_NEAR(k.steer_right,
                sg * std::atan(l1 * std::sin(a) / (l1 * std::cos(a) + sg * d1 * std::sin(a))),
                10 * kEps) << deg;
    // Paper IV-D: x3l always leads x3 while x3r always lags.
    EXPECT_GT(k.steer_left, x3) << deg;
    EXPECT_LT(k.steer_right, x3) << deg;
  }
}

TEST(SteeringCalibration, RatioIsOneAndContinuousAtZero) {
  const SteeringGeometry g = CatMobile();
  EXPECT_DOUBLE_EQ(SteeringRatio(g, 0.0), 1.0);
  // Continuity: |r(x) - 1| <= max|r'| |x|, max|r'| < 1 on [-15, 15] deg.
  for (double x : {1e-12, -1e-12, 1e-8, -1e-8}) {
    EXPECT_LE(std::abs(SteeringRatio(g, x) - 1.0), std::abs(x) + 4 * kEps) << x;
  }
  // Left turn (x3 > 0): the left wheel is inside, rolls less.
  EXPECT_LT(SteeringRatio(g, 1e-8), 1.0);
  EXPECT_GT(SteeringRatio(g, -1e-8), 1.0);
}

TEST(SteeringCalibration, RatioOfMirroredAngleIsReciprocal) {
  // Mirroring the car swaps the two wheels: r(-x3) = 1 / r(x3). This is the
  // "not quite antisymmetric" of paper IV-D.
  const SteeringGeometry g = CatMobile();
  for (double deg : {0.5, 7.0, 15.0, 49.0, 89.0}) {
    EXPECT_NEAR(SteeringRatio(g, Deg(deg)) * SteeringRatio(g, -Deg(deg)), 1.0, 10 * kEps) << deg;
  }
}

TEST(SteeringCalibration, DerivativeMatchesCentralDifferences) {
  // Points: zero, near the invertibility limit (where r' vanishes), and
  // random. Central differences with h = 1e-5: truncation h^2 |r'''| / 6
  // (|r'''| < 10 per rad^3 here: 2e-10) plus roundoff eps / h (2e-11).
  const SteeringGeometry g = CatMobile();
  const double h = 1e-5, tol = 1e-9;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.5, 1.5);
  std::vector<double> points = {0.0, Deg(49.5), Deg(-49.6)};
  for (int i = 0; i < 10; ++i) points.push_back(uniform(rng));
  for (double x : points) {
    const double fd = (SteeringRatio(g, x + h) - SteeringRatio(g, x - h)) / (2 * h);
    EXPECT_NEAR(SteeringRatioDerivative(g, x), fd, tol) << x;
  }
}

TEST(SteeringCalibration, FrontWheelArcLengthsMatchSimulatedContactPaths) {
  // Move the car along its circle in small rigid steps (closed-form pose of
  // the rear-axle midpoint), place the explicit contact points in the world
  // and sum their chords. A chord of an arc with angle dpsi is short by
  // R dpsi^3 / 24 (to leading order), so the sum is short by
  // R * Psi * dpsi^2 / 24 in all, Psi the total heading change.
  const SteeringGeometry g = CatMobile();
  const int kSteps = 20000;
  for (double deg : {-15.0, -7.0, -0.5, 0.5, 4.0, 12.0, 15.0, 45.0}) {
    for (double ds_total : {2.0, -1.5}) {
      const double x3 = Deg(deg);
      const double kappa = std::tan(x3) / g.wheelbase;  // eq. (21): heading' = tan(x3)/l1
      const ExplicitWheels w = ExplicitGeometry(g, x3);
      Eigen::Vector2d prev_l, prev_r;
      double path_l = 0.0, path_r = 0.0;
      for (int k = 0; k <= kSteps; ++k) {
        const double s = ds_total * k / kSteps;
        const double psi = kappa * s;
        // Rear midpoint on its circle, started at the origin heading +x.
        const Eigen::Vector2d p(std::sin(psi) / kappa, (1.0 - std::cos(psi)) / kappa);
        const Eigen::Matrix2d rot = Eigen::Rotation2Dd(psi).toRotationMatrix();
        const Eigen::Vector2d cl = p + rot * w.contact_left, cr = p + rot * w.contact_right;
        if (k > 0) {
          path_l += (cl - prev_l).norm();
          path_r += (cr - prev_r).norm();
        }
        prev_l = cl;
        prev_r = cr;
      }
      const double psi_total = std::abs(kappa * ds_total), dpsi = psi_total / kSteps;
      const double radius = 1.0 / std::abs(kappa) + 2 * g.wheelbase;  // >= R_l, R_r
      // Plus roundoff: each contact position is good to ~10 eps times the
      // largest coordinate involved (1/|kappa| in the circle formula), and
      // kSteps chords accumulate it.
      const double roundoff = kSteps * 10 * kEps * (1.0 / std::abs(kappa) + radius);
      const double tol = radius * psi_total * dpsi * dpsi / 24 + roundoff;
      const FrontWheelArcs arcs = FrontWheelArcLengths(g, x3, ds_total);
      const double sign = ds_total > 0 ? 1.0 : -1.0;
      EXPECT_NEAR(arcs.left, sign * path_l, tol) << deg << " " << ds_total;
      EXPECT_NEAR(arcs.right, sign * path_r, tol) << deg << " " << ds_total;
      // And the ratio of the two is eq. (22).
      EXPECT_NEAR(arcs.left / arcs.right, SteeringRatio(g, x3), 1e-14) << deg;
    }
  }
}

TEST(SteeringCalibration, FrontWheelArcLengthsEqualDsStraightAhead) {
  const SteeringGeometry g = CatMobile();
  const FrontWheelArcs at0 = FrontWheelArcLengths(g, 0.0, 0.3);
  EXPECT_DOUBLE_EQ(at0.left, 0.3);
  EXPECT_DOUBLE_EQ(at0.right, 0.3);
  // Continuity: |dS/ds - 1| grows like (d1 + d2) |x3| / l1.
  const double x = 1e-9, bound = (g.kingpin_offset + g.wheel_offset) / g.wheelbase * x + 4 * kEps;
  for (double s : {x, -x}) {
    const FrontWheelArcs a = FrontWheelArcLengths(g, s, 1.0);
    EXPECT_LE(std::abs(a.left - 1.0), bound);
    EXPECT_LE(std::abs(a.right - 1.0), bound);
  }
  EXPECT_THROW(FrontWheelArcLengths(g, kPi / 2, 1.0), Error);
}

TEST(SteeringCalibration, InvertibilityLimitIsWhereDerivativeChangesSign) {
  const SteeringGeometry g = CatMobile();
  const SteeringInvertibility inv = ComputeSteeringInvertibility(g);
  // Finite differences of the ratio itself (not the analytic derivative)
  // on either side of each limit: r'' ~ 0.5 per rad^2 there, so a step of
  // 1e-4 rad moves r' by 5e-5, far above the difference's error (~1e-11).
  const double d = 1e-4, h = 1e-6;
  auto fd = [&](double x) { return (SteeringRatio(g, x + h) - SteeringRatio(g, x - h)) / (2 * h); };
  EXPECT_LT(fd(inv.positive_limit - d), 0.0);
  EXPECT_GT(fd(inv.positive_limit + d), 0.0);
  EXPECT_GT(fd(inv.negative_limit - d), 0.0);
  EXPECT_LT(fd(inv.negative_limit + d), 0.0);
  // Strictly decreasing on a fine grid over [-a, a].
  double prev = SteeringRatio(g, -inv.a);
  for (int k = 1; k <= 10000; ++k) {
    const double r = SteeringRatio(g, -inv.a + 2 * inv.a * k / 10000);
    EXPECT_LT(r, prev) << k;
    prev = r;
  }
  // By the mirror symmetry r(-x) = 1/r(x) the two limits are opposite.
  EXPECT_NEAR(inv.positive_limit, -inv.negative_limit, 1e-12);
  EXPECT_DOUBLE_EQ(inv.a, std::min(inv.positive_limit, -inv.negative_limit));
  // Independent answer: a brute-force argmin of eq. (22) on a 0.001 deg grid
  // (Python, outside this code base) gave 49.553 deg; paper IV-D reads ~50.
  EXPECT_NEAR(inv.a * 180 / kPi, 49.553, 0.001);
}

TEST(SteeringCalibration, SampleCoversFigure5Range) {
  const SteeringGeometry g = CatMobile();
  const std::vector<SteeringRatioSample> s = SampleSteeringRatio(g, 181);
  ASSERT_EQ(s.size(), 181u);
  EXPECT_DOUBLE_EQ(s.front().x3, -kPi / 2);
  EXPECT_DOUBLE_EQ(s.back().x3, kPi / 2);
  EXPECT_NEAR(s[90].x3, 0.0, 1e-15);
  EXPECT_NEAR(s[90].ratio, 1.0, 1e-15);
  for (const SteeringRatioSample& p : s) EXPECT_DOUBLE_EQ(p.ratio, SteeringRatio(g, p.x3));
  // At x3 = pi/2 the car pivots about its rear-axle midpoint: both wheels
  // are at the kingpin distance sqrt(l1^2 + d1^2), d2 inside / outside.
  const double k = std::hypot(g.wheelbase, g.kingpin_offset);
  EXPECT_NEAR(s.back().ratio, (k - g.wheel_offset) / (k + g.wheel_offset), 1e-15);
}

// Bound on the table's linear-interpolation error (see the .cpp): with h the
// x3 spacing, h^2 max|r'|^2 max|r''| / (8 min|r'|^3), the extrema sampled
// densely here from the analytic r' and central differences of it, plus the
// roundoff of inverting through r' (eps / min|r'|).
double InterpolationBound(const SteeringGeometry& g, double max_steer, int entries) {
  double min_d1 = 1e300, max_d1 = 0, max_d2 = 0;
  const double hh = 1e-5;
  for (int k = 0; k <= 3000; ++k) {
    const double x = -max_steer + 2 * max_steer * k / 3000;
    const double r1 = std::abs(SteeringRatioDerivative(g, x));
    const double r2 = std::abs(SteeringRatioDerivative(g, x + hh) -
                               SteeringRatioDerivative(g, x - hh)) / (2 * hh);
    min_d1 = std::min(min_d1, r1);
    max_d1 = std::max(max_d1, r1);
    max_d2 = std::max(max_d2, r2);
  }
  const double h = 2 * max_steer / (entries - 1);
  return h * h * max_d1 * max_d1 * max_d2 / (8 * min_d1 * min_d1 * min_d1) + 8 * kEps / min_d1;
}

TEST(SteeringCalibration, LookupTableRoundTripsWithinInterpolationBound) {
  const SteeringGeometry g = CatMobile();
  // The default table, and a coarse one whose bound is far from roundoff,
  // so that a wrong interpolation would show.
  for (int entries : {601, 7}) {
    SteeringTableOptions options;
    options.num_entries = entries;
    const SteeringLookupTable table = BuildSteeringLookupTable(g, options);
    ASSERT_EQ(static_cast<int>(table.ratio.size()), entries);
    const double bound = InterpolationBound(g, options.max_steer, entries);
    double worst = 0.0;
    for (int k = 0; k <= 7919; ++k) {
      const double x3 = -options.max_steer + 2 * options.max_steer * k / 7919;
      bool inside = false;
      const double back = SteerFromRatio(table, SteeringRatio(g, x3), &inside);
      EXPECT_TRUE(inside);
      worst = std::max(worst, std::abs(back - x3));
    }
    EXPECT_LE(worst, bound) << entries << " entries";
    if (entries == 601) {
      EXPECT_LT(bound, 2.6e-7);  // the figure the header promises
    }
  }
}

TEST(SteeringCalibration, LookupTableRejectsNonMonotoneRangeAndFlagsOutside) {
  const SteeringGeometry g = CatMobile();
  SteeringTableOptions too_wide;
  too_wide.max_steer = Deg(55);
  EXPECT_THROW(BuildSteeringLookupTable(g, too_wide), Error);
  SteeringTableOptions ok;
  ok.max_steer = Deg(49);
  EXPECT_NO_THROW(BuildSteeringLookupTable(g, ok));

  const SteeringLookupTable table = BuildSteeringLookupTable(g);
  bool inside = true;
  EXPECT_DOUBLE_EQ(SteerFromRatio(table, SteeringRatio(g, Deg(20)), &inside), Deg(15));
  EXPECT_FALSE(inside);
  EXPECT_DOUBLE_EQ(SteerFromRatio(table, SteeringRatio(g, Deg(-20)), &inside), Deg(-15));
  EXPECT_FALSE(inside);
}

TEST(Calibration, AccumulatesAbsoluteIncrementsNotNet) {
  std::vector<EncoderCounts> samples(4);
  // Left: |10| + |-5| + |7| = 22 counts (net 12). Right: 20 + 10 + 14 = 44 (net -24).
  const std::int64_t left[] = {100, 110, 105, 112};
  const std::int64_t right[] = {-6, -26, -16, -30};
  for (int k = 0; k < 4; ++k) {
    samples[k].front_left = left[k];
    samples[k].front_right = right[k];
  }
  const EncoderSpec spec;
  const FrontWheelDistances d = AccumulateFrontWheelDistances(samples, spec);
  const double k_drv = 2 * kPi * 5.5 * kInch / 4000;
  EXPECT_NEAR(d.left, 22 * k_drv, 1e-15);
  EXPECT_NEAR(d.right, 44 * k_drv, 1e-15);
}

TEST(Calibration, EstimatesSteeringFromQuantizedSinusoidalDrive) {
  // Truth: steering held at x3; the rear-axle midpoint goes back and forth,
  // s(t) = A sin(2 pi t / T), 3 cycles, sampled every 5 ms. Each front wheel
  // rolls R / |d| times s (its circle about the ICR, radius from the explicit
  // geometry). Counts are floor(distance / K + phase), 4000 counts/rev on a
  // 5.5 in wheel.
  //
  // Error bound: on each of the drive's monotone stretches (7 here: T / 4
  // is a whole number of samples, so the turnarounds are sampled exactly)
  // the quantized count misses the true travel by < 1 count, so each total
  // S is off by < 7 K. The worst ratio error follows from S_l +- 7K over
  // S_r -+ 7K; through the table it costs at most that / min|r'| in x3, plus
  // the table's interpolation bound.
  const SteeringGeometry g = CatMobile();
  const SteeringLookupTable table = BuildSteeringLookupTable(g);
  const double k_drv = 2 * kPi * 5.5 * kInch / 4000;
  const double amplitude = 1.0, period = 4.0, dt = 0.005;
  const int cycles = 3, samples_per_cycle = static_cast<int>(std::lround(period / dt));
  const int kStretches = 2 * cycles + 1;
  double min_slope = 1e300;
  for (int k = 0; k <= 300; ++k) {
    min_slope = std::min(min_slope, std::abs(SteeringRatioDerivative(g, Deg(-15 + 0.1 * k))));
  }
  const double table_bound = InterpolationBound(g, Deg(15), 601);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  for (double deg : {-7.0, 0.3, 4.0, 12.0}) {
    const double x3 = Deg(deg);
    const ExplicitWheels w = ExplicitGeometry(g, x3);
    const double d = std::abs(w.icr.y());
    const double rate_l = (w.contact_left - w.icr).norm() / d;
    const double rate_r = (w.contact_right - w.icr).norm() / d;
    const double phase_l = phase(rng), phase_r = phase(rng);
    std::vector<EncoderCounts> samples(cycles * samples_per_cycle + 1);
    for (size_t k = 0; k < samples.size(); ++k) {
      const double s = amplitude * std::sin(2 * kPi * (k * dt) / period);
      samples[k].front_left = static_cast<std::int64_t>(std::floor(rate_l * s / k_drv + phase_l));
      samples[k].front_right = static_cast<std::int64_t>(std::floor(rate_r * s / k_drv + phase_r));
    }
    const SteeringCalibrationResult result =
        EstimateInitialSteer(table, AccumulateFrontWheelDistances(samples, EncoderSpec{}));
    EXPECT_TRUE(result.inside_table);
    const double true_l = rate_l * 4 * amplitude * cycles, true_r = rate_r * 4 * amplitude * cycles;
    const double e = kStretches * k_drv, r = true_l / true_r;
    const double ratio_bound =
        std::max((true_l + e) / (true_r - e) - r, r - (true_l - e) / (true_r + e));
    EXPECT_NEAR(result.ratio, r, ratio_bound) << deg;
    const double bound = ratio_bound / min_slope + table_bound;
    EXPECT_NEAR(result.steer, x3, bound) << deg;
    EXPECT_LT(bound, Deg(0.1));  // so the brief's 0.1 deg follows from quantization
  }
}

TEST(Calibration, FlagsSteeringBeyondTable) {
  const SteeringGeometry g = CatMobile();
  const SteeringLookupTable table = BuildSteeringLookupTable(g);
  FrontWheelDistances d;
  d.right = 10.0;
  d.left = 10.0 * SteeringRatio(g, Deg(18));
  const SteeringCalibrationResult result = EstimateInitialSteer(table, d);
  EXPECT_FALSE(result.inside_table);
  EXPECT_DOUBLE_EQ(result.steer, Deg(15));
  d.left = 0.0;
  EXPECT_THROW(EstimateInitialSteer(table, d), Error);
}

}  // namespace
}  // namespace cartrailer::steering_calibration_test
