// Vehicle kinematics: Jacobians against central differences (zero, near the
// limits, random), and the model against an independent statement of the
// no-slip constraints it encodes.
#include "cartrailer/model/vehicle.h"

#include <gtest/gtest.h>

#include <random>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"

namespace cartrailer::vehicle_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

// Central-difference step and the tolerance it implies: truncation ~ h^2
// times third derivatives (O(1) here), rounding ~ eps / h.
constexpr double kH = 1e-6;
constexpr double kTol = 1e-7;

Eigen::VectorXd ZeroState(const Vehicle& v) { return Eigen::VectorXd::Zero(v.state_dim()); }

Eigen::VectorXd NearLimits(const Vehicle& v) {
  Eigen::VectorXd x = ZeroState(v);
  x[StateIndex::kX] = 0.3;
  x[StateIndex::kY] = -0.2;
  x[StateIndex::kSteer] = Deg(14.0);
  double heading = Deg(30.0);
  for (int b = 0; b < v.num_bodies(); ++b) {
    x[StateIndex::Heading(b)] = heading;
    heading -= Deg(b % 2 == 0 ? 65.0 : -60.0);
  }
  return x;
}

Eigen::VectorXd Random(const Vehicle& v, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(v.state_dim());
  for (int i = 0; i < x.size(); ++i) x[i] = 2.0 * u(*rng);
  x[StateIndex::kSteer] = 0.4 * u(*rng);
  return x;
}

void ExpectDriveJacobianMatchesCentralDifferences(const Vehicle& v, const Eigen::VectorXd& x) {
  Eigen::VectorXd f1;
  Eigen::MatrixXd J;
  v.DriveColumn(x, &f1, &J);
  for (int j = 0; j < v.state_dim(); ++j) {
    Eigen::VectorXd xp = x, xm = x, fp, fm;
    xp[j] += kH;
    xm[j] -= kH;
    v.DriveColumn(xp, &fp, nullptr);
    v.DriveColumn(xm, &fm, nullptr);
    const Eigen::VectorXd fd = (fp - fm) / (2 * kH);
    EXPECT_LT((J.col(j) - fd).cwiseAbs().maxCoeff(), kTol) << "column " << j << " at " << x.transpose();
  }
}

void ExpectPoseJacobianMatchesCentralDifferences(const Vehicle& v, const Eigen::VectorXd& x) {
  std::vector<Pose> poses;
  std::vector<Eigen::MatrixXd> J;
  v.BodyPoses(x, &poses, &J);
  for (int j = 0; j < v.state_dim(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += kH;
    xm[j] -= kH;
    std::vector<Pose> pp, pm;
    v.BodyPoses(xp, &pp, nullptr);
    v.BodyPoses(xm, &pm, nullptr);
    for (int b = 0; b < v.num_bodies(); ++b) {
      Eigen::Vector3d fd;
      fd << (pp[b].position - pm[b].position) / (2 * kH), (pp[b].heading - pm[b].heading) / (2 * kH);
      EXPECT_LT((J[b].col(j) - fd).cwiseAbs().maxCoeff(), kTol) << "body " << b << " column " << j;
    }
  }
}

TEST(Vehicle, DriveJacobianMatchesCentralDifferencesAtZeroNearLimitsAndRandom) {
  std::mt19937 rng(7);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    ExpectDriveJacobianMatchesCentralDifferences(v, ZeroState(v));
    ExpectDriveJacobianMatchesCentralDifferences(v, NearLimits(v));
    for (int i = 0; i < 20; ++i) ExpectDriveJacobianMatchesCentralDifferences(v, Random(v, &rng));
  }
}

TEST(Vehicle, PoseJacobianMatchesCentralDifferencesAtZeroNearLimitsAndRandom) {
  std::mt19937 rng(11);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    ExpectPoseJacobianMatchesCentralDifferences(v, ZeroState(v));
    ExpectPoseJacobianMatchesCentralDifferences(v, NearLimits(v));
    for (int i = 0; i < 20; ++i) ExpectPoseJacobianMatchesCentralDifferences(v, Random(v, &rng));
  }
}

