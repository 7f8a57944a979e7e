#include "cartrailer/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"
#include "cartrailer/plan/constraints.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/path_check.h"
#include "cartrailer/plan/path_integrator.h"

namespace cartrailer {

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kConverged: return "converged";
    case PlanStatus::kMaxIterations: return "max_iterations";
    case PlanStatus::kStepTooSmall: return "step_too_small";
    case PlanStatus::kSingular: return "singular";
    case PlanStatus::kStalled: return "stalled";
    case PlanStatus::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

void PlannerOptions::Validate() const {
  FourierBasis check(num_terms, basis);
  auto bad = [](const std::string& field, double v, const std::string& want) {
    std::ostringstream m;
    m << "planner." << field << " = " << v << " " << want;
    throw Error(m.str());
  };
  if (num_steps < 1) bad("steps", num_steps, "must be >= 1; try 240");
  if (max_iterations < 1) bad("max_iterations", max_iterations, "must be >= 1; try 300");
  if (!(goal_tolerance > 0) || !std::isfinite(goal_tolerance)) bad("goal_tolerance", goal_tolerance, "must be > 0");
  if (!(penalty_sharpness > 0) || !std::isfinite(penalty_sharpness)) bad("penalty_sharpness", penalty_sharpness, "must be > 0; try 10");
  if (!(penalty_weight > 0) || !std::isfinite(penalty_weight)) bad("penalty_weight", penalty_weight, "must be > 0; try 1");
  if (!(tighten_angle >= 0) || !std::isfinite(tighten_angle)) bad("tighten_angle", tighten_angle, "must be >= 0");
  if (!(tighten_length >= 0) || !std::isfinite(tighten_length)) bad("tighten_length", tighten_length, "must be >= 0");
  if (!(max_goal_step > 0)) bad("max_goal_step", max_goal_step, "must be > 0; try 0.5");
  if (penalty_segments < 1) bad("penalty_segments", penalty_segments, "must be >= 1; try 8");
  if (!(polish_threshold >= 0)) bad("polish_threshold", polish_threshold, "must be >= 0");
  if (!(min_step > 0 && min_step <= 1)) bad("min_step", min_step, "must be in (0, 1]");
  if (stall_window < 0) bad("stall_window", stall_window, "must be >= 0 (0 = never)");
  if (!(time_limit >= 0) || !std::isfinite(time_limit)) bad("time_limit", time_limit, "must be >= 0 seconds (0 = none)");
  if (!(sign_preserving_blend > 0) || !std::isfinite(sign_preserving_blend)) {
    bad("sign_preserving_blend", sign_preserving_blend, "must be a finite number > 0; try 0.3");
  }
}

Eigen::VectorXd NewtonStep(const Eigen::MatrixXd& G, const Eigen::VectorXd& target, const Eigen::VectorXd& lambda,
                           const PlannerOptions& options) {
  const int M = options.num_terms;
  Require(G.cols() == 2 * M && lambda.size() == 2 * M && target.size() == G.rows(),
          "NewtonStep: G must have 2 num_terms columns, lambda 2 num_terms entries and target one per row of G");
  if (options.speed_step == SpeedStep::kMinimumNorm) {
    return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(G).solve(target);
  }
  // T maps the coefficients of a(s) to those of (u / max|u|) a: the
  // projection onto the basis of the product, by the uniform-grid
  // quadrature with 4M points (exact for the product's frequencies: below
  // 3M/2 periods in the Fourier basis, below 2M half periods in the cosine
  // one; and the basis' discrete orthogonality).
  const FourierBasis basis(M, options.basis);
  const int Q = 4 * M;
  Eigen::MatrixXd Phi(M, Q);
  for (int q = 0; q < Q; ++q) basis.Evaluate((q + 0.5) / Q, Phi.col(q));
  Eigen::VectorXd u = Phi.transpose() * lambda.head(M);
  u /= std::max(1e-300, u.cwiseAbs().maxCoeff());
  const Eigen::VectorXd norms = Phi.rowwise().squaredNorm();
  const Eigen::MatrixXd T = norms.cwiseInverse().asDiagonal() * (Phi * u.asDiagonal() * Phi.transpose());
  const double b = options.sign_preserving_blend;
  // delta = S z with S = [T, b I, 0; 0, 0, I] and the least ||z||: the
  // least delta^T (S S^T)^-1 delta (S has full row rank, b > 0), i.e.
  // delta = L (G L)^+ target with L L^T = S S^T, whose speed block is the
  // Cholesky factor of T T^T + b^2 I: a decomposition of G's size, as for
  // the minimum-norm step.
  Eigen::MatrixXd H = T * T.transpose();
  H.diagonal().array() += b * b;
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  Require(llt.info() == Eigen::Success, "NewtonStep: the sign-preserving metric is not positive definite");
  const Eigen::MatrixXd L = llt.matrixL();
  Eigen::MatrixXd GL(G.rows(), 2 * M);
  GL.leftCols(M) = G.leftCols(M) * L;
  GL.rightCols(M) = G.rightCols(M);
  const Eigen::VectorXd w = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(GL).solve(target);
  Eigen::VectorXd delta(2 * M);
  delta.head(M) = L * w.head(M);
  delta.tail(M) = w.tail(M);
  return delta;
}

Eigen::VectorXd InitialGuess(const std::string& shape, int num_terms, double speed_amplitude,
                             double steer_amplitude, InputBasis kind) {
  FourierBasis basis(num_terms, kind);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * num_terms);
  if (shape == "zero") return lambda;
  Require(num_terms >= 3, "planner.initial_guess '" + shape + "' needs fourier_terms >= 3");
  const bool fbf = shape == "forward_backward_forward";
  if (!fbf && shape != "sinusoidal") {
    throw Error("planner.initial_guess: unknown shape '" + shape +
                "'; use forward_backward_forward, sinusoidal, zero or a coefficients file");
  }
  if (kind == InputBasis::kFourier) {
    if (fbf) {
      lambda[1] = speed_amplitude;  // cos 2 pi s: forward, backward, forward
      lambda[num_terms + 2] = steer_amplitude;
    } else {
      lambda[2] = speed_amplitude;  // sin 2 pi s: forward, then backward
      lambda[num_terms + 1] = steer_amplitude;
    }
    return lambda;
  }
  // The same functions projected onto the basis.
  return basis.Project([&](double s) {
    const double c = std::cos(2 * M_PI * s), sn = std::sin(2 * M_PI * s);
    return Eigen::Vector2d((fbf ? c : sn) * speed_amplitude, (fbf ? sn : c) * steer_amplitude);
  });
}

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void ValidateDirection(const PlanStage& stage, int num_steps) {
  const int N = num_steps;
  Require(stage.direction.empty() || static_cast<int>(stage.direction.size()) == N + 1,
          "stage " + stage.name + ": direction has " + std::to_string(stage.direction.size()) +
              " entries; give one per node (num_steps + 1 = " + std::to_string(N + 1) + ") or none");
  for (signed char d : stage.direction) {
    Require(d == -1 || d == 0 || d == 1, "stage " + stage.name + ": direction entries must be -1, 0 or +1");
  }
  Require(stage.direction_floor >= 0 && stage.direction_floor < 1,
          "stage " + stage.name + ": direction_floor must be in [0, 1); try 0.002");
}

