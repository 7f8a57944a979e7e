// The path-space Newton planner: the Jacobian of its residual is exact for
// the discrete problem, it converges quadratically near a solution, and it
// solves the paper's experiments with paths that an independent exact
// collision test accepts at every node and half-way between nodes.
#include "cartrailer/plan/planner.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../common/catmobile.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/plan/constraints.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/path_check.h"
#include "cartrailer/plan/path_integrator.h"

namespace cartrailer::planner_test {
namespace {

using test_support::Catmobile;
using test_support::Deg;

PlanProblem FreeSpaceProblem() {
  PlanProblem p;
  p.vehicle = Catmobile(1);
  p.start = Eigen::VectorXd::Zero(5);
  p.goal = Eigen::VectorXd::Zero(5);
  const double L = p.vehicle.params().wheelbase;
  p.goal << 1.5 * L, 0.6 * L, 0.0, 0.5, 0.4;
  return p;
}

// The dock trailer at an infeasible iterate, so penalty rows are active,
// with few terms and steps; the sweep allowance (whose corner speed is
// frozen by design) is off so that every row's gradient is exact.
struct InfeasibleDock {
  io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
  PlanProblem normalized = s.problem.Scaled(1.0 / s.problem.vehicle.params().wheelbase);
  PlannerOptions options = [this] {
    PlannerOptions o = s.planner;
    o.num_terms = 11;
    o.num_steps = 120;
    o.sweep_allowance = false;
    return o;
  }();
  Eigen::VectorXd lambda = InitialGuess("sinusoidal", 11, 14.0, 1.5, PlannerOptions{}.basis);
};

// A trailer driven eight wheelbases with the steering weaving. Each step's
// own error (LocalIntegrationError) against an independent answer (every
// step again with 64 sub-steps from the same node), its RK4 order, and the
// path seen from the other end. The same inputs integrated whole with
// twice the steps: driven forward the errors are damped (the difference
// is below their sum); backed, they grow (a deviation of the trailer grows
// about e-fold per trailer length), by a factor of more than 10 against
// forward.
TEST(Planner, LocalIntegrationErrorIsEachStepsOwnErrorNotItsGrowthByTheDynamics) {
  const PlanProblem p = FreeSpaceProblem();
  const double L = p.vehicle.params().wheelbase;
  const int M = 7;
  auto Weave = [&](double speed) {
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * M);
    lambda[0] = speed;     // wheelbases per unit s
    lambda[M + 3] = 0.2;   // steering rate: cos(4 pi s)
    lambda[M + 2] = -0.1;  //   and sin(2 pi s)
    return lambda;
  };
  auto Filled = [&](const Eigen::VectorXd& lambda, int N) {
    PlannerOptions o;
    o.num_terms = M;
    o.num_steps = N;
    PlanResult r;
    r.coefficients = lambda;
    FillPath(p, o, &r);
    return std::pair{o, r};
  };
  // The whole path with twice the steps against these nodes: largest angle.
  auto OpenLoop = [&](const Eigen::VectorXd& lambda, const PlanResult& r) {
    const PlanResult r2 = Filled(lambda, 2 * (static_cast<int>(r.nodes.cols()) - 1)).second;
    double worst = 0;
    for (int k = 0; k < r.nodes.cols(); ++k) {
      worst = std::max(worst, (r2.nodes.col(2 * k) - r.nodes.col(k)).tail<3>().cwiseAbs().maxCoeff());
    }
    return worst;
  };
  const Eigen::VectorXd backed = Weave(-8.0);
  const auto [o100, r100] = Filled(backed, 100);
  const IntegrationErrorEstimate e100 = LocalIntegrationError(p, o100, r100);
  const PlanProblem normalized = p.Scaled(1.0 / L);
  const FourierBasis basis(M, o100.basis);
  PathIntegrator reference(normalized.vehicle, basis, 64 * 100);
  double position = 0;
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(3);
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd x = r100.nodes.col(k);
    x.head<2>() /= L;
    for (int j = 0; j < 64; ++j) x = reference.Step(x, backed, 64 * k + j);
    x.head<2>() *= L;
    const Eigen::VectorXd d = x - r100.nodes.col(k + 1);
    position += d.head<2>().norm();
    angles += d.tail<3>().cwiseAbs();
  }
  EXPECT_GT(e100.position, 0.85 * position);
  EXPECT_LT(e100.position, 1.0 * position);
  EXPECT_GT(e100.angle, 0.85 * angles.maxCoeff());
  EXPECT_LT(e100.angle, 1.0 * angles.maxCoeff());
  // Fourth order: the steps' errors (h^5 each, N of them) fall 16-fold.
  const auto [o200, r200] = Filled(backed, 200);
  const IntegrationErrorEstimate e200 = LocalIntegrationError(p, o200, r200);
  EXPECT_GT(e100.position / e200.position, 12.0);
  EXPECT_LT(e100.position / e200.position, 20.0);
  EXPECT_GT(e100.angle / e200.angle, 12.0);
  EXPECT_LT(e100.angle / e200.angle, 20.0);
  // Forward, damped; backed, grown.
  const Eigen::VectorXd ahead = Weave(8.0);
  const auto [of, rf] = Filled(ahead, 100);
  const double forward = OpenLoop(ahead, rf) / LocalIntegrationError(p, of, rf).angle;
  const double reverse = OpenLoop(backed, r100) / e100.angle;
  EXPECT_LT(forward, 1.0);
  EXPECT_GT(reverse, 10 * forward) << reverse << " against " << forward;
  // The same path integrated from its other end is measured in that
  // direction: as the reversed problem's path from its start.
  PlanProblem reversed = p;
  reversed.goal = r100.nodes.col(100);
  PlanResult backwards;
  backwards.coefficients = ReverseCoefficients(backed, o100.basis);
  FillPath(reversed.Reversed(), o100, &backwards);  // from reversed's goal
  const PlanResult seen = ReversedPlan(backwards);  // reversed's plan, origin goal
  ASSERT_EQ(seen.origin, PathOrigin::kGoal);
  const IntegrationErrorEstimate eg = LocalIntegrationError(reversed, o100, seen);
  // (the same up to the rounding of the frames centred on either end)
  const double direct = LocalIntegrationError(reversed.Reversed(), o100, backwards).position;
  EXPECT_NEAR(eg.position, direct, 1e-6 * direct);
  EXPECT_GT(eg.position, 0.0);
  // Nothing to measure without coefficients of the options' size.
  EXPECT_EQ(LocalIntegrationError(p, o100, PlanResult{}).position, 0.0);
}

