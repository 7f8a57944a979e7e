// The global front end and the automatic planner: primitives are exact
// solutions of the model, the Fourier fit reproduces a rough path, reversal
// in coefficient space is exact, the search finds clear paths and reports
// enclosed goals, and the automatic planner solves the paper's experiments
// with no planner settings, deterministically, within its time limit, and
// far from the origin.
#include "cartrailer/plan/front_end.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <tuple>
#include <utility>

#include "../common/catmobile.h"
#include "../common/front_end_expect.h"
#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/path_check.h"
#include "cartrailer/plan/path_integrator.h"

namespace cartrailer::front_end_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

// Independent integration: Vehicle::Derivative with many explicit midpoint
// steps, the steering prescribed in closed form.
Eigen::VectorXd DriveByMidpoint(const Vehicle& v, Eigen::VectorXd x, const FrontEndSegment& s, int steps) {
  const double h = s.length / steps;
  const double rate = (s.steer_end - s.steer_start) / s.length;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d u(s.direction, rate);  // per unit distance
    const Eigen::VectorXd mid = x + 0.5 * h * v.Derivative(x, u);
    x += h * v.Derivative(mid, u);
  }
  return x;
}

TEST(FrontEnd, PrimitiveOnConstantSteeringIsACircleArc) {
  const Vehicle car = Catmobile(0);
  const double L = car.params().wheelbase;
  const double steer = Deg(12);
  const FrontEndSegment seg{1, 0.8 * L, steer, steer};
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  x0[StateIndex::kSteer] = steer;
  const Eigen::VectorXd x = DriveSegment(car, x0, seg, 16);
  const double R = L / std::tan(steer);
  const double phi = seg.length / R;
  EXPECT_NEAR(x[StateIndex::kX], R * std::sin(phi), 1e-9);
  EXPECT_NEAR(x[StateIndex::kY], R * (1 - std::cos(phi)), 1e-9);
  EXPECT_NEAR(x[StateIndex::Heading(0)], phi, 1e-12);
}

TEST(FrontEnd, PrimitiveEndpointsMatchAnIndependentIntegration) {
  for (int trailers = 0; trailers <= 3; ++trailers) {
    const Vehicle v = Catmobile(trailers);
    const double L = v.params().wheelbase;
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
    x0[StateIndex::kSteer] = Deg(-5);
    for (int t = 1; t <= trailers; ++t) x0[StateIndex::Heading(t)] = Deg(4.0 * t);
    for (int dir : {1, -1}) {
      const FrontEndSegment seg{dir, 0.6 * L, Deg(-5), Deg(10)};
      const Eigen::VectorXd a = DriveSegment(v, x0, seg, 64);
      const Eigen::VectorXd b = DriveByMidpoint(v, x0, seg, 20000);
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7) << trailers << " trailers, direction " << dir;
      EXPECT_DOUBLE_EQ(a[StateIndex::kSteer], Deg(10));
    }
  }
}

std::vector<FrontEndSegment> ThreeRunPath(double L) {
  // Forward with a left turn, back straightening, forward again: 2 cusps.
  return {{1, 0.6 * L, 0.0, Deg(10)}, {1, 0.6 * L, Deg(10), Deg(10)}, {-1, 0.5 * L, Deg(10), Deg(-5)},
          {-1, 0.5 * L, Deg(-5), Deg(-5)}, {1, 0.6 * L, Deg(-5), 0.0}};
}

TEST(FrontEnd, SegmentInputsCoverEachRunAndStopAtCusps) {
  const std::vector<FrontEndSegment> segs = ThreeRunPath(1.0);
  const int K = 200000;
  double travel = 0, forward = 0, reverse = 0, steer = 0, max_rate = 0;
  for (int j = 0; j < K; ++j) {
    const Eigen::Vector2d u = SegmentInputs(segs, (j + 0.5) / K);
    max_rate = std::max(max_rate, std::abs(u[1]));
    travel += u[0] / K;
    (u[0] > 0 ? forward : reverse) += std::abs(u[0]) / K;
    steer += u[1] / K;
  }
  EXPECT_NEAR(forward, 1.8, 1e-6);
  EXPECT_NEAR(reverse, 1.0, 1e-6);
  EXPECT_NEAR(travel, 0.8, 1e-6);
  // Back to straight. The steering rate jumps where segments meet inside a
  // run (4 places): the midpoint rule errs by at most a jump times 1/K there.
  EXPECT_NEAR(steer, 0.0, 4 * 2 * max_rate / K);
  // Zero speed at both ends (the series is periodic) and at the cusps.
  EXPECT_NEAR(SegmentInputs(segs, 0.0)[0], 0.0, 1e-12);
  EXPECT_NEAR(SegmentInputs(segs, 1.0)[0], 0.0, 1e-12);
}

// Forward turning left, the wheels turned right at standstill, back, the
// wheels straightened at standstill, forward: 2 cusps, 2 turns at rest.
std::vector<FrontEndSegment> PathWithTurnsAtStandstill(double L) {
  return {{1, 0.6 * L, 0.0, Deg(10)}, {-1, 0.0, Deg(10), Deg(-10)}, {-1, 0.5 * L, Deg(-10), Deg(-10)},
          {1, 0.0, Deg(-10), 0.0}, {1, 0.6 * L, 0.0, 0.0}};
}

TEST(FrontEnd, ATurnAtStandstillMovesTheSteeringAlone) {
  for (int trailers : {0, 2}) {
    const Vehicle v = Catmobile(trailers);
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
    x0 << Eigen::VectorXd::LinSpaced(v.state_dim(), 0.1, 0.5);
    x0[StateIndex::kSteer] = Deg(-8);
    const FrontEndSegment turn{-1, 0.0, Deg(-8), Deg(12)};
    Eigen::MatrixXd samples;
    const Eigen::VectorXd x = DriveSegment(v, x0, turn, 4, &samples);
    ASSERT_EQ(samples.cols(), 4);
    for (int i = 0; i < v.state_dim(); ++i) {
      if (i == StateIndex::kSteer) continue;
      EXPECT_EQ(x[i], x0[i]) << i;
      for (int k = 0; k < 4; ++k) EXPECT_EQ(samples(i, k), x0[i]) << i;
    }
    EXPECT_EQ(x[StateIndex::kSteer], Deg(12));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(samples(StateIndex::kSteer, k), Deg(-8) + Deg(20) * (k + 1) / 4, 1e-15);
  }
}

TEST(FrontEnd, SegmentInputsTurnTheWheelsAtRestInTheirOwnShareOfS) {
  const std::vector<FrontEndSegment> segs = PathWithTurnsAtStandstill(1.0);
  const int K = 200000;
  double forward = 0, reverse = 0, steer = 0, max_rate = 0;
  // The turns' shares of s: where the speed is zero and the steering moves.
  double turning = 0, turn_steer = 0;
  for (int j = 0; j < K; ++j) {
    const double s = (j + 0.5) / K;
    const Eigen::Vector2d u = SegmentInputs(segs, s);
    max_rate = std::max(max_rate, std::abs(u[1]));
    (u[0] > 0 ? forward : reverse) += std::abs(u[0]) / K;
    steer += u[1] / K;
    const SegmentPoint at = SegmentAt(segs, s);
    if (segs[at.segment].length == 0) {
      EXPECT_EQ(u[0], 0.0) << s;
      turning += 1.0 / K;
      turn_steer += std::abs(u[1]) / K;
      // No travel during a turn.
      if (j % 97 == 0) {
        EXPECT_NEAR(SegmentTravel(segs, s), at.segment == 1 ? 0.6 : 1.1, 1e-12) << s;
      }
      EXPECT_GE(at.done, 0.0);
      EXPECT_LE(at.done, 1.0);
    } else {
      EXPECT_LE(at.done, segs[at.segment].length);
    }
  }
  EXPECT_NEAR(forward, 1.2, 1e-6);
  EXPECT_NEAR(reverse, 0.5, 1e-6);
  // Back to straight; the turns turn 20 and 10 degrees.
  EXPECT_NEAR(steer, 0.0, 4 * 2 * max_rate / K);
  EXPECT_NEAR(turn_steer, Deg(30), 1e-6);
  // Each turn's share: half a wheelbase per radian and the floor share
  // (0.15 of the mean of the five runs' lengths), over the whole.
  const double floor_share = 0.15 * (1.7 + 0.5 * Deg(30)) / 5;
  EXPECT_NEAR(turning, (0.5 * Deg(30) + 2 * floor_share) / (1.7 + 0.5 * Deg(30) + 5 * floor_share), 1e-4);
  EXPECT_NEAR(SegmentTravel(segs, 1.0), 1.7, 1e-12);
  EXPECT_THROW(SegmentAt({}, 0.5), Error);
  std::vector<FrontEndSegment> bad = segs;
  bad[1].steer_end = NAN;
  EXPECT_THROW(FitCoefficients(bad, 21, InputBasis::kCosine), Error);
  bad[1].steer_end = Deg(-10);
  bad[1].length = -0.1;
  EXPECT_THROW(FitCoefficients(bad, 21, InputBasis::kCosine), Error);
}

TEST(FrontEnd, FittedCoefficientsReproduceTheRoughPath) {
  // Stated tolerance: with 51 terms a three-run path is reproduced within
  // 2 % of a wheelbase in position and 1 degree in every angle (the polish
  // closes the rest); the same for a path with turns at standstill.
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
    for (int trailers : {0, 1}) {
      for (bool turns : {false, true}) {
        const Vehicle v = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
        const std::vector<FrontEndSegment> segs = turns ? PathWithTurnsAtStandstill(1.0) : ThreeRunPath(1.0);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
        for (const FrontEndSegment& s : segs) x = DriveSegment(v, x, s, 20);
        const int M = 51;
        const Eigen::VectorXd lambda = FitCoefficients(segs, M, kind);
        FourierBasis basis(M, kind);
        PathIntegrator integrator(v, basis, 800);
        Eigen::MatrixXd nodes;
        integrator.Integrate(Eigen::VectorXd::Zero(v.state_dim()), lambda, &nodes);
        const Eigen::VectorXd end = nodes.rightCols(1);
        const std::string what = ToString(kind) + ", " + std::to_string(trailers) + " trailers, turns " +
                                 std::to_string(turns);
        EXPECT_LT((end - x).head(2).norm(), 0.02) << what;
        EXPECT_LT((end - x).tail(v.state_dim() - 2).cwiseAbs().maxCoeff(), Deg(1)) << what;
      }
    }
  }
}

TEST(FrontEnd, ReversedCoefficientsDriveThePathBackwards) {
  const Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  const int M = 21;
  for (const InputBasis kind : {InputBasis::kFourier, InputBasis::kCosine}) {
    const Eigen::VectorXd lambda = InitialGuess("sinusoidal", M, 3.0, 0.3, kind);
    FourierBasis basis(M, kind);
    PathIntegrator integrator(v, basis, 2000);
    Eigen::MatrixXd forward, backward;
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(v.state_dim());
    integrator.Integrate(x0, lambda, &forward);
    const Eigen::VectorXd reversed = ReverseCoefficients(lambda, kind);
    EXPECT_EQ(ReverseCoefficients(reversed, kind), lambda);
    integrator.Integrate(forward.rightCols(1), reversed, &backward);
    const int N = static_cast<int>(forward.cols()) - 1;
    for (int k = 0; k <= N; k += 100) {
      EXPECT_LT((backward.col(k) - forward.col(N - k)).cwiseAbs().maxCoeff(), 1e-9)
          << ToString(kind) << ", node " << k;
    }
    // (the other basis' reversal is not the reversed path)
    const InputBasis other = kind == InputBasis::kFourier ? InputBasis::kCosine : InputBasis::kFourier;
    Eigen::MatrixXd wrong;
    integrator.Integrate(forward.rightCols(1), ReverseCoefficients(lambda, other), &wrong);
    EXPECT_GT((wrong.rightCols(1) - x0).cwiseAbs().maxCoeff(), 1e-3) << ToString(kind);
  }
}

PlanProblem Courtyard() {
  // The car (normalized: wheelbase 1) in a walled yard with a block in the
  // middle; the goal is behind the block, turned around.
  PlanProblem p;
  p.vehicle = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  p.start = Eigen::VectorXd::Zero(5);
  p.goal = Eigen::VectorXd::Zero(5);
  p.goal << 7.0, 0.0, 0.0, M_PI, M_PI;
  p.steer_limit = Deg(30);
  p.jackknife_limits = {Deg(60)};
  p.room = ConvexPolygon::Box(-4, 11, -6, 6, "room");
  p.obstacles.push_back({"block", {ConvexPolygon::Box(2.5, 4.0, -1.5, 1.5, "block")}});
  p.clearance_margin = 0.05;
  return p;
}

// The courtyard with a ring of four walls around the goal.
PlanProblem EnclosedGoal() {
  PlanProblem p = Courtyard();
  p.goal << 7.0, 0.0, 0.0, 0.0, 0.0;
  p.obstacles = {{"n", {ConvexPolygon::Box(4.5, 9.5, 2.5, 3.0, "n")}},
                 {"s", {ConvexPolygon::Box(4.5, 9.5, -3.0, -2.5, "s")}},
                 {"w", {ConvexPolygon::Box(4.5, 5.0, -2.5, 2.5, "w")}},
                 {"e", {ConvexPolygon::Box(9.0, 9.5, -2.5, 2.5, "e")}}};
  return p;
}

