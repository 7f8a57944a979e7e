#pragma once
// The path-space Newton planner of paper section II (eqs. 1-11).
//
// Unknowns: the Fourier coefficients lambda (2M) of both inputs. Residual:
//   psi(lambda) = [ x_N(lambda) - x_goal ; z(lambda) ]            eq. (9)
// with z_i = gamma h sum_j g(c_i(x_j)), g(c) = (1 - exp(-r c))^2 for c > 0
// (eqs. 7-8), and the update lambda <- lambda - t G^+ psi (eq. 10), G the
// exact Jacobian of psi for the RK4-discretized path (eq. 11), G^+ its
// Moore-Penrose pseudo-inverse, t from a backtracking line search on
// ||psi||^2. Positions are normalized by the wheelbase inside (IV-B step 4).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/problem.h"

namespace cartrailer {

enum class PlanStatus {
  // The goal error is within goal_tolerance and every constraint (the true
  // limits, the clearance margin) holds at every node and half-way between.
  kConverged,
  // max_iterations Newton steps were taken without converging.
  kMaxIterations,
  // The line search found no step length >= min_step that lowered ||psi||^2.
  kStepTooSmall,
  // The Jacobian of the goal residual lost rank (no direction moves the
  // endpoint), or its pseudo-inverse step was not finite.
  kSingular,
  // ||psi|| fell by less than 10 % over the last stall_window iterations
  // (only when stall_window > 0): a start that leads nowhere, given up early.
  kStalled,
  // The time limit ran out before convergence.
  kTimeLimit,
};
std::string ToString(PlanStatus status);

// The metric of the Newton step's correction of the speed input.
enum class SpeedStep {
  // The paper's minimum-norm step G^+ psi (eq. 10).
  kMinimumNorm,
  // A step that keeps the speed's sign pattern to first order (NewtonStep):
  // for polishing a rough path whose direction changes are already right,
  // where the minimum-norm step closes a lateral goal gap by back-and-forth
  // wiggles (new direction changes).
  kSignPreserving,
};

// The shape of the exterior penalty of a violation c > 0 (eq. 8).
enum class PenaltyShape {
  // The paper's (1 - e^{-r c})^2: bounded, so that a deep violation does not
  // swamp the goal rows, but flat beyond r c ~ 3, where its gradient vanishes.
  kExponential,
  // (r c)^2: the same to first order at the boundary, growing without bound,
  // so that its gradient still points out of a deep penetration.
  kQuadratic,
};

struct PlannerOptions {
  // M of eq. (3): Fourier terms per input. Odd, >= 1. The paper's 51 (its
  // scenarios keep it) against 31 with 240 steps on 210 generated scenarios
  // of seven families: the same 210 converged, 281 -> 272 direction
  // changes, the median plan 30-50 % faster (a Newton iteration's cost goes
  // with N and the Jacobian's 2M columns; docs/planner.md, session 22).
  int num_terms = 31;
  // The inputs' basis (plan/fourier_basis.h). Default kCosine, the
  // half-range cosine series: the paper's periodic series ties u(0) to
  // u(1), and a maneuver whose first and last directions differ then
  // changes direction next to an end too (a run of a few hundredths of a
  // wheelbase the car stops for), or rests at both. On the 1400 generated
  // scenarios of seed 2026 (seven families): the same 1399 converged,
  // 3400 -> 3238 direction changes (docks 360 -> 294, parallel parks
  // 394 -> 364), docs/planner.md "The input basis". The paper's scenarios
  // set kFourier.
  InputBasis basis = InputBasis::kCosine;
  // N: RK4 steps on s in [0, 1]. >= 1. About eight per term, as the
  // paper's 400 for 51.
  int num_steps = 240;
  // Newton iterations per stage. >= 1.
  int max_iterations = 300;
  // Largest goal error accepted: each position component in wheelbases, each
  // angle in rad.
  double goal_tolerance = 1e-5;
  // r of eq. (8), per wheelbase (lengths) or per rad (angles). > 0.
  double penalty_sharpness = 10.0;
  PenaltyShape penalty_shape = PenaltyShape::kExponential;
  // gamma of eq. (7), per unit of the path variable. > 0.
  double penalty_weight = 1.0;
  // The planner aims this far inside the true limits (rad, and wheelbases),
  // so that its iterate meets the true ones exactly despite the penalty's
  // double root. >= 0.
  double tighten_angle = 0.25 * M_PI / 180.0;
  double tighten_length = 0.005;
  // When true the residual rows are sqrt(z_i) instead of z_i (same zero
  // set). g of eq. (8) is quadratic at the boundary, so Newton on z_i only
  // halves a violation per step; on sqrt(z_i) it removes a linear violation
  // in one step (../docs/planner.md).
  // They switch to sqrt(z_i) once the goal error and the largest true
  // violation are both below `polish_threshold` (normalized); far from a
  // solution the paper's z_i steers better.
  bool root_penalty = true;
  double polish_threshold = 0.02;
  // Each constraint's sum of eq. (7) is split over this many consecutive
  // pieces of the path, one residual row each, so that the Newton step sees
  // where along the path a violation sits. Reduced automatically so that the
  // rows never outnumber the coefficients. >= 1; 1 is the paper's form.
  int penalty_segments = 16;
  // Goal homotopy: each Newton step aims at an endpoint at most this far
  // (norm of the normalized goal residual) from the current one, so that
  // the path deforms gradually and the penalties engage on the way instead
  // of one long step through the obstacles. > 0; infinity is the paper's.
  double max_goal_step = 0.5;
  // Add to each geometric row's margin how far the footprint's corners move
  // in half a step, so the path is clear between nodes too. The corner speed
  // per unit car speed is frozen within a Newton step (its gradient is taken
  // through the speed input only).
  bool sweep_allowance = true;
  // Smallest line-search step length. (0, 1].
  double min_step = 1e-6;
  // Give up with kStalled when the best ||psi|| of a stage fell by less than
  // 10 % over this many iterations. 0 = never (the paper's behaviour).
  int stall_window = 0;
  // Wall-clock bound on Plan in seconds (kTimeLimit when reached), checked
  // before every iteration and every cut of the line search: Plan overruns
  // it by at most an evaluation with its Jacobian and one without. 0 = none.
  double time_limit = 0.0;
  // G by the adjoint (reverse) pass over the RK4 stages
  // (PathIntegrator::Adjoint), whose cost grows with the rows that depend
  // on the states (the goal rows and the active penalty pieces, 5-25 on
  // generated scenarios) instead of with the 2M coefficients, wherever the
  // last evaluation had at most 2M / 4 such rows, and by the forward
  // sensitivities (IntegrateWithSensitivity) otherwise; false: always by
  // the forward ones. Both are the exact Jacobian of the discretized map
  // and agree to round-off.
  bool reverse_jacobian = true;
  // After a full step, the next full step's trial keeps the adjoint pass's
  // forward half and, when accepted, completes its Jacobian from it instead
  // of evaluating the accepted point again: the same iterates to the last
  // bit, one integration fewer per such iteration. false: evaluate again
  // (the test of that claim).
  bool keep_trial_jacobian = true;
  // The Newton step's metric on the speed coefficients (NewtonStep below).
  SpeedStep speed_step = SpeedStep::kMinimumNorm;
  // kSignPreserving: the weight b of the additive part, in (0, inf).
  double sign_preserving_blend = 0.3;
  // When the full Newton step fails the line search's test, a
  // second-order correction is tried before the step is cut: the step's
  // equations solved once more with the same Jacobian for the residual at
  // the full step (Nocedal & Wright, Numerical Optimization, 18.3), i.e.
  // lambda - delta - G^+ psi(lambda - delta), kept when it passes the
  // same test. Where the linear rows of a direction pattern (PlanStage)
  // are met by the full step and the goal rows, nonlinear, are not, the
  // cut steps (1/8-1/16 of the step) gain a few per cent an iteration and
  // the correction stalls. Costs one evaluation and one solve, and only
  // when the full step failed. false: the paper's line search.
  bool second_order_correction = false;
  // Checks every field; throws Error naming it.
  void Validate() const;
};

// The Newton step delta of eq. (10) for the active rows `G` and their
// target (lambda - delta is the next iterate before the line search).
// kMinimumNorm: delta = G^+ target, the paper's. kSignPreserving: the
// same equations solved with the speed correction written as
// du(s) = P[(u(s) / max|u|) a(s)] + b c(s), u the current speed input (max
// over a grid of 4M points), a and c Fourier series of the basis, P the
// projection onto it, and the least norm of (a, c, the steering correction)
// taken instead of that of delta: where u is small (a cusp, a slow
// stretch) the correction is small too, so that a step keeps the speed's
// sign pattern (the direction changes of a rough path) to first order and
// up to the truncation P (at M = 51 the correction at the speed's zeros is
// under 1 % of its largest in the test, 19 % with the minimum-norm step);
// b c moves a cusp at a cost. Both satisfy G delta = target when G has full
// row rank. Throws Error when the sizes do not match.
Eigen::VectorXd NewtonStep(const Eigen::MatrixXd& G, const Eigen::VectorXd& target, const Eigen::VectorXd& lambda,
                           const PlannerOptions& options);

// One stage of a staged plan (the paper's docking plans first without the
// dock, then with it), warm-started from the stage before.
struct PlanStage {
  std::string name = "main";
  // obstacle_mask[i] false leaves obstacle i out of this stage. Empty = all.
  std::vector<bool> obstacle_mask;
  // Overrides PlannerOptions::max_iterations when > 0.
  int max_iterations = 0;
  // Overrides PlanProblem::clearance_margin when >= 0 (continuation: a
  // smaller margin first, then the full one). Length unit.
  double clearance_margin = -1.0;
  // Overrides PlanProblem::steer_limit when > 0 (continuation over the
  // steering limit: a wide limit first, tightened stage by stage). rad.
  double steer_limit = -1.0;
  // A direction pattern (the improvement's clean-up of direction changes,
  // plan/improve.h). Empty = none. Otherwise one entry per node
  // (PlannerOptions::num_steps + 1): +1 or -1, the sign the car's speed
  // input must have at that node, 0 where it is free. The stage adds one
  // hinge row per piece of ~num_steps / num_terms nodes, its worst
  // (aim - sign * speed) as travel per step (wheelbases), aiming at
  // sign * speed >= direction_floor times the
  // largest |speed| of the stage's first iterate, and a node of the wrong
  // sign is a violation: the stage converges only with the pattern held.
  std::vector<signed char> direction;
  // The aim above, a fraction of the largest |speed|. [0, 1).
  double direction_floor = 2e-3;
  // With a direction pattern: the speed input is also held at zero at
  // s = 0 (= s = 1, the series is periodic), one linear row, so that a path
  // whose first and last directions differ needs no sign change next to an
  // end (a periodic speed with u(0) = u(1) != 0 has one there). The aim
  // then ramps up from zero over the first and last 2 % of the nodes.
  bool rest_at_ends = false;
};

struct IterationRecord {
  double residual_norm = 0;  // ||psi|| before the step
  double goal_error = 0;     // ||x_N - x_goal|| (normalized)
  double violation = 0;      // largest true-constraint violation at the nodes (normalized)
  double step = 0;           // accepted line-search step length (0 on the last record)
};

struct StageResult {
  std::string name;
  PlanStatus status = PlanStatus::kMaxIterations;
  int iterations = 0;
  // Iterations whose step was the second-order correction's
  // (PlannerOptions::second_order_correction).
  int corrections = 0;
  double wall_time_ms = 0;
  std::vector<IterationRecord> history;
};

// One start tried by the automatic planner (plan/auto_plan.h).
struct PlanAttempt {
  std::string kind;    // e.g. "given", "at_goal", "direct", "front_end", "front_end_reversed", "forward_backward_forward"
  PlanStatus status = PlanStatus::kMaxIterations;
  int iterations = 0;
  double wall_time_ms = 0;
  std::string detail;  // what the start was (front-end figures, amplitudes)
  // A front-end start's search: "found" (its rough path was polished; the
  // status is the polish's), or why there was nothing to polish:
  // "no_path", "expansion_limit", "time_limit" (FrontEndStatus), "skipped"
  // (the same search with a smaller budget had found its path). Empty for
  // the other starts.
  std::string search;
};

// The global front end's figures (plan/front_end.h), summed over its runs.
struct FrontEndReport {
  int runs = 0;             // searches run (each direction and resolution)
  int found = 0;            // searches that found a path
  int nodes_expanded = 0;
  double wall_time_ms = 0;
  std::string last_status;  // status of the last search ("" when none ran)
};

// Which end a plan's path is integrated from. The inputs are the same
// functions of s either way; a path that backs trailers a long way is
// unstable integrated from the start (a hitch-angle error of 1e-7 grows to
// a jackknife along it), and stable integrated from the goal, where the same
// motion runs forward in the reversed problem (docs/planner.md).
enum class PathOrigin {
  // nodes.col(0) is the start; nodes.col(N) is within goal_tolerance of the goal.
  kStart,
  // nodes.col(N) is the goal (to the round-off of the frame centred on the
  // start, as every plan is integrated); nodes.col(0) is within
  // goal_tolerance of the start.
  kGoal,
};
std::string ToString(PathOrigin origin);  // "start", "goal"

struct PlanResult {
  // Converged only if the last stage converged.
  PlanStatus status = PlanStatus::kMaxIterations;
  // The best iterate found (lowest ||psi|| of the last stage): the solution
  // when converged. Normalized coefficients (speed in wheelbases per unit s).
  Eigen::VectorXd coefficients;
  // States at the N+1 nodes (columns), in the problem's units.
  Eigen::MatrixXd nodes;
  // States half-way between consecutive nodes (N columns), problem units.
  Eigen::MatrixXd midpoints;
  // Inputs at the nodes: speed = dx/ds (length unit), steer_rate = dsteer/ds.
  Eigen::MatrixXd inputs;
  int iterations = 0;
  double wall_time_ms = 0;
  // The end the nodes are integrated from (kGoal: the goal errors below are
  // measured at the start, the end the integration arrives at).
  PathOrigin origin = PathOrigin::kStart;
  // The basis the coefficients are in (PlannerOptions::basis of the plan).
  InputBasis basis = InputBasis::kCosine;
  // Final figures of the best iterate, in the problem's units.
  double goal_error_position = 0;  // |endpoint - goal| of (x, y)
  double goal_error_angle = 0;     // largest |angle error| (rad)
  std::vector<StageResult> stages;
  // Filled by the automatic planner (plan/auto_plan.h): every start tried,
  // the front end's figures, and when not converged why, in a sentence.
  std::vector<PlanAttempt> attempts;
  FrontEndReport front_end;
  std::string message;
};

// Plans a path from problem.start to problem.goal. Throws Error for bad input
// (wrong sizes, a start or goal that violates a limit); a plan that does not
// converge returns its best iterate with a status saying why.
PlanResult Plan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                const Eigen::VectorXd& initial_coefficients, const PlannerOptions& options);