// One stage's residual psi (eq. 9) and its Jacobian G (eq. 11) on the
// normalized problem (whose obstacles are those of the stage).
class StageSolver {
 public:
  // Throws Error when the stage's direction pattern does not fit.
  StageSolver(const PlanProblem& problem, const PlannerOptions& options, const PlanStage& stage,
              const Eigen::VectorXd& lambda0)
      : problem_((ValidateDirection(stage, options.num_steps), problem)),
        options_(options),
        basis_(options.num_terms, options.basis),
        tight_(problem, options.tighten_angle, options.tighten_length),
        integrator_(problem.vehicle, basis_, options.num_steps),
        direction_(stage.direction) {
    n_ = problem.vehicle.state_dim();
    p_ = tight_.size();
    d_ = direction_.empty() ? 0 : 1;
    direction_piece_ = std::max(1, (options.num_steps + options.num_terms - 1) / options.num_terms);
    direction_pieces_ = options.num_steps / direction_piece_ + 1;
    rest_ = d_ > 0 && stage.rest_at_ends;
    if (d_ > 0) {
      double top = 0;
      for (int k = 0; k <= options.num_steps; ++k) {
        top = std::max(top, std::abs(integrator_.InputAtNode(lambda0, k)[InputIndex::kSpeed]));
      }
      speed_scale_ = top;
      floor_ = stage.direction_floor * top;
    }
    // Rows <= 0 add nothing to psi or G: far obstacles are screened out.
    tight_.set_screening(true);
    segments_ = 1;
    if (p_ > 0) {
      segments_ = std::clamp((2 * options.num_terms - n_) / p_, 1, options.penalty_segments);
    }
    weight_ = options.penalty_weight / options.num_steps;
    for (int i = 0; i < p_; ++i) {
      const ConstraintKind kind = tight_.rows()[i].kind;
      if (kind == ConstraintKind::kSteer) steer_row_ = i;
      const bool angle = kind == ConstraintKind::kSteer || kind == ConstraintKind::kJackknife;
      tightening_.push_back(angle ? options.tighten_angle : options.tighten_length);
      geometric_.push_back(!angle);
    }
    geometry_ = problem.room.has_value() || !problem.obstacles.empty();
    sweep_on_ = geometry_ && options.sweep_allowance;
    sweep_.setZero(problem.vehicle.num_bodies());
  }

  int rows() const { return n_ + p_ * segments_ + d_ * direction_pieces_ + (rest_ ? 1 : 0); }
  int goal_rows() const { return n_; }
  // The linear row u_speed(0) = 0 (PlanStage::rest_at_ends), -1 if none: an
  // equality, always in the Newton step like the goal rows.
  int rest_row() const { return rest_ ? rows() - 1 : -1; }

  // psi, and G when not null. Also the largest true violation at the nodes.
  void Evaluate(const Eigen::VectorXd& lambda, Eigen::VectorXd* psi, Eigen::MatrixXd* G,
                double* violation) {
    if (EvaluateDeferred(lambda, psi, G, violation, false) == Jacobian::kPending) FinishJacobian(psi, G);
  }

