#include "../common/catmobile.h"
#include "cartrailer/estimate/dead_reckoning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "cartrailer/estimate/encoders.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/vehicle.h"

namespace cartrailer::dead_reckoning_test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInch = 0.0254;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDt = 0.005;  // paper III-B: 5 ms interrupt
// Encoder constants typed in from paper-experiments.md, not from EncoderSpec.
const double kDrv = 2 * kPi * 5.5 * kInch / 4000;  // m per drive count
const double kStr = 2 * kPi / 4000;                // rad per steering count
const double kJack = 2 * kPi / 2000;               // rad per jackknife count
const double kWheelbase = 26.5 * kInch;

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

// An encoder that reads floor(value / resolution + phase): exact
// quantization with an arbitrary (unknown) zero.
std::int64_t Quantize(double value, double resolution, double phase) {
  return static_cast<std::int64_t>(std::floor(value / resolution + phase));
}

TEST(DeadReckoningEncoderSpec, ConstantsAreCatMobileResolutions) {
  const EncoderSpec spec;
  EXPECT_NEAR(spec.K_drv(), kDrv, 4 * kEps * kDrv);
  EXPECT_NEAR(spec.K_drv() / kInch, 0.00863938, 1e-8);  // 2 pi 5.5 in / 4000
  EXPECT_NEAR(spec.K_str(), kStr, 4 * kEps * kStr);
  EXPECT_NEAR(spec.K_jack(), kJack, 4 * kEps * kJack);
  EncoderSpec bad;
  bad.jackknife_counts_per_rev = 0;
  EXPECT_THROW(ValidateEncoderSpec(bad), Error);
  bad = EncoderSpec{};
  bad.wheel_radius = -1;
  EXPECT_THROW(ValidateEncoderSpec(bad), Error);
}

// The distance profiles of the rear-axle midpoint: forward at 6 in/s, and
// back and forth (reversing through zero speed).
struct Profile {
  const char* name;
  std::function<double(double)> s;  // metres at time t
};
const std::vector<Profile>& Profiles() {
  static const std::vector<Profile> profiles = {
      {"forward", [](double t) { return 6 * kInch * t; }},
      {"back_and_forth", [](double t) { return 0.4 * std::sin(2 * kPi * t / 7.0); }},
  };
  return profiles;
}

TEST(DeadReckoning, StraightLineWithinOneDriveCount) {
  // Steering 0: heading stays exact, and x_hat - x0 = K (n(k) - n(0)) times
  // the heading's direction. Both counts are floors of the same continuous
  // distance, so K (n(k) - n(0)) is within one count K of the truth:
  // |p_hat - p| < K_drv (plus roundoff of 2000 additions, < 1e-12 m).
  const Vehicle car = CatMobile(0);
  Eigen::VectorXd x0(car.state_dim());
  x0 << 1.0, -2.0, 0.0, 0.3;
  const double phase = 0.37;
  for (const Profile& profile : Profiles()) {
    EncoderCounts counts;
    counts.drive = Quantize(profile.s(0), kDrv, phase);
    counts.steer = -777;
    DeadReckoning dr(car, EncoderSpec{}, x0, counts);
    double worst = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      const double s = profile.s(k * kDt);
      counts.drive = Quantize(s, kDrv, phase);
      dr.Update(counts);
      const Eigen::VectorXd& x = dr.estimate();
      const Eigen::Vector2d truth(1.0 + std::cos(0.3) * s, -2.0 + std::sin(0.3) * s);
      worst = std::max(worst, (x.head<2>() - truth).norm());
      ASSERT_EQ(x[StateIndex::Heading(0)], 0.3);
      ASSERT_EQ(x[StateIndex::kSteer], 0.0);
    }
    EXPECT_LT(worst, kDrv + 1e-12) << profile.name;
    EXPECT_GT(worst, 0.0) << profile.name;  // the quantization is really there
    EXPECT_EQ(dr.num_updates(), 2000);
  }
}