// The model must encode rolling without slip: every axle midpoint moves
// along its own heading, the hitch point is shared by the two bodies it
// joins, and the car's front axle moves along the steered wheel. Checked by
// differentiating the body poses along the flow numerically — independent of
// the recursion in DriveColumn.
TEST(Vehicle, EveryAxleRollsWithoutSideSlipAndTheCarTurnsWithItsSteering) {
  std::mt19937 rng(3);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd x = Random(v, &rng);
      const Eigen::Vector2d u(0.7, 0.0);
      const Eigen::VectorXd xdot = v.Derivative(x, u);
      const double h = 1e-6;
      std::vector<Pose> pp, pm;
      v.BodyPoses(x + h * xdot, &pp, nullptr);
      v.BodyPoses(x - h * xdot, &pm, nullptr);
      for (int b = 0; b < v.num_bodies(); ++b) {
        const Eigen::Vector2d vel = (pp[b].position - pm[b].position) / (2 * h);
        const Eigen::Vector2d lateral(-std::sin(pp[b].heading), std::cos(pp[b].heading));
        EXPECT_NEAR(vel.dot(lateral), 0.0, 1e-6) << "body " << b << " slips sideways";
      }
      // Front axle midpoint: velocity along heading0 + steer.
      const auto front = [&](const std::vector<Pose>& p) {
        return Eigen::Vector2d(p[0].position + v.params().wheelbase *
                                                   Eigen::Vector2d(std::cos(p[0].heading), std::sin(p[0].heading)));
      };
      const Eigen::Vector2d vf = (front(pp) - front(pm)) / (2 * h);
      const double wheel = x[StateIndex::Heading(0)] + x[StateIndex::kSteer];
      EXPECT_NEAR(vf.dot(Eigen::Vector2d(-std::sin(wheel), std::cos(wheel))), 0.0, 1e-6);
      // The car's rear axle moves at the commanded speed.
      EXPECT_NEAR(((pp[0].position - pm[0].position) / (2 * h)).norm(), 0.7, 1e-6);
    }
  }
}

TEST(Vehicle, OnAxleHitchingReducesToTheStandardTrailerModel) {
  VehicleParams p = Catmobile(1).params();
  p.trailers[0].hitch_offset = 0.0;
  const Vehicle v(p);
  Eigen::VectorXd x(5);
  x << 0.1, 0.2, 0.1, 0.4, -0.3;
  const Eigen::VectorXd f1 = v.InputMatrix(x).col(InputIndex::kSpeed);
  // Standard model: th1' = sin(th0 - th1) / L1 per unit speed.
  EXPECT_NEAR(f1[StateIndex::Heading(1)], std::sin(0.7) / p.trailers[0].hitch_to_axle, 1e-14);
}

TEST(Vehicle, RejectsNonPositiveOrNonFiniteParametersNamingTheField) {
  VehicleParams p = Catmobile(1).params();
  p.trailers[0].hitch_to_axle = 0.0;
  try {
    Vehicle v(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trailers[0].hitch_to_axle"), std::string::npos) << e.what();
  }
  p = Catmobile(0).params();
  p.wheelbase = std::nan("");
  EXPECT_THROW(Vehicle{p}, Error);
}

TEST(Vehicle, StateNamesFollowTheBodies) {
  const std::vector<std::string> names = Catmobile(2).StateNames();
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "steer", "heading0", "heading1", "heading2"}));
}

// The column (and its Jacobian) from the headings' cosines and sines (the
// front end's search) against the column from the state, with 0-3 trailers at zero, near the
// limits and at random states (hitch angles up to 4 rad apart, so that
// the difference identities meet every quadrant).
TEST(Vehicle, DriveColumnFromTheHeadingsCosinesAndSinesEqualsTheColumnFromTheState) {
  std::mt19937 rng(11);
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    std::vector<Eigen::VectorXd> states = {ZeroState(v), NearLimits(v)};
    for (int r = 0; r < 20; ++r) states.push_back(Random(v, &rng));
    for (const Eigen::VectorXd& x : states) {
      std::vector<double> c, s;
      for (int b = 0; b < v.num_bodies(); ++b) {
        c.push_back(std::cos(x[StateIndex::Heading(b)]));
        s.push_back(std::sin(x[StateIndex::Heading(b)]));
      }
      Eigen::VectorXd expected, got, got_too;
      Eigen::MatrixXd J_expected, J_got;
      v.DriveColumn(x, &expected, &J_expected);
      v.DriveColumn(c.data(), s.data(), std::tan(x[StateIndex::kSteer]), &got);
      ASSERT_EQ(got.size(), v.state_dim());
      EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + expected.cwiseAbs().maxCoeff()))
          << trailers << " trailers at " << x.transpose();
      EXPECT_EQ(got[StateIndex::kSteer], 0.0);
      v.DriveColumn(c.data(), s.data(), std::tan(x[StateIndex::kSteer]), &got_too, &J_got);
      EXPECT_EQ(got_too, got);
      ASSERT_EQ(J_got.rows(), v.state_dim());
      ASSERT_EQ(J_got.cols(), v.state_dim());
      EXPECT_LT((J_got - J_expected).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + J_expected.cwiseAbs().maxCoeff()))
          << trailers << " trailers at " << x.transpose();
    }
  }
}

}  // namespace
}  // namespace cartrailer::vehicle_test
