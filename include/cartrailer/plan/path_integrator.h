#pragma once
// Fixed-step RK4 integration of xdot = f(x) u(s) on s in [0, 1] (N steps),
// with the exact sensitivities S_k = d x_k / d lambda of every node of the
// *discretized* map, so that a Newton step built on them is exact for the
// discrete problem (../docs/planner.md).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cartrailer/model/error.h"
#include "cartrailer/model/vehicle.h"
#include "cartrailer/plan/fourier_basis.h"

namespace cartrailer {

// d x / d lambda, state_dim x 2M, row-major: the hot loop works row by row.
using SensitivityMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The seeds of a reverse (adjoint) pass: entries (node k, output row, w)
// meaning that the row's gradient gains w^T S_k, w = d row / d x_k (size
// state_dim). Entries are added in any order of rows, nodes nondecreasing.
struct StateSeeds {
  int state_dim = 0;
  std::vector<int> node, row;
  std::vector<double> w;  // state_dim per entry
  void Clear(int n) {
    state_dim = n;
    node.clear();
    row.clear();
    w.clear();
  }
  // Throws Error when `gradient` does not have state_dim entries.
  template <class Row>
  void Add(int k, int output_row, const Row& gradient) {
    Require(gradient.size() == state_dim, [&] {
      return "StateSeeds::Add: a gradient of " + std::to_string(gradient.size()) + " entries; give state_dim = " +
             std::to_string(state_dim);
    });
    node.push_back(k);
    row.push_back(output_row);
    for (int i = 0; i < state_dim; ++i) w.push_back(gradient[i]);
  }
  int size() const { return static_cast<int>(node.size()); }
};

class PathIntegrator {
 public:
  // num_steps: N >= 1. The basis is sampled once at every node and midpoint.
  PathIntegrator(const Vehicle& vehicle, const FourierBasis& basis, int num_steps);

  int num_steps() const { return num_steps_; }
  int num_coefficients() const { return 2 * basis_.num_terms(); }
  double s(int k) const { return static_cast<double>(k) / num_steps_; }

  // Integrates from x0 and stores the N+1 nodes as columns of `nodes`.
  void Integrate(const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda,
                 Eigen::MatrixXd* nodes) const;

  // As Integrate, and calls visit(k, x_k, S_k) at every node k = 0..N with
  // S_k = d x_k / d lambda (state_dim x 2M). Allocates nothing itself: the
  // state and the sensitivities live in the workspace sized by the
  // constructor (the planner's inner loop, tests/alloc/).
  template <class Visitor>
  void IntegrateWithSensitivity(const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda,
                                Visitor&& visit);

  // Reverse mode, for a few outputs of many nodes (the planner's goal and
  // active penalty rows): IntegrateForAdjoint integrates from x0 as
  // Integrate does, calls visit(k, x_k) at every node k = 0..N, and keeps
  // each RK4 stage's state Jacobian u_speed J_f1(x) and f1(x). Adjoint then
  // returns, for the distinct rows of `seeds` (in `rows`, in order of first
  // appearance), J (rows x 2M) = sum over the entries of w^T S_k: the exact
  // gradient of the discretized map, the same as IntegrateWithSensitivity's
  // to round-off, by one backward pass over the stages (its cost grows with
  // the rows, not with the 2M coefficients) and a product with the sampled
  // basis. IntegrateForAdjoint allocates nothing after its first call;
  // Adjoint sizes its outputs and workspace at every call (they depend on
  // the rows). It uses the stages of the last IntegrateForAdjoint: call the
  // two in turn. Throws Error when a seed's node is outside 0..N, the seeds
  // are not in nondecreasing node order, or their sizes do not match.
  template <class Visitor>
  void IntegrateForAdjoint(const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda, Visitor&& visit);
  void Adjoint(const StateSeeds& seeds, Eigen::MatrixXd* J, std::vector<int>* rows);

  // The state one step after node k (k < N) from any state xk, by the same
  // RK4 step as Integrate's: used to measure the integration's local error.
  Eigen::VectorXd Step(const Eigen::VectorXd& xk, const Eigen::VectorXd& lambda, int k) const;

  // The state half a step after node k (k < N), by one RK4 step of length
  // 1/(2N) from x_k: used to check the path between nodes.
  Eigen::VectorXd HalfStep(const Eigen::VectorXd& xk, const Eigen::VectorXd& lambda, int k) const;

  // Steering half a step after node k as HalfStep computes it (Simpson's
  // rule on u_steer_rate, exact for RK4 since steer' = u_steer_rate(s)), and
  // the gradient of that increment with respect to the steer-rate
  // coefficients (size M) in `J_increment` when not null.
  double SteerHalfStep(double steer_k, const Eigen::VectorXd& lambda, int k,
                       Eigen::VectorXd* J_increment) const;

  // phi(s_k).
  const Eigen::VectorXd& NodeBasis(int k) const { return phi_node_[k]; }

  // u at node k.
  Eigen::Vector2d InputAtNode(const Eigen::VectorXd& lambda, int k) const;