// Direction changes of the car along a plan: sign changes of the node
// speeds, ignoring speeds below 1e-9 of the largest.
int CountCusps(const PlanResult& result);

// Recomputes result->nodes, midpoints, inputs and the goal errors from
// result->coefficients (num_terms, basis and num_steps of `options`; sets
// result->basis to it), integrating from the end that result->origin names.
void FillPath(const PlanProblem& problem, const PlannerOptions& options, PlanResult* result);

// The integration's own error along a filled path (FillPath's nodes):
// each of its N RK4 steps against two half steps from the same node with
// the same inputs (by Richardson, within 7 % of that step's error), summed
// over the steps in the direction the path was integrated. `position`:
// the rear axle's, in problem units; `angle`: the largest sum of one angle
// (steering or a heading), rad. It is how far the nodes are from a motion
// of the vehicle under these inputs, with the errors added but not grown
// by the dynamics. The whole path integrated again with twice the steps
// differs by much more where the dynamics are unstable (trailers in
// reverse: a deviation grows about e-fold per trailer length driven), as a
// real vehicle does open loop; a tracker's feedback holds it to the nodes.
struct IntegrationErrorEstimate {
  double position = 0.0;
  double angle = 0.0;
};
IntegrationErrorEstimate LocalIntegrationError(const PlanProblem& problem, const PlannerOptions& options,
                                               const PlanResult& result);

