#include "cartrailer/plan/path_integrator.h"

#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {

PathIntegrator::PathIntegrator(const Vehicle& vehicle, const FourierBasis& basis, int num_steps)
    : vehicle_(vehicle), basis_(basis), num_steps_(num_steps) {
  Require(num_steps >= 1, "planner.steps = " + std::to_string(num_steps) +
                              " must be >= 1; try 240");
  const double h = 1.0 / num_steps_;
  phi_node_.reserve(num_steps_ + 1);
  for (int k = 0; k <= num_steps_; ++k) phi_node_.push_back(basis_.Evaluate(k * h));
  for (int k = 0; k < num_steps_; ++k) {
    phi_mid_.push_back(basis_.Evaluate((k + 0.5) * h));
    phi_quarter_.push_back(basis_.Evaluate((k + 0.25) * h));
  }
  const int n = vehicle_.state_dim();
  const int c = num_coefficients();
  for (Eigen::VectorXd* v : {&f1_, &k1_, &k2_, &k3_, &k4_, &xs_, &x_}) v->setZero(n);
  Jf_.setZero(n, n);
  for (SensitivityMatrix* m : {&S_, &Ss_, &K1_, &K2_, &K3_, &K4_}) m->setZero(n, c);
}

Eigen::Vector2d PathIntegrator::InputFrom(const Eigen::VectorXd& lambda,
                                          const Eigen::VectorXd& phi) const {
  const int M = basis_.num_terms();
  return {phi.dot(lambda.head(M)), phi.dot(lambda.segment(M, M))};
}

Eigen::Vector2d PathIntegrator::InputAtNode(const Eigen::VectorXd& lambda, int k) const {
  return InputFrom(lambda, phi_node_[k]);
}

// k = f(x) u; K = (u_speed J_f1_x) S + [f1 phi^T, e_steer phi^T].
// J_f1_x is sparse (x and y rows depend on heading0 only, heading rows on
// steer and the headings in front), so the product skips its zeros.
void PathIntegrator::Stage(const Eigen::VectorXd& x, const Eigen::Vector2d& u,
                           const Eigen::VectorXd& phi, const SensitivityMatrix* S,
                           Eigen::VectorXd* k, SensitivityMatrix* K) {
  const int M = basis_.num_terms();
  const int n = vehicle_.state_dim();
  vehicle_.DriveColumn(x, &f1_, K ? &Jf_ : nullptr);
  *k = u[InputIndex::kSpeed] * f1_;
  (*k)[StateIndex::kSteer] += u[InputIndex::kSteerRate];
  if (K) {
    const double v = u[InputIndex::kSpeed];
    for (int i = 0; i < n; ++i) {
      auto row = K->row(i);
      row.setZero();
      for (int j = 0; j < n; ++j) {
        const double a = Jf_(i, j);
        if (a != 0.0) row.noalias() += (v * a) * S->row(j);
      }
      row.head(M).noalias() += f1_[i] * phi.transpose();
    }
    K->row(StateIndex::kSteer).segment(M, M) += phi.transpose();
  }
}

void PathIntegrator::Integrate(const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda,
                               Eigen::MatrixXd* nodes) const {
  const int n = vehicle_.state_dim();
  const double h = 1.0 / num_steps_;
  nodes->resize(n, num_steps_ + 1);
  Eigen::VectorXd x = x0, f1(n), k1(n), k2(n), k3(n), k4(n);
  auto F = [&](const Eigen::VectorXd& xs, const Eigen::Vector2d& u, Eigen::VectorXd* out) {
    vehicle_.DriveColumn(xs, &f1, nullptr);
    *out = u[InputIndex::kSpeed] * f1;
    (*out)[StateIndex::kSteer] += u[InputIndex::kSteerRate];
  };
  nodes->col(0) = x;
  for (int k = 0; k < num_steps_; ++k) {
    const Eigen::Vector2d u0 = InputFrom(lambda, phi_node_[k]);
    const Eigen::Vector2d um = InputFrom(lambda, phi_mid_[k]);
    const Eigen::Vector2d u1 = InputFrom(lambda, phi_node_[k + 1]);
    F(x, u0, &k1);
    F(x + 0.5 * h * k1, um, &k2);
    F(x + 0.5 * h * k2, um, &k3);
    F(x + h * k3, u1, &k4);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    nodes->col(k + 1) = x;
  }
}

