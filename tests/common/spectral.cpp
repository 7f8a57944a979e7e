#include "spectral.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace cartrailer::test_support {

ComplexEigen Eig(const Eigen::MatrixXd& M) {
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(M);
  return {es.eigenvalues(), es.eigenvectors()};
}

double Cond(const Eigen::MatrixXcd& M) {
  const Eigen::VectorXd sv = M.jacobiSvd().singularValues();
  return sv[0] / sv[sv.size() - 1];
}

Eigen::MatrixXcd RightDivide(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
  // A B^-1 = (B^-T A^T)^T.
  return B.transpose().partialPivLu().solve(A.transpose()).transpose();
}

}  // namespace cartrailer::test_support
