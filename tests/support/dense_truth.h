#pragma once
// Eigen's dense decompositions, as independent truths for the tests, compiled once.
//
// Each decomposition costs 3-10 s to instantiate in a file that uses it (column-pivoting QR 8 s,
// the symmetric eigensolver 9.5 s, at -O3), and a dozen test files used one: a test calls these
// instead, and the templates are built once, here.

#include <Eigen/Core>

namespace airmotor::test {

/// The least-squares solution of a x = b by column-pivoting Householder QR of a itself (not
/// through the normal equations); the minimum-norm basic solution when a is rank-deficient.
Eigen::VectorXd leastSquaresByQr(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

/// The solution of a x = b for a square a, by LU with full pivoting.
Eigen::VectorXd solveByLu(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

/// The solution of s x = b for a symmetric s, by the LDL' decomposition with pivoting.
Eigen::VectorXd solveSymmetric(const Eigen::MatrixXd& s, const Eigen::VectorXd& b);

/// The inverse of a square, invertible a (LU with partial pivoting).
Eigen::MatrixXd inverseOf(const Eigen::MatrixXd& a);

/// Eigenvalues (ascending) and orthonormal eigenvectors (columns) of a symmetric matrix.
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
SymmetricEigen symmetricEigen(const Eigen::MatrixXd& s);

/// An orthonormal basis of a's column space when a has full column rank: the first a.cols()
/// columns of the Q of a's Householder QR.
Eigen::MatrixXd orthonormalColumns(const Eigen::MatrixXd& a);

}  // namespace airmotor::test