TEST(DeadReckoning, ConstantSteeringCircleWithinQuantizationAndEulerBound) {
  // Truth (closed form, eq. 21 with steer fixed): heading psi(s) = psi0 +
  // kappa s, kappa = tan(x3)/l1, and the midpoint on the circle of radius
  // 1/kappa. Dead reckoning with steps ds_k = K dn_k gives heading
  // psi0 + kappa s_hat exactly (s_hat = K (n(k) - n(0))), so:
  //   |heading error| <= kappa |s_hat - s| < kappa K;
  //   the position is explicit Euler along the true path parametrized by
  //   s_hat, each step off by at most kappa ds_k^2 / 2 (|d cos psi / ds| <=
  //   kappa), and the truth at s_hat is within |s_hat - s| < K of the truth
  //   at s: |p_hat - p| < K + (kappa / 2) sum ds_k^2.
  const Vehicle car = CatMobile(0);
  const double x3 = 10 * kPi / 180, psi0 = -0.8;
  const double kappa = std::tan(x3) / kWheelbase;
  Eigen::VectorXd x0(car.state_dim());
  x0 << 0.5, 0.25, x3, psi0;
  const double phase = 0.81;
  for (const Profile& profile : Profiles()) {
    EncoderCounts counts;
    counts.drive = Quantize(profile.s(0), kDrv, phase);
    counts.steer = 12345;  // held: the steering encoder does not move
    const std::int64_t n0 = counts.drive;
    DeadReckoning dr(car, EncoderSpec{}, x0, counts);
    const Eigen::Vector2d centre =
        x0.head<2>() + Eigen::Vector2d(-std::sin(psi0), std::cos(psi0)) / kappa;
    double sum_ds2 = 0.0, worst_p = 0.0, worst_h = 0.0;
    std::int64_t prev = n0;
    for (int k = 1; k <= 4000; ++k) {
      const double s = profile.s(k * kDt);
      counts.drive = Quantize(s, kDrv, phase);
      const double ds = kDrv * static_cast<double>(counts.drive - prev);
      sum_ds2 += ds * ds;
      prev = counts.drive;
      dr.Update(counts);
      const Eigen::VectorXd& x = dr.estimate();
      const double psi = psi0 + kappa * s;
      const Eigen::Vector2d p = centre + Eigen::Vector2d(std::sin(psi), -std::cos(psi)) / kappa;
      worst_p = std::max(worst_p, (x.head<2>() - p).norm());
      worst_h = std::max(worst_h, std::abs(x[StateIndex::Heading(0)] - psi));
      ASSERT_EQ(x[StateIndex::kSteer], x3);
    }
    const double roundoff = 4000 * 10 * kEps * (1.0 / kappa + 1.0);
    const double bound_p = kDrv + 0.5 * kappa * sum_ds2 + roundoff;
    EXPECT_LT(worst_p, bound_p) << profile.name;
    EXPECT_LT(worst_h, kappa * kDrv + roundoff) << profile.name;
    // (Observed: the error reaches 60-80 % of either bound, ~0.3-0.9 mm
    // against 0.5-1.0 mm, so the bound is what explains it.)
  }
}

TEST(DeadReckoning, SteeringIsRelativeToCalibratedInitialAngle) {
  const Vehicle car = CatMobile(0);
  Eigen::VectorXd x0(car.state_dim());
  x0 << 0.0, 0.0, 0.05, 0.0;  // x3(0) from the steering calibration
  EncoderCounts counts;
  counts.drive = 500;
  counts.steer = -40000;  // the counter's zero is arbitrary
  DeadReckoning dr(car, EncoderSpec{}, x0, counts);
  counts.drive += 1000;
  counts.steer += 200;
  dr.Update(counts);
  const Eigen::VectorXd& x = dr.estimate();
  EXPECT_NEAR(x[StateIndex::kSteer], 0.05 + 200 * kStr, 4 * kEps);
  // Forward difference: the heading step uses the steering at k-1 (0.05),
  // not the new reading.
  EXPECT_NEAR(x[StateIndex::Heading(0)], std::tan(0.05) * 1000 * kDrv / kWheelbase, 4 * kEps);
  EXPECT_NEAR(x[StateIndex::kX], 1000 * kDrv, 4 * kEps);
  EXPECT_NEAR(x[StateIndex::kY], 0.0, 0.0);
  // The next step turns with the new steering.
  const double heading1 = x[StateIndex::Heading(0)];
  counts.drive += 1000;
  dr.Update(counts);
  EXPECT_NEAR(dr.estimate()[StateIndex::Heading(0)],
              heading1 + std::tan(0.05 + 200 * kStr) * 1000 * kDrv / kWheelbase, 4 * kEps);
}