// Coefficients of the reversed path: u'(s) = -u(1 - s) for both inputs, in
// `basis` (exact: each basis function is even or odd about s = 1/2).
Eigen::VectorXd ReverseCoefficients(const Eigen::VectorXd& lambda, InputBasis basis);

// The same plan seen from the other end: `r` is a plan of the problem with
// start and goal swapped; the result is the plan of the problem itself with
// the same path (coefficients reversed, nodes, midpoints and inputs in the
// other order, inputs negated) and the other origin. An involution, exact
// to the last bit. Everything else (status, stages, attempts) is kept.
PlanResult ReversedPlan(const PlanResult& r);

// The residual psi (eq. 9) and its Jacobian G (eq. 11) of one stage at
// `lambda`, on a problem already normalized by the wheelbase: for tests and
// derivative checks. `root_penalty` selects the sqrt(z_i) rows. `stage`,
// when not null, adds its direction pattern's rows (its obstacle mask and
// overrides are not applied here: `normalized` is the stage's problem);
// the pattern's aim is taken relative to `lambda`. `G` may be null: psi
// alone, by one integration without the sensitivities.
void PlanResidual(const PlanProblem& normalized, const PlannerOptions& options,
                  const Eigen::VectorXd& lambda, bool root_penalty, Eigen::VectorXd* psi,
                  Eigen::MatrixXd* G, const PlanStage* stage = nullptr);

// Named initial guesses (normalized coefficients). shape is
// "forward_backward_forward" (u_speed = a cos 2 pi s), "sinusoidal"
// (u_speed = a sin 2 pi s, u_steer_rate = b cos 2 pi s) or "zero".
// `speed_amplitude` a in wheelbases per unit s, `steer_amplitude` b in rad.
// In `basis`: the Fourier series holds these exactly; the cosine series
// holds them projected onto its M terms (the orthogonal projection: sin 2 pi s
// is not a finite sum of cos(pi k s)).
Eigen::VectorXd InitialGuess(const std::string& shape, int num_terms, double speed_amplitude,
                             double steer_amplitude, InputBasis basis);

}  // namespace cartrailer
