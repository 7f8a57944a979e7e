#pragma once
// Path improvement after feasibility (issue 9, part 2). Once the Newton
// planner has converged (psi = 0, eq. 9), the coefficients still have
// freedom: 2M unknowns against n goal rows plus the active constraint rows.
// ImprovePlan spends it on a cost J(lambda): a gradient step projected onto
// the null space of the active rows of G (eq. 11), then a Newton correction
// back onto psi = 0 by the planner itself (Plan() from the trial point on the
// last stage), accepting a trial only when the planner converges there (its
// exact check at every node and half-way point), J went down and the path
// has no more direction changes than the plan the trials start from; each
// correction holds the current plan's direction pattern (every run kept,
// the step projected with the pattern's rows). Before the trials, a
// clean-up of direction changes (ImproveOptions::min_run): the plan
// corrected by the planner to its direction pattern with the short runs
// merged (MergeShortRuns, PlanStage::direction), accepted when it converges
// with fewer direction changes and J at most cusp_weight per change removed
// above the input's; then merges of single short runs the same way
// (ImproveOptions::merge_run). The last accepted iterate is kept (each
// accepted trial lowers J; an accepted clean-up or merge has fewer
// direction changes); the input plan is returned unchanged when nothing is
// accepted. Derivation:
// ../docs/planner.md, "Improvement" and "Clean-up of direction changes".
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/planner.h"