  enum class Jacobian { kComplete, kPending, kStale };
  // As Evaluate, but when G is not null and taken by the adjoint pass, the
  // pass itself (about a third of an evaluation with G) is left to
  // FinishJacobian (kPending), which completes G with the same numbers
  // Evaluate gives: for a line-search trial, whose Jacobian is needed only
  // if the trial is accepted. psi is complete either way. For a `trial`,
  // kStale when an evaluation with G at this point, choosing by its own
  // rows, would take the forward sensitivities instead: evaluate again
  // then, so the iterates stay those of evaluating every accepted point
  // afresh, to the last bit. Another evaluation in between discards a
  // pending pass.
  Jacobian EvaluateDeferred(const Eigen::VectorXd& lambda, Eigen::VectorXd* psi, Eigen::MatrixXd* G,
                            double* violation, bool trial) {
    psi->setZero(rows());
    if (G) G->setZero(rows(), integrator_.num_coefficients());
    nodes_lambda_.resize(0);  // (set again once nodes_ holds this lambda's nodes)
    pending_ = false;
    double worst = -1e300;
    const int M = basis_.num_terms();
    const double half_step = 0.5 / integrator_.num_steps();
    // A row's gradient through the state at node k, w = d row / d x_k:
    // G's row gains w S_k, by the forward sensitivities (S) or, recorded as
    // a seed, by the adjoint pass after the integration.
    const bool grad = G != nullptr;
    auto through_state = [&](int row, const auto& w, int k, const SensitivityMatrix* S) {
      if (S) {
        G->row(row).noalias() += w * *S;
      } else {
        seeds_.Add(k, row, w);
      }
    };
    auto node = [&](int k, const Eigen::VectorXd& x, const SensitivityMatrix* S) {
      // Sweep allowance: how far any footprint corner moves in half a step,
      // |u_speed(s_k)| h/2 rho(x_k) (rho: largest corner speed per unit car
      // speed), added to the geometric rows' margin so that the path stays
      // clear between nodes too. Its gradient is taken through u_speed only.
      const double u_speed = integrator_.InputAtNode(lambda, k)[InputIndex::kSpeed];
      if (sweep_on_) {
        CornerSpeeds(x, &rho_);  // also fills poses_ and J_pose_
        sweep_ = kSweepSafety * half_step * std::abs(u_speed) * rho_;
        tight_.Evaluate(x, &c_, grad ? &Jc_ : nullptr, &sweep_, &poses_, &J_pose_);
      } else {
        tight_.Evaluate(x, &c_, grad ? &Jc_ : nullptr, &sweep_);
      }
      const int seg = std::min(segments_ - 1, k * segments_ / integrator_.num_steps());
      for (int i = 0; i < p_; ++i) {
        const int body = tight_.rows()[i].body;
        worst = std::max(worst, c_[i] - tightening_[i] - (geometric_[i] ? sweep_[body] : 0.0));
        if (c_[i] <= 0) continue;
        const int row = n_ + i * segments_ + seg;
        double dz;
        (*psi)[row] += weight_ * Penalty(c_[i], &dz);  // eq. (8)
        if (grad) {
          const double dg = weight_ * dz;
          w_ = dg * Jc_.row(i);
          through_state(row, w_, k, S);
          if (sweep_on_ && geometric_[i] && u_speed != 0) {
            const double d_sweep = kSweepSafety * half_step * rho_[body] * (u_speed > 0 ? 1.0 : -1.0);
            G->row(row).head(M) += (dg * d_sweep) * integrator_.NodeBasis(k).transpose();
          }
        }
      }
      // Steering half-way to the next node: the Fourier steering rate can
      // bulge between nodes, and steering is cheap to sample exactly there.
      if (steer_row_ >= 0 && k < integrator_.num_steps()) {
        const double steer = integrator_.SteerHalfStep(x[StateIndex::kSteer], lambda, k,
                                                       grad ? &J_steer_mid_ : nullptr);
        const double cm = std::abs(steer) - (problem_.steer_limit - options_.tighten_angle);
        worst = std::max(worst, cm - options_.tighten_angle);
        if (cm > 0) {
          const int row = n_ + steer_row_ * segments_ + seg;
          double dz;
          (*psi)[row] += weight_ * Penalty(cm, &dz);
          if (grad) {
            const double sg = steer >= 0 ? 1.0 : -1.0;
            const double dg = weight_ * dz * sg;
            w_.setZero(n_);
            w_[StateIndex::kSteer] = dg;
            through_state(row, w_, k, S);
            G->row(row).segment(M, M) += dg * J_steer_mid_.transpose();
          }
        }
      }
      // Direction pattern (PlanStage::direction): -sign * speed as travel
      // per step, a violation where it is > 0, aimed at <= -floor. Linear
      // in lambda, so a hinge row (no penalty function): the node that
      // misses the aim most in each piece of ~N / M nodes, one row per
      // piece, so that Newton puts it on the aim in one step. (A row per
      // node asks a series of M terms for exact values at points 8 times
      // closer than it resolves, and its least-norm step blows up.)
      if (d_ > 0 && direction_[k] != 0) {
        const int N = integrator_.num_steps();
        const double h = 1.0 / N;
        const double sg = direction_[k];
        double aim = floor_;
        if (rest_) aim *= std::min(1.0, std::min(k, N - k) / std::max(1.0, 0.02 * N));
        worst = std::max(worst, -sg * u_speed * h);
        const double c = (aim - sg * u_speed) * h;
        const int row = n_ + p_ * segments_ + k / direction_piece_;
        if (c > (*psi)[row]) {
          (*psi)[row] = c;
          if (grad) G->row(row).head(M) = (-sg * h) * integrator_.NodeBasis(k).transpose();
        }
      }
      if (rest_ && k == 0) {
        // Held to round-off: a true violation above 1e-9 of the top speed.
        const double h = 1.0 / integrator_.num_steps();
        worst = std::max(worst, (std::abs(u_speed) - 1e-9 * speed_scale_) * h);
        (*psi)[rest_row()] = u_speed * h;
        if (grad) G->row(rest_row()).head(M) = h * integrator_.NodeBasis(0).transpose();
      }
      if (k == integrator_.num_steps()) {
        psi->head(n_) = x - problem_.goal;
        if (S) {
          G->topRows(n_) = *S;
        } else if (grad) {
          for (int i = 0; i < n_; ++i) {
            w_.setZero(n_);
            w_[i] = 1.0;
            seeds_.Add(k, i, w_);
          }
        }
      }
    };
    // The adjoint pass where it is the cheaper one: its cost grows with the
    // rows that depend on the states, the forward pass's with the 2M
    // coefficients, and on the planner's benchmark program
    // (plan_bench Iteration) they cost the same at about 2M / 4 such rows.
    // The count is the last evaluation's, almost always the line search's
    // at this same point.
    const bool adjoint = AdjointNext();
    if (G && adjoint) {
      // The rows' gradients by the adjoint pass: its cost grows with the
      // rows that have a seed (the goal rows and the active penalty
      // pieces), not with the 2M coefficients.
      seeds_.Clear(n_);
      nodes_.resize(n_, integrator_.num_steps() + 1);
      integrator_.IntegrateForAdjoint(problem_.start, lambda, [&](int k, const Eigen::VectorXd& x) {
        nodes_.col(k) = x;
        node(k, x, nullptr);
      });
    } else if (G) {
      nodes_.resize(n_, integrator_.num_steps() + 1);
      integrator_.IntegrateWithSensitivity(problem_.start, lambda,
                                           [&](int k, const Eigen::VectorXd& x, const SensitivityMatrix& S) {
                                             nodes_.col(k) = x;
                                             node(k, x, &S);
                                           });
    } else {
      integrator_.Integrate(problem_.start, lambda, &nodes_);
      for (int k = 0; k <= integrator_.num_steps(); ++k) node(k, nodes_.col(k), nullptr);
    }
    nodes_lambda_ = lambda;
    // The rows that depend on the states here (goal rows and the active
    // penalty pieces): the next Jacobian's, at this point or one close by.
    state_rows_ = n_;
    for (int i = n_; i < n_ + p_ * segments_; ++i) state_rows_ += (*psi)[i] != 0.0;
    *violation = p_ + d_ > 0 ? std::max(0.0, worst) : 0.0;
    pending_ = G && adjoint;
    if (pending_) {
      // G's rows without a state term are complete; the rest waits for the
      // adjoint pass, and so do the root rows' scaling of G.
      if (root_) TakeRoots(psi, nullptr);
      if (trial && !AdjointNext()) {
        pending_ = false;
        return Jacobian::kStale;
      }
      return Jacobian::kPending;
    }
    if (root_) TakeRoots(psi, G);
    return Jacobian::kComplete;
  }