Eigen::VectorXd PathIntegrator::Rk4(const Eigen::VectorXd& xk, double h, const Eigen::Vector2d& u0,
                                    const Eigen::Vector2d& um, const Eigen::Vector2d& u1) const {
  Eigen::VectorXd f1(vehicle_.state_dim());
  auto F = [&](const Eigen::VectorXd& xs, const Eigen::Vector2d& u) {
    vehicle_.DriveColumn(xs, &f1, nullptr);
    Eigen::VectorXd out = u[InputIndex::kSpeed] * f1;
    out[StateIndex::kSteer] += u[InputIndex::kSteerRate];
    return out;
  };
  const Eigen::VectorXd k1 = F(xk, u0);
  const Eigen::VectorXd k2 = F(xk + 0.5 * h * k1, um);
  const Eigen::VectorXd k3 = F(xk + 0.5 * h * k2, um);
  const Eigen::VectorXd k4 = F(xk + h * k3, u1);
  return xk + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

Eigen::VectorXd PathIntegrator::Step(const Eigen::VectorXd& xk, const Eigen::VectorXd& lambda,
                                     int k) const {
  Require(k >= 0 && k < num_steps_, "PathIntegrator::Step: k is outside 0..N-1");
  return Rk4(xk, 1.0 / num_steps_, InputFrom(lambda, phi_node_[k]), InputFrom(lambda, phi_mid_[k]),
             InputFrom(lambda, phi_node_[k + 1]));
}

Eigen::VectorXd PathIntegrator::HalfStep(const Eigen::VectorXd& xk, const Eigen::VectorXd& lambda,
                                         int k) const {
  return Rk4(xk, 0.5 / num_steps_, InputFrom(lambda, phi_node_[k]), InputFrom(lambda, phi_quarter_[k]),
             InputFrom(lambda, phi_mid_[k]));
}

}  // namespace cartrailer

namespace cartrailer {

double PathIntegrator::SteerHalfStep(double steer_k, const Eigen::VectorXd& lambda, int k,
                                     Eigen::VectorXd* J_increment) const {
  const int M = basis_.num_terms();
  const double w = 0.5 / num_steps_ / 6.0;
  const Eigen::VectorXd& a = phi_node_[k];
  const Eigen::VectorXd& b = phi_quarter_[k];
  const Eigen::VectorXd& c = phi_mid_[k];
  const auto coeff = lambda.segment(M, M);
  if (J_increment) *J_increment = w * (a + 4.0 * b + c);
  return steer_k + w * (a.dot(coeff) + 4.0 * b.dot(coeff) + c.dot(coeff));
}

}  // namespace cartrailer