// Re-drives each primitive of a found path finely from the search's state at
// its start (chained from the start instead, the re-drive of a path that
// backs trailers diverges from the search's by RK4's truncation error
// amplified by the reversing instability) and checks the samples with the
// exact geometry. The search integrates with RK4 steps of 0.16 wheelbases,
// the re-drive with 40 sub-steps a primitive: they agree to RK4's
// truncation error.
void ExpectEverySampleClear(const PlanProblem& p, const FrontEndResult& r) {
  ASSERT_EQ(r.states.cols(), static_cast<int>(r.segments.size()) + 1);
  std::vector<Eigen::VectorXd> samples;
  for (size_t k = 0; k < r.segments.size(); ++k) {
    Eigen::MatrixXd fine;
    const Eigen::VectorXd end =
        DriveSegment(p.vehicle, r.states.col(static_cast<int>(k)), r.segments[k], 40, &fine);
    EXPECT_LT((end - r.states.col(static_cast<int>(k) + 1)).norm(), 1e-4) << "primitive " << k;
    for (int i = 0; i < fine.cols(); ++i) samples.push_back(fine.col(i));
  }
  Eigen::MatrixXd all(p.vehicle.state_dim(), static_cast<int>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) all.col(static_cast<int>(i)) = samples[i];
  const PathCheck check = CheckPath(p, all);
  EXPECT_FALSE(check.collided);
  EXPECT_GE(check.min_clearance, p.clearance_margin - 0.01);  // samples 0.08 apart, corners move < 0.01 between
  EXPECT_LE(check.steer_excess, 0.0);
  EXPECT_LE(check.jackknife_excess, 0.0);
  EXPECT_LE(r.goal_gap_position, r.goal_region_position);
  EXPECT_LE(r.goal_gap_angle, r.goal_region_angle);
}

TEST(FrontEnd, FindsAPathWhoseEverySampleIsClear) {
  const PlanProblem p = Courtyard();
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by max_expansions: the same on a loaded machine
  const FrontEndResult r = SearchPath(p, o);
  ASSERT_EQ(r.status, FrontEndStatus::kFound) << r.nodes_expanded << " nodes";
  ExpectEverySampleClear(p, r);
}

// The goal region holds positions and headings only: the search's last
// primitive ends at a level of its steering grid. The path then ends with a
// short segment in the same direction that steers to the goal's angle,
// clear and in the goal region; the rest of the path is the search's.
TEST(FrontEnd, APathEndsSteeredAtTheGoalsAngle) {
  PlanProblem p = Courtyard();
  p.goal[StateIndex::kSteer] = Deg(5);  // on no level of the grid
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by max_expansions
  // Without goal shots: a shot ends where it came closest to the goal, and a
  // segment beyond it in the same direction leaves the region more often
  // than not (the polish then turns the wheel to the goal's angle).
  o.goal_shots = false;
  o.steer_to_goal = false;
  const FrontEndResult plain = SearchPath(p, o);
  ASSERT_EQ(plain.status, FrontEndStatus::kFound);
  const double gap = std::abs(plain.states.rightCols(1)(StateIndex::kSteer) - p.goal[StateIndex::kSteer]);
  ASSERT_GT(gap, o.tighten_angle) << "the search ended at the goal's steering: nothing to test";
  o.steer_to_goal = true;
  const FrontEndResult r = SearchPath(p, o);
  ASSERT_EQ(r.status, FrontEndStatus::kFound);
  ASSERT_EQ(r.segments.size(), plain.segments.size() + 1);
  for (size_t i = 0; i < plain.segments.size(); ++i) {
    EXPECT_EQ(r.segments[i].length, plain.segments[i].length) << i;
    EXPECT_EQ(r.segments[i].steer_end, plain.segments[i].steer_end) << i;
  }
  const FrontEndSegment& last = r.segments.back();
  EXPECT_EQ(last.direction, plain.segments.back().direction);
  EXPECT_EQ(last.steer_start, plain.states.rightCols(1)(StateIndex::kSteer));
  EXPECT_EQ(last.steer_end, p.goal[StateIndex::kSteer]);
  EXPECT_EQ(r.states.rightCols(1)(StateIndex::kSteer), p.goal[StateIndex::kSteer]);
  // In the open the longest is clear and in the region.
  EXPECT_EQ(last.length, 0.3 * p.vehicle.params().wheelbase);
  ExpectEverySampleClear(p, r);  // and in the goal region
  // Where the search already ends within tighten_angle of the goal's
  // steering, the path is the search's.
  p.goal[StateIndex::kSteer] = plain.states.rightCols(1)(StateIndex::kSteer) + 0.5 * o.tighten_angle;
  const FrontEndResult near = SearchPath(p, o);
  ASSERT_EQ(near.status, FrontEndStatus::kFound);
  EXPECT_EQ(near.segments.size(), plain.segments.size());
}

// The goal region: 2.5 times the tolerances (the heading at most 30 deg)
// where the goal has room, the tolerances themselves where its clearance
// beyond the margin is under a quarter wheelbase, and the tolerances
// without the scaling. The search's budget is tiny: only the region is
// looked at.
TEST(FrontEnd, GoalRegionGrowsWithTheGoalsFreeSpaceAndNeverShrinks) {
  FrontEndOptions o;
  o.max_expansions = 20;
  const PlanProblem open = Courtyard();  // the goal is 1.5 wheelbases from the block, more from the walls
  const FrontEndResult wide = SearchPath(open, o);
  EXPECT_NEAR(wide.goal_region_position, 2.5 * o.goal_position_tolerance, 1e-12);
  EXPECT_NEAR(wide.goal_region_angle, Deg(30), 1e-12);
  PlanProblem tight = Courtyard();  // walls 0.175 beside the trailer, 0.25 beside the car
  tight.obstacles.push_back({"north", {ConvexPolygon::Box(5.0, 10.0, 0.6, 1.0, "north")}});
  tight.obstacles.push_back({"south", {ConvexPolygon::Box(5.0, 10.0, -1.0, -0.6, "south")}});
  const FrontEndResult narrow = SearchPath(tight, o);
  EXPECT_NEAR(narrow.goal_region_position, o.goal_position_tolerance, 1e-12);
  EXPECT_NEAR(narrow.goal_region_angle, o.goal_heading_tolerance, 1e-12);
  o.goal_region_by_clearance = false;
  const FrontEndResult fixed = SearchPath(open, o);
  EXPECT_NEAR(fixed.goal_region_position, o.goal_position_tolerance, 1e-12);
  EXPECT_NEAR(fixed.goal_region_angle, o.goal_heading_tolerance, 1e-12);
}

// Reversing with one or two trailers under StabilizingSteer (held over
// steps of 0.16 wheelbases, as the search does): from hitch angles 5-13
// degrees off, the last jackknife angle settles at its reference and no
// angle grows; with the steering held fixed instead, the hitch angle runs
// away. (Three trailers are not stabilized by the cascade at every
// reference: the search keeps only the primitives that stay within the
// limits.)
TEST(FrontEnd, StabilizingSteerHoldsTheLastJackknifeAngleReversing) {
  for (int n = 1; n <= 2; ++n) {
    const Vehicle v = Catmobile(n).Scaled(1.0 / Catmobile(0).params().wheelbase);
    for (double reference : {Deg(-12), Deg(0), Deg(12)}) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
      for (int t = 1; t <= n; ++t) x[StateIndex::Heading(t)] = Deg(t % 2 ? 8.0 : -5.0);
      const std::vector<double> caps(n - 1, Deg(40));
      double worst = 0;
      for (int k = 0; k < 150; ++k) {  // 24 wheelbases
        const double steer = x[StateIndex::kSteer];
        const double cmd = std::clamp(StabilizingSteer(v, x, reference, Deg(35), caps), steer - 0.2, steer + 0.2);
        x = DriveSegment(v, x, {-1, 0.16, steer, cmd}, 2);
        for (int t = 1; t <= n; ++t) worst = std::max(worst, std::abs(Vehicle::Jackknife(x, t)));
      }
      EXPECT_NEAR(Vehicle::Jackknife(x, n), reference, Deg(0.5)) << n << " trailers, reference " << reference;
      EXPECT_LT(worst, Deg(45)) << n << " trailers";
    }
  }
  // Open loop: the steering fixed, the hitch angle runs away.
  const Vehicle v = Catmobile(1).Scaled(1.0 / Catmobile(0).params().wheelbase);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
  x[StateIndex::Heading(1)] = Deg(8);
  x = DriveSegment(v, x, {-1, 6.0, 0.0, 0.0}, 60);
  EXPECT_GT(std::abs(Vehicle::Jackknife(x, 1)), Deg(45));
  // No trailers: no cascade; too few caps: an error naming them.
  EXPECT_EQ(StabilizingSteer(Catmobile(0), Eigen::VectorXd::Zero(4), 0.1, 0.5, {}), 0.0);
  EXPECT_THROW(StabilizingSteer(Catmobile(2), Eigen::VectorXd::Zero(6), 0.1, 0.5, {}), Error);
}

// Backing the car and trailer into a bay behind the start: the path the
// search finds reverses with stabilized primitives (several short
// linear-steering sub-steps each), is exact under DriveSegment and clear
// at every fine sample.
TEST(FrontEnd, BacksATrailerWithStabilizedPrimitivesExactly) {
  PlanProblem p = Courtyard();
  p.start << 3.0, -3.5, 0.0, 0.0, 0.0;
  p.goal << 0.5, -2.0, 0.0, 0.0, 0.0;
  p.obstacles = {{"bay_n", {ConvexPolygon::Box(-4.0, -0.2, -1.1, -0.9, "bay_n")}},
                 {"bay_s", {ConvexPolygon::Box(-4.0, -0.2, -3.1, -2.9, "bay_s")}}};
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by max_expansions: the same on a loaded machine
  const FrontEndResult r = SearchPath(p, o);
  ASSERT_EQ(r.status, FrontEndStatus::kFound) << r.nodes_expanded << " nodes";
  ASSERT_EQ(r.states.cols(), static_cast<int>(r.segments.size()) + 1);
  int reverse = 0;
  std::vector<Eigen::VectorXd> samples;
  for (size_t i = 0; i < r.segments.size(); ++i) {
    const FrontEndSegment& s = r.segments[i];
    reverse += s.direction < 0;
    if (i > 0) {
      EXPECT_EQ(s.steer_start, r.segments[i - 1].steer_end) << "segment " << i;  // continuous
    }
    // Each segment from the search's own state (reversing amplifies any
    // difference, so the states are compared segment by segment): one RK4
    // steps of at most 0.16 wheelbases against 40 (RK4 truncation).
    Eigen::MatrixXd fine;
    const Eigen::VectorXd x = DriveSegment(p.vehicle, r.states.col(static_cast<int>(i)), s, 40, &fine);
    for (int k = 0; k < fine.cols(); ++k) samples.push_back(fine.col(k));
    EXPECT_LT((x - r.states.col(static_cast<int>(i) + 1)).norm(), 1e-4) << "segment " << i;
  }
  EXPECT_GE(reverse, 3);
  Eigen::MatrixXd all(p.vehicle.state_dim(), static_cast<int>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) all.col(static_cast<int>(i)) = samples[i];
  const PathCheck check = CheckPath(p, all);
  EXPECT_FALSE(check.collided);
  EXPECT_LE(check.jackknife_excess, 0.0);
  EXPECT_LE(check.steer_excess, 0.0);
}

// Goal shots (FrontEndOptions::goal_shots): from the root, in the open, a
// train of two trailers backed onto a goal line 4 wheelbases behind and 0.15
// to the side, and the car alone driven forward onto one ahead. Each shot is
// one closed-loop drive that ends the search at its first expansion, every
// sample of it a clear state of the model; without shots the search needs
// more.
// Validate throws for `o` with a field set by `set`.
template <class Set>
void ExpectRejected(const FrontEndOptions& o, Set set) {
  FrontEndOptions bad = o;
  set(bad);
  EXPECT_THROW(bad.Validate(), Error);
}

PlanProblem OpenLot(int trailers, const Eigen::Vector2d& goal) {
  PlanProblem p;
  p.vehicle = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
  p.start = Eigen::VectorXd::Zero(4 + trailers);
  p.goal = Eigen::VectorXd::Zero(4 + trailers);
  p.goal.head(2) = goal;
  p.steer_limit = Deg(30);
  p.jackknife_limits.assign(trailers, Deg(60));
  p.room = ConvexPolygon::Box(-12, 12, -8, 8, "room");
  p.clearance_margin = 0.05;
  return p;
}

TEST(FrontEnd, AGoalShotEndsTheSearchWithAClosedLoopDriveOfTheModel) {
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by expansions
  o.goal_region_by_clearance = false;  // the plain region: 0.4 wheelbases, 12 degrees
  o.shots_after = 0;
  for (const auto& [trailers, goal, direction] :
       {std::tuple{2, Eigen::Vector2d(-4.0, 0.15), -1}, std::tuple{0, Eigen::Vector2d(4.0, 0.5), 1}}) {
    SCOPED_TRACE(trailers);
    const PlanProblem p = OpenLot(trailers, goal);
    const FrontEndResult r = SearchPath(p, o);
    ASSERT_EQ(r.status, FrontEndStatus::kFound);
    EXPECT_EQ(r.nodes_expanded, 1);
    EXPECT_EQ(r.shots_succeeded, 1);
    for (const FrontEndSegment& sg : r.segments) EXPECT_EQ(sg.direction, direction);
    ExpectEverySampleClear(p, r);
    FrontEndOptions without = o;
    without.goal_shots = false;
    const FrontEndResult q = SearchPath(p, without);
    EXPECT_EQ(q.shots_succeeded + q.shots_failed, 0);
    EXPECT_GT(q.nodes_expanded, 1);
  }
  // Before shots_after expansions, none.
  FrontEndOptions late = o;
  late.shots_after = 1000;
  const FrontEndResult r = SearchPath(OpenLot(0, Eigen::Vector2d(4.0, 0.5)), late);
  EXPECT_EQ(r.shots_succeeded + r.shots_failed, 0);
  ExpectRejected(o, [](FrontEndOptions& b) { b.shot_interval = 0; });
  ExpectRejected(o, [](FrontEndOptions& b) { b.shots_after = -1; });
  ExpectRejected(o, [](FrontEndOptions& b) { b.standstill_shortest_fraction = 0.0; });
  ExpectRejected(o, [](FrontEndOptions& b) { b.standstill_shortest_fraction = 0.5; });
  ExpectRejected(o, [](FrontEndOptions& b) { b.shot_radius = std::numeric_limits<double>::infinity(); });
}