  // The adjoint pass of the last EvaluateDeferred, which returned
  // kPending, with psi and G as it left them.
  void FinishJacobian(const Eigen::VectorXd* psi, Eigen::MatrixXd* G) {
    Require(pending_, "StageSolver: no Jacobian pending");
    pending_ = false;
    integrator_.Adjoint(seeds_, &J_rows_, &seed_rows_);
    for (int r = 0; r < static_cast<int>(seed_rows_.size()); ++r) G->row(seed_rows_[r]) += J_rows_.row(r);
    if (root_) {
      // TakeRoots's scaling, by the roots psi already holds.
      for (int i = n_; i < n_ + p_ * segments_; ++i) {
        if (!((*psi)[i] <= 0)) G->row(i) /= 2 * (*psi)[i];  // (a NaN row too, as TakeRoots)
      }
    }
  }

  // The root penalty (PlannerOptions::root_penalty) from the plain one:
  // each active penalty piece psi_i > 0 becomes sqrt(psi_i), its row of G
  // divided by 2 sqrt(psi_i). Evaluate applies it in root mode; the solver
  // applies it to an evaluation of plain mode when it switches, rather than
  // evaluating again (the same numbers).
  void TakeRoots(Eigen::VectorXd* psi, Eigen::MatrixXd* G) const {
    for (int i = n_; i < n_ + p_ * segments_; ++i) {
      if ((*psi)[i] <= 0) continue;
      const double root = std::sqrt((*psi)[i]);
      if (G) G->row(i) /= 2 * root;
      (*psi)[i] = root;
    }
  }

  // g of eq. (8) for a violation c > 0, and dg/dc.
  double Penalty(double c, double* dz) const {
    const double r = options_.penalty_sharpness;
    if (options_.penalty_shape == PenaltyShape::kQuadratic) {
      *dz = 2 * r * r * c;
      return (r * c) * (r * c);
    }
    const double e = std::exp(-r * c);
    *dz = 2 * (1 - e) * r * e;
    return (1 - e) * (1 - e);
  }

  bool GoalReached(const Eigen::VectorXd& psi) const {
    return psi.head(n_).cwiseAbs().maxCoeff() <= options_.goal_tolerance;
  }

