#pragma once
// Complex eigen-decompositions and condition numbers for the independent
// reference solutions of tests/control (lqr_test.cpp, tracking_test.cpp).
// Compiled once in spectral.cpp: Eigen's complex solvers are the most
// expensive templates of the test build to instantiate.
#include <Eigen/Dense>

namespace cartrailer::test_support {

struct ComplexEigen {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;  // unit columns, one per value
};

// The eigenvalues and eigenvectors of a real square matrix.
ComplexEigen Eig(const Eigen::MatrixXd& M);

// The 2-norm condition number (largest over smallest singular value).
double Cond(const Eigen::MatrixXcd& M);

// A B^-1 for square invertible B.
Eigen::MatrixXcd RightDivide(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B);

}  // namespace cartrailer::test_support
