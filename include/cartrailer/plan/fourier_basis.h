#pragma once
// The control parameterization of paper eq. (3): each input is a truncated
// Fourier series in the path variable s in [0, 1],
//   u_j(s) = sum_i phi_i(s) lambda_{j,i},
// phi_0 = 1, phi_{2k-1} = cos(2 pi k s), phi_{2k} = sin(2 pi k s), k = 1..(M-1)/2.
// Coefficients are stacked input by input: lambda = [lambda_speed (M), lambda_steer_rate (M)].
#include <Eigen/Dense>

namespace cartrailer {

class FourierBasis {
 public:
  // num_terms: M, odd and >= 1. Throws Error otherwise.
  explicit FourierBasis(int num_terms);
  int num_terms() const { return num_terms_; }
  // Total number of coefficients for `num_inputs` inputs.
  int num_coefficients(int num_inputs) const { return num_inputs * num_terms_; }
  // phi(s) into `phi` (size M).
  void Evaluate(double s, Eigen::Ref<Eigen::VectorXd> phi) const;
  Eigen::VectorXd Evaluate(double s) const;
  // u(s) for the stacked coefficients of two inputs.
  Eigen::Vector2d Input(const Eigen::VectorXd& lambda, double s) const;

 private:
  int num_terms_;
};

}  // namespace cartrailer
