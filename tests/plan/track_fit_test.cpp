// The fit of a rough path by its states (plan/track_fit.h): the travel and
// the states along the segments against closed forms and an independent
// integration, and the fit against the projection of the inputs on a long
// path with quick steering corrections, measured by an integration of its
// own.
#include "cartrailer/plan/track_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../common/catmobile.h"
#include "cartrailer/model/error.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/front_end.h"
#include "cartrailer/plan/path_integrator.h"

namespace cartrailer::track_fit_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

// A long pulled path with three quick steering corrections of 0.15-0.3
// wheelbases, as the front end drives in a corridor (its steering grid's
// levels), then reversing a little: 2 runs.
std::vector<FrontEndSegment> CorridorPath() {
  std::vector<FrontEndSegment> segs;
  auto straight = [&](int n) {
    for (int i = 0; i < n; ++i) segs.push_back({1, 0.6, 0.0, 0.0});
  };
  auto correct = [&](double quick) {
    segs.push_back({1, 0.6, 0.0, 0.18});
    segs.push_back({1, quick, 0.18, -0.18});
    segs.push_back({1, 0.6, -0.18, 0.0});
  };
  straight(6);
  correct(0.15);
  straight(4);
  correct(0.3);
  straight(5);
  correct(0.3);
  segs.push_back({-1, 0.5, 0.0, 0.1});
  return segs;
}

// The largest distance of an axle from its place in `reference`, over every
// node: the fit's claim, measured here by an integration of its own.
double LargestAxleGap(const Vehicle& v, const Eigen::VectorXd& start, const Eigen::VectorXd& lambda,
                      const Eigen::MatrixXd& reference) {
  const int N = static_cast<int>(reference.cols()) - 1;
  FourierBasis basis(static_cast<int>(lambda.size()) / 2);
  PathIntegrator integrator(v, basis, N);
  Eigen::MatrixXd nodes;
  integrator.Integrate(start, lambda, &nodes);
  double gap = 0;
  std::vector<Pose> a, b;
  for (int k = 0; k <= N; ++k) {
    v.BodyPoses(nodes.col(k), &a, nullptr);
    v.BodyPoses(reference.col(k), &b, nullptr);
    for (size_t i = 0; i < a.size(); ++i) gap = std::max(gap, (a[i].position - b[i].position).norm());
  }
  return gap;
}

// The fit's cost, by an integration of the test's own: the squared state
// error at every stride-th node but the start, and the last.
double FitCost(const Vehicle& v, const Eigen::VectorXd& start, const Eigen::VectorXd& lambda,
               const Eigen::VectorXd& lambda_0, const Eigen::MatrixXd& reference, const TrackFitOptions& o) {
  const int N = static_cast<int>(reference.cols()) - 1;
  FourierBasis basis(static_cast<int>(lambda.size()) / 2);
  PathIntegrator integrator(v, basis, N);
  Eigen::MatrixXd nodes;
  integrator.Integrate(start, lambda, &nodes);
  double cost = o.regularization * (lambda - lambda_0).squaredNorm();
  for (int k = 1; k <= N; ++k) {
    if (k % o.stride == 0 || k == N) cost += (nodes.col(k) - reference.col(k)).squaredNorm();
  }
  return cost;
}

TEST(SegmentTravel, IsTheIntegralOfTheSpeedOfSegmentInputs) {
  const std::vector<FrontEndSegment> segs = CorridorPath();
  const int K = 200000;  // midpoint rule on a smooth speed per run
  double travel = 0;
  for (int j = 0; j < K; ++j) {
    const double s = (j + 0.5) / K;
    travel += std::abs(SegmentInputs(segs, s)[0]) / K;
    if ((j + 1) % 20000 == 0) {
      EXPECT_NEAR(SegmentTravel(segs, (j + 1.0) / K), travel, 1e-6) << "s " << s;
    }
  }
  double total = 0;
  for (const FrontEndSegment& g : segs) total += g.length;
  EXPECT_DOUBLE_EQ(SegmentTravel(segs, 0.0), 0.0);
  EXPECT_NEAR(SegmentTravel(segs, 1.0), total, 1e-12);
}