// Dubins paths against an independent integration: every word found ends
// at the goal pose when its pieces are driven by many midpoint steps of the
// unicycle (x' = cos th, y' = sin th, th' = turn / R), and DubinsPose agrees
// with the integration along the way; known shortest paths: straight ahead,
// and a half circle to the pose beside.
TEST(FrontEnd, DubinsPathsEndAtTheGoalPoseAndTheShortestIsKnownWhereItIsKnown) {
  auto drive = [](Pose q, const DubinsPath& path, double upto) {
    double done = 0;
    for (int k = 0; k < 3; ++k) {
      const int steps = 4000;
      const double piece = std::min(path.length[k], std::max(0.0, upto - done));
      const double h = piece / steps;
      for (int i = 0; i < steps; ++i) {
        const double w = path.turn[k] / path.radius;
        const double mid = q.heading + 0.5 * h * w;
        q.position += h * Eigen::Vector2d(std::cos(mid), std::sin(mid));
        q.heading += h * w;
      }
      done += piece;
    }
    return q;
  };
  std::mt19937 rng(7);
  auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  int words = 0;
  for (int trial = 0; trial < 25; ++trial) {
    Pose from, to;
    from.position = Eigen::Vector2d(uniform(-3, 3), uniform(-3, 3));
    from.heading = uniform(-M_PI, M_PI);
    to.position = Eigen::Vector2d(uniform(-3, 3), uniform(-3, 3));
    to.heading = uniform(-M_PI, M_PI);
    const double R = uniform(0.5, 2.0);
    const std::vector<DubinsPath> paths = DubinsPaths(from, to, R);
    ASSERT_GE(paths.size(), 4u) << "the four C S C words exist at least when the circles are apart, "
                                   "and some always do";
    EXPECT_GE(paths.front().total(), (to.position - from.position).norm() - 1e-12);
    for (size_t i = 0; i < paths.size(); ++i) {
      const DubinsPath& p = paths[i];
      if (i > 0) {
        EXPECT_LE(paths[i - 1].total(), p.total());
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(p.length[k], 0.0);
        if (p.turn[k] != 0) {
          EXPECT_LT(p.length[k], 2 * M_PI * R + 1e-12);
        }
      }
      const Pose end = drive(from, p, p.total());
      EXPECT_NEAR((end.position - to.position).norm(), 0.0, 1e-6 * R) << "word " << i;
      EXPECT_NEAR(std::remainder(end.heading - to.heading, 2 * M_PI), 0.0, 1e-6) << "word " << i;
      const Pose halfway = DubinsPose(from, p, 0.5 * p.total());
      const Pose driven = drive(from, p, 0.5 * p.total());
      EXPECT_NEAR((halfway.position - driven.position).norm(), 0.0, 1e-6 * R);
      ++words;
    }
  }
  EXPECT_GT(words, 25 * 4);
  const double R = 1.5;
  Pose origin;
  origin.position = Eigen::Vector2d::Zero();
  origin.heading = 0;
  Pose ahead = origin;
  ahead.position = Eigen::Vector2d(5.0, 0.0);
  ASSERT_FALSE(DubinsPaths(origin, ahead, R).empty());
  EXPECT_NEAR(DubinsPaths(origin, ahead, R).front().total(), 5.0, 1e-12);
  Pose beside;
  beside.position = Eigen::Vector2d(0.0, 2 * R);
  beside.heading = M_PI;
  ASSERT_FALSE(DubinsPaths(origin, beside, R).empty());
  const DubinsPath half = DubinsPaths(origin, beside, R).front();
  EXPECT_NEAR(half.total(), M_PI * R, 1e-9);
  double turned_left = 0;  // (the word may hold pieces of length 0)
  for (int k = 0; k < 3; ++k) turned_left += half.turn[k] == 1 ? half.length[k] : 0.0;
  EXPECT_NEAR(turned_left, M_PI * R, 1e-9) << "a left turn";
  // Collinear ends in rotated frames: the straight, not a loop that
  // rounding left at a full turn; the same pose: the path of length 0.
  for (double th : {0.3, 1.1, 2.0, -2.7, 3.0}) {
    Pose a, b;
    a.position = Eigen::Vector2d(1.7, -0.4);
    a.heading = b.heading = th;
    b.position = a.position + 7.3 * Eigen::Vector2d(std::cos(th), std::sin(th));
    const std::vector<DubinsPath> straight = DubinsPaths(a, b, 0.9), stay = DubinsPaths(a, a, 0.9);
    ASSERT_FALSE(straight.empty());
    ASSERT_FALSE(stay.empty());
    EXPECT_NEAR(straight.front().total(), 7.3, 1e-9) << th;
    EXPECT_NEAR(stay.front().total(), 0.0, 1e-9) << th;
    EXPECT_NEAR((DubinsPose(a, stay.front(), 1.0).position - a.position).norm(), 0.0, 1e-9);
  }
  EXPECT_THROW(DubinsPaths(origin, ahead, 0.0), Error);
  EXPECT_THROW(DubinsPaths(origin, ahead, std::numeric_limits<double>::infinity()), Error);
}

// The train's steering limit against the model: driven forward at the
// returned angle for long, the trailers settle with the largest hitch angle
// at 80 % of its limit (and within it for each).
TEST(FrontEnd, TrainSteerLimitHoldsTheSteadyHitchAnglesAtTheFractionOfTheirLimits) {
  for (int trailers : {1, 2, 3}) {
    SCOPED_TRACE(trailers);
    const Vehicle v = Catmobile(trailers);
    const std::vector<double> limits = [&] {
      std::vector<double> l;
      for (int t = 0; t < trailers; ++t) l.push_back(Deg(t == 1 ? 35 : 50));
      return l;
    }();
    const double steer = TrainSteerLimit(v, Deg(30), limits, 0.8);
    ASSERT_LT(steer, Deg(30));
    ASSERT_GT(steer, 0.0);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
    x[StateIndex::kSteer] = steer;
    const double L = v.params().wheelbase;
    x = DriveSegment(v, x, FrontEndSegment{1, 60 * L, steer, steer}, 6000);
    double largest = 0;
    for (int t = 1; t <= trailers; ++t) {
      const double ratio = std::abs(Vehicle::Jackknife(x, t)) / limits[t - 1];
      EXPECT_LE(ratio, 0.8 + 1e-6) << "trailer " << t;
      largest = std::max(largest, ratio);
    }
    EXPECT_NEAR(largest, 0.8, 1e-4);
    // Generous limits: the car's own where the train has a steady turn at
    // it (with three trailers, the third's axle would turn about a point
    // ahead of it: no steady turn at 30 degrees whatever the limits).
    const double generous = TrainSteerLimit(v, Deg(30), std::vector<double>(trailers, Deg(179)), 0.8);
    if (trailers < 3) {
      EXPECT_EQ(generous, Deg(30));
    } else {
      EXPECT_LT(generous, Deg(30));
    }
    EXPECT_THROW(TrainSteerLimit(v, Deg(30), std::vector<double>(trailers - 1, Deg(50)), 0.8), Error);
  }
  EXPECT_EQ(TrainSteerLimit(Catmobile(0), Deg(30), {}, 0.8), Deg(30));
}

// The steady turn of a curvature against the model: driven forward at its
// steering angle for long, the train settles onto its hitch angles (the
// model's own answer, by integration), and the last trailer's axle then
// turns with that curvature. A curvature no steady turn has: false.
TEST(FrontEnd, ReversePathTrackersSteadyTurnIsTheModelsSettledForwardTurn) {
  for (int trailers : {1, 2, 3}) {
    SCOPED_TRACE(trailers);
    const Vehicle v = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
    const ReversePathTracker tracker(v, 0.16, 0.8);
    for (double k : {0.12, -0.2}) {
      SCOPED_TRACE(k);
      Eigen::VectorXd steady;
      ASSERT_TRUE(tracker.SteadyTurn(k, &steady));
      ASSERT_EQ(steady.size(), trailers + 1);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
      x[StateIndex::kSteer] = steady[trailers];
      x = DriveSegment(v, x, FrontEndSegment{1, 200.0, x[StateIndex::kSteer], x[StateIndex::kSteer]}, 8000);
      for (int t = 1; t <= trailers; ++t) {
        EXPECT_NEAR(Vehicle::Jackknife(x, t), steady[trailers - t], 1e-6) << "trailer " << t;
      }
      // The last axle's heading turned per its distance driven.
      Eigen::MatrixXd samples;
      DriveSegment(v, x, FrontEndSegment{1, 2.0, x[StateIndex::kSteer], x[StateIndex::kSteer]}, 400, &samples);
      double travelled = 0, turned = 0;
      std::vector<Pose> a, b;
      v.BodyPoses(x, &a, nullptr);
      for (int c = 0; c < samples.cols(); ++c) {
        v.BodyPoses(samples.col(c), &b, nullptr);
        travelled += (b.back().position - a.back().position).norm();
        turned += b.back().heading - a.back().heading;
        a = b;
      }
      EXPECT_NEAR(turned / travelled, k, 1e-6 * std::abs(k) + 1e-9);
    }
    Eigen::VectorXd none;  // (the first hitch angle would pass 90 degrees)
    EXPECT_FALSE(tracker.SteadyTurn(5.0, &none));
    EXPECT_EQ(none, Eigen::VectorXd::Zero(trailers + 1));
    Eigen::VectorXd straight;
    EXPECT_TRUE(tracker.SteadyTurn(0.0, &straight));
    EXPECT_EQ(straight, Eigen::VectorXd::Zero(trailers + 1));
  }
}

