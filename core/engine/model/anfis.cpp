// The first-order TSK model (model/anfis.h): its parts, parameters, evaluation and premise
// gradient. Membership functions are model/membership.cpp, the initial models anfis_init.cpp.
#include "model/anfis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/numbers.h"

namespace airmotor {

namespace {

constexpr double kNoFiring = 1e-300;  // sum of firing strengths below which no rule fires

}  // namespace

std::string Anfis::validate() const {
  std::ostringstream msg;
  if (mfs_.empty()) return "An ANFIS needs at least one input.";
  for (std::size_t j = 0; j < mfs_.size(); ++j) {
    if (mfs_[j].empty()) {
      msg << "Input " << j + 1 << " has no membership function.";
      return msg.str();
    }
    for (std::size_t k = 0; k < mfs_[j].size(); ++k) {
      if (std::string e = mfs_[j][k].validate(); !e.empty()) {
        msg << "Input " << j + 1 << ", membership function " << k + 1 << ": " << e << '.';
        return msg.str();
      }
    }
  }
  if (rules_.empty()) return "An ANFIS needs at least one rule.";
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const Rule& rule = rules_[r];
    if (rule.mf.size() != mfs_.size()) {
      msg << "Rule " << r + 1 << " has " << rule.mf.size() << " antecedents for " << mfs_.size()
          << " inputs.";
      return msg.str();
    }
    for (std::size_t j = 0; j < mfs_.size(); ++j) {
      if (rule.mf[j] < 0 || rule.mf[j] >= int(mfs_[j].size())) {
        msg << "Rule " << r + 1 << " names membership function "
            << static_cast<long long>(rule.mf[j]) + 1 << " of input " << j + 1 << ", which has "
            << mfs_[j].size() << ".";
        return msg.str();
      }
    }
    if (rule.consequent.size() != Eigen::Index(mfs_.size()) + 1 || !rule.consequent.allFinite()) {
      msg << "Rule " << r + 1 << " needs " << mfs_.size() + 1 << " finite consequent coefficients.";
      return msg.str();
    }
  }
  return {};
}

Result<Anfis> Anfis::fromParts(std::vector<std::vector<Membership>> mfs, std::vector<Rule> rules) {
  Anfis a;
  a.mfs_ = std::move(mfs);
  a.rules_ = std::move(rules);
  if (std::string e = a.validate(); !e.empty()) return Error{e};
  const auto n = Eigen::Index(a.mfs_.size());
  a.lo_ = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  a.hi_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  return a;
}

Status Anfis::setRanges(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  if (lo.size() != inputCount() || hi.size() != inputCount())
    return Error{"give a range for every input"};
  for (int j = 0; j < inputCount(); ++j) {
    if (!(lo(j) < hi(j))) {
      std::ostringstream msg;
      msg << "Input " << j + 1 << "'s range must have lo < hi, got " << lo(j) << " .. " << hi(j)
          << ".";
      return Error{msg.str()};
    }
  }
  lo_ = lo;
  hi_ = hi;
  return {};
}

Eigen::MatrixXd Anfis::clipped(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd c(X.rows(), X.cols());
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    c.col(j) = X.col(j).cwiseMax(lo_(j)).cwiseMin(hi_(j));
  return c;
}

void Anfis::setConsequent(int rule, const Eigen::VectorXd& c) {
  rules_[std::size_t(rule)].consequent = c;
}

Eigen::Index Anfis::premiseCount() const {
  Eigen::Index n = 0;
  for (const auto& input : mfs_)
    for (const Membership& m : input)
      n += m.parameterCount();
  return n;
}

Eigen::VectorXd Anfis::premiseParameters() const {
  Eigen::VectorXd p(premiseCount());
  Eigen::Index at = 0;
  for (const auto& input : mfs_)
    for (const Membership& m : input)
      for (int i = 0; i < m.parameterCount(); ++i)
        p(at++) = m.p[std::size_t(i)];
  return p;
}

void Anfis::setPremiseParameters(const Eigen::VectorXd& p) {
  Eigen::Index at = 0;
  for (auto& input : mfs_)
    for (Membership& m : input)
      for (int i = 0; i < m.parameterCount(); ++i)
        m.p[std::size_t(i)] = p(at++);
}

Eigen::VectorXd Anfis::consequentParameters() const {
  Eigen::VectorXd c(consequentCount());
  const Eigen::Index width = inputCount() + 1;
  for (std::size_t r = 0; r < rules_.size(); ++r)
    c.segment(Eigen::Index(r) * width, width) = rules_[r].consequent;
  return c;
}

void Anfis::setConsequentParameters(const Eigen::VectorXd& c) {
  const Eigen::Index width = inputCount() + 1;
  for (std::size_t r = 0; r < rules_.size(); ++r)
    rules_[r].consequent = c.segment(Eigen::Index(r) * width, width);
}

