#include "cartrailer/plan/path_integrator.h"

#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {

PathIntegrator::PathIntegrator(const Vehicle& vehicle, const FourierBasis& basis, int num_steps)
    : vehicle_(vehicle), basis_(basis), num_steps_(num_steps) {
  Require(num_steps >= 1, "planner.steps = " + std::to_string(num_steps) +
                              " must be >= 1; try 400");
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

Eigen::VectorXd PathIntegrator::HalfStep(const Eigen::VectorXd& xk, const Eigen::VectorXd& lambda,
                                         int k) const {
  const double h = 0.5 / num_steps_;
  const int n = vehicle_.state_dim();
  Eigen::VectorXd f1(n);
  auto F = [&](const Eigen::VectorXd& xs, const Eigen::Vector2d& u) {
    vehicle_.DriveColumn(xs, &f1, nullptr);
    Eigen::VectorXd out = u[InputIndex::kSpeed] * f1;
    out[StateIndex::kSteer] += u[InputIndex::kSteerRate];
    return out;
  };
  const Eigen::Vector2d u0 = InputFrom(lambda, phi_node_[k]);
  const Eigen::Vector2d uq = InputFrom(lambda, phi_quarter_[k]);
  const Eigen::Vector2d um = InputFrom(lambda, phi_mid_[k]);
  const Eigen::VectorXd k1 = F(xk, u0);
  const Eigen::VectorXd k2 = F(xk + 0.5 * h * k1, uq);
  const Eigen::VectorXd k3 = F(xk + 0.5 * h * k2, uq);
  const Eigen::VectorXd k4 = F(xk + h * k3, um);
  return xk + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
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