namespace cartrailer {

void PathIntegrator::PrepareAdjoint() {
  const int n = vehicle_.state_dim();
  const size_t steps = static_cast<size_t>(num_steps_);
  if (stage_A_.size() == steps * 4 * n * n) return;
  stage_A_.assign(steps * 4 * n * n, 0.0);
  stage_f1_.assign(steps * 4 * n, 0.0);
  const int M = basis_.num_terms();
  phi_node_matrix_.resize(num_steps_ + 1, M);
  phi_mid_matrix_.resize(num_steps_, M);
  for (int k = 0; k <= num_steps_; ++k) phi_node_matrix_.row(k) = phi_node_[k].transpose();
  for (int k = 0; k < num_steps_; ++k) phi_mid_matrix_.row(k) = phi_mid_[k].transpose();
}

// The transpose of one RK4 step (IntegrateForAdjoint's stages), row by row
// for every output: with L = d out / d x_{k+1} and the stages
// x_{k+1} = x_k + h/6 (k1 + 2 k2 + 2 k3 + k4), k_i = u_i f1(xs_i) + ...,
// xs_1 = x_k, xs_2 = x_k + h/2 k1, xs_3 = x_k + h/2 k2, xs_4 = x_k + h k3:
//   b4 = h/6 L,            xb4 = b4 A4,   (u1 gains b4 f1_4)
//   b3 = h/3 L + h xb4,    xb3 = b3 A3,   (um gains b3 f1_3)
//   b2 = h/3 L + h/2 xb3,  xb2 = b2 A2,   (um gains b2 f1_2)
//   b1 = h/6 L + h/2 xb2,  xb1 = b1 A1,   (u0 gains b1 f1_1)
//   d out / d x_k = L + xb1 + xb2 + xb3 + xb4,
// with A_i = u_speed,i J_f1(xs_i) and the steering rate entering k_i as
// e_steer (its gradient is b_i's steer column).
void PathIntegrator::Adjoint(const StateSeeds& seeds, Eigen::MatrixXd* J, std::vector<int>* rows) {
  const int n = vehicle_.state_dim();
  const int N = num_steps_;
  const int M = basis_.num_terms();
  Require(seeds.state_dim == n && static_cast<int>(seeds.w.size()) == seeds.size() * n &&
              seeds.row.size() == seeds.node.size(),
          [&] {
            return "PathIntegrator::Adjoint: seeds of state_dim " + std::to_string(seeds.state_dim) + " with " +
                   std::to_string(seeds.node.size()) + " nodes, " + std::to_string(seeds.row.size()) + " rows and " +
                   std::to_string(seeds.w.size()) + " gradient entries; expected state_dim " + std::to_string(n) +
                   " and one row and state_dim entries per node";
          });
  Require(stage_A_.size() == static_cast<size_t>(N) * 4 * n * n,
          "PathIntegrator::Adjoint: call IntegrateForAdjoint first");
  // Distinct rows, in order of first appearance.
  rows->clear();
  std::vector<int> slot;
  for (int e = 0; e < seeds.size(); ++e) {
    const int r = seeds.row[e];
    Require(r >= 0 && seeds.node[e] >= 0 && seeds.node[e] <= N,
            "PathIntegrator::Adjoint: a seed's node or row is out of range");
    if (r >= static_cast<int>(slot.size())) slot.resize(r + 1, -1);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(rows->size());
      rows->push_back(r);
    }
  }
  const int R = static_cast<int>(rows->size());
  J->setZero(R, 2 * M);
  if (R == 0) return;
  lam_.setZero(R, n);
  bar_.resize(R, n);
  acc_.resize(R, n);
  xb2_.resize(R, n);
  xb3_.resize(R, n);
  w_node_speed_.setZero(R, N + 1);
  w_node_steer_.setZero(R, N + 1);
  w_mid_speed_.setZero(R, N);
  w_mid_steer_.setZero(R, N);
  const double h = 1.0 / N;
  int e = seeds.size() - 1;
  for (int k = N;; --k) {
    for (; e >= 0 && seeds.node[e] == k; --e) {
      lam_.row(slot[seeds.row[e]]) += Eigen::Map<const Eigen::RowVectorXd>(seeds.w.data() + static_cast<size_t>(e) * n, n);
    }
    Require(e < 0 || seeds.node[e] < k, "PathIntegrator::Adjoint: seeds must come in nondecreasing node order");
    if (k == 0) break;
    const int j = k - 1;  // the step from x_j to x_k
    const double* A_step = stage_A_.data() + static_cast<size_t>(j) * 4 * n * n;
    const double* f_step = stage_f1_.data() + static_cast<size_t>(j) * 4 * n;
    const int steer = StateIndex::kSteer;
    // out += b A_i (R x n times n x n) and the input gradients b f1_i and
    // b e_steer, column by column: A_i is sparse (x, y rows on the heading
    // only, each heading on the steering and the headings in front), so its
    // zeros are skipped, as in Stage.
    auto stage = [&](int i, Eigen::MatrixXd* out, auto speed_col, auto steer_col) {
      const double* A = A_step + static_cast<size_t>(i) * n * n;  // column-major
      const double* f = f_step + static_cast<size_t>(i) * n;
      for (int c = 0; c < n; ++c) {
        auto o = out->col(c);
        for (int r = 0; r < n; ++r) {
          const double a = A[c * n + r];
          if (a != 0.0) o.noalias() += a * bar_.col(r);
        }
      }
      for (int r = 0; r < n; ++r) {
        if (f[r] != 0.0) speed_col.noalias() += f[r] * bar_.col(r);
      }
      steer_col += bar_.col(steer);
    };
    // Stage 4: b = h/6 L; acc = xb4.
    bar_ = (h / 6.0) * lam_;
    acc_.setZero();
    stage(3, &acc_, w_node_speed_.col(j + 1), w_node_steer_.col(j + 1));
    // Stage 3: b = h/3 L + h xb4; xb3.
    bar_ = (h / 3.0) * lam_ + h * acc_;
    xb3_.setZero();
    stage(2, &xb3_, w_mid_speed_.col(j), w_mid_steer_.col(j));
    // Stage 2: b = h/3 L + h/2 xb3; xb2.
    bar_ = (h / 3.0) * lam_ + (0.5 * h) * xb3_;
    xb2_.setZero();
    stage(1, &xb2_, w_mid_speed_.col(j), w_mid_steer_.col(j));
    // Stage 1: b = h/6 L + h/2 xb2; xb1 into acc with the others.
    bar_ = (h / 6.0) * lam_ + (0.5 * h) * xb2_;
    acc_ += xb3_ + xb2_;
    stage(0, &acc_, w_node_speed_.col(j), w_node_steer_.col(j));
    lam_ += acc_;
  }
  J->leftCols(M).noalias() = w_node_speed_ * phi_node_matrix_;
  J->leftCols(M).noalias() += w_mid_speed_ * phi_mid_matrix_;
  J->rightCols(M).noalias() = w_node_steer_ * phi_node_matrix_;
  J->rightCols(M).noalias() += w_mid_steer_ * phi_mid_matrix_;
}

}  // namespace cartrailer
