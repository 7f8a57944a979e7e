// The simulated CATmobile's steering encoder: where its zero sits within a
// count (SimProfile::steer_encoder_phase) decides whether readings are
// biased. Checked against the true shaft angle over a sweep of angles.
#include "cartrailer/sim/catmobile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"

namespace cartrailer::catmobile_test {
namespace {

using test_support::Catmobile;

// Mean and largest |reading - truth| over a sweep of true steering angles
// across many counts, in counts.
std::pair<double, double> ReadingError(const SimProfile& profile) {
  const Vehicle v = Catmobile(0);
  const EncoderSpec spec;
  SimulatedCatmobile car(v, profile, spec, Eigen::VectorXd::Zero(4), 1);
  const double count = spec.K_str();
  double sum = 0, worst = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    // 0.137 counts apart (not a divisor of a count), over +-137 counts.
    const double target = (i - n / 2) * 0.137 * count;
    car.SetIdealTargets(0.0, target);
    car.Advance(0.005);
    const double truth = car.truth().shaft_angle;
    const double read = count * static_cast<double>(car.ReadEncoders().steer);
    sum += (read - truth) / count;
    worst = std::max(worst, std::abs(read - truth) / count);
  }
  return {sum / n, worst};
}

TEST(SimulatedCatmobile, TheNominalSteeringEncoderReadsMidCountWithoutBias) {
  const auto [mean, worst] = ReadingError(NominalProfile());
  EXPECT_LT(std::abs(mean), 0.02) << mean;
  EXPECT_LE(worst, 0.5 + 1e-9);
  // Its zero on an edge: every reading up to a count low, half on average.
  SimProfile edge = NominalProfile();
  edge.steer_encoder_phase = 0.0;
  const auto [edge_mean, edge_worst] = ReadingError(edge);
  EXPECT_NEAR(edge_mean, -0.5, 0.02);
  EXPECT_GT(edge_worst, 0.9);
  EXPECT_LE(edge_worst, 1.0);
}

TEST(SimulatedCatmobile, AnEncoderPhaseOutsideACountIsRejected) {
  SimProfile p = NominalProfile();
  p.steer_encoder_phase = 1.0;
  EXPECT_THROW(p.Validate(), Error);
  p.steer_encoder_phase = -0.1;
  EXPECT_THROW(p.Validate(), Error);
  p.steer_encoder_phase = std::nan("");
  EXPECT_THROW(p.Validate(), Error);
}

}  // namespace
}  // namespace cartrailer::catmobile_test