void Anfis::constrain(double minWidth) {
  for (auto& input : mfs_)
    for (Membership& m : input)
      m.constrain(minWidth);
}

Eigen::MatrixXd Anfis::normalisedStrengths(const Eigen::MatrixXd& input) const {
  const Eigen::MatrixXd X = clipped(input);
  const Eigen::Index rows = X.rows();
  const int n = inputCount();
  Eigen::MatrixXd w(rows, ruleCount());
  std::vector<std::vector<double>> mu(mfs_.size());
  for (std::size_t j = 0; j < mfs_.size(); ++j)
    mu[j].resize(mfs_[j].size());
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (int j = 0; j < n; ++j)
      for (std::size_t k = 0; k < mfs_[std::size_t(j)].size(); ++k)
        mu[std::size_t(j)][k] = mfs_[std::size_t(j)][k].value(X(i, j));
    double sum = 0.0;
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      double s = 1.0;
      for (int j = 0; j < n; ++j)
        s *= mu[std::size_t(j)][std::size_t(rules_[r].mf[std::size_t(j)])];
      w(i, Eigen::Index(r)) = s;
      sum += s;
    }
    if (sum > kNoFiring)
      w.row(i) /= sum;
    else
      w.row(i).setConstant(1.0 / ruleCount());
  }
  return w;
}

Eigen::MatrixXd Anfis::consequentDesign(const Eigen::MatrixXd& input) const {
  Eigen::MatrixXd A;
  consequentDesign(input, A);
  return A;
}

void Anfis::consequentDesign(const Eigen::MatrixXd& input, Eigen::MatrixXd& A) const {
  const Eigen::MatrixXd X = clipped(input);
  const Eigen::MatrixXd w = normalisedStrengths(X);
  const int n = inputCount();
  A.resize(X.rows(), consequentCount());
  for (int r = 0; r < ruleCount(); ++r) {
    for (int j = 0; j < n; ++j)
      A.col(Eigen::Index(r) * (n + 1) + j) = w.col(r).cwiseProduct(X.col(j));
    A.col(Eigen::Index(r) * (n + 1) + n) = w.col(r);
  }
}

Eigen::VectorXd Anfis::evaluate(const Eigen::MatrixXd& input) const {
  // sum_r wbar_r (c_r . [x, 1]) without the rows x (rules * (inputs + 1)) design matrix.
  const Eigen::MatrixXd X = clipped(input);
  const Eigen::MatrixXd w = normalisedStrengths(X);
  const int n = inputCount();
  Eigen::MatrixXd C(ruleCount(), n);
  Eigen::VectorXd constant(ruleCount());
  for (int r = 0; r < ruleCount(); ++r) {
    C.row(r) = rules_[std::size_t(r)].consequent.head(n).transpose();
    constant(r) = rules_[std::size_t(r)].consequent(n);
  }
  Eigen::MatrixXd f = X * C.transpose();
  f.rowwise() += constant.transpose();
  return w.cwiseProduct(f).rowwise().sum();
}

double Anfis::evaluate(const double* input) const {
  // One row without matrices (a free run calls this once per sample): the memberships once per
  // MF, then every rule's strength and output.
  const int n = inputCount();
  thread_local std::vector<double> x;
  thread_local std::vector<std::vector<double>> mu;
  x.resize(std::size_t(n));
  mu.resize(mfs_.size());
  for (int j = 0; j < n; ++j) {
    x[std::size_t(j)] = std::clamp(input[j], lo_(j), hi_(j));
    mu[std::size_t(j)].resize(mfs_[std::size_t(j)].size());
    for (std::size_t k = 0; k < mfs_[std::size_t(j)].size(); ++k)
      mu[std::size_t(j)][k] = mfs_[std::size_t(j)][k].value(x[std::size_t(j)]);
  }
  double sum = 0.0, weighted = 0.0, mean = 0.0;
  for (const Rule& r : rules_) {
    double w = 1.0;
    double f = r.consequent(n);
    for (int j = 0; j < n; ++j) {
      w *= mu[std::size_t(j)][std::size_t(r.mf[std::size_t(j)])];
      f += r.consequent(j) * x[std::size_t(j)];
    }
    sum += w;
    weighted += w * f;
    mean += f;
  }
  return sum > kNoFiring ? weighted / sum : mean / double(rules_.size());
}

