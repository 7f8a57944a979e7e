// The exact check against a brute-force reference that measures every body
// against every piece at every configuration (CheckPath skips pieces whose
// bounding circles prove they cannot change a figure).
#include "cartrailer/plan/path_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"

namespace cartrailer::path_check_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

PathCheck Reference(const PlanProblem& problem, const Eigen::MatrixXd& configurations) {
  PathCheck out;
  const Vehicle& v = problem.vehicle;
  std::vector<Pose> poses;
  for (int k = 0; k < configurations.cols(); ++k) {
    const Eigen::VectorXd x = configurations.col(k);
    out.steer_excess = std::max(out.steer_excess, std::abs(x[StateIndex::kSteer]) - problem.steer_limit);
    for (int i = 1; i <= v.num_trailers(); ++i) {
      out.jackknife_excess =
          std::max(out.jackknife_excess, std::abs(Vehicle::Jackknife(x, i)) - problem.JackknifeLimit(i));
    }
    v.BodyPoses(x, &poses, nullptr);
    for (int b = 0; b < v.num_bodies(); ++b) {
      const ConvexPolygon body = FootprintPolygon(poses[b], v.BodyFootprint(b));
      std::vector<std::pair<double, bool>> d;  // clearance, is a wall
      if (problem.room) d.push_back({ClearanceInside(body, *problem.room), true});
      for (const Obstacle& o : problem.obstacles) {
        for (const ConvexPolygon& piece : o.pieces) d.push_back({SignedDistance(body, piece), false});
      }
      for (const auto& [c, wall] : d) {
        (wall ? out.min_wall_clearance : out.min_obstacle_clearance) =
            std::min(wall ? out.min_wall_clearance : out.min_obstacle_clearance, c);
        if (c < out.min_clearance) {
          out.min_clearance = c;
          out.worst_index = k;
        }
        out.collided |= c < 0;
      }
    }
  }
  return out;
}

void ExpectSame(const PathCheck& a, const PathCheck& b) {
  EXPECT_EQ(a.steer_excess, b.steer_excess);
  EXPECT_EQ(a.jackknife_excess, b.jackknife_excess);
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.min_wall_clearance, b.min_wall_clearance);
  EXPECT_EQ(a.min_obstacle_clearance, b.min_obstacle_clearance);
  EXPECT_EQ(a.worst_index, b.worst_index);
  EXPECT_EQ(a.collided, b.collided);
}

// A car with two trailers among many small pieces, on random walks that
// sometimes overlap them; and the same far from the origin. Also screened
// at a margin (CheckPath's screen_above).
TEST(CheckPath, EqualsMeasuringEveryPieceAtEveryConfiguration) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int screened[2] = {0, 0};  // screened decisions: obstacles' margin held, missed
  long saved = 0;             // exact distances the screen skipped
  for (double far : {0.0, 1e7}) {
    for (int trial = 0; trial < 12; ++trial) {
      PlanProblem p;
      p.vehicle = Catmobile(2);
      p.steer_limit = Deg(12);
      p.jackknife_limits = {Deg(70), Deg(60)};
      const Eigen::Vector2d o(far, -far);
      p.room = ConvexPolygon::Box(o.x() - 4, o.x() + 4, o.y() - 4, o.y() + 4, "room");
      // Many pieces, or a few (where the margin often holds).
      for (int k = 0; k < (trial % 2 == 0 ? 25 : 3); ++k) {
        const double cx = o.x() + 3.5 * u(rng), cy = o.y() + 3.5 * u(rng), r = 0.05 + 0.2 * (1 + u(rng));
        p.obstacles.push_back({"obstacle",
                               {ConvexPolygon({{cx - r, cy - r}, {cx + r, cy - 0.5 * r}, {cx, cy + r}}, "tri")}});
      }
      Eigen::MatrixXd x(6, 60);
      Eigen::VectorXd s(6);
      s << o.x() + u(rng), o.y() + u(rng), Deg(10) * u(rng), 3 * u(rng), 0, 0;
      s[4] = s[3] + 0.5 * u(rng);
      s[5] = s[4] + 0.5 * u(rng);
      for (int k = 0; k < x.cols(); ++k) {
        s[0] += 0.05 * std::cos(s[3]);
        s[1] += 0.05 * std::sin(s[3]);
        s[3] += 0.05 * u(rng);
        s[4] += 0.05 * u(rng);
        s[5] += 0.05 * u(rng);
        x.col(k) = s;
      }
      const PathCheck reference = Reference(p, x);
      const PathCheck unscreened = CheckPath(p, x);
      ExpectSame(unscreened, reference);
      // Screened at a margin (a decision): the same below it, and only
      // known to be at or above it otherwise; everything else the same.
      for (double screen : {0.0, 0.02, 0.1, 0.5}) {
        const PathCheck c = CheckPath(p, x, screen);
        EXPECT_EQ(c.steer_excess, reference.steer_excess);
        EXPECT_EQ(c.jackknife_excess, reference.jackknife_excess);
        EXPECT_EQ(c.min_wall_clearance, reference.min_wall_clearance);
        EXPECT_EQ(c.collided, reference.collided);
        EXPECT_EQ(c.min_clearance < screen, reference.min_clearance < screen) << screen;
        if (reference.min_clearance < screen) {
          EXPECT_EQ(c.min_clearance, reference.min_clearance);
          EXPECT_EQ(c.worst_index, reference.worst_index);
        }
        if (reference.min_obstacle_clearance < screen) {
          EXPECT_EQ(c.min_obstacle_clearance, reference.min_obstacle_clearance);
        } else {
          EXPECT_GE(c.min_obstacle_clearance, screen);
        }
        ++screened[reference.min_obstacle_clearance < screen];
        // Never more exact distances than unscreened; fewer in all.
        EXPECT_LE(c.measured, unscreened.measured);
        saved += unscreened.measured - c.measured;
      }
    }
  }
  // Both sides of every decision were exercised, and the screen skipped
  // pieces the unscreened check measured.
  EXPECT_GT(screened[0], 0);
  EXPECT_GT(screened[1], 0);
  EXPECT_GT(saved, 0);
}

