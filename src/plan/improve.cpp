#include "cartrailer/plan/improve.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"
#include "cartrailer/plan/fourier_basis.h"

namespace cartrailer {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string Num(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// Midpoint-rule samples of s in [0, 1] for the cost: the inputs are
// trigonometric polynomials of degree (M-1)/2 <= 25 at the default M, and
// 512 samples integrate their smooth functions far below the cost's use.
constexpr int kSamples = 512;
// Smoothing of |u| in the length (wheelbases per unit s; the paper's paths
// run at 10-60) and of |d tanh / ds| in the cusp count (per unit s).
constexpr double kSpeedSmoothing = 1e-3;
constexpr double kCuspSmoothing = 1e-2;

// The problem of one stage, normalized by the wheelbase as Plan() does.
PlanProblem StageProblem(const PlanProblem& problem, const PlanStage& stage) {
  const double L0 = problem.vehicle.params().wheelbase;
  PlanProblem staged = problem.Scaled(1.0 / L0);
  if (!stage.obstacle_mask.empty()) {
    staged.obstacles.clear();
    const PlanProblem all = problem.Scaled(1.0 / L0);
    for (size_t i = 0; i < all.obstacles.size(); ++i) {
      if (i < stage.obstacle_mask.size() && stage.obstacle_mask[i]) staged.obstacles.push_back(all.obstacles[i]);
    }
  }
  if (stage.clearance_margin >= 0) staged.clearance_margin = stage.clearance_margin / L0;
  if (stage.steer_limit > 0) staged.steer_limit = stage.steer_limit;
  return staged;
}


}  // namespace

std::string ToString(PlanObjective objective) {
  switch (objective) {
    case PlanObjective::kNone:
      return "none";
    case PlanObjective::kLength:
      return "length";
    case PlanObjective::kTime:
      return "time";
    case PlanObjective::kCuspsAndLength:
      return "cusps_and_length";
  }
  return "unknown";
}

std::string ToString(ImproveStatus status) {
  switch (status) {
    case ImproveStatus::kImproved:
      return "improved";
    case ImproveStatus::kNoImprovement:
      return "no_improvement";
    case ImproveStatus::kSkipped:
      return "skipped";
  }
  return "unknown";
}

void ImproveOptions::Validate() const {
  Require(iterations >= 0, "planner.improve_iterations = " + std::to_string(iterations) +
                               " must be >= 0 (0 turns the improvement off)");
  Require(std::isfinite(time_limit) && time_limit > 0,
          "planner.improve_time_limit = " + Num(time_limit) + " must be a finite number of seconds > 0");
  Require(correction_iterations >= 1, "improve.correction_iterations = " +
                                          std::to_string(correction_iterations) + " must be >= 1");
  Require(std::isfinite(max_speed) && max_speed > 0 && std::isfinite(max_steer_rate) && max_steer_rate > 0,
          "improve: max_speed = " + Num(max_speed) + " and max_steer_rate = " + Num(max_steer_rate) +
              " must be > 0 (the trajectory's limits)");
  Require(std::isfinite(cusp_weight) && cusp_weight >= 0,
          "improve.cusp_weight = " + Num(cusp_weight) + " must be >= 0 (wheelbases per cusp)");
}

double PlanCost(const ImproveOptions& options, const FourierBasis& basis, double wheelbase, double cusp_scale,
                const Eigen::VectorXd& lambda, Eigen::VectorXd* gradient) {
  const int M = basis.num_terms();
  Require(lambda.size() == 2 * M, "PlanCost: expected " + std::to_string(2 * M) + " coefficients");
  Require(wheelbase > 0 && cusp_scale > 0, "PlanCost: wheelbase and cusp_scale must be > 0");
  if (gradient) gradient->setZero(2 * M);
  Eigen::VectorXd phi(M), dphi(M);
  double cost = 0.0;
  const double w = 1.0 / kSamples;
  for (int q = 0; q < kSamples; ++q) {
    const double s = (q + 0.5) / kSamples;
    basis.Evaluate(s, phi);
    const double u1 = phi.dot(lambda.head(M));
    const double u2 = phi.dot(lambda.tail(M));
    if (options.objective == PlanObjective::kTime) {
      // Seconds per unit s at full speed / full steering rate, combined
      // smoothly (the uniform retiming's max, as a 2-norm so it is C^1).
      const double cs = wheelbase / options.max_speed, cw = 1.0 / options.max_steer_rate;
      const double a = u1 * cs, b = u2 * cw;
      const double r = std::sqrt(a * a + b * b + kSpeedSmoothing * kSpeedSmoothing);
      cost += w * r;
      if (gradient) {
        gradient->head(M) += (w * a / r * cs) * phi;
        gradient->tail(M) += (w * b / r * cw) * phi;
      }
      continue;
    }
    if (options.objective == PlanObjective::kNone) continue;
    // Path length (wheelbases): int |u1| ds, smoothed at u1 = 0.
    const double r = std::sqrt(u1 * u1 + kSpeedSmoothing * kSpeedSmoothing);
    cost += w * r;
    if (gradient) gradient->head(M) += (w * u1 / r) * phi;
    if (options.objective != PlanObjective::kCuspsAndLength || options.cusp_weight == 0) continue;
    // Smooth count of direction changes: tanh(u1 / scale) swings by 2 at
    // each, so C = 1/2 int |d tanh(u1 / scale) / ds| ds.
    dphi.setZero();
    for (int k = 1; 2 * k < M + 1; ++k) {
      dphi[2 * k - 1] = -2 * M_PI * k * phi[2 * k];
      dphi[2 * k] = 2 * M_PI * k * phi[2 * k - 1];
    }
    const double u1p = dphi.dot(lambda.head(M));
    const double th = std::tanh(u1 / cusp_scale);
    const double sech2 = 1 - th * th;
    const double c = sech2 * u1p / cusp_scale;
    const double T = std::sqrt(c * c + kCuspSmoothing * kCuspSmoothing);
    const double k_c = options.cusp_weight * 0.5 * w;
    cost += k_c * T;
    if (gradient) {
      // dc/dlambda = (sech2 dphi - 2 sech2 th u1p / scale phi) / scale.
      gradient->head(M) += (k_c * c / T / cusp_scale) *
                           (sech2 * dphi - (2 * sech2 * th * u1p / cusp_scale) * phi);
    }
  }
  return cost;
}

ImproveResult ImprovePlan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                          const PlannerOptions& options, const PlanResult& plan, const ImproveOptions& improve) {
  const auto t0 = Clock::now();
  improve.Validate();
  Require(!stages.empty(), "improve: give the plan's stages");
  ImproveResult out;
  out.plan = plan;
  if (improve.objective == PlanObjective::kNone || plan.status != PlanStatus::kConverged ||
      improve.iterations == 0) {
    out.status = ImproveStatus::kSkipped;
    out.wall_time_ms = 1e3 * Seconds(t0);
    return out;
  }
  const double L0 = problem.vehicle.params().wheelbase;
  const PlanProblem staged = StageProblem(problem, stages.back());
  const FourierBasis basis(options.num_terms);
  // The cusp count's switching speed: 5% of the plan's top speed, held
  // fixed so the cost is one smooth function over the whole improvement.
  const double cusp_scale =
      std::max(1e-6, 0.05 * plan.inputs.row(InputIndex::kSpeed).cwiseAbs().maxCoeff() / L0);
  Eigen::VectorXd lambda = plan.coefficients, gradient, psi;
  Eigen::MatrixXd G;
  double cost = PlanCost(improve, basis, L0, cusp_scale, lambda, &gradient);
  out.objective.push_back(cost);
  out.status = ImproveStatus::kNoImprovement;
  // A smooth cost cannot see a shallow new sign change of u1, but the
  // retiming stops the car at each: a trial may not add direction changes.
  const int max_cusps = CountCusps(plan);
  PlanStage correction = stages.back();
  correction.max_iterations = improve.correction_iterations;
  const int n = problem.vehicle.state_dim();
  // Trust radius in coefficient space (normalized units), grown on success
  // and shrunk on failure.
  double radius = 0.02 * std::max(1.0, lambda.norm());
  while (out.trials < improve.iterations && Seconds(t0) < improve.time_limit) {
    // Null space of the active rows of G: the goal rows and every
    // constraint piece with psi_i != 0 (inactive pieces are zero rows).
    PlanResidual(staged, options, lambda, /*root_penalty=*/true, &psi, &G);
    std::vector<int> active;
    for (int i = 0; i < G.rows(); ++i) {
      if (i < n || psi[i] != 0.0) active.push_back(i);
    }
    Eigen::MatrixXd G_active(static_cast<int>(active.size()), G.cols());
    for (int i = 0; i < static_cast<int>(active.size()); ++i) G_active.row(i) = G.row(active[i]);
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(G_active);
    // P g = g - G_a^+ G_a g: the gradient's part that leaves psi unchanged
    // to first order.
    const Eigen::VectorXd projected = gradient - cod.solve(G_active * gradient);
    const double norm = projected.norm();
    if (!(norm > 1e-12 * std::max(1.0, gradient.norm()))) break;  // stationary on psi = 0
    const Eigen::VectorXd trial = lambda - (radius / norm) * projected;
    ++out.trials;
    // The Newton correction back onto psi = 0 is the planner's own, and
    // converged means its exact check passed at the corrected point.
    const PlanResult corrected = Plan(problem, {correction}, trial, options);
    if (corrected.status == PlanStatus::kConverged && CountCusps(corrected) <= max_cusps) {
      Eigen::VectorXd trial_gradient;
      const double trial_cost = PlanCost(improve, basis, L0, cusp_scale, corrected.coefficients, &trial_gradient);
      if (trial_cost < cost) {
        cost = trial_cost;
        lambda = corrected.coefficients;
        gradient = trial_gradient;
        out.objective.push_back(cost);
        ++out.accepted;
        out.status = ImproveStatus::kImproved;
        PlanResult kept = corrected;
        kept.stages = plan.stages;
        kept.iterations = plan.iterations;
        out.plan = std::move(kept);
        radius *= 2.0;
        continue;
      }
    }
    radius *= 0.25;
  }
  out.wall_time_ms = 1e3 * Seconds(t0);
  out.plan.wall_time_ms = plan.wall_time_ms + out.wall_time_ms;
  return out;
}

}  // namespace cartrailer
