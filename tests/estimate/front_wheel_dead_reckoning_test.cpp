// Dead reckoning from the front wheels (issue 11 item 8): on a circle at a
// constant steering angle, where the pose has a closed form (radius
// R = L0 / tan(x3), heading = s / R), the estimate from the free-rolling
// front wheels lands on the circle although the drive wheel slips 5 %, while
// the paper's drive-wheel estimate is off by the slip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "../common/catmobile.h"
#include "cartrailer/estimate/dead_reckoning.h"
#include "cartrailer/estimate/steering_calibration.h"

namespace cartrailer::front_wheel_dead_reckoning_test {
namespace {

constexpr double kInch = 0.0254;

std::int64_t Quantize(double value, double resolution) {
  return static_cast<std::int64_t>(std::floor(value / resolution + 0.37));
}

struct CircleRun {
  Eigen::VectorXd front, rear, exact;
};

CircleRun DriveCircle(double steer, double distance, double slip) {
  const Vehicle vehicle = test_support::Catmobile(0);
  const EncoderSpec spec;
  SteeringGeometry geometry;
  geometry.wheelbase = vehicle.params().wheelbase;
  const FrontWheelArcs rate = FrontWheelArcLengths(geometry, steer, 1.0);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  x0[StateIndex::kSteer] = steer;
  auto counts_at = [&](double s) {
    EncoderCounts c;
    // The driven wheel slips: its encoder counts (1 + slip) times the travel.
    c.drive = Quantize(s * (1.0 + slip), spec.K_drv());
    c.steer = 0;
    c.front_left = Quantize(rate.left * s, spec.K_drv());
    c.front_right = Quantize(rate.right * s, spec.K_drv());
    return c;
  };
  DeadReckoningOptions front;
  front.front_wheel_distance = true;
  front.geometry = geometry;
  DeadReckoning by_front(vehicle, spec, x0, counts_at(0.0), front);
  DeadReckoning by_rear(vehicle, spec, x0, counts_at(0.0));
  const double v = 0.15, dt = 0.005;
  const int ticks = static_cast<int>(std::ceil(distance / (v * dt)));
  for (int k = 1; k <= ticks; ++k) {
    const EncoderCounts c = counts_at(distance * k / ticks);
    by_front.Update(c);
    by_rear.Update(c);
  }
  const double curvature = std::tan(steer) / vehicle.params().wheelbase;  // 1 / R
  const double heading = distance * curvature;
  CircleRun run{by_front.estimate(), by_rear.estimate(), x0};
  // x = R sin(heading), y = R (1 - cos(heading)), written to hold at R = inf.
  run.exact[StateIndex::kX] = steer == 0.0 ? distance : std::sin(heading) / curvature;
  run.exact[StateIndex::kY] = steer == 0.0 ? 0.0 : (1.0 - std::cos(heading)) / curvature;
  run.exact[StateIndex::Heading(0)] = heading;
  return run;
}

TEST(FrontWheelDeadReckoning, OnACircleTheFrontWheelEstimateMatchesTheClosedFormDespiteDriveWheelSlip) {
  for (double steer : {0.0, 10.0 * M_PI / 180, -14.0 * M_PI / 180}) {
    const CircleRun r = DriveCircle(steer, 2.0, 0.05);
    const double front_error = (r.front.head(2) - r.exact.head(2)).norm();
    const double rear_error = (r.rear.head(2) - r.exact.head(2)).norm();
    // Quantization (0.22 mm per count) and the Euler step's O(ds) error over
    // 2 m; the slipping drive wheel is off by about 5 % of 2 m.
    EXPECT_LT(front_error, 1.5e-3) << "steer " << steer;
    EXPECT_NEAR(r.front[StateIndex::Heading(0)], r.exact[StateIndex::Heading(0)], 2e-3) << "steer " << steer;
    EXPECT_GT(rear_error, 0.05 * 2.0 * 0.8) << "steer " << steer;
  }
}

TEST(FrontWheelDeadReckoning, WithoutSlipBothEstimatesAgreeWithTheClosedForm) {
  const CircleRun r = DriveCircle(8.0 * M_PI / 180, 1.5, 0.0);
  EXPECT_LT((r.front.head(2) - r.exact.head(2)).norm(), 1.5e-3);
  EXPECT_LT((r.rear.head(2) - r.exact.head(2)).norm(), 1.5e-3);
  EXPECT_LT((r.front.head(2) - r.rear.head(2)).norm(), 1.5e-3);
}

}  // namespace
}  // namespace cartrailer::front_wheel_dead_reckoning_test