  // Every true limit, and the clearance margin by exact geometry, at every
  // node and half-way between nodes.
  bool ConstraintsSatisfied(const Eigen::VectorXd& lambda, double node_violation) {
    if (node_violation > 0) return false;
    if (p_ == 0) return true;  // (a direction pattern is checked at the nodes)
    // The nodes of the last evaluation when it was at lambda (the solver
    // checks the point it has just evaluated): the same integration.
    if (nodes_lambda_.size() != lambda.size() || nodes_lambda_ != lambda) {
      integrator_.Integrate(problem_.start, lambda, &nodes_);
      nodes_lambda_ = lambda;
    }
    Eigen::MatrixXd all(n_, 2 * integrator_.num_steps() + 1);
    all.leftCols(integrator_.num_steps() + 1) = nodes_;
    for (int k = 0; k < integrator_.num_steps(); ++k) {
      all.col(integrator_.num_steps() + 1 + k) = integrator_.HalfStep(nodes_.col(k), lambda, k);
    }
    // Only whether the margin holds: pieces proved farther are not measured.
    const PathCheck check = CheckPath(problem_, all, std::max(0.0, problem_.clearance_margin));
    return check.steer_excess <= 0 && check.jackknife_excess <= 0 &&
           (!geometry_ || check.min_clearance >= problem_.clearance_margin);
  }

  // Whether an evaluation with G now takes the adjoint pass (the rows
  // with a state term at the last evaluation are few; Evaluate).
  bool AdjointNext() const {
    return options_.reverse_jacobian && (state_rows_ < 0 || 4 * state_rows_ <= integrator_.num_coefficients());
  }

  bool root() const { return root_; }
  void set_root(bool root) { root_ = root; }

 private:
  static constexpr double kSweepSafety = 1.25;

  // Largest footprint-corner speed of each body per unit car speed.
  void CornerSpeeds(const Eigen::VectorXd& x, Eigen::VectorXd* rho) {
    const Vehicle& v = problem_.vehicle;
    v.BodyPoses(x, &poses_, &J_pose_);
    v.DriveColumn(x, &f1_, nullptr);
    rho->resize(v.num_bodies());
    for (int b = 0; b < v.num_bodies(); ++b) {
      const Eigen::Vector3d rate = J_pose_[b] * f1_;  // (vx, vy, omega) per unit speed
      double best = 0;
      for (const Eigen::Vector2d& c : FootprintCorners(poses_[b], v.BodyFootprint(b))) {
        const Eigen::Vector2d arm = c - poses_[b].position;
        best = std::max(best, Eigen::Vector2d(rate[0] - rate[2] * arm.y(), rate[1] + rate[2] * arm.x()).norm());
      }
      (*rho)[b] = best;
    }
  }

  const PlanProblem& problem_;
  const PlannerOptions& options_;
  FourierBasis basis_;
  ConstraintSet tight_;
  PathIntegrator integrator_;
  std::vector<signed char> direction_;
  int n_ = 0, p_ = 0, segments_ = 1;
  int d_ = 0;            // 1 with a direction pattern: its row block
  int direction_piece_ = 1, direction_pieces_ = 0;  // nodes per row, rows
  bool rest_ = false;    // the row u_speed(0) = 0
  double floor_ = 0;     // the pattern's aim (normalized speed)
  double speed_scale_ = 0;  // largest |speed| of the stage's first iterate
  int steer_row_ = -1;
  bool geometry_ = false;
  bool sweep_on_ = false;
  double weight_ = 0;
  bool root_ = false;
  int state_rows_ = -1;  // at the last evaluation; -1 before the first
  bool pending_ = false;  // the last evaluation's adjoint pass is due (FinishJacobian)
  std::vector<double> tightening_;  // c_true = c_tight - tightening, row by row
  std::vector<bool> geometric_;
  Eigen::VectorXd c_, J_steer_mid_, sweep_, rho_, f1_;
  Eigen::RowVectorXd w_;
  Eigen::MatrixXd Jc_, nodes_, J_rows_;
  Eigen::VectorXd nodes_lambda_;  // the coefficients nodes_ were integrated from
  StateSeeds seeds_;
  std::vector<int> seed_rows_;
  std::vector<Pose> poses_;
  std::vector<Eigen::MatrixXd> J_pose_;
};