// The tracker against the model in closed loop, reversing at its own
// steps: onto a straight line from 0.5 wheelbases aside and 10 degrees
// askew, and from a straight train onto a circle it cannot turn onto at
// once (1.2 times the radius of the steady turn that holds the hitch
// angles at 80 % of 50-degree limits; with three trailers, whose transient
// there jackknifes, 2.8 times), with 1 to 3 trailers; the hitch angles
// stay within their limits throughout, and BacksOntoCircle agrees. The
// cascade the search's reverse primitives use (StabilizingSteer, holding
// the last hitch angle at the steady one) jackknifes on the two-trailer
// circle.
TEST(FrontEnd, AReversePathTrackerBacksATrainOntoALineAndOntoACircle) {
  for (int trailers : {1, 2, 3}) {
    SCOPED_TRACE(trailers);
    const Vehicle v = Catmobile(trailers).Scaled(1.0 / Catmobile(0).params().wheelbase);
    const std::vector<double> limits(trailers, Deg(50));
    const double steer = TrainSteerLimit(v, Deg(30), limits, 0.8);
    double r2 = std::pow(1.0 / std::tan(steer), 2);
    for (const TrailerParams& t : v.params().trailers) r2 += t.hitch_offset * t.hitch_offset - t.hitch_to_axle * t.hitch_to_axle;
    ASSERT_GT(r2, 0.0);
    const double tight = 1.0 / (1.2 * std::sqrt(r2));
    const double k = trailers < 3 ? tight : 1.0 / (2.8 * std::sqrt(r2));
    const double step = 0.16, max_rate = 0.8;
    const ReversePathTracker tracker(v, step, max_rate, {0.0, tight, -tight, k, -k}, limits);
    EXPECT_LT(tracker.closed_loop_radius(), 1.0);
    ASSERT_EQ(tracker.schedule().size(), 5u);
    // Reverses `distance` with the tracker against `reference` (the
    // nearest reference pose of the last axle and the curvature there);
    // the largest hitch angle on the way.
    auto drive = [&](Eigen::VectorXd* x, double distance,
                     const std::function<std::pair<Pose, double>(const Eigen::Vector2d&)>& reference) {
      double worst = 0;
      std::vector<Pose> poses;
      for (int i = 0; i < static_cast<int>(distance / step); ++i) {
        v.BodyPoses(*x, &poses, nullptr);
        const auto [ref, curvature] = reference(poses.back().position);
        const double rate = tracker.SteerRate(*x, ref, curvature);
        EXPECT_LE(std::abs(rate), max_rate);
        const double now = (*x)[StateIndex::kSteer];
        *x = DriveSegment(v, *x, FrontEndSegment{-1, step, now, std::clamp(now + rate * step, -Deg(30), Deg(30))}, 1);
        for (int t = 1; t <= trailers; ++t) worst = std::max(worst, std::abs(Vehicle::Jackknife(*x, t)));
        if (worst > M_PI / 2) break;  // jackknifed
      }
      return worst;
    };
    // The line y = 0, heading 0 (the train backs towards -x).
    Eigen::VectorXd x = Eigen::VectorXd::Zero(v.state_dim());
    x[StateIndex::kY] = 0.5;
    for (int b = 0; b <= trailers; ++b) x[StateIndex::Heading(b)] = Deg(10);
    EXPECT_LT(drive(&x, 40.0, [](const Eigen::Vector2d& p) { return std::pair{Pose{Eigen::Vector2d(p.x(), 0.0), 0.0}, 0.0}; }),
              Deg(50));
    std::vector<Pose> poses;
    v.BodyPoses(x, &poses, nullptr);
    EXPECT_LT(std::abs(poses.back().position.y()), 0.02);
    EXPECT_LT(std::abs(poses.back().heading), 0.01);
    for (int t = 1; t <= trailers; ++t) EXPECT_LT(std::abs(Vehicle::Jackknife(x, t)), 0.01);
    // The circle of curvature c through the last axle, tangent to the
    // straight train there.
    auto circle = [&](double c) {
      Eigen::VectorXd y = Eigen::VectorXd::Zero(v.state_dim());
      std::vector<Pose> q;
      v.BodyPoses(y, &q, nullptr);
      const Eigen::Vector2d centre = q.back().position + Eigen::Vector2d(0.0, 1.0 / c);
      const double worst = drive(&y, 8.0 / c, [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d d = p - centre;
        const double angle = std::atan2(d.y(), d.x());
        return std::pair{Pose{centre + (1.0 / c) * Eigen::Vector2d(std::cos(angle), std::sin(angle)), angle + M_PI / 2}, c};
      });
      v.BodyPoses(y, &q, nullptr);
      return std::tuple{worst, std::abs((q.back().position - centre).norm() - 1.0 / c), y};
    };
    const auto [worst, off, y] = circle(k);
    EXPECT_LT(worst, Deg(50));
    EXPECT_LT(off, 0.05);
    Eigen::VectorXd steady;
    ASSERT_TRUE(tracker.SteadyTurn(k, &steady));
    for (int t = 1; t <= trailers; ++t) EXPECT_NEAR(Vehicle::Jackknife(y, t), steady[trailers - t], 0.01) << t;
    EXPECT_TRUE(tracker.BacksOntoCircle(k, limits, Deg(30)));
    EXPECT_TRUE(tracker.BacksOntoCircle(-k, limits, Deg(30)));
    if (trailers == 3) {
      EXPECT_GT(std::get<0>(circle(tight)), Deg(50));
      EXPECT_FALSE(tracker.BacksOntoCircle(tight, limits, Deg(30)));
    }
    if (trailers == 2) {
      // The cascade on the same circle: the hitch angle it holds is the
      // steady one, and the train jackknifes in the transient.
      Eigen::VectorXd z = Eigen::VectorXd::Zero(v.state_dim());
      double cascade_worst = 0;
      for (int i = 0; i < static_cast<int>(8.0 / k / step); ++i) {
        const double now = z[StateIndex::kSteer];
        const double cmd = StabilizingSteer(v, z, steady[0], Deg(30), {0.8 * Deg(50)});
        z = DriveSegment(v, z, FrontEndSegment{-1, step, now, std::clamp(cmd, now - max_rate * step, now + max_rate * step)}, 1);
        for (int t = 1; t <= trailers; ++t) cascade_worst = std::max(cascade_worst, std::abs(Vehicle::Jackknife(z, t)));
      }
      EXPECT_GT(cascade_worst, Deg(50));
    }
  }
  const Vehicle car = Catmobile(0);
  EXPECT_THROW(ReversePathTracker(car, 0.16, 0.8), Error);
  const Vehicle two = Catmobile(2);
  EXPECT_THROW(ReversePathTracker(two, 0.0, 0.8), Error);
  EXPECT_THROW(ReversePathTracker(two, 0.16, std::numeric_limits<double>::infinity()), Error);
  EXPECT_THROW(ReversePathTracker(two, 0.16, 0.8, {}), Error);
  EXPECT_THROW(ReversePathTracker(two, 0.16, 0.8, {0.0}, {Deg(50)}), Error);
  EXPECT_THROW(ReversePathTracker(two, 0.16, 0.8, {0.0}, {Deg(50), 0.0}), Error);
  EXPECT_THROW(ReversePathTracker(two, 0.16, 0.8, {1e3}), Error);  // no steady turn under 90 degrees
  const ReversePathTracker ok(two, 0.16, 0.8);
  EXPECT_THROW(ok.BacksOntoCircle(0.1, {Deg(50)}, Deg(30)), Error);
}

// A U turn with two trailers in an open room: the search alone fills the
// basin around the car's goal with bent trains; the Dubins shot drives the
// train around onto the goal's line a train's length out and straight in.
TEST(FrontEnd, ADubinsShotDrivesATrainThroughAUTurnOntoTheGoalsLine) {
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by expansions
  o.max_expansions = 3000;
  PlanProblem p = OpenLot(2, Eigen::Vector2d(0.0, 5.0));
  p.room = ConvexPolygon::Box(-14, 14, -10, 10, "room");
  for (int b = 0; b <= 2; ++b) p.goal[StateIndex::Heading(b)] = M_PI;
  const FrontEndResult r = SearchPath(p, o);
  ASSERT_EQ(r.status, FrontEndStatus::kFound) << r.nodes_expanded << " nodes";
  EXPECT_EQ(r.shots_succeeded, 1);
  EXPECT_TRUE(r.dubins_shot);
  EXPECT_LT(r.nodes_expanded, 100);
  for (const FrontEndSegment& sg : r.segments) EXPECT_EQ(sg.direction, 1);
  ExpectEverySampleClear(p, r);
  // Mirrored, turning right to -pi (headings are continuous: the words
  // that turn left end a full turn away and are not driven).
  PlanProblem mirrored = p;
  mirrored.goal[StateIndex::kY] = -5.0;
  for (int b = 0; b <= 2; ++b) mirrored.goal[StateIndex::Heading(b)] = -M_PI;
  const FrontEndResult m = SearchPath(mirrored, o);
  ASSERT_EQ(m.status, FrontEndStatus::kFound) << m.nodes_expanded << " nodes";
  EXPECT_TRUE(m.dubins_shot);
  EXPECT_EQ(m.nodes_expanded, r.nodes_expanded);
  const Eigen::VectorXd end = m.states.col(m.states.cols() - 1);
  for (int b = 0; b <= 2; ++b) EXPECT_LE(std::abs(end[StateIndex::Heading(b)] + M_PI), m.goal_region_angle);
  ExpectEverySampleClear(mirrored, m);
  FrontEndOptions without = o;
  without.dubins_shots = false;
  without.reverse_dubins_shots = false;
  const FrontEndResult q = SearchPath(p, without);
  EXPECT_GT(q.nodes_expanded, 10 * r.nodes_expanded) << ToString(q.status);
  // No cells, no Dubins shot.
  FrontEndOptions none = o;
  none.dubins_shot_cells = 0;
  EXPECT_EQ(SearchPath(p, none).nodes_expanded, q.nodes_expanded);
  ExpectRejected(o, [](FrontEndOptions& b) { b.dubins_shot_cell = 0; });
  ExpectRejected(o, [](FrontEndOptions& b) { b.dubins_shot_cells = -1; });
}

// A train of two trailers backed a quarter turn into a dock across an open
// yard: the reverse Dubins shot (the last trailer as the car, followed by
// ReversePathTracker) reaches the goal straight in after a few hundred
// expansions; the search alone needs more than three times as many over
// the two sides (331 + 740 against 1381 + 2116 when this was last
// measured). Mirrored, it turns the other way. The mirrored search is not
// the mirror image of the first (the closed set's cells are not
// symmetric about the dock's axis), and its count without the reverse
// shots moves with the integration's last bits (4134 before the search's
// sub-steps turned their cosines and sines, 2116 after): so the pair's sum
// is held to three times, each side to twice.
TEST(FrontEnd, AReverseDubinsShotBacksATrainAlongACurveIntoADock) {
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by expansions
  o.max_expansions = 20000;
  int with_shots = 0, search_alone = 0;
  for (const double side : {1.0, -1.0}) {
    SCOPED_TRACE(side);
    const double train = (9.0 + 33.0 + 6.0 + 33.0) / 26.5;  // hitch offsets and hitch-to-axle lengths
    const double y = side * (-train - 4.0);                 // the dock's axis
    PlanProblem p = OpenLot(2, Eigen::Vector2d(-10.0 + train, y));
    p.room = ConvexPolygon::Box(-14, 14, -10, 10, "room");
    for (int b = 0; b <= 2; ++b) p.start[StateIndex::Heading(b)] = side * M_PI / 2;
    const double half = 22.5 / 26.5 / 2 + 0.3;  // the trailers' half width and 0.3 of play
    p.obstacles.push_back({"dock_a", {ConvexPolygon::Box(-13, -8.5, y - half - 2, y - half, "dock_a")}});
    p.obstacles.push_back({"dock_b", {ConvexPolygon::Box(-13, -8.5, y + half, y + half + 2, "dock_b")}});
    const FrontEndResult r = SearchPath(p, o);
    ASSERT_EQ(r.status, FrontEndStatus::kFound) << r.nodes_expanded << " nodes";
    EXPECT_EQ(r.shots_succeeded, 1);
    EXPECT_TRUE(r.dubins_shot);
    EXPECT_TRUE(r.reverse_dubins_shot);
    EXPECT_EQ(r.segments.back().direction, -1);
    ExpectEverySampleClear(p, r);
    const Eigen::VectorXd end = r.states.col(r.states.cols() - 1);
    for (int b = 0; b <= 2; ++b) EXPECT_LE(std::abs(end[StateIndex::Heading(b)]), r.goal_region_angle);
    FrontEndOptions without = o;
    without.reverse_dubins_shots = false;
    const FrontEndResult q = SearchPath(p, without);
    EXPECT_FALSE(q.reverse_dubins_shot);
    EXPECT_GT(q.nodes_expanded, 2 * r.nodes_expanded) << ToString(q.status);
    with_shots += r.nodes_expanded;
    search_alone += q.nodes_expanded;
    if (side > 0) {
      // The automatic planner polishes the search from the start that ends
      // with the shot; its searches from the goal shoot none (there the
      // train would be driven forward along its last trailer's path).
      AutoPlanOptions a;
      a.time_limit = 300;
      PlannerOptions po;
      const PlanResult plan = PlanAuto(p, {}, nullptr, po, a);
      EXPECT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
      bool shot_polished = false;
      for (const PlanAttempt& at : plan.attempts) {
        const bool reverse_shot = at.detail.find("in reverse along a Dubins path") != std::string::npos;
        if (at.kind == "front_end_reversed") {
          EXPECT_FALSE(reverse_shot) << at.detail;
        }
        if (at.kind == "front_end" && at.status == PlanStatus::kConverged) shot_polished = reverse_shot;
      }
      EXPECT_TRUE(shot_polished);
    }
  }
  EXPECT_GT(search_alone, 3 * with_shots);
}

// Headings are continuous: a goal heading of 270 degrees from 0 is three
// quarters of a turn counter-clockwise, and -90 a quarter turn clockwise,
// to the same pose. The search ends near the heading asked for (the goal
// region's angle is a plain difference, and a pose a full turn further is
// another state), not at the wrapped one a full turn away.
TEST(FrontEnd, HeadingsAreContinuousAGoalThreeQuartersOfATurnAwayIsNotAQuarterTurnTheOtherWay) {
  FrontEndOptions o;
  o.time_limit = 600;  // bounded by expansions
  for (int trailers : {0, 1}) {
    for (double heading : {-0.5 * M_PI, 1.5 * M_PI}) {
      SCOPED_TRACE(testing::Message() << trailers << " trailers, goal heading " << heading);
      PlanProblem p = OpenLot(trailers, Eigen::Vector2d(4.0, -4.0));
      for (int b = 0; b <= trailers; ++b) p.goal[StateIndex::Heading(b)] = heading;
      const FrontEndResult r = SearchPath(p, o);
      ASSERT_EQ(r.status, FrontEndStatus::kFound) << r.nodes_expanded << " nodes";
      const Eigen::VectorXd end = r.states.col(r.states.cols() - 1);
      for (int b = 0; b <= trailers; ++b) {
        EXPECT_LE(std::abs(end[StateIndex::Heading(b)] - heading), r.goal_region_angle) << "body " << b;
      }
      ExpectEverySampleClear(p, r);
    }
  }
}

// A scenario's problem as the automatic planner searches it: centred on the
// start, from the goal (reversed) or the start, in wheelbases.
PlanProblem SearchedProblem(const std::string& file, bool from_goal) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/" + file);
  const PlanProblem centred = Translated(s.problem, -s.problem.start.head<2>());
  return (from_goal ? centred.Reversed() : centred).Scaled(1.0 / s.problem.vehicle.params().wheelbase);
}

// The steering is continuous through a found path (each segment starts at
// the steering the one before left), and every turn at standstill but one
// at the start lies between drives of opposite directions. Returns the
// turns.
int ExpectTurnsAtDirectionChanges(const FrontEndResult& r, bool turn_at_start) {
  int turns = 0;
  for (size_t k = 0; k < r.segments.size(); ++k) {
    const FrontEndSegment& g = r.segments[k];
    EXPECT_NEAR(g.steer_start, r.states(StateIndex::kSteer, static_cast<int>(k)), 1e-12) << k;
    if (g.length > 0) continue;
    ++turns;
    EXPECT_LT(k + 1, r.segments.size()) << k;
    if (k == 0) {
      EXPECT_TRUE(turn_at_start);
      continue;
    }
    if (k + 1 >= r.segments.size()) continue;
    EXPECT_GT(r.segments[k - 1].length, 0.0) << k;
    EXPECT_NE(r.segments[k - 1].direction, r.segments[k + 1].direction) << k;
  }
  return turns;
}