TEST(Planner, ResidualJacobianIsExactForTheDiscreteProblem) {
  InfeasibleDock d;
  const PlanProblem& normalized = d.normalized;
  PlannerOptions& o = d.options;
  const Eigen::VectorXd& lambda = d.lambda;
  for (int variant = 0; variant < 4; ++variant) {
    const bool root = variant % 2 == 1;
    o.penalty_shape = variant < 2 ? PenaltyShape::kExponential : PenaltyShape::kQuadratic;
    Eigen::VectorXd psi;
    Eigen::MatrixXd G;
    PlanResidual(normalized, o, lambda, root, &psi, &G);
    ASSERT_GT((psi.tail(psi.size() - 5).array() > 0).count(), 3) << "no active penalty rows";
    const double h = 1e-7;
    for (int j = 0; j < lambda.size(); ++j) {
      Eigen::VectorXd lp = lambda, lm = lambda, pp, pm;
      lp[j] += h;
      lm[j] -= h;
      PlanResidual(normalized, o, lp, root, &pp, nullptr);
      PlanResidual(normalized, o, lm, root, &pm, nullptr);
      const Eigen::VectorXd fd = (pp - pm) / (2 * h);
      EXPECT_LT((G.col(j) - fd).cwiseAbs().maxCoeff(), 2e-5 * (1 + fd.cwiseAbs().maxCoeff()))
          << "coefficient " << j << (root ? " (root rows)" : "") << " shape " << variant / 2;
    }
  }
}

// A stage whose direction pattern is +1 at every node but the two ends,
// held at rest there (PlanStage::rest_at_ends).
PlanStage ForwardPatternAtRest(int num_steps) {
  PlanStage stage;
  stage.direction.assign(num_steps + 1, 1);
  stage.direction.front() = stage.direction.back() = 0;
  stage.rest_at_ends = true;
  return stage;
}