// A violation by less than the sixth digit is written with the digits that
// tell the value from its bound, not as "clearance 0.027, needs 0.027".
TEST(DescribeViolation, WritesTheDigitsThatTellAValueFromItsBound) {
  PlanProblem p;
  p.vehicle = Catmobile(1);
  p.steer_limit = Deg(12);
  p.jackknife_limits = {Deg(45)};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.vehicle.state_dim());
  x[StateIndex::kSteer] = Deg(12) * (1 + 1e-10);
  const std::string steer = DescribeViolation(p, x, 0.0);
  EXPECT_NE(steer.find("exceeds the steering limit 12 deg"), std::string::npos) << steer;
  EXPECT_EQ(steer.find("steer 12 deg"), std::string::npos) << steer;
  x[StateIndex::kSteer] = 0;
  x[StateIndex::Heading(1)] = -Deg(45) * (1 + 1e-10);
  const std::string jackknife = DescribeViolation(p, x, 0.0);
  EXPECT_NE(jackknife.find("jackknife angle 1 = 45.0000000"), std::string::npos) << jackknife;
  EXPECT_NE(jackknife.find("exceeds its limit 45 deg"), std::string::npos) << jackknife;
  // A box beside the car: its clearance a hair below the margin asked for.
  x.setZero();
  std::vector<Pose> poses;
  p.vehicle.BodyPoses(x, &poses, nullptr);
  const ConvexPolygon car = FootprintPolygon(poses[0], p.vehicle.BodyFootprint(0));
  double top = -1e300;
  for (const Eigen::Vector2d& v : car.vertices()) top = std::max(top, v.y());
  p.obstacles.push_back({"box", {ConvexPolygon::Box(-10, 10, top + 0.027, top + 5, "box")}});
  p.room.reset();
  const std::string close = DescribeViolation(p, x, 0.027 * (1 + 1e-9));
  EXPECT_NE(close.find("too close to obstacle 'box'"), std::string::npos) << close;
  EXPECT_EQ(close.find("clearance 0.027, needs 0.027)"), std::string::npos) << close;
  EXPECT_NE(close.find("needs 0.027000000"), std::string::npos) << close;
}

TEST(CheckPath, ANegativeOrNaNScreenIsRefused) {
  PlanProblem p;
  p.vehicle = Catmobile(0);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4, 2);
  EXPECT_THROW(CheckPath(p, x, -0.1), Error);
  EXPECT_THROW(CheckPath(p, x, std::nan("")), Error);
}

// A diverged path (a NaN or an infinity in any state, the steering too) is
// refused naming the configuration, not reported clear: the clearance of a
// NaN footprint reads +inf, and a NaN steering angle is lost by max().
TEST(CheckPath, ANonFiniteConfigurationIsRefusedNamingIt) {
  PlanProblem p;
  p.vehicle = Catmobile(0);
  p.room = ConvexPolygon::Box(-10, 10, -10, 10, "room");
  for (int row = 0; row < 4; ++row) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
      Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4, 3);
      x(row, 1) = bad;
      try {
        CheckPath(p, x);
        ADD_FAILURE() << "no exception for row " << row;
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("configuration 1 of 3 is not finite"), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_FALSE(CheckPath(p, Eigen::MatrixXd::Zero(4, 3)).collided);
}

}  // namespace
}  // namespace cartrailer::path_check_test
