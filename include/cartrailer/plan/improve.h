#pragma once
// Path improvement after feasibility (issue 9, part 2). Once the Newton
// planner has converged (psi = 0, eq. 9), the coefficients still have
// freedom: 2M unknowns against n goal rows plus the active constraint rows.
// ImprovePlan spends it on a cost J(lambda): a gradient step projected onto
// the null space of the active rows of G (eq. 11), then a Newton correction
// back onto psi = 0 by the planner itself (Plan() from the trial point on the
// last stage), accepting a trial only when the planner converges there (its
// exact check at every node and half-way point), J went down and the path
// has no more direction changes than the input plan. The best
// accepted iterate is kept; the input plan is returned unchanged when no
// trial is accepted. Derivation: ../docs/planner.md, "Improvement".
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
  // kTime: the speed and steering-rate limits the time is measured against
  // (m/s, rad/s), > 0. Defaults: the CATmobile's 6 in/s and 30 deg/s.
  double max_speed = 6.0 * 0.0254;
  double max_steer_rate = 30.0 * M_PI / 180.0;
  // kCuspsAndLength: cost of one direction change, in wheelbases of path
  // length. >= 0. Default 2.
  double cusp_weight = 2.0;
  void Validate() const;
};

// The cost on normalized coefficients (speed in wheelbases per unit s) and
// its gradient (may be null). `wheelbase` (m) converts max_speed for kTime;
// `cusp_scale` is the speed (wheelbases per unit s) below which the smooth
// cusp count's tanh(u / cusp_scale) switches sign, > 0.
double PlanCost(const ImproveOptions& options, const FourierBasis& basis, double wheelbase,
                double cusp_scale, const Eigen::VectorXd& lambda, Eigen::VectorXd* gradient);

enum class ImproveStatus {
  kImproved,       // at least one trial was accepted
  kNoImprovement,  // no trial lowered the cost with the plan converged
  kSkipped,        // objective none, or the input plan had not converged
};
std::string ToString(ImproveStatus status);

struct ImproveResult {
  ImproveStatus status = ImproveStatus::kSkipped;
  // The best converged plan (the input plan when nothing was accepted).
  PlanResult plan;
  // Cost of the input plan, then of each accepted iterate.
  std::vector<double> objective;
  int trials = 0;    // trial steps taken
  int accepted = 0;  // of which accepted
  double wall_time_ms = 0;
};

// `plan` is Plan(problem, stages, ..., options)'s result. Throws Error for
// bad options.
ImproveResult ImprovePlan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                          const PlannerOptions& options, const PlanResult& plan,
                          const ImproveOptions& improve);

}  // namespace cartrailer