TEST(DeadReckoning, TrailerHeadingsFollowMeasuredJackknifeAngles) {
  // Car on a circle; jackknife angles prescribed (any motion: they are
  // measured, not integrated) and read by 2000 counts/rev encoders with the
  // convention count ~ heading(i-1) - heading(i). Trailer i's heading is the
  // car's minus the sum of jackknife angles, so its error is below the car's
  // heading bound (kappa K_drv) plus i quantization steps K_jack.
  const Vehicle rig = CatMobile(2);
  const double x3 = -6 * kPi / 180, psi0 = 0.4;
  const double kappa = std::tan(x3) / kWheelbase;
  auto beta = [](int i, double t) { return (i == 1 ? 0.2 : -0.35) + 0.3 * std::sin(t + i); };
  Eigen::VectorXd x0(rig.state_dim());
  x0 << 0.0, 0.0, x3, psi0, psi0 - beta(1, 0), psi0 - beta(1, 0) - beta(2, 0);
  const double phase_d = 0.5, phase_j[2] = {0.13, 0.92};
  auto read = [&](double t) {
    EncoderCounts c;
    c.drive = Quantize(6 * kInch * t, kDrv, phase_d);
    c.steer = 0;
    c.jackknife = {Quantize(beta(1, t), kJack, phase_j[0]), Quantize(beta(2, t), kJack, phase_j[1])};
    return c;
  };
  DeadReckoning dr(rig, EncoderSpec{}, x0, read(0));
  double worst[2] = {0.0, 0.0};
  for (int k = 1; k <= 2000; ++k) {
    const double t = k * kDt;
    dr.Update(read(t));
    const double psi = psi0 + kappa * 6 * kInch * t;
    const double truth1 = psi - beta(1, t), truth2 = truth1 - beta(2, t);
    worst[0] = std::max(worst[0], std::abs(dr.estimate()[StateIndex::Heading(1)] - truth1));
    worst[1] = std::max(worst[1], std::abs(dr.estimate()[StateIndex::Heading(2)] - truth2));
  }
  const double roundoff = 1e-12;
  EXPECT_LT(worst[0], std::abs(kappa) * kDrv + kJack + roundoff);
  EXPECT_LT(worst[1], std::abs(kappa) * kDrv + 2 * kJack + roundoff);
}

TEST(DeadReckoning, RejectsMismatchedInputsNamingTheField) {
  const Vehicle rig = CatMobile(1);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(rig.state_dim());
  EncoderCounts counts;
  counts.jackknife = {0};
  EXPECT_THROW(DeadReckoning(rig, EncoderSpec{}, Eigen::VectorXd::Zero(4), counts), Error);
  EncoderCounts no_jack;
  try {
    DeadReckoning dr(rig, EncoderSpec{}, x0, no_jack);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("jackknife"), std::string::npos) << e.what();
  }
  DeadReckoning dr(rig, EncoderSpec{}, x0, counts);
  EXPECT_THROW(dr.Update(no_jack), Error);
  x0[StateIndex::kY] = std::nan("");
  EXPECT_THROW(DeadReckoning(rig, EncoderSpec{}, x0, counts), Error);
}

}  // namespace
}  // namespace cartrailer::dead_reckoning_test