// The paper's parallel park (scenarios/parallel_park.yaml: a slot 1.31
// car lengths long, 6.5 inches of play at either end beyond the margin),
// searched from the slot out to the start: with steering that moves only
// while the wheels roll, the car cannot change lock between moves that
// short, and the search exhausts its reachable space within 100
// expansions. Turning the wheels at standstill at each direction change,
// it works the car out as a driver does.
// (With moves of a quarter primitive at least: with the shorter ones of
// FrontEndOptions::standstill_shortest_fraction this search needs more than
// its 15000 expansions, against 5966.)
TEST(FrontEnd, TurningTheWheelsAtStandstillWorksThePapersCarOutOfItsSlot) {
  const PlanProblem p = SearchedProblem("scenarios/parallel_park.yaml", /*from_goal=*/true);
  FrontEndOptions o = AutoPlanOptions::DefaultFrontEndLevels()[0];
  ASSERT_FALSE(o.turn_at_standstill);
  o.standstill_shortest_fraction = 0.25;
  const FrontEndResult without = SearchPath(p, o);
  o.turn_at_standstill = true;
  const FrontEndResult with = SearchPath(p, o);
  EXPECT_EQ(without.status, FrontEndStatus::kNoPath);
  EXPECT_LT(without.nodes_expanded, 100);
  ASSERT_EQ(with.status, FrontEndStatus::kFound);
  EXPECT_LT(with.nodes_expanded, o.max_expansions);
  ExpectEverySampleClear(p, with);
  // Every turn at standstill is at a direction change, between drives (it
  // carries the next drive's direction), further than a moving primitive
  // steers, and the steering is continuous through the path.
  EXPECT_GT(ExpectTurnsAtDirectionChanges(with, /*turn_at_start=*/false), 0);
  for (size_t k = 1; k + 1 < with.segments.size(); ++k) {
    const FrontEndSegment& g = with.segments[k];
    if (g.length > 0) continue;
    EXPECT_NE(with.segments[k - 1].direction, g.direction) << k;
    EXPECT_EQ(with.segments[k + 1].direction, g.direction) << k;
    EXPECT_GT(std::abs(g.steer_end - g.steer_start), o.max_level_change * 2 * p.steer_limit / (o.steer_levels - 1));
  }
}

// A full-size car in a parallel slot 0.12 car lengths longer than it, among
// 29 parked cars (tests/data/hostile/tight_parallel_slot.yaml, session 25's
// hostile round), searched from the slot: with moves of a quarter
// primitive at least, even the search that turns the wheels at standstill
// exhausts its space after one expansion (a quarter primitive is more roll
// than the slot leaves). With its moves halved on down to 1/32 where they
// collide (the default), it works the car out. A search that does not turn
// at standstill is the same either way.
TEST(FrontEnd, ShorterMovesTurningAtStandstillWorkACarOutOfATightParallelSlot) {
  const PlanProblem p = SearchedProblem("tests/data/hostile/tight_parallel_slot.yaml", /*from_goal=*/true);
  FrontEndOptions o = AutoPlanOptions::DefaultFrontEndLevels()[0];
  o.turn_at_standstill = true;
  ASSERT_EQ(o.standstill_shortest_fraction, 1.0 / 32);
  FrontEndOptions quarter = o;
  quarter.standstill_shortest_fraction = 0.25;
  const FrontEndResult without = SearchPath(p, quarter);
  EXPECT_EQ(without.status, FrontEndStatus::kNoPath);
  EXPECT_LT(without.nodes_expanded, 10);
  const FrontEndResult with = SearchPath(p, o);
  ASSERT_EQ(with.status, FrontEndStatus::kFound);
  ExpectEverySampleClear(p, with);
  bool short_move = false;
  for (const FrontEndSegment& g : with.segments) {
    short_move = short_move || (g.length > 0 && g.length < 0.25 * o.primitive_length - 1e-12);
  }
  EXPECT_TRUE(short_move);
  FrontEndOptions rolling = AutoPlanOptions::DefaultFrontEndLevels()[0];
  ASSERT_FALSE(rolling.turn_at_standstill);
  FrontEndOptions rolling_quarter = rolling;
  rolling_quarter.standstill_shortest_fraction = 0.25;
  const FrontEndResult a = SearchPath(p, rolling), b = SearchPath(p, rolling_quarter);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
}

// The automatic planner on the same slot (it failed there before the
// shorter moves, after 3.6 s): the raced searches exhaust their space, the
// same searches turning the wheels at standstill with moves of a quarter
// primitive at least too, and the one with the shorter moves finds the
// rough path; the plan converges clear of every car.
TEST(AutoPlan, ACarIsPlannedIntoAParallelSlotATenthOfItsLengthLongerThanIt) {
  const io::Scenario s =
      io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/tight_parallel_slot.yaml");
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions and iterations
  a.named_guesses = false;
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  EXPECT_NE(r.attempts.back().detail.find("(turning the wheels at standstill) (moves down to 0.03125 of a primitive)"),
            std::string::npos)
      << r.attempts.back().detail;
  const PathCheck c = io::CheckPlan(s, r);
  EXPECT_FALSE(c.collided);
  EXPECT_LE(c.steer_excess, 0.0);
  EXPECT_GT(c.min_clearance, 0.0);
  AutoPlanOptions bad = a;
  bad.short_moves_fraction = 0.5;
  EXPECT_THROW(PlanAuto(s.problem, s.stages, nullptr, s.planner, bad), Error);
}

// With a trailer (tests/data/hostile/pickup_trailer_bay.yaml), searched from
// the bay with one cell size everywhere (the second default level): pulling
// the train out, it exhausts its reachable space within 1000 expansions;
// turning the wheels at standstill after its stabilized reverse primitives
// (which steer by their cascade), it finds a path.
TEST(FrontEnd, TurningAtStandstillAfterTheStabilizedReversePullsATrailerOutOfItsBay) {
  const PlanProblem p = SearchedProblem("tests/data/hostile/pickup_trailer_bay.yaml", /*from_goal=*/true);
  FrontEndOptions o = AutoPlanOptions::DefaultFrontEndLevels()[1];
  ASSERT_FALSE(o.fine_near_obstacles);
  const FrontEndResult without = SearchPath(p, o);
  EXPECT_EQ(without.status, FrontEndStatus::kNoPath);
  EXPECT_LT(without.nodes_expanded, 1000);
  o.turn_at_standstill = true;
  const FrontEndResult with = SearchPath(p, o);
  ASSERT_EQ(with.status, FrontEndStatus::kFound);
  ExpectEverySampleClear(p, with);
  EXPECT_GT(ExpectTurnsAtDirectionChanges(with, /*turn_at_start=*/false), 0);
}

// tests/data/hostile/unpark_full_lock.yaml: a car parked in a garage with
// its wheels at full lock; every primitive from the start collides (the
// search ends after its first expansion) until the wheels turn back at
// standstill before the first move.
TEST(FrontEnd, TurningAtStandstillAtTheStartUnparksACarLeftAtFullLock) {
  const io::Scenario s =
      io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/unpark_full_lock.yaml");
  const PlanProblem p = SearchedProblem("tests/data/hostile/unpark_full_lock.yaml", /*from_goal=*/false);
  FrontEndOptions o = AutoPlanOptions::DefaultFrontEndLevels()[0];
  const FrontEndResult without = SearchPath(p, o);
  EXPECT_EQ(without.status, FrontEndStatus::kNoPath);
  EXPECT_LE(without.nodes_expanded, 1);
  o.turn_at_standstill = true;
  const FrontEndResult with = SearchPath(p, o);
  ASSERT_EQ(with.status, FrontEndStatus::kFound);
  ExpectEverySampleClear(p, with);
  ASSERT_FALSE(with.segments.empty());
  EXPECT_EQ(with.segments.front().length, 0.0);
  ExpectTurnsAtDirectionChanges(with, /*turn_at_start=*/true);
  EXPECT_EQ(with.segments.front().steer_start, p.start[StateIndex::kSteer]);
  // The automatic planner gets there through its retry.
  AutoPlanOptions a;
  a.time_limit = 300;
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  EXPECT_EQ(r.status, PlanStatus::kConverged) << r.message;
}

TEST(FrontEnd, FindsNoPathToAnEnclosedGoal) {
  const PlanProblem p = EnclosedGoal();
  FrontEndOptions o;
  o.max_expansions = 20000;
  o.time_limit = 600;
  const FrontEndResult r = SearchPath(p, o);
  EXPECT_NE(r.status, FrontEndStatus::kFound);
  EXPECT_TRUE(r.segments.empty());
  EXPECT_LE(r.nodes_expanded, o.max_expansions);
}

// tests/data/generated/dock_155.yaml (instance 155 of `cartrailer generate
// dock --count 200 --seed 2026`, one trailer): searched from the goal, the
// reverse Dubins shots reach the start (the train driven forward along a
// path planned for its last trailer); polished, that path was 346 inches
// against 304 from the start's search. So the automatic planner's searches
// from the goal shoot none.
TEST(FrontEnd, TheAutomaticPlannersSearchesFromTheGoalShootNoReverseDubinsShots) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_155.yaml");
  const PlanProblem from_goal = Translated(s.problem, -s.problem.start.head<2>()).Reversed().Scaled(
      1.0 / s.problem.vehicle.params().wheelbase);
  const FrontEndResult r = SearchPath(from_goal, AutoPlanOptions::DefaultFrontEndLevels()[0]);
  ASSERT_EQ(r.status, FrontEndStatus::kFound);
  EXPECT_TRUE(r.reverse_dubins_shot);
  AutoPlanOptions a;
  a.time_limit = 300;
  const PlanResult plan = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  EXPECT_EQ(plan.status, PlanStatus::kConverged) << plan.message;
  for (const PlanAttempt& at : plan.attempts) {
    if (at.kind == "front_end_reversed") {
      EXPECT_EQ(at.detail.find("in reverse along a Dubins path"), std::string::npos) << at.detail;
    }
  }
}

// tests/data/generated/dock_39.yaml (instance 39 of `cartrailer generate
// dock --count 200 --seed 2026`, two trailers): the coarse search from the
// dock, out to the start, has to arrive with both trailers aligned; without
// the trailers' heading term its heuristic does not see them and the
// search spends its 15000 expansions near the start (measured: 5633 with
// it at the default weight 5, 313 at 3).
TEST(FrontEnd, TheTrailersHeadingTermFindsTheDocksPathWithinTheBudget) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_39.yaml");
  const PlanProblem p = Translated(s.problem, -s.problem.start.head<2>()).Reversed().Scaled(
      1.0 / s.problem.vehicle.params().wheelbase);
  FrontEndOptions o = AutoPlanOptions::DefaultFrontEndLevels()[0];
  ASSERT_GT(o.trailer_heading_weight, 0.0);
  const FrontEndResult with = SearchPath(p, o);
  o.trailer_heading_weight = 0;
  const FrontEndResult without = SearchPath(p, o);
  ASSERT_EQ(with.status, FrontEndStatus::kFound);
  EXPECT_LT(with.nodes_expanded, 10000);
  EXPECT_EQ(without.status, FrontEndStatus::kExpansionLimit);
  // The path is one of the model's: each primitive re-driven with 64 RK4
  // sub-steps from the search's state ends where the search's did.
  ASSERT_EQ(with.states.cols(), static_cast<int>(with.segments.size()) + 1);
  for (size_t k = 0; k < with.segments.size(); ++k) {
    const Eigen::VectorXd end = DriveSegment(p.vehicle, with.states.col(static_cast<int>(k)), with.segments[k], 64);
    EXPECT_LT((end - with.states.col(static_cast<int>(k) + 1)).norm(), 1e-4) << "primitive " << k;
  }
  o.trailer_heading_weight = -1;
  EXPECT_THROW(o.Validate(), Error);
}

// The paper's dock (scenarios/dock_trailer.yaml: a room of 8 x 6.6
// wheelbases, a turning radius of 4.7 at 12 degrees, a trailer): nearly
// every state is near a wall, where the finer closed set keys the steering
// level and direction with cells 0.2x and headings 6x; the search from the
// dock spends its 15000 expansions there. With one cell size everywhere
// (the second default level) it finds a path well within them.
TEST(FrontEnd, OneCellSizeEverywhereFindsThePaperDocksPathWithinTheBudget) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  const PlanProblem p = Translated(s.problem, -s.problem.start.head<2>()).Reversed().Scaled(
      1.0 / s.problem.vehicle.params().wheelbase);
  const std::vector<FrontEndOptions> levels = AutoPlanOptions::DefaultFrontEndLevels();
  ASSERT_GE(levels.size(), 2u);
  ASSERT_TRUE(levels[0].fine_near_obstacles);
  ASSERT_FALSE(levels[1].fine_near_obstacles);
  EXPECT_EQ(SearchPath(p, levels[0]).status, FrontEndStatus::kExpansionLimit);
  FrontEndOptions uniform = levels[0];
  uniform.fine_near_obstacles = false;
  const FrontEndResult r = SearchPath(p, uniform);
  ASSERT_EQ(r.status, FrontEndStatus::kFound);
  EXPECT_LT(r.nodes_expanded, 10000);
  ExpectEverySampleClear(p, r);
}

// The paper's dock from the dock out, as the automatic planner searches it
// (centred on the start, reversed, in wheelbases).
PlanProblem PaperDockFromTheGoal() {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  return Translated(s.problem, -s.problem.start.head<2>()).Reversed().Scaled(
      1.0 / s.problem.vehicle.params().wheelbase);
}

void ExpectSameSearch(const FrontEndResult& a, const FrontEndResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
  EXPECT_EQ(a.nodes_generated, b.nodes_generated);
  test_support::ExpectSameSegments(a.segments, b.segments);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.goal_gap_position, b.goal_gap_position);
  EXPECT_EQ(a.goal_gap_angle, b.goal_gap_angle);
}

