#pragma once
// Fixed-step RK4 integration of xdot = f(x) u(s) on s in [0, 1] (N steps),
// with the exact sensitivities S_k = d x_k / d lambda of every node of the
// *discretized* map, so that a Newton step built on them is exact for the
// discrete problem (../docs/planner.md).
#include <Eigen/Dense>
#include <vector>

#include "cartrailer/model/vehicle.h"
#include "cartrailer/plan/fourier_basis.h"

namespace cartrailer {

// d x / d lambda, state_dim x 2M, row-major: the hot loop works row by row.
using SensitivityMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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

}  // namespace cartrailer
