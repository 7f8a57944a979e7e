#include "cartrailer/plan/improve.h"

#include <algorithm>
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


// A plan's speed input at the nodes, in wheelbases per unit s.
Eigen::VectorXd SpeedInWheelbases(const PlanResult& plan, double wheelbase) {
  return plan.inputs.row(InputIndex::kSpeed).transpose() / wheelbase;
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
  Require(trial_residual > 0, "improve.trial_residual = " + Num(trial_residual) +
                                  " must be > 0 (infinity: no test of the trial point)");
  Require(std::isfinite(max_speed) && max_speed > 0 && std::isfinite(max_steer_rate) && max_steer_rate > 0,
          "improve: max_speed = " + Num(max_speed) + " and max_steer_rate = " + Num(max_steer_rate) +
              " must be > 0 (the trajectory's limits)");
  Require(std::isfinite(cusp_weight) && cusp_weight >= 0,
          "improve.cusp_weight = " + Num(cusp_weight) + " must be >= 0 (wheelbases per cusp)");
  Require(std::isfinite(min_run) && min_run >= 0,
          "improve.min_run = " + Num(min_run) + " must be >= 0 wheelbases (0 turns the clean-up off)");
  Require(cleanup_iterations >= 1,
          "improve.cleanup_iterations = " + std::to_string(cleanup_iterations) + " must be >= 1");
  Require(std::isfinite(merge_run) && merge_run >= 0,
          "improve.merge_run = " + Num(merge_run) + " must be >= 0 wheelbases (0 turns the merges off)");
  Require(merge_tries >= 0, "improve.merge_tries = " + std::to_string(merge_tries) + " must be >= 0");
  Require(merge_iterations >= 1,
          "improve.merge_iterations = " + std::to_string(merge_iterations) + " must be >= 1");
  Require(merge_start_residual > 0, "improve.merge_start_residual = " + Num(merge_start_residual) +
                                        " must be > 0 (infinity: every merge is corrected)");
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
    basis.EvaluateDerivative(s, dphi);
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

namespace {

struct Run {
  int sign, first, last;
  double travel;
};

// The runs of one sign of a speed profile (|speed| <= 1e-9 of the largest
// joins the run it is in) and the travel of each (rectangle rule).
std::vector<Run> SpeedRuns(const Eigen::VectorXd& speed) {
  const int N = static_cast<int>(speed.size()) - 1;
  const double h = 1.0 / N;
  const double zero = 1e-9 * speed.cwiseAbs().maxCoeff();
  std::vector<Run> runs;
  for (int k = 0; k <= N; ++k) {
    const double v = speed[k];
    const int sg = std::abs(v) <= zero ? 0 : (v > 0 ? 1 : -1);
    if (runs.empty() || (sg != 0 && runs.back().sign != 0 && sg != runs.back().sign)) {
      runs.push_back({sg, k, k, 0.0});
    } else if (runs.back().sign == 0) {
      runs.back().sign = sg;  // leading zeros join the first signed run
    }
    runs.back().last = k;
    runs.back().travel += std::abs(v) * h;
  }
  if (runs.front().sign == 0) runs.front().sign = 1;  // an all-zero profile
  return runs;
}

// Merges runs[i] into its neighbours: an inner one joins the two around it
// (two direction changes fewer), an end one the next (one fewer).
void MergeRunAt(std::vector<Run>& runs, size_t i) {
  size_t lo = i, hi = i;
  if (i > 0) lo = i - 1;
  if (i + 1 < runs.size()) hi = i + 1;
  const int sign = runs[i == 0 ? 1 : i - 1].sign;
  Run merged{sign, runs[lo].first, runs[hi].last, 0.0};
  for (size_t j = lo; j <= hi; ++j) merged.travel += runs[j].travel;
  runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(lo), runs.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
  runs.insert(runs.begin() + static_cast<std::ptrdiff_t>(lo), merged);
}

std::vector<signed char> RunPattern(const std::vector<Run>& runs, int N, int window, bool* rest_at_ends,
                                    int* changes) {
  std::vector<signed char> direction(N + 1);
  for (const Run& r : runs) {
    for (int k = r.first; k <= r.last; ++k) direction[k] = static_cast<signed char>(r.sign);
  }
  for (size_t i = 1; i < runs.size(); ++i) {
    const int b = runs[i].first;
    for (int k = std::max(0, b - window); k <= std::min(N, b + window - 1); ++k) direction[k] = 0;
  }
  const bool rest = runs.front().sign != runs.back().sign;
  if (rest_at_ends) {
    *rest_at_ends = rest;
    if (rest) direction.front() = direction.back() = 0;
  }
  if (changes) *changes = static_cast<int>(runs.size()) - 1;
  return direction;
}

}  // namespace

std::vector<signed char> MergeShortRuns(const Eigen::VectorXd& speed, double min_travel, int window,
                                        bool* rest_at_ends, int* changes) {
  Require(speed.size() >= 2 && speed.allFinite(), "MergeShortRuns: give at least 2 finite speeds");
  Require(min_travel >= 0 && window >= 0, "MergeShortRuns: min_travel and window must be >= 0");
  std::vector<Run> runs = SpeedRuns(speed);
  while (runs.size() > 1) {
    size_t shortest = 0;
    for (size_t i = 1; i < runs.size(); ++i) {
      if (runs[i].travel < runs[shortest].travel) shortest = i;
    }
    if (!(runs[shortest].travel < min_travel)) break;
    MergeRunAt(runs, shortest);
  }
  return RunPattern(runs, static_cast<int>(speed.size()) - 1, window, rest_at_ends, changes);
}

std::vector<double> RunTravels(const Eigen::VectorXd& speed) {
  Require(speed.size() >= 2 && speed.allFinite(), "RunTravels: give at least 2 finite speeds");
  std::vector<double> travels;
  for (const Run& r : SpeedRuns(speed)) travels.push_back(r.travel);
  return travels;
}

std::vector<signed char> MergeRun(const Eigen::VectorXd& speed, int index, int window, bool* rest_at_ends,
                                  int* changes) {
  Require(speed.size() >= 2 && speed.allFinite(), "MergeRun: give at least 2 finite speeds");
  Require(window >= 0, "MergeRun: window must be >= 0");
  std::vector<Run> runs = SpeedRuns(speed);
  Require(runs.size() >= 2 && index >= 0 && index < static_cast<int>(runs.size()),
          "MergeRun: run " + std::to_string(index) + " of " + std::to_string(runs.size()) +
              " cannot be merged (give the index of a run of a profile with at least 2)");
  MergeRunAt(runs, static_cast<size_t>(index));
  return RunPattern(runs, static_cast<int>(speed.size()) - 1, window, rest_at_ends, changes);
}

Eigen::VectorXd ClipSpeedToPattern(const FourierBasis& basis, const Eigen::VectorXd& lambda,
                                   const std::vector<signed char>& pattern) {
  const int M = basis.num_terms();
  Require(lambda.size() == 2 * M, "ClipSpeedToPattern: expected " + std::to_string(2 * M) + " coefficients");
  Require(pattern.size() >= 2, "ClipSpeedToPattern: give a pattern of at least 2 nodes");
  const int N = static_cast<int>(pattern.size()) - 1;
  Eigen::MatrixXd Phi(N + 1, M);
  Eigen::VectorXd change = Eigen::VectorXd::Zero(N + 1);
  Eigen::VectorXd phi(M);
  bool any = false;
  for (int k = 0; k <= N; ++k) {
    basis.Evaluate(static_cast<double>(k) / N, phi);
    Phi.row(k) = phi.transpose();
    const double u = phi.dot(lambda.head(M));
    if (pattern[k] != 0 && pattern[k] * u < 0) {
      change[k] = -u;
      any = true;
    }
  }
  Eigen::VectorXd out = lambda;
  if (any) out.head(M) += Phi.colPivHouseholderQr().solve(change);
  return out;
}

ImproveResult ImprovePlan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                          const PlannerOptions& options, const PlanResult& plan, const ImproveOptions& improve) {
  const auto t0 = Clock::now();
  improve.Validate();
  Require(!stages.empty(), "improve: give the plan's stages");
  ImproveResult out;
  out.plan = plan;
  if (plan.inputs.cols() > 0) out.cusps_before = out.cusps_after = CountCusps(plan);
  if (improve.objective == PlanObjective::kNone || plan.status != PlanStatus::kConverged ||
      improve.iterations == 0) {
    out.status = ImproveStatus::kSkipped;
    out.wall_time_ms = 1e3 * Seconds(t0);
    return out;
  }
  const double L0 = problem.vehicle.params().wheelbase;
  const PlanProblem staged = StageProblem(problem, stages.back());
  const FourierBasis basis(options.num_terms, options.basis);
  // The periodic series ties u(0) to u(1): a pattern whose first and last
  // directions differ rests at both ends (PlanStage::rest_at_ends). The
  // cosine series has both ends free, and no such rows.
  const bool periodic = options.basis == InputBasis::kFourier;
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
  int max_cusps = CountCusps(plan);
  out.cusps_before = out.cusps_after = max_cusps;
  // Clean-up of direction changes: the polish leaves runs of a few
  // hundredths of a wheelbase (a truncated Fourier series wiggles where the
  // speed is small, and a periodic one whose first and last directions
  // differ changes sign next to an end), and the retiming stops the car at
  // each. The planner corrects the plan to the pattern with those runs
  // merged; accepted when it converges (its exact check) with fewer
  // direction changes, at a cost of at most cusp_weight per change removed
  // (the default objective `length` with a penalty on direction changes).
  // Free nodes either side of each direction change kept, where it may move.
  const int window = std::max(2, options.num_steps / 100);
  // Each direction change removed may cost up to cusp_weight wheelbases of
  // length (kTime: the time to drive them at full speed).
  const double per_cusp =
      improve.cusp_weight * (improve.objective == PlanObjective::kTime ? L0 / improve.max_speed : 1.0);
  // The planner corrects the plan to `pattern`; accepted when it converges
  // (its exact check) with fewer direction changes at a cost of at most
  // per_cusp per change removed above the current one.
  auto try_pattern = [&](const std::vector<signed char>& pattern, bool rest, bool clip, int iterations, int stall) {
    PlanStage clean = stages.back();
    clean.direction = pattern;
    clean.rest_at_ends = rest;
    clean.max_iterations = iterations;
    PlannerOptions o = options;
    o.second_order_correction = improve.second_order_correction;
    o.time_limit = std::max(1e-3, improve.time_limit - Seconds(t0));
    o.stall_window = stall;  // a clean-up that does not close gives up early
    Eigen::VectorXd from = lambda;
    if (clip) from = ClipSpeedToPattern(basis, lambda, pattern);
    if (clip && std::isfinite(improve.merge_start_residual)) {
      // (one evaluation: the residual the correction would start from)
      Eigen::VectorXd psi0;
      PlanResidual(staged, o, from, /*root_penalty=*/false, &psi0, nullptr, &clean);
      if (!(psi0.norm() <= improve.merge_start_residual)) {
        ++out.merges_screened;
        return false;
      }
    }
    const PlanResult cleaned = Plan(problem, {clean}, from, o);
    for (const StageResult& st : cleaned.stages) out.corrections += st.corrections;
    const int cusps = CountCusps(cleaned);
    if (cleaned.status != PlanStatus::kConverged || cusps >= max_cusps) return false;
    Eigen::VectorXd cleaned_gradient;
    const double cleaned_cost = PlanCost(improve, basis, L0, cusp_scale, cleaned.coefficients, &cleaned_gradient);
    if (!(cleaned_cost <= cost + per_cusp * (max_cusps - cusps))) return false;
    cost = cleaned_cost;
    lambda = cleaned.coefficients;
    gradient = cleaned_gradient;
    out.objective.push_back(cost);
    out.status = ImproveStatus::kImproved;
    out.cleaned = true;
    out.cusps_after = max_cusps = cusps;
    PlanResult kept_plan = cleaned;
    kept_plan.stages = plan.stages;
    kept_plan.iterations = plan.iterations;
    out.plan = std::move(kept_plan);
    return true;
  };
  if (improve.min_run > 0 && max_cusps > 0) {
    bool rest = false;
    int kept = 0;
    const std::vector<signed char> pattern =
        MergeShortRuns(SpeedInWheelbases(plan, L0), improve.min_run, window, periodic ? &rest : nullptr, &kept);
    if (kept < max_cusps) try_pattern(pattern, rest, false, improve.cleanup_iterations, 3);
  }
  out.cleanup_ms = 1e3 * Seconds(t0);
  // Then the runs shorter than merge_run, one at a time, the shortest
  // first: the clean-up above merges every run below min_run at once, and
  // fails as a whole when one of them cannot go; a run of a tenth of a
  // wheelbase often can, alone. The correction starts from the plan with
  // its speed clipped to the new pattern (ClipSpeedToPattern), which
  // trades the pattern's violation for a goal error of the run's travel.
  // A refused run is not tried again until a merge is accepted; three
  // refusals in a row end the merges (on 300 generated plans, 1 of 26 tries
  // after three refusals in a row was accepted, against 166 of 452 before).
  {
    std::vector<int> refused;  // runs refused since the last merge (their index)
    int refusals_in_a_row = 0;
    while (out.merges_tried < improve.merge_tries && refusals_in_a_row < 3 && max_cusps > 0 &&
           Seconds(t0) < improve.time_limit) {
      const Eigen::VectorXd speed = SpeedInWheelbases(out.plan, L0);
      const std::vector<double> travels = RunTravels(speed);
      int shortest = -1;
      for (int i = 0; i < static_cast<int>(travels.size()); ++i) {
        if (!(travels[i] < improve.merge_run)) continue;
        if (std::find(refused.begin(), refused.end(), i) != refused.end()) continue;
        if (shortest < 0 || travels[i] < travels[shortest]) shortest = i;
      }
      if (shortest < 0) break;
      ++out.merges_tried;
      bool rest = false;
      const std::vector<signed char> pattern = MergeRun(speed, shortest, window, periodic ? &rest : nullptr, nullptr);
      if (try_pattern(pattern, rest, /*clip=*/true, improve.merge_iterations, /*stall=*/4)) {
        ++out.merges_accepted;
        refused.clear();
        refusals_in_a_row = 0;
      } else {
        refused.push_back(shortest);
        ++refusals_in_a_row;
      }
    }
  }
  out.merges_ms = 1e3 * Seconds(t0) - out.cleanup_ms;
  // The corrections hold the current plan's direction pattern (every run
  // kept, the ends at rest when their directions differ), and the step is
  // projected with its rows: otherwise a step moves u(0) off zero, the
  // periodic speed changes sign next to an end again, and the trial is
  // refused for the direction change it added.
  PlanStage correction = stages.back();
  correction.max_iterations = improve.correction_iterations;
  auto hold_pattern = [&](const PlanResult& current) {
    correction.rest_at_ends = false;
    correction.direction = MergeShortRuns(SpeedInWheelbases(current, L0), 0.0, window,
                                          periodic ? &correction.rest_at_ends : nullptr, nullptr);
  };
  hold_pattern(out.plan);
  const int n = problem.vehicle.state_dim();
  // Trust radius in coefficient space (normalized units), grown on success
  // and shrunk on failure.
  double radius = 0.02 * std::max(1.0, lambda.norm());
  // The projected gradient at lambda; computed again only after lambda
  // moved (a refused trial only shrinks the radius).
  Eigen::VectorXd projected;
  bool projected_fresh = false;
  PlannerOptions trial_options = options;
  trial_options.second_order_correction = improve.second_order_correction;
  while (out.trials < improve.iterations && Seconds(t0) < improve.time_limit) {
    if (!projected_fresh) {
      // Null space of the active rows of G: the goal rows and every
      // constraint piece with psi_i != 0 (inactive pieces are zero rows).
      PlanResidual(staged, options, lambda, /*root_penalty=*/true, &psi, &G, &correction);
      std::vector<int> active;
      for (int i = 0; i < G.rows(); ++i) {
        // (the last row is the rest row u(0) = 0 when the pattern has one:
        // an equality, always active)
        if (i < n || psi[i] != 0.0 || (correction.rest_at_ends && i == G.rows() - 1)) active.push_back(i);
      }
      Eigen::MatrixXd G_active(static_cast<int>(active.size()), G.cols());
      for (int i = 0; i < static_cast<int>(active.size()); ++i) G_active.row(i) = G.row(active[i]);
      const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(G_active);
      // P g = g - G_a^+ G_a g: the gradient's part that leaves psi
      // unchanged to first order.
      projected = gradient - cod.solve(G_active * gradient);
      projected_fresh = true;
    }
    const double norm = projected.norm();
    if (!(norm > 1e-12 * std::max(1.0, gradient.norm()))) break;  // stationary on psi = 0
    Eigen::VectorXd trial = lambda - (radius / norm) * projected;
    // psi at the trial point first (an evaluation, about a fifth of a
    // Newton iteration): a trial step whose curvature left more than
    // trial_residual is shortened to the quadratic model's radius before a
    // correction is spent on it.
    for (int cut = 0; cut < 3 && std::isfinite(improve.trial_residual); ++cut) {
      PlanResidual(staged, options, trial, /*root_penalty=*/true, &psi, nullptr, &correction);
      const double r = psi.norm();
      if (r <= improve.trial_residual) break;
      radius *= std::max(0.1, 0.9 * std::sqrt(improve.trial_residual / r));
      trial = lambda - (radius / norm) * projected;
      ++out.shortened;
    }
    ++out.trials;
    // The Newton correction back onto psi = 0 is the planner's own, and
    // converged means its exact check passed at the corrected point.
    const PlanResult corrected = Plan(problem, {correction}, trial, trial_options);
    for (const StageResult& st : corrected.stages) out.corrections += st.corrections;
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
        hold_pattern(out.plan);
        projected_fresh = false;
        radius *= 2.0;
        continue;
      }
    }
    radius *= 0.25;
  }
  out.wall_time_ms = 1e3 * Seconds(t0);
  out.trials_ms = out.wall_time_ms - out.cleanup_ms - out.merges_ms;
  out.plan.wall_time_ms = plan.wall_time_ms + out.wall_time_ms;
  return out;
}

}  // namespace cartrailer