namespace cartrailer {

enum class PlanObjective {
  kNone,             // no improvement
  kLength,           // J = int sqrt(u_speed^2 + eps^2) ds: the car's path length
  kTime,             // J = int sqrt((u_speed / v)^2 + (u_steer / w)^2 + eps^2) ds
  kCuspsAndLength,   // kLength + cusp_weight * (smooth count of direction changes)
};

// "none", "length", "time", "cusps_and_length" (the scenario's spelling).
std::string ToString(PlanObjective objective);

struct ImproveOptions {
  PlanObjective objective = PlanObjective::kLength;
  // Trial steps (each a projected gradient step and a Newton correction).
  // >= 0. Default 4: the count, not the clock, bounds the improvement, so
  // the same scenario gives the same path on a loaded machine.
  int iterations = 4;
  // Wall-time safety bound of the improvement, s. > 0. Default 2.
  double time_limit = 2.0;
  // Newton iterations of each correction back onto psi = 0. >= 1.
  int correction_iterations = 6;
  // The ||psi|| (normalized, the root rows) a trial point should keep for
  // its correction: the projected step keeps psi = 0 to first order, so
  // psi there is the step's curvature, ~ radius^2; above this the radius
  // is cut to the quadratic model's estimate (by at most 10x a cut, at most
  // 3 cuts, one evaluation of psi each) and the correction then runs from
  // the last cut's point. On 60 generated plans, 52 % of the corrections
  // from above 1e-2 failed (after 6 iterations each) against 7 % below.
  // > 0; infinity: no test.
  double trial_residual = 1e-2;
  // kTime: the speed and steering-rate limits the time is measured against
  // (m/s, rad/s), > 0. Defaults: the CATmobile's 6 in/s and 30 deg/s.
  double max_speed = 6.0 * 0.0254;
  double max_steer_rate = 30.0 * M_PI / 180.0;
  // kCuspsAndLength: cost of one direction change, in wheelbases of path
  // length. >= 0. Default 2.
  double cusp_weight = 2.0;
  // Clean-up of direction changes, before the gradient trials: the runs of
  // one direction shorter than this (wheelbases of travel) are merged into
  // their neighbours (MergeShortRuns) and the planner corrects the plan to
  // that pattern (PlanStage::direction). >= 0; 0 turns it off.
  double min_run = 0.05;
  // Newton iterations of that correction. >= 1.
  int cleanup_iterations = 8;
  // Then the runs shorter than this (wheelbases of travel) are merged one
  // at a time, the shortest first, each corrected from the plan with its
  // speed clipped to the new pattern (ClipSpeedToPattern) and accepted
  // like the clean-up; a refused run is tried again only after a merge is
  // accepted, and three refusals in a row end the merges. >= 0; 0 turns
  // them off. Default 1: on 300 generated plans (seed 7) the direction
  // changes fell from 734 to 535 (path length -0.3 %); 5 of the 126 runs
  // of 0.2-1 wheelbases tried were merged, among them the paper double
  // trailer's (3 direction changes -> 2).
  double merge_run = 1.0;
  // At most this many merges tried. >= 0.
  int merge_tries = 6;
  // Newton iterations of each merge's correction. >= 1.
  int merge_iterations = 12;
  // A merge whose start (the plan with its speed clipped to the new
  // pattern) has a residual (goal and constraint rows, normalized, as the
  // planner's first iteration sees it) above this is refused without its
  // correction, and counted as a refusal: a run whose removal moves the
  // goal by a wheelbase or more is hardly ever merged. On 600 generated
  // plans (seed 2026, the first 100 of six families): 1 of 101 such tries
  // was accepted, and they took 1.1 of the merges' 5.0 s (between 0.5 and
  // 1, 7 of 91 in 1.0 s; under 0.3, 135 of 316). > 0; infinity: every
  // merge is corrected.
  double merge_start_residual = 1.0;
  // The clean-up's, the merges' and the trials' corrections take the
  // line search's second-order correction
  // (PlannerOptions::second_order_correction).
  bool second_order_correction = true;
  void Validate() const;
};

// The cost on normalized coefficients (speed in wheelbases per unit s) and
// its gradient (may be null). `wheelbase` (m) converts max_speed for kTime;
// `cusp_scale` is the speed (wheelbases per unit s) below which the smooth
// cusp count's tanh(u / cusp_scale) switches sign, > 0.
double PlanCost(const ImproveOptions& options, const FourierBasis& basis, double wheelbase,
                double cusp_scale, const Eigen::VectorXd& lambda, Eigen::VectorXd* gradient);

enum class ImproveStatus {
  kImproved,       // at least one trial, clean-up or merge was accepted
  kNoImprovement,  // no trial lowered the cost with the plan converged
  kSkipped,        // objective none, or the input plan had not converged
};
std::string ToString(ImproveStatus status);

struct ImproveResult {
  ImproveStatus status = ImproveStatus::kSkipped;
  // The best converged plan (the input plan when nothing was accepted).
  PlanResult plan;
  // Cost of the input plan, then of each accepted iterate: first the
  // clean-up's and the merges' (objective.size() - 1 - accepted of them;
  // each may be higher than the one before, by at most cusp_weight per
  // direction change it removed), then the trials' (each lower than the
  // one before).
  std::vector<double> objective;
  int trials = 0;    // trial steps taken
  int accepted = 0;  // of which accepted
  // Times a trial step was shortened before its correction
  // (ImproveOptions::trial_residual), at most 3 per trial.
  int shortened = 0;
  // The clean-up of direction changes and the merges: the plan's count
  // before and after (equal when none was accepted), and whether one was.
  int cusps_before = 0;
  int cusps_after = 0;
  bool cleaned = false;
  // The merges of single short runs (ImproveOptions::merge_run): tried
  // and accepted (each accepted one is also counted in `cleaned`).
  int merges_tried = 0;
  int merges_accepted = 0;
  // Of the tried: refused for their start's residual
  // (ImproveOptions::merge_start_residual), without a correction.
  int merges_screened = 0;
  // Newton iterations of the clean-up's, the merges' and the trials'
  // corrections whose step was the second-order correction's
  // (ImproveOptions::second_order_correction).
  int corrections = 0;
  double wall_time_ms = 0;
  // Of wall_time_ms: the clean-up, the merges and the gradient trials.
  double cleanup_ms = 0;
  double merges_ms = 0;
  double trials_ms = 0;
};

// The direction pattern of a speed profile `speed` (one value per node,
// s = k / N, N = speed.size() - 1) with its short runs merged: the runs of
// one sign (|speed| <= 1e-9 of the largest counts as the run it is in) whose
// travel (the integral of |speed| over s, by the nodes' rectangle rule) is
// below `min_travel` are merged, the shortest first, into their
// neighbours: an inner one joins the two around it (two direction changes
// fewer), an end one the next (one fewer). Returns +1/-1 per node, with 0
// within `window` nodes of each direction change kept (where it may move)
// and, when `rest_at_ends` is not null and the first and last directions
// differ, at nodes 0 and N with *rest_at_ends = true (PlanStage). Also
// sets *changes (when not null) to the direction changes kept. Throws Error
// when speed has fewer than 2 values, min_travel < 0 or window < 0.
std::vector<signed char> MergeShortRuns(const Eigen::VectorXd& speed, double min_travel, int window,
                                        bool* rest_at_ends, int* changes);

// The travel of each run of one sign of `speed` (as MergeShortRuns counts
// them), in the path's order.
std::vector<double> RunTravels(const Eigen::VectorXd& speed);

// The direction pattern of `speed` with run `index` (RunTravels' order)
// merged alone into its neighbours, as MergeShortRuns merges one.
std::vector<signed char> MergeRun(const Eigen::VectorXd& speed, int index, int window, bool* rest_at_ends,
                                  int* changes);

// The coefficients `lambda` with the speed's nodes (s = k / N, N =
// pattern.size() - 1) that have the wrong sign for `pattern` moved to
// zero, by the least-squares change of the speed's coefficients (the
// steering rate's are kept): a start for a correction to a pattern with
// a run merged. Throws Error for sizes that do not match.
Eigen::VectorXd ClipSpeedToPattern(const FourierBasis& basis, const Eigen::VectorXd& lambda,
                                   const std::vector<signed char>& pattern);

// `plan` is Plan(problem, stages, ..., options)'s result. Throws Error for
// bad options.
ImproveResult ImprovePlan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                          const PlannerOptions& options, const PlanResult& plan,
                          const ImproveOptions& improve);

}  // namespace cartrailer
