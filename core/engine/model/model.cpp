#include "model/model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

namespace airmotor {

std::vector<Eigen::VectorXd> predictRecordsOsa(const Model& model, const RecordSet& records) {
  std::vector<Eigen::VectorXd> out;
  out.reserve(records.size());
  for (const Record& r : records)
    out.push_back(model.predictOsa(r.data));
  return out;
}

std::vector<Eigen::VectorXd> simulateRecords(const Model& model, const RecordSet& records) {
  std::vector<Eigen::VectorXd> out;
  out.reserve(records.size());
  for (const Record& r : records)
    out.push_back(model.simulate(r.data));
  return out;
}

std::vector<std::complex<double>> outputPolynomialPoles(const Eigen::VectorXd& a) {
  const Eigen::Index n = a.size();
  std::vector<std::complex<double>> roots;
  if (n == 0) return roots;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!a.allFinite()) return std::vector<std::complex<double>>(std::size_t(n), {nan, nan});
  // The companion matrix of z^n - a_1 z^(n-1) - ... - a_n: its characteristic polynomial.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  companion.row(0) = a.transpose();
  if (n > 1) companion.bottomLeftCorner(n - 1, n - 1).setIdentity();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success)
    return std::vector<std::complex<double>>(std::size_t(n), {nan, nan});
  const Eigen::VectorXcd values = solver.eigenvalues();
  roots.assign(values.data(), values.data() + values.size());
  std::sort(roots.begin(), roots.end(),
            [](const std::complex<double>& x, const std::complex<double>& y) {
              const double ax = std::abs(x), ay = std::abs(y);
              if (ax != ay) return ax > ay;
              if (x.imag() != y.imag()) return x.imag() > y.imag();
              return x.real() > y.real();
            });
  return roots;
}

bool insideUnitCircle(const std::vector<std::complex<double>>& poles) {
  return std::all_of(poles.begin(), poles.end(),
                     [](const std::complex<double>& z) { return std::abs(z) < 1.0; });
}

}  // namespace airmotor
