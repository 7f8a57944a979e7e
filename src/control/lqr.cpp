#include "cartrailer/control/lqr.h"

#include <cmath>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer {
namespace {

std::string Size(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

// Throws unless M is n x n, finite, symmetric (to 1e-12 relative) and has a
// non-negative diagonal.
void RequireWeight(const Eigen::MatrixXd& M, Eigen::Index n, const std::string& name) {
  Require(M.rows() == n && M.cols() == n, "FiniteHorizonLqr: " + name + " is " + Size(M) +
                                              "; expected " + std::to_string(n) + " x " +
                                              std::to_string(n) + " (state_dim)");
  Require(M.allFinite(), "FiniteHorizonLqr: " + name + " holds a non-finite value");
  const double scale = M.cwiseAbs().maxCoeff();
  Require((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale,
          "FiniteHorizonLqr: " + name + " is not symmetric; pass (M + M') / 2");
  for (Eigen::Index i = 0; i < n; ++i) {
    std::ostringstream msg;
    msg << "FiniteHorizonLqr: " << name << "(" << i << "," << i << ") = " << M(i, i)
        << " must be >= 0; a weight is non-negative";
    Require(M(i, i) >= 0, msg.str());
  }
}

// P <- (P + P') / 2 in place, without a temporary.
void Symmetrize(Eigen::MatrixXd* P) {
  const Eigen::Index n = P->rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double mean = 0.5 * ((*P)(i, j) + (*P)(j, i));
      (*P)(i, j) = mean;
      (*P)(j, i) = mean;
    }
  }
}

}  // namespace

std::string ToString(LqrStatus status) {
  switch (status) {
    case LqrStatus::kSuccess:
      return "success";
    case LqrStatus::kBreakdown:
      return "breakdown";
  }
  return "unknown";
}

FiniteHorizonLqrResult FiniteHorizonLqr(const std::vector<Eigen::MatrixXd>& A,
                                        const std::vector<Eigen::MatrixXd>& B,
                                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                        const Eigen::MatrixXd& P_N,
                                        const FiniteHorizonLqrOptions& options) {
  Require(!A.empty(), "FiniteHorizonLqr: A is empty; give one A_k per step (N >= 1)");
  Require(A.size() == B.size(), "FiniteHorizonLqr: A has " + std::to_string(A.size()) +
                                    " matrices and B " + std::to_string(B.size()) +
                                    "; give one (A_k, B_k) pair per step");
  const Eigen::Index n = A[0].rows();
  const Eigen::Index m = B[0].cols();
  Require(n >= 1 && m >= 1, "FiniteHorizonLqr: A[0] is " + Size(A[0]) + " and B[0] " +
                                Size(B[0]) + "; expected n x n and n x m with n, m >= 1");
  const int N = static_cast<int>(A.size());
  // Messages built only on failure: the check of N steps allocates nothing.
  for (int k = 0; k < N; ++k) {
    Require(A[k].rows() == n && A[k].cols() == n, [&] {
      return "FiniteHorizonLqr: A[" + std::to_string(k) + "] is " + Size(A[k]) + "; expected " +
             std::to_string(n) + " x " + std::to_string(n) + " as A[0]";
    });
    Require(B[k].rows() == n && B[k].cols() == m, [&] {
      return "FiniteHorizonLqr: B[" + std::to_string(k) + "] is " + Size(B[k]) + "; expected " +
             std::to_string(n) + " x " + std::to_string(m) + " as B[0]";
    });
    Require(A[k].allFinite() && B[k].allFinite(), [&] {
      const std::string ks = std::to_string(k);
      return "FiniteHorizonLqr: A[" + ks + "] or B[" + ks + "] holds a non-finite value";
    });
  }
  RequireWeight(Q, n, "Q");
  RequireWeight(P_N, n, "P_N");
  Require(R.rows() == m && R.cols() == m,
          "FiniteHorizonLqr: R is " + Size(R) + "; expected " + std::to_string(m) + " x " +
              std::to_string(m) + " (inputs)");
  Require(R.allFinite() && (R - R.transpose()).cwiseAbs().maxCoeff() <=
                               1e-12 * R.cwiseAbs().maxCoeff(),
          "FiniteHorizonLqr: R must be finite and symmetric");
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  llt.compute(R);
  Require(llt.info() == Eigen::Success && R.diagonal().minCoeff() > 0,
          "FiniteHorizonLqr: R is not positive definite (a control weight is <= 0); give "
          "every input a weight > 0");

  // Everything sized once; the loop below allocates nothing.
  FiniteHorizonLqrResult result;
  result.K.assign(N, Eigen::MatrixXd::Zero(m, n));
  const int num_P = options.keep_cost_to_go ? N + 1 : 2;
  result.P.assign(num_P, Eigen::MatrixXd::Zero(n, n));
  Eigen::MatrixXd PA(n, n), PB(n, m), AmBK(n, n);
  Eigen::MatrixXd S(m, m);
  // Slots of P_{k+1} and P_k in result.P (ping-pong when not keeping all).
  const auto slot = [&](int k) { return options.keep_cost_to_go ? k : k % 2; };
  result.P[slot(N)] = P_N;
  for (int k = N - 1; k >= 0; --k) {
    const Eigen::MatrixXd& P_next = result.P[slot(k + 1)];
    Eigen::MatrixXd& P = result.P[slot(k)];
    Eigen::MatrixXd& K = result.K[k];
    PA.noalias() = P_next * A[k];
    PB.noalias() = P_next * B[k];
    // S = B' P B + R, the Hessian of the stage cost in u (eq. 15).
    S = R;
    S.noalias() += B[k].transpose() * PB;
    llt.compute(S);
    // K = S^-1 B' P A = S^-1 (P B)' A (P symmetric).
    K.noalias() = PB.transpose() * A[k];
    if (llt.info() == Eigen::Success) llt.solveInPlace(K);
    // P_k = A' P (A - B K) + Q = (P A)' (A - B K) + Q.
    AmBK = A[k];
    AmBK.noalias() -= B[k] * K;
    P = Q;
    P.noalias() += PA.transpose() * AmBK;
    Symmetrize(&P);
    if (llt.info() != Eigen::Success || !K.allFinite() || !P.allFinite()) {
      result.status = LqrStatus::kBreakdown;
      result.failed_step = k;
      for (int j = 0; j <= k; ++j) result.K[j].setZero();
      P.setZero();
      break;
    }
  }
  if (!options.keep_cost_to_go) {
    // P_0 sits in slot 0 (0 % 2); drop the other slot.
    result.P.resize(1);
  }
  return result;
}

}  // namespace cartrailer