StageResult SolveStage(const PlanProblem& problem, const PlanStage& stage,
                       const PlannerOptions& options, Clock::time_point deadline,
                       Eigen::VectorXd* lambda) {
  const auto t0 = Clock::now();
  StageResult result;
  result.name = stage.name;
  const int max_iterations = stage.max_iterations > 0 ? stage.max_iterations : options.max_iterations;
  StageSolver solver(problem, options, stage, *lambda);
  Eigen::VectorXd psi, trial_psi;
  Eigen::MatrixXd G, trial_G;
  double violation = 0, trial_violation = 0;
  solver.Evaluate(*lambda, &psi, &G, &violation);
  // Whether the last accepted step was a full one: the next full step is
  // then evaluated with its Jacobian's forward half (EvaluateDeferred), so
  // that an accepted full step costs no second integration.
  bool last_full = true;
  Eigen::VectorXd best = *lambda;
  double best_norm = psi.norm();
  std::vector<int> active;
  Eigen::MatrixXd G_active;
  Eigen::VectorXd target_active;
  Eigen::VectorXd corrected_delta;  // the step with its second-order correction
  // Best ||psi|| after each iteration, for the stall test (reset when the
  // rows change form).
  std::vector<double> best_history;
  for (int it = 0;; ++it) {
    IterationRecord rec;
    rec.residual_norm = psi.norm();
    rec.goal_error = psi.head(solver.goal_rows()).norm();
    rec.violation = violation;
    result.history.push_back(rec);
    result.iterations = it;
    if (solver.GoalReached(psi) && solver.ConstraintsSatisfied(*lambda, violation)) {
      result.status = PlanStatus::kConverged;
      best = *lambda;
      break;
    }
    if (it >= max_iterations) {
      result.status = PlanStatus::kMaxIterations;
      break;
    }
    best_history.push_back(best_norm);
    const int window = options.stall_window;
    if (window > 0 && static_cast<int>(best_history.size()) > window &&
        best_norm > 0.9 * best_history[best_history.size() - 1 - window]) {
      result.status = PlanStatus::kStalled;
      break;
    }
    if (options.time_limit > 0 && Clock::now() > deadline) {
      result.status = PlanStatus::kTimeLimit;
      break;
    }
    if (options.root_penalty && !solver.root() && rec.goal_error < options.polish_threshold &&
        violation < options.polish_threshold) {
      solver.set_root(true);
      solver.TakeRoots(&psi, &G);
      best_norm = psi.norm();
      best = *lambda;
      best_history.clear();
    }
    // eq. (10): the minimum-norm least-squares step G^+ psi (or the
    // sign-preserving one, NewtonStep). Rows of
    // inactive constraint pieces are zero in both psi and G and drop out of
    // the pseudo-inverse, so it is taken on the active rows only.
    Eigen::VectorXd target = psi;
    const double goal_norm = psi.head(solver.goal_rows()).norm();
    if (goal_norm > options.max_goal_step) {
      target.head(solver.goal_rows()) *= options.max_goal_step / goal_norm;
    }
    active.clear();
    for (int i = 0; i < G.rows(); ++i) {
      if (i < solver.goal_rows() || i == solver.rest_row() || psi[i] != 0.0) active.push_back(i);
    }
    G_active.resize(static_cast<int>(active.size()), G.cols());
    target_active.resize(static_cast<int>(active.size()));
    for (int i = 0; i < static_cast<int>(active.size()); ++i) {
      G_active.row(i) = G.row(active[i]);
      target_active[i] = target[active[i]];
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> goal_cod(G.topRows(solver.goal_rows()));
    const Eigen::VectorXd delta = NewtonStep(G_active, target_active, *lambda, options);
    if (goal_cod.rank() < solver.goal_rows() || !delta.allFinite()) {
      result.status = PlanStatus::kSingular;
      break;
    }
    // Backtracking (Armijo) on ||psi||^2 along -delta.
    const double phi0 = psi.squaredNorm();
    const double slope = -2.0 * psi.dot(G * delta);  // d/dt ||psi(lambda - t delta)||^2 at 0
    double t = 1.0;
    bool accepted = false, out_of_time = false, corrected = false;
    // trial_G: the full step's Jacobian, its adjoint pass pending.
    bool full_with_jacobian = false;
    auto trial_jacobian = StageSolver::Jacobian::kStale;
    for (; t >= options.min_step; t *= 0.5) {
      // The clock at every trial too: with large settings (2001 terms,
      // 20000 steps) one evaluation takes a third of a second and a line
      // search twenty of them, so checking between iterations alone let a
      // 10 s limit run to 16 s.
      if (t < 1.0 && options.time_limit > 0 && Clock::now() > deadline) {
        out_of_time = true;
        break;
      }
      full_with_jacobian = options.keep_trial_jacobian && t == 1.0 && last_full && solver.AdjointNext();
      if (full_with_jacobian) {
        trial_jacobian = solver.EvaluateDeferred(*lambda - t * delta, &trial_psi, &trial_G, &trial_violation, true);
      } else {
        solver.Evaluate(*lambda - t * delta, &trial_psi, nullptr, &trial_violation);
      }
      const double phi = trial_psi.squaredNorm();
      if (std::isfinite(phi) && phi <= phi0 + 1e-4 * t * std::min(slope, 0.0) && phi < phi0) {
        accepted = true;
        break;
      }
      // The rows that became active at the full step (an obstacle's, a
      // piece of the pattern's) are not in the correction's equations: when
      // they alone hold as much as the whole residual before the step, no
      // correction of the others passes the test, and it is not tried. Nor
      // past the time limit (the bound of PlannerOptions::time_limit).
      double active_part = 0;
      if (t == 1.0 && options.second_order_correction) {
        for (const int i : active) active_part += trial_psi[i] * trial_psi[i];
      }
      if (t == 1.0 && options.second_order_correction && std::isfinite(phi) && phi - active_part < phi0 &&
          !(options.time_limit > 0 && Clock::now() > deadline)) {
        // The same equations for the residual at the full step, with the
        // same Jacobian and active rows (rows that became active there are
        // left to the next iteration).
        for (int i = 0; i < static_cast<int>(active.size()); ++i) target_active[i] = trial_psi[active[i]];
        const double trial_goal = trial_psi.head(solver.goal_rows()).norm();
        if (trial_goal > options.max_goal_step) {
          target_active.head(solver.goal_rows()) *= options.max_goal_step / trial_goal;
        }
        corrected_delta = delta + NewtonStep(G_active, target_active, *lambda, options);
        if (corrected_delta.allFinite()) {
          solver.Evaluate(*lambda - corrected_delta, &trial_psi, nullptr, &trial_violation);
          const double phi_c = trial_psi.squaredNorm();
          if (std::isfinite(phi_c) && phi_c <= phi0 + 1e-4 * std::min(slope, 0.0) && phi_c < phi0) {
            corrected = accepted = true;
            ++result.corrections;
            break;
          }
        }
      }
    }
    if (out_of_time) {
      result.status = PlanStatus::kTimeLimit;
      break;
    }
    if (!accepted) {
      result.status = PlanStatus::kStepTooSmall;
      break;
    }
    result.history.back().step = t;
    if (corrected) {
      *lambda -= corrected_delta;
    } else {
      *lambda -= t * delta;
    }
    if (!corrected && t == 1.0 && full_with_jacobian && trial_jacobian == StageSolver::Jacobian::kPending) {
      // (the same numbers as evaluating again at the new lambda)
      solver.FinishJacobian(&trial_psi, &trial_G);
      psi.swap(trial_psi);
      G.swap(trial_G);
      violation = trial_violation;
    } else {
      solver.Evaluate(*lambda, &psi, &G, &violation);
    }
    last_full = t == 1.0 && !corrected;
    if (psi.norm() < best_norm) {
      best_norm = psi.norm();
      best = *lambda;
    }
  }
  if (result.status != PlanStatus::kConverged) *lambda = best;
  result.wall_time_ms = Ms(t0, Clock::now());
  return result;
}

void CheckConfiguration(const PlanProblem& problem, const Eigen::VectorXd& x, const std::string& which) {
  Require(x.size() == problem.vehicle.state_dim() && x.allFinite(),
          which + " must be a finite state of size " + std::to_string(problem.vehicle.state_dim()));
}

}  // namespace

