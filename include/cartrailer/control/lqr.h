#pragma once
// Finite-horizon discrete LQR by the backward Riccati recursion of paper
// section IV-A, eqs. (15)-(16), for the time-varying system
//   delta x_{k+1} = A_k delta x_k + B_k delta u_k,  k = 0..N-1 (eq. 13),
// minimizing J = 1/2 x_N' P_N x_N + 1/2 sum_k (x_k' Q x_k + u_k' R u_k)
// (eq. 15) with the feedback delta u_k = -K_k delta x_k (eq. 16).
// Modelled on Drake's systems/controllers/finite_horizon_linear_quadratic_regulator.h.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace cartrailer {

enum class LqrStatus {
  // Every step k = N-1..0 produced finite K_k and P_k.
  kSuccess,
  // At step `failed_step` the matrix B_k' P_{k+1} B_k + R was not
  // numerically positive definite (Cholesky failed) or a result was not
  // finite. Gains and cost-to-go of the steps after it (k > failed_step) are
  // valid; those at and before it are left zero.
  kBreakdown,
};
std::string ToString(LqrStatus status);

struct FiniteHorizonLqrOptions {
  // When true, Result::P holds every P_k (k = 0..N); when false only P_0
  // (memory: N+1 n x n matrices otherwise). Default true.
  bool keep_cost_to_go = true;
};

struct FiniteHorizonLqrResult {
  LqrStatus status = LqrStatus::kSuccess;
  // Step of the breakdown when status is kBreakdown, else -1.
  int failed_step = -1;
  // K_k, k = 0..N-1: m x n feedback gains, delta u_k = -K_k delta x_k.
  std::vector<Eigen::MatrixXd> K;
  // P_k, k = 0..N (P[N] = P_N): n x n symmetric cost-to-go matrices,
  // J*_k(x) = 1/2 x' P_k x. Only P_0 when keep_cost_to_go is false.
  std::vector<Eigen::MatrixXd> P;
};

// Runs the recursion (paper, after eq. 15)
//   K_k = (B_k' P_{k+1} B_k + R)^-1 B_k' P_{k+1} A_k
//   P_k = A_k' P_{k+1} (A_k - B_k K_k) + Q,       P_N given,
// with P_k symmetrized every step; everything is sized before the loop and
// nothing is allocated inside it.
// Preconditions (each throws Error naming the argument): A non-empty, every
// A[k] n x n and B[k] n x m (m >= 1) with A.size() == B.size(), all finite;
// Q and P_N n x n symmetric with non-negative diagonal; R m x m symmetric
// positive definite. (Q >= 0 and P_N >= 0 beyond their diagonals are the
// caller's to ensure; diagonal weights, the paper's choice, satisfy them.)
FiniteHorizonLqrResult FiniteHorizonLqr(const std::vector<Eigen::MatrixXd>& A,
                                        const std::vector<Eigen::MatrixXd>& B,
                                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                        const Eigen::MatrixXd& P_N,
                                        const FiniteHorizonLqrOptions& options = {});

}  // namespace cartrailer