double Anfis::premiseGradient(const Eigen::MatrixXd& input, const Eigen::VectorXd& t,
                              Eigen::VectorXd& gradient) const {
  const Eigen::MatrixXd X = clipped(input);
  const int n = inputCount();
  const Eigen::Index rows = X.rows();
  // Offsets of each MF's parameters in the premise vector.
  std::vector<std::vector<Eigen::Index>> offset(mfs_.size());
  Eigen::Index at = 0;
  for (std::size_t j = 0; j < mfs_.size(); ++j)
    for (const Membership& m : mfs_[j]) {
      offset[j].push_back(at);
      at += m.parameterCount();
    }
  gradient.setZero(at);
  std::vector<std::vector<double>> mu(mfs_.size()), dmu(mfs_.size());
  for (std::size_t j = 0; j < mfs_.size(); ++j) {
    mu[j].resize(mfs_[j].size());
    dmu[j].resize(mfs_[j].size());
  }
  std::vector<double> w(rules_.size()), f(rules_.size()), prefix(std::size_t(n) + 1),
      suffix(std::size_t(n) + 1);
  double d[4];
  double sse = 0.0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (int j = 0; j < n; ++j)
      for (std::size_t k = 0; k < mfs_[std::size_t(j)].size(); ++k) {
        mu[std::size_t(j)][k] = mfs_[std::size_t(j)][k].value(X(i, j));
        dmu[std::size_t(j)][k] = 0.0;
      }
    double sum = 0.0, weighted = 0.0;
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      double s = 1.0;
      for (int j = 0; j < n; ++j)
        s *= mu[std::size_t(j)][std::size_t(rules_[r].mf[std::size_t(j)])];
      const Eigen::VectorXd& c = rules_[r].consequent;
      double fr = c(n);
      for (int j = 0; j < n; ++j)
        fr += c(j) * X(i, j);
      w[r] = s;
      f[r] = fr;
      sum += s;
      weighted += s * fr;
    }
    if (!(sum > kNoFiring)) {
      // No rule fires: the output is the mean of the rules' outputs, flat in the premises.
      double mean = 0.0;
      for (double fr : f)
        mean += fr / double(f.size());
      sse += (mean - t(i)) * (mean - t(i));
      continue;
    }
    const double out = weighted / sum;
    const double e = out - t(i);
    sse += e * e;
    // d out / d mu_jk = sum over the rules using it of (f_r - out) / sum * prod of the rule's
    // other memberships (prefix and suffix products: no division by a zero membership).
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      const double scale = e * (f[r] - out) / sum;
      if (scale == 0.0) continue;
      prefix[0] = 1.0;
      for (int j = 0; j < n; ++j)
        prefix[std::size_t(j) + 1] =
            prefix[std::size_t(j)] * mu[std::size_t(j)][std::size_t(rules_[r].mf[std::size_t(j)])];
      suffix[std::size_t(n)] = 1.0;
      for (int j = n - 1; j >= 0; --j)
        suffix[std::size_t(j)] = suffix[std::size_t(j) + 1] *
                                 mu[std::size_t(j)][std::size_t(rules_[r].mf[std::size_t(j)])];
      for (int j = 0; j < n; ++j)
        dmu[std::size_t(j)][std::size_t(rules_[r].mf[std::size_t(j)])] +=
            scale * prefix[std::size_t(j)] * suffix[std::size_t(j) + 1];
    }
    for (int j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < mfs_[std::size_t(j)].size(); ++k) {
        if (dmu[std::size_t(j)][k] == 0.0) continue;
        const Membership& m = mfs_[std::size_t(j)][k];
        m.gradient(X(i, j), d);
        for (int q = 0; q < m.parameterCount(); ++q)
          gradient(offset[std::size_t(j)][k] + q) += dmu[std::size_t(j)][k] * d[q];
      }
    }
  }
  return sse;
}

std::vector<std::string> Anfis::ruleTexts(const std::vector<std::string>& inputNames,
                                          const std::string& output, int digits) const {
  const int n = inputCount();
  const auto name = [&](int j) {
    if (j < int(inputNames.size())) return inputNames[std::size_t(j)];
    std::ostringstream s;
    s << 'x' << j + 1;
    return s.str();
  };
  std::vector<std::string> texts;
  for (const Rule& rule : rules_) {
    std::ostringstream text;
    text << "If ";
    for (int j = 0; j < n; ++j)
      text << (j ? " and " : "") << name(j) << " is MF" << rule.mf[std::size_t(j)] + 1;
    text << " then " << output << " =";
    bool first = true;
    for (int i = 0; i <= n; ++i) {
      const double c = rule.consequent(i);
      if (c == 0.0 && !(i == n && first)) continue;  // a zero term says nothing (but y = 0 does)
      if (first)
        text << ' ' << roundedNumber(c, digits);
      else
        text << (c < 0 ? " - " : " + ") << roundedNumber(std::abs(c), digits);
      if (i < n) text << ' ' << name(i);
      first = false;
    }
    texts.push_back(text.str());
  }
  return texts;
}

}  // namespace airmotor