void PlanResidual(const PlanProblem& normalized, const PlannerOptions& options,
                  const Eigen::VectorXd& lambda, bool root_penalty, Eigen::VectorXd* psi,
                  Eigen::MatrixXd* G, const PlanStage* stage) {
  options.Validate();
  const PlanStage plain;
  StageSolver solver(normalized, options, stage ? *stage : plain, lambda);
  solver.set_root(root_penalty);
  double violation = 0;
  solver.Evaluate(lambda, psi, G, &violation);
}

int CountCusps(const PlanResult& r) {
  int cusps = 0, sign = 0;
  const double scale = r.inputs.row(InputIndex::kSpeed).cwiseAbs().maxCoeff();
  for (int k = 0; k < r.inputs.cols(); ++k) {
    const double v = r.inputs(InputIndex::kSpeed, k);
    if (std::abs(v) <= 1e-9 * scale) continue;
    const int sg = v > 0 ? 1 : -1;
    if (sign != 0 && sg != sign) ++cusps;
    sign = sg;
  }
  return cusps;
}

Eigen::VectorXd ReverseCoefficients(const Eigen::VectorXd& lambda, InputBasis basis) {
  // Fourier: phi_0 = 1 and phi_{2k-1} = cos(2 pi k s) are even about
  // s = 1/2, so -u(1 - s) negates their coefficients; phi_{2k} =
  // sin(2 pi k s) is odd and keeps them. Cosine: cos(pi k (1 - s)) =
  // (-1)^k cos(pi k s), even about s = 1/2 for even k (fourier_basis.h).
  Eigen::VectorXd out = lambda;
  const int M = static_cast<int>(lambda.size()) / 2;
  for (int input = 0; input < 2; ++input) {
    for (int i = 0; i < M; ++i) {
      const bool even_about_half = basis == InputBasis::kCosine ? i % 2 == 0 : (i == 0 || i % 2 == 1);
      if (even_about_half) out[input * M + i] = -lambda[input * M + i];
    }
  }
  return out;
}

std::string ToString(PathOrigin origin) { return origin == PathOrigin::kGoal ? "goal" : "start"; }

PlanResult ReversedPlan(const PlanResult& r) {
  PlanResult out = r;
  out.origin = r.origin == PathOrigin::kStart ? PathOrigin::kGoal : PathOrigin::kStart;
  out.coefficients = ReverseCoefficients(r.coefficients, r.basis);
  out.nodes = r.nodes.rowwise().reverse();
  out.midpoints = r.midpoints.rowwise().reverse();
  // x(s) = y(1 - s): dx/ds = -dy/ds there, for the speed and the steering rate.
  out.inputs = -r.inputs.rowwise().reverse();
  return out;
}