// The automatic planner races searches in slices (plan/auto_plan.h): a
// search run in slices of 777 expansions is the search run at once, to the
// last bit.
TEST(FrontEndSearch, InSlicesIsTheSearchAtOnce) {
  const PlanProblem p = PaperDockFromTheGoal();
  FrontEndOptions uniform = AutoPlanOptions::DefaultFrontEndLevels()[1];
  ASSERT_FALSE(uniform.fine_near_obstacles);
  const FrontEndResult whole = SearchPath(p, uniform);
  ASSERT_EQ(whole.status, FrontEndStatus::kFound);
  FrontEndSearch sliced(p, uniform);
  EXPECT_EQ(sliced.result().nodes_expanded, 0);  // nothing expanded yet
  int slices = 0;
  while (sliced.Continue(777, 600)) {
    ++slices;
    EXPECT_EQ(sliced.result().nodes_expanded, 777 * slices);
    EXPECT_EQ(sliced.result().status, FrontEndStatus::kExpansionLimit);  // so far
    EXPECT_TRUE(sliced.result().segments.empty());
  }
  EXPECT_GE(slices, whole.nodes_expanded / 777);
  EXPECT_TRUE(sliced.ended());
  ExpectSameSearch(sliced.result(), whole);
  // An ended search stays as it is.
  EXPECT_FALSE(sliced.Continue(1000, 600));
  ExpectSameSearch(sliced.result(), whole);
}

// A search that ran out of its budget goes on with a larger one as if it
// had had that one from the start (the automatic planner's long levels go
// on from the raced short ones); a smaller one changes nothing.
TEST(FrontEndSearch, GoesOnWithALargerBudgetAsIfItHadHadIt) {
  const PlanProblem p = PaperDockFromTheGoal();
  FrontEndOptions small = AutoPlanOptions::DefaultFrontEndLevels()[1];
  small.max_expansions = 1000;
  FrontEndOptions large = small;
  large.max_expansions = 20000;
  const FrontEndResult fresh = SearchPath(p, large);
  ASSERT_EQ(fresh.status, FrontEndStatus::kFound);
  ASSERT_GT(fresh.nodes_expanded, small.max_expansions);
  FrontEndSearch search(p, small);
  EXPECT_FALSE(search.Continue(1 << 30, 600));  // never past its budget
  EXPECT_EQ(search.result().status, FrontEndStatus::kExpansionLimit);
  EXPECT_EQ(search.result().nodes_expanded, small.max_expansions);
  search.RaiseBudget(100);  // smaller: ignored
  EXPECT_EQ(search.max_expansions(), small.max_expansions);
  EXPECT_FALSE(search.Continue(1000, 600));
  EXPECT_EQ(search.result().nodes_expanded, small.max_expansions);
  search.RaiseBudget(large.max_expansions);
  EXPECT_FALSE(search.ended());
  EXPECT_FALSE(search.Continue(1 << 30, 600));
  ExpectSameSearch(search.result(), fresh);
  EXPECT_THROW(search.Continue(-1, 1), Error);
  EXPECT_THROW(search.Continue(1, -1), Error);
  EXPECT_THROW(search.RaiseBudget(0), Error);
}

// Searches of one context build the obstacle field and the heuristic maps
// once per tighten angle, and a search with shared maps is the search with
// its own.
TEST(FrontEndSearch, SearchesOfOneContextShareTheirMaps) {
  const PlanProblem p = PaperDockFromTheGoal();
  const std::vector<FrontEndOptions> levels = AutoPlanOptions::DefaultFrontEndLevels();
  const FrontEndContext context(p);
  EXPECT_EQ(context.maps_built(), 0);
  FrontEndOptions a = levels[0], b = levels[1];
  a.max_expansions = b.max_expansions = 500;
  FrontEndSearch first(context, a);
  EXPECT_EQ(context.maps_built(), 1);
  FrontEndSearch second(context, b);
  EXPECT_EQ(context.maps_built(), 1);
  first.Continue(1 << 30, 600);
  second.Continue(1 << 30, 600);
  ExpectSameSearch(first.result(), SearchPath(p, a));
  ExpectSameSearch(second.result(), SearchPath(p, b));
  FrontEndOptions looser = b;
  looser.tighten_angle = 2 * b.tighten_angle;
  FrontEndSearch third(context, looser);
  EXPECT_EQ(context.maps_built(), 2);
  third.Continue(1 << 30, 600);
  ExpectSameSearch(third.result(), SearchPath(p, looser));
  // A copy of the context shares it.
  const FrontEndContext copy = context;
  FrontEndSearch fourth(copy, a);
  EXPECT_EQ(context.maps_built(), 2);
  Eigen::VectorXd short_start = p.start.head(2);
  PlanProblem bad = p;
  bad.start = short_start;
  EXPECT_THROW(FrontEndContext{bad}, Error);
}

io::Scenario WithoutPlanner(const std::string& name) {
  std::ifstream in(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  // Delete the planner: section (up to the next top-level key or rule).
  const std::string t = text.str();
  const size_t a = t.find("\nplanner:");
  EXPECT_NE(a, std::string::npos);
  size_t b = a + 1;
  while (true) {
    b = t.find('\n', b);
    if (b == std::string::npos || (b + 1 < t.size() && t[b + 1] != ' ' && t[b + 1] != '\n')) break;
    ++b;
  }
  const std::string stripped = t.substr(0, a + 1) + (b == std::string::npos ? "" : t.substr(b + 1));
  EXPECT_EQ(stripped.find("initial_guess"), std::string::npos);
  return io::ParseScenario(stripped, name + "_without_planner.yaml");
}

class PaperWithoutPlanner : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperWithoutPlanner, ConvergesWithDefaultSettings) {
  const io::Scenario s = WithoutPlanner(GetParam());
  // The searches are bounded by expansions, not time; a generous time limit
  // keeps a slow (sanitized, loaded) build from cutting them short.
  io::PlanScenarioOptions o;
  o.time_limit = 300;
  const io::ScenarioPlan r = io::PlanScenario(s, o);
  ASSERT_TRUE(r.converged()) << r.result.message;
  EXPECT_FALSE(r.check.collided);
  EXPECT_GE(r.check.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(r.check.steer_excess, 0.0);
  EXPECT_LE(r.check.jackknife_excess, 0.0);
  EXPECT_LT(r.result.goal_error_position, 1e-5 * s.problem.vehicle.params().wheelbase * 2);
  ASSERT_FALSE(r.result.attempts.empty());
  EXPECT_EQ(r.result.attempts.back().status, PlanStatus::kConverged);
  // A front-end start that converged had its rough path polished; the
  // named guesses have no search.
  const PlanAttempt& last = r.result.attempts.back();
  EXPECT_EQ(last.search, last.kind.rfind("front_end", 0) == 0 ? "found" : "") << last.kind;
  const nlohmann::json& written = r.json.at("attempts").back();
  EXPECT_EQ(written.contains("search"), !last.search.empty());
  EXPECT_TRUE(r.json.contains("attempts"));
  EXPECT_TRUE(r.json.contains("front_end"));
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperWithoutPlanner,
                         ::testing::Values("parallel_park", "parallel_park_35deg", "dock_trailer",
                                           "double_trailer_park"));

TEST(AutoPlan, IsDeterministic) {
  const io::Scenario s = WithoutPlanner("dock_trailer");
  io::PlanScenarioOptions o;
  o.time_limit = 300;  // bounded by expansions; the clock must not bind
  const io::ScenarioPlan a = io::PlanScenario(s, o);
  const io::ScenarioPlan b = io::PlanScenario(s, o);
  ASSERT_EQ(a.result.status, b.result.status);
  EXPECT_EQ(a.result.coefficients, b.result.coefficients);
  EXPECT_EQ(a.result.attempts.size(), b.result.attempts.size());
}

// The paper's parallel park with no planner settings: both raced searches
// from the slot exhaust their reachable space within 100 expansions; the
// race replaces each with the same search turning the wheels at
// standstill, whose rough path converges (before, only a named guess
// converged, after every search from the start had spent its budget).
// A double-trailer train shifted sideways by less than the front end's goal
// region in a corridor (tests/data/hostile/double_trailer_shift.yaml): no
// search finds a path within its budget. The named guesses take turns with
// the race from its second round (AutoPlanOptions::named_in_race) and the
// first converges there; after the race, the same guess converges only once
// every raced search has spent its budget.
TEST(AutoPlan, NamedGuessesTakeTurnsWithTheRace) {
  io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/double_trailer_shift.yaml");
  // (found with the paper's series, 51 terms and 400 steps, the default
  // until session 22: with 31 a named guess converges before the race)
  s.planner.num_terms = 51;
  s.planner.num_steps = 400;
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions; the clock must not bind
  // (and with the race's first slice of 2000 and the guesses from its
  // second round, the defaults until session 23)
  a.race_slice = 2000;
  a.named_in_race = 2;
  // The raced levels with 6000 expansions (rounds to 2000, 4000 and 6000):
  // the same order of starts for half the test's time.
  for (int l = 0; l < a.raced_levels; ++l) a.front_end_levels[l].max_expansions = 6000;
  const PlanResult in_race = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(in_race.status, PlanStatus::kConverged) << in_race.message;
  const PlanAttempt& won = in_race.attempts.back();
  EXPECT_EQ(won.status, PlanStatus::kConverged);
  EXPECT_EQ(won.kind.rfind("front_end", 0), std::string::npos) << won.kind;  // a named guess
  EXPECT_EQ(in_race.front_end.found, 0);
  a.named_in_race = 0;
  const PlanResult after = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(after.status, PlanStatus::kConverged) << after.message;
  EXPECT_EQ(after.attempts.back().kind, won.kind);
  EXPECT_EQ(after.attempts.back().detail, won.detail);
  // Raced to the end: the two coarse searches, which do not end, expanded
  // 2000 nodes more each (4000 -> 6000).
  EXPECT_GE(after.front_end.nodes_expanded, in_race.front_end.nodes_expanded + 4000)
      << after.front_end.nodes_expanded << " against " << in_race.front_end.nodes_expanded;
  // The same path either way: the guess and its polish do not depend on
  // when they ran.
  EXPECT_EQ(after.coefficients, in_race.coefficients);
  // From the first round on, the guess has its turn sooner.
  a.named_in_race = 1;
  const PlanResult first = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(first.status, PlanStatus::kConverged) << first.message;
  EXPECT_EQ(first.coefficients, in_race.coefficients);
  EXPECT_LT(first.front_end.nodes_expanded, in_race.front_end.nodes_expanded);
  a.named_in_race = -1;
  EXPECT_THROW(a.Validate(), Error);
}

// A slot too tight for any primitive (tests/data/hostile/slot_too_tight.yaml):
// the search from the goal exhausts its space, turning at standstill too.
// The level with the finest cells then runs before the longer coarse one
// (AutoPlanOptions::finest_first_when_exhausted); without the option, in
// the levels' order.
TEST(AutoPlan, AfterASearchTurningAtStandstillExhaustedItsSpaceTheFinestLevelRunsFirst) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/slot_too_tight.yaml");
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions; the clock must not bind
  a.named_guesses = false;
  const std::vector<FrontEndOptions> d = AutoPlanOptions::DefaultFrontEndLevels();
  // Small budgets: coarse, uniform (raced), the coarse again with more,
  // and the fine level (the finest cells).
  // (the fine level is the one before the last, the tight level: it does
  // not turn the wheels at standstill from the start)
  const FrontEndOptions& fine = d[d.size() - 2];
  ASSERT_FALSE(fine.turn_at_standstill);
  a.front_end_levels = {d[0], d[1], d[0], fine};
  for (int l : {0, 1, 3}) a.front_end_levels[l].max_expansions = 2000;
  a.front_end_levels[2].max_expansions = 3000;
  ASSERT_LT(fine.cell_size, d[0].cell_size);
  auto first_of = [](const PlanResult& r, const std::string& level) {
    for (size_t i = 0; i < r.attempts.size(); ++i) {
      if (r.attempts[i].detail.rfind(level + ",", 0) == 0) return static_cast<int>(i);
    }
    return -1;
  };
  const PlanResult with = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  EXPECT_NE(with.status, PlanStatus::kConverged);
  bool exhausted_turning = false;
  for (const PlanAttempt& at : with.attempts) {
    exhausted_turning |= at.search == "no_path" && at.detail.find("(turning the wheels at standstill)") != std::string::npos;
  }
  ASSERT_TRUE(exhausted_turning);
  ASSERT_GE(first_of(with, "level 3"), 0);
  ASSERT_GE(first_of(with, "level 2"), 0);
  EXPECT_LT(first_of(with, "level 3"), first_of(with, "level 2"));
  a.finest_first_when_exhausted = false;
  const PlanResult without = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  EXPECT_GT(first_of(without, "level 3"), first_of(without, "level 2"));
  EXPECT_EQ(without.attempts.size(), with.attempts.size());
}

