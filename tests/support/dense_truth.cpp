#include "support/dense_truth.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

namespace airmotor::test {

Eigen::VectorXd leastSquaresByQr(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return a.colPivHouseholderQr().solve(b);
}

Eigen::VectorXd solveByLu(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return a.fullPivLu().solve(b);
}

Eigen::VectorXd solveSymmetric(const Eigen::MatrixXd& s, const Eigen::VectorXd& b) {
  return s.ldlt().solve(b);
}

Eigen::MatrixXd inverseOf(const Eigen::MatrixXd& a) {
  return a.partialPivLu().inverse();
}

SymmetricEigen symmetricEigen(const Eigen::MatrixXd& s) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s);
  return {eig.eigenvalues(), eig.eigenvectors()};
}

Eigen::MatrixXd orthonormalColumns(const Eigen::MatrixXd& a) {
  return Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ() *
         Eigen::MatrixXd::Identity(a.rows(), a.cols());
}

}  // namespace airmotor::test