void FillPath(const PlanProblem& problem, const PlannerOptions& options, PlanResult* result) {
  result->basis = options.basis;  // (the coefficients are read in it)
  if (result->origin == PathOrigin::kGoal) {
    // The reversed problem's path from its start (our goal), seen backwards.
    PlanResult r = ReversedPlan(*result);
    FillPath(problem.Reversed(), options, &r);
    const PlanResult back = ReversedPlan(r);
    result->nodes = back.nodes;
    result->midpoints = back.midpoints;
    result->inputs = back.inputs;
    result->goal_error_position = back.goal_error_position;
    result->goal_error_angle = back.goal_error_angle;
    return;
  }
  const double L0 = problem.vehicle.params().wheelbase;
  const PlanProblem normalized = problem.Scaled(1.0 / L0);
  const Eigen::VectorXd& lambda = result->coefficients;
  FourierBasis basis(options.num_terms, options.basis);
  PathIntegrator integrator(normalized.vehicle, basis, options.num_steps);
  integrator.Integrate(normalized.start, lambda, &result->nodes);
  result->inputs.resize(kNumInputs, options.num_steps + 1);
  for (int k = 0; k <= options.num_steps; ++k) {
    result->inputs.col(k) = integrator.InputAtNode(lambda, k);
  }
  result->midpoints.resize(normalized.vehicle.state_dim(), options.num_steps);
  for (int k = 0; k < options.num_steps; ++k) {
    result->midpoints.col(k) = integrator.HalfStep(result->nodes.col(k), lambda, k);
  }
  result->nodes.topRows(2) *= L0;
  result->midpoints.topRows(2) *= L0;
  result->inputs.row(InputIndex::kSpeed) *= L0;
  const Eigen::VectorXd err = result->nodes.col(options.num_steps) - problem.goal;
  result->goal_error_position = err.head(2).norm();
  result->goal_error_angle = err.tail(err.size() - 2).cwiseAbs().maxCoeff();
}

IntegrationErrorEstimate LocalIntegrationError(const PlanProblem& problem, const PlannerOptions& options,
                                               const PlanResult& result) {
  IntegrationErrorEstimate out;
  const int N = static_cast<int>(result.nodes.cols()) - 1;
  if (N < 1 || result.coefficients.size() != 2 * options.num_terms) return out;
  // The nodes again in the frame centred on the start, as the planner
  // integrates them: the stored ones were rounded at their full
  // magnitude, and summed over N steps that rounding would be the error
  // measured far from the origin.
  PlanProblem centred = problem;
  const Eigen::Vector2d origin = problem.start.head<2>();
  centred.start.head<2>() -= origin;
  centred.goal.head<2>() -= origin;
  PlannerOptions at_nodes = options;
  at_nodes.num_steps = N;
  PlanResult filled = result;
  FillPath(centred, at_nodes, &filled);
  // In the direction of integration: the reversed problem's path for a
  // path integrated from the goal.
  const bool from_goal = result.origin == PathOrigin::kGoal;
  const PlanResult r = from_goal ? ReversedPlan(filled) : filled;
  const PlanProblem p = from_goal ? centred.Reversed() : centred;
  const double L0 = p.vehicle.params().wheelbase;
  const PlanProblem normalized = p.Scaled(1.0 / L0);
  Eigen::MatrixXd nodes = r.nodes;  // in wheelbases
  nodes.topRows(2) /= L0;
  FourierBasis basis(options.num_terms, options.basis);
  PathIntegrator fine(normalized.vehicle, basis, 2 * N);
  const int n = static_cast<int>(nodes.rows());
  Eigen::VectorXd angle_sums = Eigen::VectorXd::Zero(n - 2);
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd two_halves =
        fine.Step(fine.Step(nodes.col(k), r.coefficients, 2 * k), r.coefficients, 2 * k + 1);
    const Eigen::VectorXd d = two_halves - nodes.col(k + 1);
    out.position += d.head<2>().norm() * L0;
    angle_sums += d.tail(n - 2).cwiseAbs();
  }
  out.angle = angle_sums.size() > 0 ? angle_sums.maxCoeff() : 0.0;
  return out;
}

PlanResult Plan(const PlanProblem& problem, const std::vector<PlanStage>& stages,
                const Eigen::VectorXd& initial_coefficients, const PlannerOptions& options) {
  const auto t0 = Clock::now();
  options.Validate();
  CheckConfiguration(problem, problem.start, "start");
  CheckConfiguration(problem, problem.goal, "goal");
  Require(!stages.empty(), "planner.stages: give at least one stage");
  Require(initial_coefficients.size() == 2 * options.num_terms && initial_coefficients.allFinite(),
          "initial coefficients: expected " + std::to_string(2 * options.num_terms) +
              " finite numbers (2 inputs x fourier_terms), got " +
              std::to_string(initial_coefficients.size()));
  const double L0 = problem.vehicle.params().wheelbase;
  const PlanProblem normalized = problem.Scaled(1.0 / L0);  // paper IV-B step 4

  PlanResult result;
  result.basis = options.basis;
  Eigen::VectorXd lambda = initial_coefficients;
  const Clock::time_point deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit));
  for (const PlanStage& stage : stages) {
    PlanProblem staged = normalized;
    if (!stage.obstacle_mask.empty()) {
      staged.obstacles.clear();
      for (size_t i = 0; i < normalized.obstacles.size(); ++i) {
        if (i < stage.obstacle_mask.size() && stage.obstacle_mask[i]) {
          staged.obstacles.push_back(normalized.obstacles[i]);
        }
      }
    }
    if (stage.clearance_margin >= 0) staged.clearance_margin = stage.clearance_margin / L0;
    if (stage.steer_limit > 0) staged.steer_limit = stage.steer_limit;
    StageResult sr = SolveStage(staged, stage, options, deadline, &lambda);
    result.iterations += sr.iterations;
    result.status = sr.status;
    const bool give_up = sr.status == PlanStatus::kTimeLimit || sr.status == PlanStatus::kStalled;
    result.stages.push_back(std::move(sr));
    if (give_up) break;  // later stages would start from a start already given up
  }
  result.coefficients = lambda;
  FillPath(problem, options, &result);
  result.wall_time_ms = Ms(t0, Clock::now());
  return result;
}

}  // namespace cartrailer
