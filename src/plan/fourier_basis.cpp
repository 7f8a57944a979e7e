#include "cartrailer/plan/fourier_basis.h"

#include <cmath>
#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {

std::string ToString(InputBasis basis) { return basis == InputBasis::kCosine ? "cosine" : "fourier"; }

FourierBasis::FourierBasis(int num_terms, InputBasis kind) : num_terms_(num_terms), kind_(kind) {
  if (kind == InputBasis::kCosine) {
    Require(num_terms >= 1, "planner.fourier_terms = " + std::to_string(num_terms) + " must be >= 1; try 31");
    return;
  }
  Require(num_terms >= 1 && num_terms % 2 == 1,
          "planner.fourier_terms = " + std::to_string(num_terms) +
              " must be odd and >= 1 (the constant, then cos and sin pairs); try 31");
}

void FourierBasis::Evaluate(double s, Eigen::Ref<Eigen::VectorXd> phi) const {
  phi[0] = 1.0;
  if (kind_ == InputBasis::kCosine) {
    // cos(pi k s) by the Chebyshev recurrence c_{k+1} = 2 c_1 c_k - c_{k-1}
    // (one cos call).
    if (num_terms_ < 2) return;
    const double c1 = std::cos(M_PI * s);
    phi[1] = c1;
    for (int k = 2; k < num_terms_; ++k) phi[k] = 2 * c1 * phi[k - 1] - phi[k - 2];
    return;
  }
  // cos/sin of 2 pi k s by the angle-addition recurrence (one sincos call).
  const double c1 = std::cos(2 * M_PI * s), s1 = std::sin(2 * M_PI * s);
  double ck = 1.0, sk = 0.0;
  for (int k = 1; 2 * k <= num_terms_ - 1; ++k) {
    const double c = ck * c1 - sk * s1;
    const double sn = sk * c1 + ck * s1;
    ck = c;
    sk = sn;
    phi[2 * k - 1] = ck;
    phi[2 * k] = sk;
  }
}

Eigen::VectorXd FourierBasis::Evaluate(double s) const {
  Eigen::VectorXd phi(num_terms_);
  Evaluate(s, phi);
  return phi;
}

void FourierBasis::EvaluateDerivative(double s, Eigen::Ref<Eigen::VectorXd> dphi) const {
  dphi[0] = 0.0;
  if (kind_ == InputBasis::kCosine) {
    // d/ds cos(pi k s) = -pi k sin(pi k s), sin(pi k s) by the same
    // recurrence from sin(pi s).
    if (num_terms_ < 2) return;
    const double c1 = std::cos(M_PI * s), s1 = std::sin(M_PI * s);
    double prev = 0.0, cur = s1;  // sin(0), sin(pi s)
    dphi[1] = -M_PI * cur;
    for (int k = 2; k < num_terms_; ++k) {
      const double next = 2 * c1 * cur - prev;
      prev = cur;
      cur = next;
      dphi[k] = -M_PI * k * cur;
    }
    return;
  }
  const Eigen::VectorXd phi = Evaluate(s);
  for (int k = 1; 2 * k <= num_terms_ - 1; ++k) {
    dphi[2 * k - 1] = -2 * M_PI * k * phi[2 * k];
    dphi[2 * k] = 2 * M_PI * k * phi[2 * k - 1];
  }
}

Eigen::Vector2d FourierBasis::Input(const Eigen::VectorXd& lambda, double s) const {
  const Eigen::VectorXd phi = Evaluate(s);
  return {phi.dot(lambda.head(num_terms_)), phi.dot(lambda.segment(num_terms_, num_terms_))};
}

}  // namespace cartrailer
