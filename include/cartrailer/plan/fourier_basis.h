#pragma once
// The control parameterization of paper eq. (3): each input is a truncated
// series in the path variable s in [0, 1],
//   u_j(s) = sum_i phi_i(s) lambda_{j,i},
// in one of two bases of M terms (InputBasis):
// - kFourier, the paper's: phi_0 = 1, phi_{2k-1} = cos(2 pi k s),
//   phi_{2k} = sin(2 pi k s), k = 1..(M-1)/2 (M odd). Periodic: u(0) = u(1),
//   so a maneuver whose first and last directions differ changes direction
//   next to an end as well, or has both ends at rest.
// - kCosine, the half-range cosine series: phi_k = cos(pi k s),
//   k = 0..M-1. The even extension of u to [-1, 1] is periodic, so u(0) and
//   u(1) are free (and u'(0) = u'(1) = 0): the same resolution (M-1 half
//   periods against (M-1)/2 whole ones) without the periodic series' ties
//   between the ends (../../docs/planner.md, "The input basis").
// Both are orthogonal on [0, 1] and on the N-point midpoint grid (N > M).
// Coefficients are stacked input by input: lambda = [lambda_speed (M), lambda_steer_rate (M)].
#include <Eigen/Dense>
#include <functional>
#include <string>

namespace cartrailer {

enum class InputBasis { kFourier, kCosine };

// "fourier", "cosine" (the scenario's spelling).
std::string ToString(InputBasis basis);

class FourierBasis {
 public:
  // num_terms: M >= 1, odd for kFourier. Throws Error otherwise.
  explicit FourierBasis(int num_terms, InputBasis kind = InputBasis::kFourier);
  int num_terms() const { return num_terms_; }
  InputBasis kind() const { return kind_; }
  // Total number of coefficients for `num_inputs` inputs.
  int num_coefficients(int num_inputs) const { return num_inputs * num_terms_; }
  // phi(s) into `phi` (size M).
  void Evaluate(double s, Eigen::Ref<Eigen::VectorXd> phi) const;
  Eigen::VectorXd Evaluate(double s) const;
  // d phi / ds into `dphi` (size M).
  void EvaluateDerivative(double s, Eigen::Ref<Eigen::VectorXd> dphi) const;
  // u(s) for the stacked coefficients of two inputs.
  Eigen::Vector2d Input(const Eigen::VectorXd& lambda, double s) const;
  // The orthogonal projection of two inputs `u(s)` onto the basis: the
  // stacked coefficients, by the midpoint rule on max(4096, 32 M) points
  // (the basis is orthogonal there: the projection is a sum over them).
  Eigen::VectorXd Project(const std::function<Eigen::Vector2d(double)>& u) const;

 private:
  int num_terms_;
  InputBasis kind_;
};

}  // namespace cartrailer