// tests/data/hostile/van_kturn_4.yaml (bench/hostile/, session 22): a 6.2 m
// van turns round in a street 1.22 of its lengths wide, a witness of nine
// moves. One cell size everywhere exhausts the street from either end in
// under 1500 expansions; the default levels' last, the tight one (a tenth
// of a wheelbase, 144 heading bins, primitives of a quarter wheelbase, the
// wheels turned at standstill), finds a rough path, exactly within the
// limits and the margin at every sample.
TEST(FrontEnd, TheTightLevelFindsAVansTurnInAStreetThatOneCellSizeEverywhereExhausts) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/van_kturn_4.yaml");
  const std::vector<FrontEndOptions> d = AutoPlanOptions::DefaultFrontEndLevels();
  const FrontEndOptions& uniform = d[1];
  const FrontEndOptions& tight = d.back();
  ASSERT_FALSE(uniform.fine_near_obstacles);
  ASSERT_TRUE(tight.turn_at_standstill);
  const FrontEndResult exhausted = SearchPath(s.problem, uniform);
  EXPECT_EQ(exhausted.status, FrontEndStatus::kNoPath);
  EXPECT_LT(exhausted.nodes_expanded, 0.25 * uniform.max_expansions);
  const FrontEndResult found = SearchPath(s.problem, tight);
  ASSERT_EQ(found.status, FrontEndStatus::kFound);
  EXPECT_LE(found.nodes_expanded, tight.max_expansions);
  // Every sample of the rough path, driven by the model, within the limits
  // and clear by the margin (the exact check), and it turns the van round.
  const int n = s.problem.vehicle.state_dim();
  Eigen::VectorXd x = s.problem.start;
  std::vector<Eigen::VectorXd> samples{x};
  int cusps = 0, moving = 0;  // (the direction of the last segment that moved)
  for (const FrontEndSegment& seg : found.segments) {
    Eigen::MatrixXd part;
    x = DriveSegment(s.problem.vehicle, x, seg, 16, &part);
    for (int k = 0; k < part.cols(); ++k) samples.push_back(part.col(k));
    if (seg.length > 0) {
      cusps += moving != 0 && seg.direction != moving;
      moving = seg.direction;
    }
  }
  Eigen::MatrixXd states(n, static_cast<int>(samples.size()));
  for (size_t k = 0; k < samples.size(); ++k) states.col(static_cast<int>(k)) = samples[k];
  const PathCheck c = CheckPath(s.problem, states);
  EXPECT_FALSE(c.collided);
  EXPECT_GE(c.min_clearance, s.problem.clearance_margin);
  EXPECT_LE(c.steer_excess, 0.0);
  EXPECT_GE(cusps, 4);  // a street narrower than the turning circle
  EXPECT_LT(std::abs(x[StateIndex::Heading(0)] - s.problem.goal[StateIndex::Heading(0)]), 0.5);
}

// The same van: the raced searches with one cell size everywhere exhaust
// the street from both ends, so the tight level runs first after the race
// and the named guesses (AutoPlanOptions::finest_first_when_exhausted),
// before the long searches that cannot enter it either (with it last, the
// 10 s limit ends the plan first), and its rough path converges.
TEST(AutoPlan, WhereOneCellSizeEverywhereExhaustsTheSpaceFromBothEndsTheTightLevelRunsFirst) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/van_kturn_4.yaml");
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions; the clock must not bind
  a.named_guesses = false;
  a.search_in_goal_frame = false;  // (the scene's frame, where this was found)
  // (no raced search with moves shorter than a quarter primitive, as when
  // this was found: it finds a path first, with 15 direction changes)
  a.short_moves_fraction = 0.25;
  for (FrontEndOptions& level : a.front_end_levels) level.standstill_shortest_fraction = 0.25;
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  const std::string tight = "level " + std::to_string(a.front_end_levels.size() - 1) + ",";
  EXPECT_EQ(r.attempts.back().detail.rfind(tight, 0), 0u) << r.attempts.back().detail;
  int exhausted_uniform_ends = 0;
  for (const PlanAttempt& at : r.attempts) {
    // before it, only the race of the first two levels
    EXPECT_TRUE(at.detail.rfind("level 0,", 0) == 0 || at.detail.rfind("level 1,", 0) == 0 ||
                at.detail.rfind(tight, 0) == 0)
        << at.detail;
    exhausted_uniform_ends += at.detail.rfind("level 1,", 0) == 0 && at.search == "no_path";
  }
  EXPECT_GE(exhausted_uniform_ends, 2);
  const PathCheck c = io::CheckPlan(s, r);
  EXPECT_FALSE(c.collided);
  EXPECT_GE(c.min_clearance, s.problem.clearance_margin);
}

TEST(AutoPlan, ASearchThatExhaustsItsSpaceRacesOnTurningTheWheelsAtStandstill) {
  io::Scenario s = WithoutPlanner("parallel_park");
  // (found with the paper's series, 51 terms and 400 steps, the default
  // until session 22)
  s.planner.num_terms = 51;
  s.planner.num_steps = 400;
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions; the clock must not bind
  const PlanResult with = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(with.status, PlanStatus::kConverged) << with.message;
  const PlanAttempt& last = with.attempts.back();
  EXPECT_EQ(last.kind, "front_end_reversed");
  EXPECT_EQ(last.search, "found");
  EXPECT_NE(last.detail.find("(turning the wheels at standstill)"), std::string::npos) << last.detail;
  int exhausted = 0;
  for (const PlanAttempt& at : with.attempts) exhausted += at.search == "no_path";
  EXPECT_GE(exhausted, 1);
  a.standstill_retry = false;
  const PlanResult without = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  for (const PlanAttempt& at : without.attempts) {
    EXPECT_EQ(at.detail.find("standstill"), std::string::npos) << at.detail;
  }
  EXPECT_GT(without.attempts.size(), with.attempts.size());
  // Only a search that exhausted its space within standstill_retry_share
  // of its budget is retried.
  a.standstill_retry = true;
  a.standstill_retry_share = 1e-4;  // 1.5 expansions: the searches exhausted theirs after 5 and 52
  const PlanResult beyond = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  for (const PlanAttempt& at : beyond.attempts) {
    EXPECT_EQ(at.detail.find("standstill"), std::string::npos) << at.detail;
  }
  a.standstill_retry_share = 1.5;
  EXPECT_THROW(a.Validate(), Error);
  a.standstill_retry_share = 0.25;
  // In turn (no race), the exhausted search runs again right after, turning.
  a.raced_levels = 0;
  const PlanResult sequence = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(sequence.status, PlanStatus::kConverged) << sequence.message;
  ASSERT_GE(sequence.attempts.size(), 2u);
  EXPECT_EQ(sequence.attempts[0].search, "no_path");
  EXPECT_EQ(sequence.attempts[1].kind, sequence.attempts[0].kind);
  EXPECT_NE(sequence.attempts[1].detail.find("(turning the wheels at standstill)"), std::string::npos)
      << sequence.attempts[1].detail;
}

// The plan with `raced` and with the same options in turn (raced_levels 0).
std::pair<PlanResult, PlanResult> RacedAndSequence(const io::Scenario& s, const AutoPlanOptions& raced) {
  AutoPlanOptions sequence = raced;
  sequence.raced_levels = 0;
  return {PlanAuto(s.problem, s.stages, nullptr, s.planner, raced),
          PlanAuto(s.problem, s.stages, nullptr, s.planner, sequence)};
}

// tests/data/generated/dock_108.yaml (instance 108 of `cartrailer generate
// dock --count 200 --seed 2026`): the coarse search finds nothing from either
// end within 15000 expansions; the one with one cell size everywhere finds
// a path from the dock at 727. With the first two levels racing (the
// default), that path is found while the coarse one has spent 1000, and the
// plan is the same to the last bit as the sequence's, which finds it after
// both coarse searches (named guesses off; budgets of 3000 so that the
// sequence costs less test time).
TEST(AutoPlan, RacedSearchesFindTheSequencesPathSooner) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_108.yaml");
  AutoPlanOptions raced;
  raced.time_limit = 900;  // bounded by expansions
  raced.named_guesses = false;
  raced.search_in_goal_frame = false;  // (the scene's frame, where these counts were found)
  raced.front_end_levels.resize(2);
  for (FrontEndOptions& l : raced.front_end_levels) l.max_expansions = 3000;
  ASSERT_EQ(raced.raced_levels, 2);
  ASSERT_EQ(raced.race_slice, 500);
  const auto [r, q] = RacedAndSequence(s, raced);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  ASSERT_EQ(q.status, PlanStatus::kConverged) << q.message;
  EXPECT_EQ(r.coefficients, q.coefficients);
  // The race: the four searches had 500 each in the first round; in the
  // second (to 1000) the coarse search from the dock had 500 more, then
  // the other level's found its path; one attempt, which says so.
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].kind, "front_end_reversed");
  EXPECT_EQ(r.attempts[0].detail.rfind("level 1, found, 727 nodes", 0), 0u) << r.attempts[0].detail;
  EXPECT_NE(r.attempts[0].detail.find("(raced: the other searches had expanded 2000 nodes"), std::string::npos)
      << r.attempts[0].detail;
  EXPECT_EQ(r.front_end.nodes_expanded, 1000 + 727 + 500 + 500);
  EXPECT_EQ(r.front_end.runs, 4);
  // The sequence: both coarse searches spent their budgets first.
  ASSERT_EQ(q.attempts.size(), 3u);
  EXPECT_EQ(q.attempts[0].detail.rfind("level 0, expansion_limit, 3000 nodes", 0), 0u) << q.attempts[0].detail;
  EXPECT_EQ(q.attempts[1].detail.rfind("level 0, expansion_limit, 3000 nodes", 0), 0u) << q.attempts[1].detail;
  EXPECT_EQ(q.attempts[2].detail.rfind("level 1, found, 727 nodes", 0), 0u) << q.attempts[2].detail;
  EXPECT_EQ(q.front_end.nodes_expanded, 2 * 3000 + 727);
  AutoPlanOptions bad = raced;
  bad.raced_levels = -1;
  EXPECT_THROW(bad.Validate(), Error);
  bad = raced;
  bad.race_slice = 0;
  EXPECT_THROW(bad.Validate(), Error);
}

// tests/data/generated/dock_66.yaml: the coarse search from the dock finds
// its path at 2531 expansions (with a goal shot). With budgets of 1000 for
// the two raced levels
// nothing is found in the race; the third level (the coarse one with 20000)
// goes on from the raced coarse search instead of starting again: the same
// plan as the sequence's, 1000 expansions fewer.
TEST(AutoPlan, ALongLevelGoesOnFromTheRacedSearch) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/dock_66.yaml");
  const std::vector<FrontEndOptions> levels = AutoPlanOptions::DefaultFrontEndLevels();
  AutoPlanOptions raced;
  raced.time_limit = 900;  // bounded by expansions
  raced.named_guesses = false;
  raced.search_in_goal_frame = false;  // (the scene's frame, where these counts were found)
  raced.front_end_levels = {levels[0], levels[1], levels[0]};
  raced.front_end_levels[0].max_expansions = raced.front_end_levels[1].max_expansions = 1000;
  raced.front_end_levels[2].max_expansions = 20000;
  const auto [r, q] = RacedAndSequence(s, raced);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  ASSERT_EQ(q.status, PlanStatus::kConverged) << q.message;
  EXPECT_EQ(r.coefficients, q.coefficients);
  const PlanAttempt& last = r.attempts.back();
  EXPECT_EQ(last.kind, "front_end_reversed");
  EXPECT_EQ(last.detail.rfind("level 2, found, 2531 nodes", 0), 0u) << last.detail;
  EXPECT_NE(last.detail.find("(going on from the search of level 0 at 1000 nodes)"), std::string::npos)
      << last.detail;
  EXPECT_EQ(q.attempts.back().detail.rfind("level 2, found, 2531 nodes", 0), 0u) << q.attempts.back().detail;
  EXPECT_EQ(r.front_end.nodes_expanded + 1000, q.front_end.nodes_expanded);
}

// tests/data/generated/cluttered_47.yaml (instance 47 of `cartrailer generate
// cluttered --count 200 --seed 2026`, two trailers among clutter): the coarse
// search finds a rough path from either end within 200 expansions, ending
// 0.29 wheelbases and 8.6 degrees (from the goal) and 0.39 and 11.6 (from the
// start) away, beyond half of its goal region (0.4, 12 degrees); both
// polishes stall. Each search then runs once more in the region of half
// that size, with goal shots from its first expansion (here within 3000
// expansions, so the test stays short: with the default 15000 the one from
// the goal finds a path at 14132 and the plan converges, which nothing else
// in the portfolio did within 10 s). With tight_region 0, no such retry.
TEST(AutoPlan, APolishThatFailsFarFromTheGoalRetriesTheSearchInATightRegion) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/cluttered_47.yaml");
  AutoPlanOptions o;
  o.time_limit = 900;  // bounded by expansions
  o.named_guesses = false;
  o.front_end_levels.resize(1);
  o.front_end_levels[0].max_expansions = 3000;
  o.raced_levels = 1;
  ASSERT_EQ(o.tight_region, 0.5);
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, o);
  auto tight = [](const PlanAttempt& a) { return a.detail.find("(tight goal region)") != std::string::npos; };
  int retries = 0;
  for (size_t i = 0; i < r.attempts.size(); ++i) {
    if (!tight(r.attempts[i])) continue;
    ++retries;
    // Right after the failed polish of the same level and end.
    ASSERT_GT(i, 0u);
    const PlanAttempt& before = r.attempts[i - 1];
    EXPECT_EQ(before.kind, r.attempts[i].kind);
    EXPECT_EQ(before.detail.rfind("level 0, found, ", 0), 0u) << before.detail;
    EXPECT_NE(before.status, PlanStatus::kConverged);
    EXPECT_FALSE(tight(before));
    EXPECT_EQ(r.attempts[i].detail.rfind("level 0, ", 0), 0u) << r.attempts[i].detail;
  }
  EXPECT_EQ(retries, 2);  // once per end
  o.tight_region = 0;
  const PlanResult q = PlanAuto(s.problem, s.stages, nullptr, s.planner, o);
  for (const PlanAttempt& a : q.attempts) EXPECT_FALSE(tight(a)) << a.detail;
  EXPECT_EQ(q.attempts.size() + 2, r.attempts.size());
  AutoPlanOptions bad;
  for (double f : {-0.1, 1.0, std::nan("")}) {
    bad.tight_region = f;
    EXPECT_THROW(bad.Validate(), Error) << f;
  }
}

