#include "cartrailer/plan/fourier_basis.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

// cos/sin of 2 pi k s, k = 1..(M-1)/2, by the angle-addition recurrence (one
// sincos call): pair(k, cos, sin) for each.
template <typename Pair>
void FourierPairs(double s, int num_terms, Pair pair) {
  const double c1 = std::cos(2 * M_PI * s), s1 = std::sin(2 * M_PI * s);
  double ck = 1.0, sk = 0.0;
  for (int k = 1; 2 * k <= num_terms - 1; ++k) {
    const double c = ck * c1 - sk * s1;
    const double sn = sk * c1 + ck * s1;
    ck = c;
    sk = sn;
    pair(k, ck, sk);
  }
}

}  // namespace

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
  FourierPairs(s, num_terms_, [&](int k, double ck, double sk) {
    phi[2 * k - 1] = ck;
    phi[2 * k] = sk;
  });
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
  FourierPairs(s, num_terms_, [&](int k, double ck, double sk) {
    dphi[2 * k - 1] = -2 * M_PI * k * sk;
    dphi[2 * k] = 2 * M_PI * k * ck;
  });
}

Eigen::VectorXd FourierBasis::Project(const std::function<Eigen::Vector2d(double)>& u) const {
  const int M = num_terms_;
  const int K = std::max(4096, 32 * M);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * M);
  Eigen::VectorXd phi(M), norm = Eigen::VectorXd::Zero(M);
  for (int j = 0; j < K; ++j) {
    const double s = (j + 0.5) / K;
    Evaluate(s, phi);
    const Eigen::Vector2d v = u(s);
    lambda.head(M) += v[0] * phi;
    lambda.tail(M) += v[1] * phi;
    norm += phi.cwiseAbs2();
  }
  lambda.head(M).array() /= norm.array();
  lambda.tail(M).array() /= norm.array();
  return lambda;
}

Eigen::Vector2d FourierBasis::Input(const Eigen::VectorXd& lambda, double s) const {
  const Eigen::VectorXd phi = Evaluate(s);
  return {phi.dot(lambda.head(num_terms_)), phi.dot(lambda.segment(num_terms_, num_terms_))};
}

}  // namespace cartrailer
