#include "model/narx.h"

#include <algorithm>
#include <cassert>
#include <sstream>
#include <utility>
#include <vector>

namespace airmotor {

int NarxStructure::maxLag() const {
  return std::max(ny, nk + nu - 1);
}

int NarxStructure::regressorSize() const {
  return ny + nu * inputs;
}

std::string NarxStructure::validate() const {
  std::ostringstream msg;
  if (ny < 0 || ny > kMaxLag) {
    msg << "The number of output lags ny must be 0 to " << kMaxLag << ", not " << ny << '.';
  } else if (nu < 1 || nu > kMaxLag) {
    msg << "The number of input lags nu must be 1 to " << kMaxLag << ", not " << nu << '.';
  } else if (nk < 0 || nk > kMaxLag) {
    msg << "The input delay nk must be 0 to " << kMaxLag << ", not " << nk << '.';
  } else if (inputs < 1 || inputs > kMaxInputs) {
    msg << "A NARX model needs 1 to " << kMaxInputs << " input channels, not " << inputs << '.';
  }
  return msg.str();
}

void fillNarxRegressor(const NarxStructure& s, const Eigen::MatrixXd& u, const Eigen::VectorXd& y,
                       Eigen::Index k, double* out) {
  assert(k >= s.maxLag() && k < u.rows() && u.cols() == s.inputs);
  for (int i = 1; i <= s.ny; ++i)
    *out++ = y(k - i);
  for (int j = 0; j < s.inputs; ++j) {
    const double* column = u.col(j).data();
    for (int i = 0; i < s.nu; ++i)
      *out++ = column[k - s.nk - i];
  }
}

Eigen::MatrixXd narxRegressors(const NarxStructure& s, const Eigen::MatrixXd& u,
                               const Eigen::VectorXd& y) {
  assert(u.rows() == y.size() && u.cols() == s.inputs);
  const Eigen::Index lag = s.maxLag();
  const Eigen::Index rows = std::max<Eigen::Index>(0, u.rows() - lag);
  // Built column by column: each column is a shifted segment of one signal.
  Eigen::MatrixXd x(rows, s.regressorSize());
  if (rows == 0) return x;
  Eigen::Index c = 0;
  for (int i = 1; i <= s.ny; ++i)
    x.col(c++) = y.segment(lag - i, rows);
  for (int j = 0; j < s.inputs; ++j)
    for (int i = 0; i < s.nu; ++i)
      x.col(c++) = u.col(j).segment(lag - s.nk - i, rows);
  return x;
}

Eigen::VectorXd narxTargets(const NarxStructure& s, const Eigen::VectorXd& y) {
  const Eigen::Index lag = s.maxLag();
  return y.tail(std::max<Eigen::Index>(0, y.size() - lag));
}

void stackedNarxRegressors(const NarxStructure& s, const RecordSet& records,
                           const Normalisation* scaling, Eigen::MatrixXd& regressors,
                           Eigen::VectorXd& targets) {
  // The inputs (N x inputs) and output 0 of a record, scaled or in engineering units.
  const auto signals = [scaling](const TimeSeries& data) {
    if (scaling)
      return std::pair{normalisedInputs(*scaling, data), normalisedOutput(*scaling, data)};
    return std::pair{data.inputMatrix(), Eigen::VectorXd(data.y(0))};
  };
  if (records.size() == 1) {
    const auto [u, y] = signals(records.front());
    regressors = narxRegressors(s, u, y);
    targets = narxTargets(s, y);
    return;
  }
  Eigen::Index rows = 0;
  for (const Record& r : records)
    rows += std::max<Eigen::Index>(0, r.data.size() - s.maxLag());
  regressors.resize(rows, s.regressorSize());
  targets.resize(rows);
  Eigen::Index at = 0;
  for (const Record& r : records) {
    if (r.data.size() <= s.maxLag()) continue;
    const auto [u, y] = signals(r.data);
    const Eigen::MatrixXd x = narxRegressors(s, u, y);
    regressors.middleRows(at, x.rows()) = x;
    targets.segment(at, x.rows()) = narxTargets(s, y);
    at += x.rows();
  }
}

Eigen::VectorXd simulateNarx(const NarxStructure& s, const Eigen::MatrixXd& u,
                             const Eigen::VectorXd& yInitial, const NarxFunction& f) {
  const Eigen::Index n = u.rows();
  const Eigen::Index lag = std::min<Eigen::Index>(n, s.maxLag());
  assert(yInitial.size() >= lag);
  Eigen::VectorXd y(n);
  y.head(lag) = yInitial.head(lag);
  std::vector<double> regressor(static_cast<std::size_t>(s.regressorSize()));
  for (Eigen::Index k = lag; k < n; ++k) {
    fillNarxRegressor(s, u, y, k, regressor.data());
    y(k) = f(regressor.data());
  }
  return y;
}

Eigen::VectorXd predictNarxOsa(const NarxStructure& s, const Eigen::MatrixXd& u,
                               const Eigen::VectorXd& y, const NarxFunction& f) {
  const Eigen::Index n = u.rows();
  assert(y.size() == n);
  const Eigen::Index lag = std::min<Eigen::Index>(n, s.maxLag());
  Eigen::VectorXd out(n);
  out.head(lag) = y.head(lag);
  std::vector<double> regressor(static_cast<std::size_t>(s.regressorSize()));
  for (Eigen::Index k = lag; k < n; ++k) {
    fillNarxRegressor(s, u, y, k, regressor.data());
    out(k) = f(regressor.data());
  }
  return out;
}

NarxHistory::NarxHistory(const NarxStructure& s, const Normalisation* scaling)
    : s_(s),
      scaled_(scaling != nullptr),
      y_(std::size_t(s.ny), 0.0),
      u_(std::size_t(s.inputs) * std::size_t(std::max(2, s.nk + s.nu)), 0.0),
      x_(std::size_t(s.regressorSize()), 0.0) {
  assert(s.validate().empty());
  if (scaling) {
    assert(checkNarxNormalisation(s, *scaling).empty());
    scaling_ = *scaling;
  }
}

double NarxHistory::scaleInput(int j, double u) const {
  return scaled_ ? scaling_.inputs[std::size_t(j)].apply(u) : u;
}

double NarxHistory::scaleOutput(double y) const {
  return scaled_ ? scaling_.outputs[0].apply(y) : y;
}

void NarxHistory::reset(double y, const double* u) {
  std::fill(y_.begin(), y_.end(), scaleOutput(y));
  const auto block = std::size_t(blockSize());
  for (int j = 0; j < s_.inputs; ++j) {
    const auto first = u_.begin() + std::ptrdiff_t(std::size_t(j) * block);
    std::fill(first, first + std::ptrdiff_t(block), scaleInput(j, u[j]));
  }
}

void NarxHistory::reset(const TimeSeries& data, Eigen::Index k) {
  assert(data.inputs().size() == std::size_t(s_.inputs) && !data.outputs().empty());
  assert(k >= std::max(s_.maxLag() - 1, 0) && k < data.size());
  const Eigen::VectorXd& y = data.y(0);
  for (int i = 0; i < s_.ny; ++i)
    y_[std::size_t(i)] = scaleOutput(y(k - i));
  const int block = blockSize();
  for (int j = 0; j < s_.inputs; ++j) {
    const Eigen::VectorXd& u = data.u(std::size_t(j));
    // Entries 0 and 1 (u(k+1), u(k)) come with the next step; u(k-m) at m + 1.
    for (int m = 1; m + 1 < block; ++m)
      u_[std::size_t(j * block + m + 1)] = scaleInput(j, u(k - m));
  }
}

const double* NarxHistory::regressor(const double* u, const double* next) {
  double* out = x_.data();
  for (int i = 0; i < s_.ny; ++i)
    *out++ = y_[std::size_t(i)];
  const int block = blockSize();
  for (int j = 0; j < s_.inputs; ++j) {
    double* h = u_.data() + std::ptrdiff_t(j) * block;
    h[1] = scaleInput(j, u[j]);
    h[0] = s_.nk == 0 ? scaleInput(j, next[j]) : h[1];  // h[0] is not in the regressor otherwise
    // u(k+1-nk-i) for i = 0 .. nu-1 is at nk + i.
    for (int i = 0; i < s_.nu; ++i)
      *out++ = h[s_.nk + i];
  }
  return x_.data();
}

void NarxHistory::push(double y) {
  if (s_.ny > 0) {
    std::copy_backward(y_.begin(), y_.end() - 1, y_.end());
    y_[0] = y;
  }
  const int block = blockSize();
  for (int j = 0; j < s_.inputs; ++j) {
    double* h = u_.data() + std::ptrdiff_t(j) * block;
    std::copy_backward(h, h + block - 1, h + block);
  }
}

std::string checkNarxNormalisation(const NarxStructure& s, const Normalisation& n) {
  if (n.inputs.size() == static_cast<std::size_t>(s.inputs) && !n.outputs.empty()) return {};
  std::ostringstream msg;
  msg << "The normalisation covers " << n.inputs.size() << " input"
      << (n.inputs.size() == 1 ? "" : "s") << " and " << n.outputs.size() << " output"
      << (n.outputs.size() == 1 ? "" : "s") << ", but the model needs " << s.inputs << " input"
      << (s.inputs == 1 ? "" : "s") << " and one output.";
  return msg.str();
}

std::string checkNarxData(const NarxStructure& s, const Normalisation& n, const TimeSeries& data) {
  std::ostringstream msg;
  const auto inputs = static_cast<std::size_t>(s.inputs);
  if (data.inputs().size() != inputs) {
    msg << "The model has " << s.inputs << " input channel" << (s.inputs == 1 ? "" : "s")
        << ", but the data has " << data.inputs().size() << '.';
  } else if (data.outputs().empty()) {
    msg << "The data has no output channel.";
  } else {
    return checkNarxNormalisation(s, n);
  }
  return msg.str();
}

Eigen::MatrixXd normalisedInputs(const Normalisation& n, const TimeSeries& data) {
  assert(n.inputs.size() == data.inputs().size());
  Eigen::MatrixXd u(data.size(), static_cast<Eigen::Index>(data.inputs().size()));
  for (std::size_t j = 0; j < data.inputs().size(); ++j)
    u.col(static_cast<Eigen::Index>(j)) = n.inputs[j].apply(data.u(j));
  return u;
}

Eigen::VectorXd normalisedOutput(const Normalisation& n, const TimeSeries& data) {
  assert(!n.outputs.empty() && !data.outputs().empty());
  return n.outputs[0].apply(data.y(0));
}

std::vector<std::string> narxRegressorNames(const NarxStructure& s) {
  const auto lagged = [](std::string name, int lag) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on chained operator+.
    name.append(lag == 0 ? "(k" : "(k-");
    if (lag != 0) name.append(std::to_string(lag));
    name.append(")");
    return name;
  };
  std::vector<std::string> names;
  for (int i = 1; i <= s.ny; ++i)
    names.push_back(lagged("y", i));
  for (int j = 0; j < s.inputs; ++j) {
    std::string u = "u";
    if (s.inputs > 1) u.append(std::to_string(j + 1));
    for (int i = 0; i < s.nu; ++i)
      names.push_back(lagged(u, s.nk + i));
  }
  return names;
}

}  // namespace airmotor