TEST(SegmentStates, AnArcAndAStraightLineInReverseAreTheClosedForms) {
  // The car alone, normalized (wheelbase 1): a straight segment, then an
  // arc at a constant steering angle of radius 1 / tan(steer).
  const Vehicle v = Catmobile(0).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const double steer = Deg(20);
  std::vector<FrontEndSegment> segs = {{1, 1.5, steer, steer}, {1, 2.0, steer, steer}};
  Eigen::VectorXd start = Eigen::VectorXd::Zero(v.state_dim());
  start[StateIndex::kSteer] = steer;
  const int N = 50;
  const Eigen::MatrixXd X = SegmentStates(v, start, segs, N);
  ASSERT_EQ(X.rows(), v.state_dim());
  ASSERT_EQ(X.cols(), N + 1);
  const double R = 1.0 / std::tan(steer);
  for (int k = 0; k <= N; ++k) {
    const double d = SegmentTravel(segs, static_cast<double>(k) / N);
    const double th = d / R;
    EXPECT_NEAR(X(StateIndex::kX, k), R * std::sin(th), 1e-9) << k;
    EXPECT_NEAR(X(StateIndex::kY, k), R * (1 - std::cos(th)), 1e-9) << k;
    EXPECT_NEAR(X(StateIndex::Heading(0), k), th, 1e-9) << k;
    EXPECT_NEAR(X(StateIndex::kSteer, k), steer, 1e-12) << k;
  }
  // Straight in reverse: the position moves back along the heading.
  segs = {{-1, 2.0, 0.0, 0.0}};
  start.setZero();
  start[StateIndex::Heading(0)] = 0.3;
  const Eigen::MatrixXd B = SegmentStates(v, start, segs, N);
  for (int k = 0; k <= N; ++k) {
    const double d = SegmentTravel(segs, static_cast<double>(k) / N);
    EXPECT_NEAR(B(StateIndex::kX, k), -d * std::cos(0.3), 1e-12);
    EXPECT_NEAR(B(StateIndex::kY, k), -d * std::sin(0.3), 1e-12);
  }
}