// G by the adjoint pass (the default) and by the forward sensitivities:
// two computations of the same exact Jacobian, which agree to round-off on
// every row kind (goal, penalty pieces of every constraint, the steering
// half-way rows, the sweep allowance, the direction pattern and the rest
// row), with root rows and without, for both penalty shapes; psi is the
// same to the bit. The finite-difference tests above and below check the
// default (adjoint) one against the residual itself.
TEST(Planner, AdjointAndForwardJacobiansAgree) {
  InfeasibleDock d;
  const PlanStage pattern = ForwardPatternAtRest(d.options.num_steps);
  // The penalty rows: after the goal rows, up to where the pattern's begin;
  // the steering limit's pieces come first (ConstraintSet's order).
  Eigen::VectorXd plain;
  PlanResidual(d.normalized, d.options, d.lambda, false, &plain, nullptr);
  const int penalty_end = static_cast<int>(plain.size());
  const ConstraintSet rows(d.normalized, d.options.tighten_angle, d.options.tighten_length);
  ASSERT_EQ(rows.rows().front().kind, ConstraintKind::kSteer);
  const int steer_pieces = (penalty_end - d.normalized.vehicle.state_dim()) / rows.size();
  int compared = 0;
  for (const bool sweep : {false, true}) {
    for (const PenaltyShape shape : {PenaltyShape::kExponential, PenaltyShape::kQuadratic}) {
      for (const bool root : {false, true}) {
        for (const PlanStage* stage : std::vector<const PlanStage*>{nullptr, &pattern}) {
          PlannerOptions o = d.options;
          o.sweep_allowance = sweep;
          o.penalty_shape = shape;
          Eigen::VectorXd psi_adjoint, psi_forward;
          Eigen::MatrixXd G_adjoint, G_forward;
          o.reverse_jacobian = true;
          PlanResidual(d.normalized, o, d.lambda, root, &psi_adjoint, &G_adjoint, stage);
          o.reverse_jacobian = false;
          PlanResidual(d.normalized, o, d.lambda, root, &psi_forward, &G_forward, stage);
          EXPECT_EQ(psi_adjoint, psi_forward);
          ASSERT_EQ(G_adjoint.rows(), G_forward.rows());
          const double scale = 1 + G_forward.cwiseAbs().maxCoeff();
          EXPECT_LT((G_adjoint - G_forward).cwiseAbs().maxCoeff(), 1e-12 * scale)
              << "sweep " << sweep << " root " << root << " pattern " << (stage != nullptr);
          // Penalty pieces of several constraints are active (the iterate
          // is infeasible), the steering's among them: their rows, after the
          // goal rows and before the pattern's, have gradients.
          const int n = d.normalized.vehicle.state_dim();
          int active_pieces = 0;
          for (int i = n; i < penalty_end; ++i) active_pieces += G_forward.row(i).cwiseAbs().maxCoeff() > 0;
          EXPECT_GT(active_pieces, 3);
          EXPECT_GT(G_forward.block(n, 0, steer_pieces, G_forward.cols()).cwiseAbs().maxCoeff(), 0.0)
              << "no active steering piece";
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 16);
}

TEST(Planner, DirectionPatternRowsJacobianIsExact) {
  // A pattern of +1 everywhere against a sinusoidal speed: the hinge rows
  // are active where the speed is negative; with the rest row u(0) = 0.
  // direction_floor 0: the aim does not move with lambda, so central
  // differences see the rows alone.
  InfeasibleDock d;
  PlanStage stage = ForwardPatternAtRest(d.options.num_steps);
  stage.direction_floor = 0;
  for (const bool root : {false, true}) {
    Eigen::VectorXd psi, plain;
    Eigen::MatrixXd G;
    PlanResidual(d.normalized, d.options, d.lambda, root, &psi, &G, &stage);
    PlanResidual(d.normalized, d.options, d.lambda, root, &plain, nullptr);
    ASSERT_GT(psi.size(), plain.size());
    // The rows before the pattern's are the plain residual's.
    EXPECT_EQ(psi.head(plain.size()), plain);
    const Eigen::VectorXd pattern = psi.tail(psi.size() - plain.size());
    ASSERT_GT((pattern.head(pattern.size() - 1).array() > 0).count(), 3) << "no active direction rows";
    // The root transform leaves the pattern's rows alone (hinge and linear
    // rows): the same values with root rows on and off.
    Eigen::VectorXd unrooted;
    PlanResidual(d.normalized, d.options, d.lambda, false, &unrooted, nullptr, &stage);
    EXPECT_EQ(pattern, unrooted.tail(pattern.size()));
    // The rest row: u(0) h.
    const FourierBasis basis(d.options.num_terms, d.options.basis);
    Eigen::VectorXd phi(d.options.num_terms);
    basis.Evaluate(0.0, phi);
    EXPECT_NEAR(pattern[pattern.size() - 1], phi.dot(d.lambda.head(d.options.num_terms)) / d.options.num_steps,
                1e-12);
    const double h = 1e-7;
    for (int j = 0; j < d.lambda.size(); ++j) {
      Eigen::VectorXd lp = d.lambda, lm = d.lambda, pp, pm;
      lp[j] += h;
      lm[j] -= h;
      PlanResidual(d.normalized, d.options, lp, root, &pp, nullptr, &stage);
      PlanResidual(d.normalized, d.options, lm, root, &pm, nullptr, &stage);
      const Eigen::VectorXd fd = (pp - pm) / (2 * h);
      EXPECT_LT((G.col(j) - fd).cwiseAbs().maxCoeff(), 2e-5 * (1 + fd.cwiseAbs().maxCoeff()))
          << "coefficient " << j << (root ? " (root rows)" : "");
    }
  }
  // A pattern of the wrong length is refused, naming the stage.
  stage.direction.pop_back();
  Eigen::VectorXd psi;
  EXPECT_THROW(PlanResidual(d.normalized, d.options, d.lambda, false, &psi, nullptr, &stage), Error);
}

TEST(Planner, QuadraticPenaltyAgreesWithThePapersAtTheBoundaryAndKeepsGrowingInside) {
  // One penalty row of the same iterate under both shapes: equal to first
  // order for shallow violations (both (r c)^2 there), and where the
  // paper's saturates (each node's term below 1) the quadratic one is
  // larger and its gradient does not vanish.
  InfeasibleDock d;
  const PlanProblem& normalized = d.normalized;
  PlannerOptions& o = d.options;
  const Eigen::VectorXd& lambda = d.lambda;
  Eigen::VectorXd pe, pq;
  Eigen::MatrixXd Ge, Gq;
  o.penalty_shape = PenaltyShape::kExponential;
  PlanResidual(normalized, o, lambda, false, &pe, &Ge);
  o.penalty_shape = PenaltyShape::kQuadratic;
  PlanResidual(normalized, o, lambda, false, &pq, &Gq);
  ASSERT_EQ(pe.size(), pq.size());
  EXPECT_EQ(pe.head(5), pq.head(5));  // the goal rows do not change
  int deeper = 0;
  for (int i = 5; i < pe.size(); ++i) {
    EXPECT_GE(pq[i], pe[i]) << "row " << i;  // (r c)^2 >= (1 - e^{-r c})^2
    EXPECT_EQ(pq[i] > 0, pe[i] > 0) << "row " << i;
    deeper += pq[i] > 2 * pe[i] && Gq.row(i).norm() > 2 * Ge.row(i).norm();
  }
  EXPECT_GT(deeper, 0) << "no deep violation at this iterate";
}

TEST(Planner, ConvergesQuadraticallyOnAnUnconstrainedFreeSpaceProblem) {
  const PlanProblem p = FreeSpaceProblem();
  PlannerOptions o;
  o.num_terms = 11;
  o.num_steps = 200;
  o.goal_tolerance = 1e-12;
  o.max_goal_step = std::numeric_limits<double>::infinity();
  const PlanResult r = Plan(p, {PlanStage{}}, InitialGuess("sinusoidal", 11, 3.0, 0.2, o.basis), o);
  ASSERT_EQ(r.status, PlanStatus::kConverged);
  const std::vector<IterationRecord>& h = r.stages[0].history;
  ASSERT_GE(h.size(), 4u);
  // Over the last full steps, r_{k+1} <= C r_k^2 (quadratic convergence): the
  // ratio r_{k+1} / r_k^2 stays bounded while r_{k+1} / r_k goes to zero.
  std::printf("residual norms and ratios r_{k+1}/r_k^2:\n");
  int quadratic_steps = 0;
  for (size_t k = 0; k + 1 < h.size(); ++k) {
    const double a = h[k].residual_norm, b = h[k + 1].residual_norm;
    std::printf("  %2zu  %.3e  %.3e\n", k, a, b / (a * a));
    if (a < 5e-2 && b > 1e-13 && h[k].step == 1.0) {
      EXPECT_LT(b / (a * a), 50.0) << "iteration " << k;
      EXPECT_LT(b / a, 0.2);
      ++quadratic_steps;
    }
  }
  EXPECT_GE(quadratic_steps, 2);
}

TEST(Planner, NotConvergingReportsItsStatusAndKeepsTheBestIterate) {
  PlanProblem p = FreeSpaceProblem();
  PlannerOptions o;
  o.num_terms = 11;
  o.num_steps = 100;
  o.max_iterations = 1;
  const Eigen::VectorXd guess = InitialGuess("sinusoidal", 11, 3.0, 0.2, o.basis);
  const PlanResult r = Plan(p, {PlanStage{}}, guess, o);
  EXPECT_EQ(r.status, PlanStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 1);
  ASSERT_EQ(r.stages[0].history.size(), 2u);
  // The best iterate is the better of the two visited.
  EXPECT_LT(r.stages[0].history[1].residual_norm, r.stages[0].history[0].residual_norm);
  EXPECT_FALSE(r.coefficients.isApprox(guess));
}

// --- The paper's experiments, checked by an independent exact test. -------

// Segment intersection and containment for two convex polygons given as
// vertex lists: an implementation independent of model/geometry.
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return (v > 0) - (v < 0);
  };
  return orient(a, b, c) * orient(a, b, d) <= 0 && orient(c, d, a) * orient(c, d, b) <= 0;
}

bool InsideConvex(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  int sign = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i], w = p - poly[i];
    const int s = (e.x() * w.y() - e.y() * w.x()) > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

// Distance between two convex polygons (0 if they touch or overlap).
double IndependentDistance(const std::vector<Eigen::Vector2d>& A, const std::vector<Eigen::Vector2d>& B) {
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < B.size(); ++j)
      if (SegmentsIntersect(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()])) return 0.0;
  if (InsideConvex(A, B[0]) || InsideConvex(B, A[0])) return 0.0;
  double d = 1e300;
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < B.size(); ++j) {
      d = std::min(d, SegmentDistance(A[i], B[j], B[(j + 1) % B.size()]));
      d = std::min(d, SegmentDistance(B[j], A[i], A[(i + 1) % A.size()]));
    }
  return d;
}