 private:
  // RK4 stage derivative and its sensitivity K = A S + B Phi.
  void Stage(const Eigen::VectorXd& x, const Eigen::Vector2d& u, const Eigen::VectorXd& phi,
             const SensitivityMatrix* S, Eigen::VectorXd* k, SensitivityMatrix* K);
  Eigen::Vector2d InputFrom(const Eigen::VectorXd& lambda, const Eigen::VectorXd& phi) const;
  // One RK4 step of length h from xk with the inputs at its start, middle
  // and end (Step, HalfStep).
  Eigen::VectorXd Rk4(const Eigen::VectorXd& xk, double h, const Eigen::Vector2d& u0, const Eigen::Vector2d& um,
                      const Eigen::Vector2d& u1) const;

  const Vehicle& vehicle_;
  FourierBasis basis_;
  int num_steps_;
  std::vector<Eigen::VectorXd> phi_node_;  // N+1
  std::vector<Eigen::VectorXd> phi_mid_;   // N
  std::vector<Eigen::VectorXd> phi_quarter_;  // N: s_k + h/4 (for HalfStep)
  // Workspace, sized once.
  Eigen::VectorXd f1_, k1_, k2_, k3_, k4_, xs_, x_;
  Eigen::MatrixXd Jf_;
  SensitivityMatrix S_, Ss_, K1_, K2_, K3_, K4_;
  // Reverse mode: per step and stage, u_speed J_f1 (n x n, column-major,
  // one block of n * n) and f1 (n); the sampled basis as matrices (rows:
  // nodes, midpoints); the backward pass's accumulators.
  void PrepareAdjoint();
  std::vector<double> stage_A_, stage_f1_;
  Eigen::MatrixXd phi_node_matrix_, phi_mid_matrix_;
  Eigen::MatrixXd lam_, bar_, acc_, xb2_, xb3_, w_node_speed_, w_node_steer_, w_mid_speed_, w_mid_steer_;
};

template <class Visitor>
void PathIntegrator::IntegrateWithSensitivity(const Eigen::VectorXd& x0,
                                              const Eigen::VectorXd& lambda, Visitor&& visit) {
  const int n = vehicle_.state_dim();
  const double h = 1.0 / num_steps_;
  // x_ is the workspace's state (sized by the constructor): no allocation.
  Eigen::VectorXd& x = x_;
  x = x0;
  S_.setZero(n, num_coefficients());
  visit(0, x, S_);
  for (int k = 0; k < num_steps_; ++k) {
    const Eigen::Vector2d u0 = InputFrom(lambda, phi_node_[k]);
    const Eigen::Vector2d um = InputFrom(lambda, phi_mid_[k]);
    const Eigen::Vector2d u1 = InputFrom(lambda, phi_node_[k + 1]);
    Stage(x, u0, phi_node_[k], &S_, &k1_, &K1_);
    xs_ = x + 0.5 * h * k1_;
    Ss_ = S_ + 0.5 * h * K1_;
    Stage(xs_, um, phi_mid_[k], &Ss_, &k2_, &K2_);
    xs_ = x + 0.5 * h * k2_;
    Ss_ = S_ + 0.5 * h * K2_;
    Stage(xs_, um, phi_mid_[k], &Ss_, &k3_, &K3_);
    xs_ = x + h * k3_;
    Ss_ = S_ + h * K3_;
    Stage(xs_, u1, phi_node_[k + 1], &Ss_, &k4_, &K4_);
    x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    S_ += (h / 6.0) * (K1_ + 2.0 * K2_ + 2.0 * K3_ + K4_);
    visit(k + 1, x, S_);
  }
}

template <class Visitor>
void PathIntegrator::IntegrateForAdjoint(const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda,
                                         Visitor&& visit) {
  PrepareAdjoint();
  const int n = vehicle_.state_dim();
  const double h = 1.0 / num_steps_;
  Eigen::VectorXd& x = x_;
  x = x0;
  visit(0, x);
  // One stage: k = u_speed f1(xs) + u_steer e_steer, keeping u_speed J_f1
  // and f1 for the backward pass.
  auto stage = [&](const Eigen::VectorXd& xs, const Eigen::Vector2d& u, int step, int i, Eigen::VectorXd* k) {
    vehicle_.DriveColumn(xs, &f1_, &Jf_);
    double* A = stage_A_.data() + (static_cast<size_t>(step) * 4 + i) * n * n;
    double* f = stage_f1_.data() + (static_cast<size_t>(step) * 4 + i) * n;
    const double v = u[InputIndex::kSpeed];
    for (int c = 0; c < n; ++c) {
      for (int r = 0; r < n; ++r) A[c * n + r] = v * Jf_(r, c);
    }
    for (int r = 0; r < n; ++r) f[r] = f1_[r];
    *k = v * f1_;
    (*k)[StateIndex::kSteer] += u[InputIndex::kSteerRate];
  };
  for (int k = 0; k < num_steps_; ++k) {
    const Eigen::Vector2d u0 = InputFrom(lambda, phi_node_[k]);
    const Eigen::Vector2d um = InputFrom(lambda, phi_mid_[k]);
    const Eigen::Vector2d u1 = InputFrom(lambda, phi_node_[k + 1]);
    stage(x, u0, k, 0, &k1_);
    xs_ = x + 0.5 * h * k1_;
    stage(xs_, um, k, 1, &k2_);
    xs_ = x + 0.5 * h * k2_;
    stage(xs_, um, k, 2, &k3_);
    xs_ = x + h * k3_;
    stage(xs_, u1, k, 3, &k4_);
    x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    visit(k + 1, x);
  }
}

}  // namespace cartrailer