TEST(SegmentStates, TheLastNodeIsWhereTheSegmentsDriveTheVehicle) {
  // With trailers, against DriveSegment through the whole segments with
  // ten times the sub-steps.
  const Vehicle v = Catmobile(2).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const std::vector<FrontEndSegment> segs = CorridorPath();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
  for (const FrontEndSegment& g : segs) x = DriveSegment(v, x, g, 1000);
  const Eigen::MatrixXd X = SegmentStates(v, Eigen::VectorXd::Zero(v.state_dim()), segs, 400);
  EXPECT_LT((X.rightCols(1) - x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(X.col(0), Eigen::VectorXd::Zero(v.state_dim()));
}

// A turn at standstill (length 0) between the drives of a cusp: while s is
// in its share the vehicle stands and only the steering moves, from the
// drive's last angle to the next one's; the last node is where DriveSegment
// drives the segments.
TEST(SegmentStates, ATurnAtStandstillMovesOnlyTheSteeringWhileItsShareOfSLasts) {
  const Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const std::vector<FrontEndSegment> segs = {
      {1, 0.8, 0.0, Deg(15)}, {-1, 0.0, Deg(15), Deg(-15)}, {-1, 0.6, Deg(-15), Deg(-15)}};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
  const Eigen::VectorXd after_drive = DriveSegment(v, x, segs[0], 1000);
  for (const FrontEndSegment& g : segs) x = DriveSegment(v, x, g, 1000);
  const int N = 400;
  const Eigen::MatrixXd X = SegmentStates(v, Eigen::VectorXd::Zero(v.state_dim()), segs, N);
  EXPECT_LT((X.rightCols(1) - x).cwiseAbs().maxCoeff(), 1e-9);
  int standing = 0;
  double last_steer = Deg(15);
  for (int k = 0; k <= N; ++k) {
    const SegmentPoint at = SegmentAt(segs, static_cast<double>(k) / N);
    if (at.segment != 1) continue;
    ++standing;
    for (int i = 0; i < v.state_dim(); ++i) {
      if (i != StateIndex::kSteer) {
        EXPECT_NEAR(X(i, k), after_drive[i], 1e-9) << "node " << k << ", state " << i;
      }
    }
    EXPECT_NEAR(X(StateIndex::kSteer, k), Deg(15) + (Deg(-15) - Deg(15)) * at.done, 1e-12) << "node " << k;
    EXPECT_LE(X(StateIndex::kSteer, k), last_steer + 1e-15) << "node " << k;  // turning right throughout
    last_steer = X(StateIndex::kSteer, k);
  }
  EXPECT_GT(standing, 10);
}

TEST(TrackSegments, FollowsTheRoughPathWhereTheProjectionOfItsInputsDrifts) {
  const Vehicle v = Catmobile(2).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const std::vector<FrontEndSegment> segs = CorridorPath();
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(v.state_dim());
  const int M = 51, N = 400;
  const Eigen::VectorXd projected = FitCoefficients(segs, M, InputBasis::kFourier);
  const Eigen::MatrixXd reference = SegmentStates(v, start, segs, N);
  const TrackFitResult fit = TrackSegments(v, start, segs, projected, N, InputBasis::kFourier);
  const double before = LargestAxleGap(v, start, projected, reference);
  const double after = LargestAxleGap(v, start, fit.coefficients, reference);
  // The projection smooths the quick corrections: its heading errors carry
  // the axles a tenth of a wheelbase and more off the path.
  EXPECT_GT(before, 0.1);
  // Sampled every 4th node: the gap at every node is within 2x the claim.
  EXPECT_LT(after, 2 * TrackFitOptions{}.tolerance);
  EXPECT_LT(after, 0.1 * before);
  EXPECT_GE(fit.iterations, 1);
  EXPECT_LE(fit.iterations, TrackFitOptions{}.max_iterations);
  EXPECT_NEAR(fit.initial_deviation, before, 0.1 * before);  // sampled nodes only
  EXPECT_LE(fit.deviation, after + 1e-12);
  EXPECT_GT(fit.wall_time_ms, 0);
  // Lower in the fit's own cost than the projection, and TrackStates on the
  // same reference is the same fit.
  const TrackFitOptions o;
  EXPECT_LT(FitCost(v, start, fit.coefficients, projected, reference, o),
            0.01 * FitCost(v, start, projected, projected, reference, o));
  const TrackFitResult same = TrackStates(v, start, reference, projected, InputBasis::kFourier);
  EXPECT_EQ(same.coefficients, fit.coefficients);
  EXPECT_EQ(same.iterations, fit.iterations);
}

// A reference that starts away from `start` (the replay of a rough path
// from the other end of the goal region's gap): the fit cannot move node 0
// and does not count it, and still lowers the cost.
TEST(TrackStates, AReferenceOffsetAtTheStartIsFollowedWhereItCanBe) {
  const Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const std::vector<FrontEndSegment> segs = CorridorPath();
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(v.state_dim());
  const int M = 51, N = 400;
  Eigen::VectorXd offset_start = start;
  offset_start[StateIndex::kY] = 0.2;  // the reference runs 0.2 wheelbases to the side
  const Eigen::MatrixXd reference = SegmentStates(v, offset_start, segs, N);
  const Eigen::VectorXd projected = FitCoefficients(segs, M, InputBasis::kFourier);
  const TrackFitResult fit = TrackStates(v, start, reference, projected, InputBasis::kFourier);
  const TrackFitOptions o;
  EXPECT_GE(fit.iterations, 1);
  EXPECT_LT(FitCost(v, start, fit.coefficients, projected, reference, o),
            0.5 * FitCost(v, start, projected, projected, reference, o));
  EXPECT_LT(fit.deviation, fit.initial_deviation);
}

// One trailer, CorridorPath from rest at the origin, its projection on 21
// terms: the small case of the tests of options and bad input.
struct SmallCase {
  Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  std::vector<FrontEndSegment> segs = CorridorPath();
  Eigen::VectorXd start = Eigen::VectorXd::Zero(v.state_dim());
  Eigen::VectorXd projected = FitCoefficients(segs, 21, InputBasis::kFourier);
};

TEST(TrackSegments, ZeroIterationsKeepsTheProjection) {
  const auto [v, segs, start, projected] = SmallCase{};
  TrackFitOptions o;
  o.max_iterations = 0;
  const TrackFitResult fit = TrackSegments(v, start, segs, projected, 200, InputBasis::kFourier, o);
  EXPECT_EQ(fit.coefficients, projected);
  EXPECT_EQ(fit.iterations, 0);
  EXPECT_EQ(fit.deviation, fit.initial_deviation);
  EXPECT_GT(fit.deviation, 0);
}

TEST(TrackSegments, RefusesBadInputNamingTheField) {
  const auto [v, segs, start, projected] = SmallCase{};
  TrackFitOptions o;
  o.stride = 0;
  EXPECT_THROW(TrackSegments(v, start, segs, projected, 200, InputBasis::kFourier, o), Error);
  o = {};
  o.tolerance = 0;
  EXPECT_THROW(TrackSegments(v, start, segs, projected, 200, InputBasis::kFourier, o), Error);
  EXPECT_THROW(TrackSegments(v, start, segs, projected.head(40), 200, InputBasis::kFourier), Error);  // 20 terms: even
  EXPECT_THROW(TrackSegments(v, start, segs, projected.head(41), 200, InputBasis::kFourier), Error);  // odd size
  EXPECT_THROW(TrackStates(v, start, Eigen::MatrixXd::Zero(v.state_dim() + 1, 201), projected, InputBasis::kFourier), Error);
  EXPECT_THROW(TrackStates(v, start, Eigen::MatrixXd::Zero(v.state_dim(), 1), projected, InputBasis::kFourier), Error);
  Eigen::VectorXd nan = projected;
  nan[3] = NAN;
  EXPECT_THROW(TrackSegments(v, start, segs, nan, 200, InputBasis::kFourier), Error);
  EXPECT_THROW(TrackSegments(v, start.head(2), segs, projected, 200, InputBasis::kFourier), Error);
  EXPECT_THROW(SegmentStates(v, start, {}, 200), Error);
  EXPECT_THROW(SegmentStates(v, start, segs, 0), Error);
  std::vector<FrontEndSegment> bad = segs;
  bad[2].length = -1;
  EXPECT_THROW(SegmentStates(v, start, bad, 200), Error);
  bad[2].length = NAN;
  EXPECT_THROW(SegmentStates(v, start, bad, 200), Error);
  bad[2].length = 0;  // a turn at standstill: fine, with finite angles
  EXPECT_NO_THROW(SegmentStates(v, start, bad, 200));
  bad[2].steer_end = INFINITY;
  EXPECT_THROW(SegmentStates(v, start, bad, 200), Error);
  // Each bad option is named in the message.
  auto message = [&](const TrackFitOptions& bad) {
    try {
      TrackSegments(v, start, segs, projected, 200, InputBasis::kFourier, bad);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  o = {};
  o.stride = 0;
  EXPECT_NE(message(o).find("track_fit.stride"), std::string::npos) << message(o);
  o = {};
  o.max_iterations = -1;
  EXPECT_NE(message(o).find("track_fit.max_iterations"), std::string::npos) << message(o);
  o = {};
  o.tolerance = NAN;
  EXPECT_NE(message(o).find("track_fit.tolerance"), std::string::npos) << message(o);
  o = {};
  o.regularization = -1e-7;
  EXPECT_NE(message(o).find("track_fit.regularization = -1e-07"), std::string::npos) << message(o);
}

}  // namespace
}  // namespace cartrailer::track_fit_test
