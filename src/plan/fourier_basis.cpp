#include "cartrailer/plan/fourier_basis.h"

#include <cmath>
#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {

FourierBasis::FourierBasis(int num_terms) : num_terms_(num_terms) {
  Require(num_terms >= 1 && num_terms % 2 == 1,
          "planner.fourier_terms = " + std::to_string(num_terms) +
              " must be odd and >= 1 (the constant, then cos and sin pairs); try 31");
}

void FourierBasis::Evaluate(double s, Eigen::Ref<Eigen::VectorXd> phi) const {
  phi[0] = 1.0;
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

Eigen::Vector2d FourierBasis::Input(const Eigen::VectorXd& lambda, double s) const {
  const Eigen::VectorXd phi = Evaluate(s);
  return {phi.dot(lambda.head(num_terms_)), phi.dot(lambda.segment(num_terms_, num_terms_))};
}

}  // namespace cartrailer