// Corners of body b of state x, computed here from the model's geometry
// (axle, hitch offsets, lengths) without the library's pose code.
std::vector<std::vector<Eigen::Vector2d>> Bodies(const VehicleParams& p, const Eigen::VectorXd& x) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  Eigen::Vector2d axle(x[0], x[1]);
  auto rect = [](const Eigen::Vector2d& c, double th, double front, double rear, double w) {
    const Eigen::Vector2d e(std::cos(th), std::sin(th)), n(-std::sin(th), std::cos(th));
    return std::vector<Eigen::Vector2d>{c + front * e - 0.5 * w * n, c + front * e + 0.5 * w * n,
                                        c - rear * e + 0.5 * w * n, c - rear * e - 0.5 * w * n};
  };
  out.push_back(rect(axle, x[3], p.wheelbase + p.front_overhang, p.rear_overhang, p.width));
  for (size_t i = 0; i < p.trailers.size(); ++i) {
    const double thf = x[3 + i], th = x[4 + i];
    const Eigen::Vector2d hitch = axle - p.trailers[i].hitch_offset * Eigen::Vector2d(std::cos(thf), std::sin(thf));
    axle = hitch - p.trailers[i].hitch_to_axle * Eigen::Vector2d(std::cos(th), std::sin(th));
    out.push_back(rect(axle, th, p.trailers[i].hitch_to_axle, p.trailers[i].rear_overhang, p.trailers[i].width));
  }
  return out;
}

