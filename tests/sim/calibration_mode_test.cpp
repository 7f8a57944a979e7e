// The calibration drive (paper IV-D) on the simulated CATmobile: with an
// unknown steering angle the estimate from the front wheels' encoders lands
// within 0.1 deg of the truth (the bound, with the encoders'
// quantization) for several angles, and the car ends where it started.
#include "cartrailer/sim/calibration_mode.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../common/catmobile.h"

namespace cartrailer::calibration_mode_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;
using test_support::kInch;

void ExpectAccurateAndDriftless(const SimProfile& profile, double true_deg, double drift_bound) {
  const Vehicle vehicle = Catmobile(0);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  // What the controller believes; the simulator adds the profile's offset.
  x0[StateIndex::kSteer] = Deg(true_deg) - profile.steer_offset;
  const CalibrationRun run = RunCalibration(vehicle, profile, x0, CalibrationOptions{});
  const double error_deg = (run.result.steer - run.true_steer) * 180 / M_PI;
  const double drift = (run.end_truth.head(2) - run.start_truth.head(2)).norm();
  std::printf("%s, true %+6.2f deg: estimate %+8.4f deg (error %+.4f), ended %.3f in from the start\n",
              profile.name.c_str(), run.true_steer * 180 / M_PI, run.result.steer * 180 / M_PI, error_deg,
              drift / kInch);
  EXPECT_NEAR(run.true_steer, Deg(true_deg), 1e-12);  // the truth is what we asked for
  EXPECT_TRUE(run.result.inside_table);
  EXPECT_LT(std::abs(error_deg), 0.1);
  EXPECT_LT(drift, drift_bound);
  // The drive was a real drive, not a no-op: each wheel rolled the 3 cycles
  // of +-8 in, 96 in of rear-wheel travel (scaled by the steering's arcs).
  EXPECT_GT(run.distances.left, 80 * kInch);
  EXPECT_GT(run.distances.right, 80 * kInch);
}

TEST(CalibrationDrive, EstimatesSeveralUnknownSteeringAnglesWithinATenthOfADegreeOnTheIdealCar) {
  for (double deg : {-12.0, -4.0, 0.0, 2.5, 9.0}) ExpectAccurateAndDriftless(NominalProfile(), deg, 0.02 * kInch);
}

TEST(CalibrationDrive, EstimatesSeveralUnknownSteeringAnglesWithinATenthOfADegreeOnTheRealisticCar) {
  // Slip (2 %), backlash and the wrong wheel radius: the car still comes back
  // to within a fraction of an inch, as driftless kinematics promise.
  for (double deg : {-10.0, -1.5, 0.5, 6.0, 13.0}) ExpectAccurateAndDriftless(RealisticProfile(), deg, 0.5 * kInch);
}

}  // namespace
}  // namespace cartrailer::calibration_mode_test