TEST(AutoPlan, PlansFarFromTheOriginLikeNearIt) {
  // Coordinates of 1e9 m, as geodetic frames give: the planner works in a
  // frame centred on the start, so the path is the same shifted.
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  const Eigen::Vector2d far(1e9, -2.5e9);
  const PlanProblem shifted = Translated(s.problem, far);
  const Eigen::VectorXd given = io::InitialCoefficients(s);
  AutoPlanOptions a;
  const PlanResult near_result = PlanAuto(s.problem, s.stages, &given, s.planner, a);
  const PlanResult far_result = PlanAuto(shifted, s.stages, &given, s.planner, a);
  ASSERT_EQ(near_result.status, PlanStatus::kConverged);
  ASSERT_EQ(far_result.status, PlanStatus::kConverged);
  EXPECT_EQ(near_result.iterations, far_result.iterations);
  Eigen::MatrixXd moved = far_result.nodes;
  moved.row(StateIndex::kX).array() -= far.x();
  moved.row(StateIndex::kY).array() -= far.y();
  // The shift itself rounds positions to 1e9 * 2^-52 ~ 2e-7 m.
  EXPECT_LT((moved - near_result.nodes).cwiseAbs().maxCoeff(), 1e-5);
  // And a box that far away is accepted as convex.
  EXPECT_NO_THROW(ConvexPolygon::Box(4.5e9, 4.5e9 + 0.6, 1e9, 1e9 + 0.6, "box"));
}

// A scene and its copies turned about a far point are searched alike: the
// searches run in a frame turned to the car's goal heading
// (AutoPlanOptions::search_in_goal_frame), so the closed set's cells, the
// distance field's grid and the pose lattice turn with the scene. (In the
// scene's own frame, a tug and three carts backed into a bay turned by
// 149.7 degrees found no path in 60 s, and converged at 145 and 155: session
// 24's hostile round.) The problem is the reverse Dubins shot's dock with
// its goal heading a quarter turn off the lattice's.
TEST(AutoPlan, ASceneAndItsTurnedCopiesAreSearchedAlike) {
  const double train = (9.0 + 33.0 + 6.0 + 33.0) / 26.5;
  const double y = -train - 4.0;
  PlanProblem p = OpenLot(2, Eigen::Vector2d(-10.0 + train, y));
  p.room = ConvexPolygon::Box(-14, 14, -10, 10, "room");
  for (int b = 0; b <= 2; ++b) p.start[StateIndex::Heading(b)] = M_PI / 2;
  const double half = 22.5 / 26.5 / 2 + 0.3;
  p.obstacles.push_back({"dock_a", {ConvexPolygon::Box(-13, -8.5, y - half - 2, y - half, "dock_a")}});
  p.obstacles.push_back({"dock_b", {ConvexPolygon::Box(-13, -8.5, y + half, y + half + 2, "dock_b")}});
  PlannerOptions po;
  AutoPlanOptions a;
  a.time_limit = 300;
  const PlanResult r = PlanAuto(p, {PlanStage{}}, nullptr, po, a);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  for (const double turn : {0.4, 2.6119, -1.9}) {
    SCOPED_TRACE(turn);
    const Eigen::Vector2d far(1e5, -3e5);
    const PlanProblem turned = Translated(p.Rotated(turn), far);
    EXPECT_NEAR(turned.goal[StateIndex::Heading(1)], p.goal[StateIndex::Heading(1)] + turn, 1e-15);
    const PlanResult q = PlanAuto(turned, {PlanStage{}}, nullptr, po, a);
    ASSERT_EQ(q.status, PlanStatus::kConverged) << q.message;
    EXPECT_EQ(q.front_end.nodes_expanded, r.front_end.nodes_expanded);
    EXPECT_EQ(q.attempts.size(), r.attempts.size());
    EXPECT_EQ(q.attempts.back().kind, r.attempts.back().kind);
    // The same path, turned and moved (to the rounding of the turn and of
    // the shift by 3e5).
    Eigen::MatrixXd back = q.nodes;
    back.row(StateIndex::kX).array() -= far.x();
    back.row(StateIndex::kY).array() -= far.y();
    const Eigen::Rotation2Dd undo(-turn);
    for (int k = 0; k < back.cols(); ++k) {
      back.col(k).head<2>() = undo * Eigen::Vector2d(back.col(k).head<2>());
      for (int b = 0; b <= 2; ++b) back(StateIndex::Heading(b), k) -= turn;
    }
    EXPECT_LT((back - r.nodes).cwiseAbs().maxCoeff(), 1e-6);
  }
  // Turned and turned back, the problem is the same to rounding.
  const PlanProblem round_trip = p.Rotated(2.6119).Rotated(-2.6119);
  EXPECT_LT((round_trip.goal - p.goal).cwiseAbs().maxCoeff(), 1e-14);
  for (size_t k = 0; k < p.obstacles.size(); ++k) {
    for (int v = 0; v < 4; ++v) {
      EXPECT_LT((round_trip.obstacles[k].pieces[0].vertices()[v] - p.obstacles[k].pieces[0].vertices()[v]).norm(),
                1e-13);
    }
  }
}

// A goal a few centimetres from the start (straight ahead, straight behind
// with two trailers): one segment to it, polished ("direct"), not a search
// (which tests only the successors of a node for the goal region, and
// drove a tug and two carts round a 51 m loop for a 4 cm move).
TEST(AutoPlan, AGoalAFewCentimetresAwayIsReachedByOneSegment) {
  for (const auto& [trailers, dx] : {std::pair{0, 0.035 / 0.65}, std::pair{2, -0.04 / 0.65}}) {
    SCOPED_TRACE(trailers);
    PlanProblem p = OpenLot(trailers, Eigen::Vector2d(dx, 0.0));
    PlannerOptions po;
    const PlanResult r = PlanAuto(p, {PlanStage{}}, nullptr, po, AutoPlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
    ASSERT_EQ(r.attempts.size(), 1u);
    EXPECT_EQ(r.attempts[0].kind, "direct") << r.attempts[0].detail;
    EXPECT_EQ(r.front_end.runs, 0);
    // Straight there: no direction change, about the gap's length.
    double length = 0;
    for (int k = 1; k < r.nodes.cols(); ++k) length += (r.nodes.col(k).head<2>() - r.nodes.col(k - 1).head<2>()).norm();
    EXPECT_LT(length, 1.5 * std::abs(dx));
    // Without the direct start the searches run.
    AutoPlanOptions without;
    without.direct_start = false;
    const PlanResult q = PlanAuto(p, {PlanStage{}}, nullptr, po, without);
    EXPECT_GT(q.front_end.runs, 0);
  }
}

// A car and two trailers shifted 8 in sideways and 3 in back in a corridor
// 50 in wide (tests/data/hostile/double_trailer_lane_change.yaml, a
// variant of the paper's double trailer): no search finds a path (here
// none may expand more than one node; with their budgets they all fail,
// docs/planner.md, session 18) and the named guesses stall, but the lane
// change (an S-curve forward and a straight reverse), which takes the
// first named guess's turn, converges. Without it, or with the goal ahead
// rather than beside the start, there is no such attempt.
TEST(AutoPlan, AGoalBesideTheStartIsReachedByALaneChange) {
  const io::Scenario s =
      io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/hostile/double_trailer_lane_change.yaml");
  AutoPlanOptions a;
  a.time_limit = 300;  // bounded by expansions and iterations
  for (FrontEndOptions& level : a.front_end_levels) level.max_expansions = 1;
  auto shifts = [](const PlanResult& r) {
    int n = 0;
    for (const PlanAttempt& at : r.attempts) n += at.kind == "shift";
    return n;
  };
  const PlanResult r = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.attempts.back().kind, "shift") << r.attempts.back().detail;
  EXPECT_EQ(shifts(r), 1);
  EXPECT_EQ(r.attempts.back().detail.rfind("a lane change to a goal 0.31", 0), 0u) << r.attempts.back().detail;
  // The scenario's own check of the plan (clearance at every node and half
  // way, every limit, the goal) is the independent answer.
  const PathCheck c = io::CheckPlan(s, r);
  EXPECT_FALSE(c.collided);
  EXPECT_LE(c.steer_excess, 0.0);
  EXPECT_LE(c.jackknife_excess, 0.0);
  AutoPlanOptions without = a;
  without.shift_start = false;
  without.named_guesses = false;
  EXPECT_EQ(shifts(PlanAuto(s.problem, s.stages, nullptr, s.planner, without)), 0);
  // A goal ahead as far as to the side is no lane change (in the open, the
  // car alone: the first named guess converges there).
  PlanProblem ahead = OpenLot(0, Eigen::Vector2d(0.33, 0.33));
  EXPECT_EQ(shifts(PlanAuto(ahead, {PlanStage{}}, nullptr, PlannerOptions{}, a)), 0);
}

// A goal three quarters of a turn counter-clockwise (270 degrees from 0)
// with a trailer: the plan turns that way round and ends on the heading
// asked for. (When the front end compared headings modulo a full turn, its
// rough paths here turned a quarter clockwise and the polish had a full turn
// to undo: this plan took 2 s instead of 0.06, and a generated open yard
// with a U turn failed.)
TEST(AutoPlan, AGoalThreeQuartersOfATurnAwayIsReachedTurningThatWay) {
  PlanProblem p = OpenLot(1, Eigen::Vector2d(4.0, -4.0));
  p.goal[StateIndex::Heading(0)] = p.goal[StateIndex::Heading(1)] = 1.5 * M_PI;
  PlannerOptions po;
  const PlanResult r = PlanAuto(p, {PlanStage{}}, nullptr, po, AutoPlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  const Eigen::VectorXd end = r.nodes.col(r.nodes.cols() - 1);
  EXPECT_NEAR(end[StateIndex::Heading(0)], 1.5 * M_PI, po.goal_tolerance);
  EXPECT_NEAR(end[StateIndex::Heading(1)], 1.5 * M_PI, po.goal_tolerance);
  // It got there by turning: the heading passed through pi on the way.
  EXPECT_GT(r.nodes.row(StateIndex::Heading(0)).maxCoeff(), M_PI);
}

// Start and goal the same state: the plan is the path that stays where it
// is (every coefficient zero), exact at once; before, the front end drove a
// maneuver of about a wheelbase away and back (its goal region never holds
// the start). A start off the goal by more than the goal tolerance is
// planned as before.
TEST(AutoPlan, AStartAtTheGoalIsThePathThatStays) {
  PlanProblem p = OpenLot(2, Eigen::Vector2d(3.0, 1.0));
  p.start = p.goal;
  PlannerOptions po;
  const PlanResult r = PlanAuto(p, {PlanStage{}}, nullptr, po, AutoPlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::kConverged) << r.message;
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].kind, "at_goal");
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.coefficients.cwiseAbs().maxCoeff(), 0.0);
  for (int k = 0; k < r.nodes.cols(); ++k) EXPECT_EQ(r.nodes.col(k), p.goal) << "node " << k;
  PlanProblem off = p;
  off.start[StateIndex::kX] += 10 * po.goal_tolerance * p.vehicle.params().wheelbase;
  AutoPlanOptions brief;
  brief.time_limit = 0.5;  // only its first attempt is looked at
  const PlanResult q = PlanAuto(off, {PlanStage{}}, nullptr, po, brief);
  ASSERT_FALSE(q.attempts.empty());
  EXPECT_NE(q.attempts[0].kind, "at_goal");
}

TEST(AutoPlan, AnEnclosedGoalEndsWithinTheTimeLimitAndSaysWhy) {
  const PlanProblem p = EnclosedGoal();
  AutoPlanOptions a;
  a.time_limit = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = PlanAuto(p, {PlanStage{}}, nullptr, PlannerOptions{}, a);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(r.status, PlanStatus::kConverged);
  // The limit bounds every start; the one running when it expires stops at
  // its next iteration.
  EXPECT_LT(seconds, a.time_limit + 1.0);
  EXPECT_NE(r.message.find("front end found no path"), std::string::npos) << r.message;
  // ... and that every search from the goal ran out of places to go.
  EXPECT_NE(r.message.find(") exhausted the space it can reach within "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("the goal may be enclosed"), std::string::npos) << r.message;
  EXPECT_GT(r.nodes.cols(), 1);  // a best iterate to write
  EXPECT_FALSE(r.attempts.empty());
  // Every front-end start says why nothing was polished: no search finds a
  // rough path to an enclosed goal.
  for (const PlanAttempt& at : r.attempts) {
    if (at.kind.rfind("front_end", 0) != 0) continue;
    EXPECT_TRUE(at.search == "no_path" || at.search == "expansion_limit" || at.search == "time_limit" ||
                at.search == "skipped")
        << at.search << ": " << at.detail;
  }
  // With too little time for the searches, the outcome is the time limit,
  // and the best iterate's own status is in the message.
  a.time_limit = 0.2;
  const PlanResult short_run = PlanAuto(p, {PlanStage{}}, nullptr, PlannerOptions{}, a);
  EXPECT_EQ(short_run.status, PlanStatus::kTimeLimit) << short_run.message;
  EXPECT_NE(short_run.message.find("the time limit (0.2 s) ran out"), std::string::npos) << short_run.message;
  EXPECT_TRUE(short_run.message.find("the best iterate (status ") != std::string::npos ||
              short_run.message.find("no start was polished") != std::string::npos)
      << short_run.message;
  if (r.message.find("time limit") != std::string::npos) {
    EXPECT_EQ(r.status, PlanStatus::kTimeLimit);
  }
}

}  // namespace
}  // namespace cartrailer::front_end_test