void ExpectFeasible(const io::Scenario& s, const Eigen::MatrixXd& states, const char* what) {
  const PlanProblem& P = s.problem;
  const double margin = P.clearance_margin;
  double min_clear = 1e300;
  for (int k = 0; k < states.cols(); ++k) {
    const Eigen::VectorXd x = states.col(k);
    ASSERT_LE(std::abs(x[StateIndex::kSteer]), P.steer_limit) << what << " " << k;
    for (int i = 1; i <= P.vehicle.num_trailers(); ++i) {
      ASSERT_LE(std::abs(x[2 + i] - x[3 + i]), P.JackknifeLimit(i)) << what << " " << k;
    }
    for (const auto& body : Bodies(P.vehicle.params(), x)) {
      if (P.room) {
        for (const auto& c : body) {
          ASSERT_TRUE(InsideConvex(P.room->vertices(), c)) << what << " " << k << " leaves the room";
          for (int e = 0; e < P.room->size(); ++e) {
            min_clear = std::min(min_clear, SegmentDistance(c, P.room->vertices()[e],
                                                            P.room->vertices()[(e + 1) % P.room->size()]));
          }
        }
      }
      for (const Obstacle& o : P.obstacles) {
        for (const ConvexPolygon& piece : o.pieces) {
          const double d = IndependentDistance(body, piece.vertices());
          ASSERT_GT(d, 0.0) << what << " " << k << " hits " << o.name;
          min_clear = std::min(min_clear, d);
        }
      }
    }
  }
  EXPECT_GE(min_clear, margin * (1 - 1e-9)) << what << ": clearance below the margin";
}

class PaperExperiment : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperExperiment, ConvergesToAGoalWithinToleranceAndAPathClearAtNodesAndMidpoints) {
  const io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const PlanResult r = Plan(s.problem, s.stages, io::InitialCoefficients(s), s.planner);
  ASSERT_EQ(r.status, PlanStatus::kConverged) << GetParam();
  const double L = s.problem.vehicle.params().wheelbase;
  EXPECT_LT(r.goal_error_position, 1e-3 * L);
  EXPECT_LT(r.goal_error_angle, Deg(0.01));
  EXPECT_TRUE(r.nodes.col(0).isApprox(s.problem.start));
  ExpectFeasible(s, r.nodes, "node");
  ExpectFeasible(s, r.midpoints, "midpoint");
  std::printf("%s: %d iterations, %.1f ms, goal error %.2e in\n", GetParam(), r.iterations, r.wall_time_ms,
              r.goal_error_position / 0.0254);
}

// PlannerOptions::keep_trial_jacobian: the accepted full step's Jacobian
// completed from its trial gives the iterates of evaluating the accepted
// point again, to the last bit (the paper's four from their own guesses,
// and generated scenarios through the automatic planner, whose polishes
// take the adjoint pass where the rows are few and the forward one where
// they are many).
TEST(Planner, KeepingTheTrialsJacobianGivesTheSameIteratesToTheLastBit) {
  for (const char* name : {"parallel_park", "parallel_park_35deg", "dock_trailer", "double_trailer_park"}) {
    io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const PlanResult kept = Plan(s.problem, s.stages, io::InitialCoefficients(s), s.planner);
    s.planner.keep_trial_jacobian = false;
    const PlanResult again = Plan(s.problem, s.stages, io::InitialCoefficients(s), s.planner);
    ASSERT_EQ(kept.status, PlanStatus::kConverged) << name;
    EXPECT_EQ(kept.iterations, again.iterations) << name;
    EXPECT_TRUE(kept.coefficients == again.coefficients) << name;
  }
  for (const char* name : {"dock_1", "mixed_0", "parallel_park_0"}) {
    io::Scenario s = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/tests/data/generated/" + name + ".yaml");
    AutoPlanOptions a;
    a.time_limit = 1e6;  // (no clock in the comparison)
    const PlanResult kept = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
    s.planner.keep_trial_jacobian = false;
    const PlanResult again = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
    ASSERT_EQ(kept.status, PlanStatus::kConverged) << name;
    EXPECT_EQ(kept.iterations, again.iterations) << name;
    EXPECT_TRUE(kept.coefficients == again.coefficients) << name;
  }
}

// Far from the origin the local error is measured in the frame centred on
// the start: the same figure as at the origin, not the rounding of the
// stored coordinates summed over the steps.
TEST(Planner, LocalIntegrationErrorFarFromTheOriginIsTheSameAsAtTheOrigin) {
  const PlanProblem p = FreeSpaceProblem();
  const int M = 7;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * M);
  lambda[0] = 6.0;
  lambda[M + 2] = 0.4;
  PlannerOptions o;
  o.num_terms = M;
  o.num_steps = 400;
  PlanResult near;
  near.coefficients = lambda;
  FillPath(p, o, &near);
  PlanProblem far = p;
  far.start.head<2>() += Eigen::Vector2d(1e9, -1e9);
  far.goal.head<2>() += Eigen::Vector2d(1e9, -1e9);
  PlanResult away = near;
  away.nodes.topRows(2).colwise() += Eigen::Vector2d(1e9, -1e9);
  const IntegrationErrorEstimate a = LocalIntegrationError(p, o, near);
  const IntegrationErrorEstimate b = LocalIntegrationError(far, o, away);
  ASSERT_GT(a.position, 0.0);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.angle, b.angle);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PaperExperiment,
                         ::testing::Values("parallel_park", "parallel_park_35deg", "dock_trailer",
                                           "double_trailer_park"));

}  // namespace
}  // namespace cartrailer::planner_test
