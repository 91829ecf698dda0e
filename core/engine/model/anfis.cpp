#include "model/anfis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace airmotor {

namespace {

constexpr double kNoFiring = 1e-300;  // sum of firing strengths below which no rule fires

int countFor(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::GBell:
      return 3;
    case MembershipKind::Gauss:
      return 2;
    case MembershipKind::Triangle:
      return 3;
    case MembershipKind::Trapezoid:
      return 4;
  }
  return 3;
}

}  // namespace

const char* membershipKindName(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::GBell:
      return "gbellmf";
    case MembershipKind::Gauss:
      return "gaussmf";
    case MembershipKind::Triangle:
      return "trimf";
    case MembershipKind::Trapezoid:
      return "trapmf";
  }
  return "gbellmf";
}

std::optional<MembershipKind> parseMembershipKind(std::string_view name) {
  for (MembershipKind k : {MembershipKind::GBell, MembershipKind::Gauss, MembershipKind::Triangle,
                           MembershipKind::Trapezoid})
    if (name == membershipKindName(k)) return k;
  return std::nullopt;
}

// ---- Membership -------------------------------------------------------------------------------

int Membership::parameterCount() const {
  return countFor(kind);
}

double Membership::value(double x) const {
  switch (kind) {
    case MembershipKind::GBell: {
      const double t = std::abs((x - p[2]) / p[0]);
      return 1.0 / (1.0 + std::pow(t, 2.0 * p[1]));
    }
    case MembershipKind::Gauss: {
      const double t = (x - p[1]) / p[0];
      return std::exp(-0.5 * t * t);
    }
    case MembershipKind::Triangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (x == b) return 1.0;
      if (x > a && x < b) return (x - a) / (b - a);
      if (x > b && x < c) return (c - x) / (c - b);
      return 0.0;
    }
    case MembershipKind::Trapezoid: {
      const double a = p[0], b = p[1], c = p[2], d = p[3];
      if (x >= b && x <= c) return 1.0;
      if (x > a && x < b) return (x - a) / (b - a);
      if (x > c && x < d) return (d - x) / (d - c);
      return 0.0;
    }
  }
  return 0.0;
}

void Membership::gradient(double x, double* d) const {
  std::fill(d, d + parameterCount(), 0.0);
  switch (kind) {
    case MembershipKind::GBell: {
      // f = 1 / (1 + u), u = |t|^(2b), t = (x - c) / a.
      const double a = p[0], b = p[1], c = p[2];
      const double t = (x - c) / a;
      if (t == 0.0) return;  // f = 1 at the centre, a flat maximum in every parameter
      const double u = std::pow(std::abs(t), 2.0 * b);
      const double f = 1.0 / (1.0 + u);
      const double f2 = f * f;
      d[0] = 2.0 * b * u * f2 / a;
      d[1] = -2.0 * u * std::log(std::abs(t)) * f2;
      d[2] = 2.0 * b * u * f2 / (t * a);
      return;
    }
    case MembershipKind::Gauss: {
      const double s = p[0], c = p[1];
      const double f = value(x);
      d[0] = f * (x - c) * (x - c) / (s * s * s);
      d[1] = f * (x - c) / (s * s);
      return;
    }
    case MembershipKind::Triangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (x > a && x < b) {
        d[0] = (x - b) / ((b - a) * (b - a));
        d[1] = -(x - a) / ((b - a) * (b - a));
      } else if (x >= b && x < c && c > b) {
        d[1] = (c - x) / ((c - b) * (c - b));
        d[2] = (x - b) / ((c - b) * (c - b));
      }
      return;
    }
    case MembershipKind::Trapezoid: {
      const double a = p[0], b = p[1], c = p[2], e = p[3];
      if (x > a && x < b) {
        d[0] = (x - b) / ((b - a) * (b - a));
        d[1] = -(x - a) / ((b - a) * (b - a));
      } else if (x > c && x < e) {
        d[2] = (e - x) / ((e - c) * (e - c));
        d[3] = (x - c) / ((e - c) * (e - c));
      }
      return;
    }
  }
}

void Membership::constrain(double minWidth) {
  switch (kind) {
    case MembershipKind::GBell:
      p[0] = std::max(std::abs(p[0]), minWidth);
      p[1] = std::max(p[1], minWidth);
      return;
    case MembershipKind::Gauss:
      p[0] = std::max(std::abs(p[0]), minWidth);
      return;
    case MembershipKind::Triangle:
      std::sort(p.begin(), p.begin() + 3);
      return;
    case MembershipKind::Trapezoid:
      std::sort(p.begin(), p.end());
      return;
  }
}

std::string Membership::validate() const {
  for (int i = 0; i < parameterCount(); ++i)
    if (!std::isfinite(p[std::size_t(i)])) return "a parameter is not finite";
  switch (kind) {
    case MembershipKind::GBell:
      if (!(p[0] > 0.0)) return "the bell's width a must be positive";
      if (!(p[1] > 0.0)) return "the bell's slope b must be positive";
      return {};
    case MembershipKind::Gauss:
      if (!(p[0] > 0.0)) return "the Gaussian's sigma must be positive";
      return {};
    case MembershipKind::Triangle:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2]))
        return "the triangle needs a <= b <= c with a < c";
      return {};
    case MembershipKind::Trapezoid:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3] && p[0] < p[3]))
        return "the trapezoid needs a <= b <= c <= d with a < d";
      return {};
  }
  return {};
}

// ---- Anfis ------------------------------------------------------------------------------------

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
        msg << "Rule " << r + 1 << " names membership function " << rule.mf[j] + 1 << " of input "
            << j + 1 << ", which has " << mfs_[j].size() << ".";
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

Result<Anfis::Size> Anfis::gridSize(const std::vector<int>& count, MembershipKind kind, int inputs,
                                    long long maxRules, long long maxParameters) {
  if (inputs < 1 || count.size() != std::size_t(inputs))
    return Error{"give a number of membership functions for every input"};
  Size s;
  s.rules = 1;
  for (int c : count) {
    if (c < 1) return Error{"every input needs at least one membership function"};
    s.premise += static_cast<long long>(c) * countFor(kind);
    if (s.rules > maxRules) break;
    s.rules *= c;
  }
  std::ostringstream msg;
  if (s.rules > maxRules) {
    msg << "A grid of " << count.front() << " membership functions on each of " << inputs
        << " inputs gives more than " << maxRules
        << " rules, too many to fit in memory and time; use fewer membership functions or "
           "fewer inputs (lags).";
    return Error{msg.str()};
  }
  s.consequent = s.rules * (inputs + 1);
  if (s.premise + s.consequent > maxParameters) {
    msg << "A grid of " << s.rules << " rules has " << s.premise + s.consequent
        << " parameters, more than " << maxParameters
        << "; use fewer membership functions or fewer inputs (lags).";
    return Error{msg.str()};
  }
  return s;
}

Result<Anfis> Anfis::grid(const std::vector<int>& count, MembershipKind kind,
                          const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int inputs = static_cast<int>(count.size());
  Result<Size> size = gridSize(count, kind, inputs);
  if (!size) return size.error();
  if (lo.size() != inputs || hi.size() != inputs)
    return Error{"give the data range of every input"};
  std::vector<std::vector<Membership>> mfs(static_cast<std::size_t>(inputs));
  for (int j = 0; j < inputs; ++j) {
    if (!(std::isfinite(lo(j)) && std::isfinite(hi(j)) && hi(j) > lo(j))) {
      std::ostringstream msg;
      msg << "Input " << j + 1 << " has no spread (range " << lo(j) << " .. " << hi(j)
          << "): membership functions cannot be laid over it.";
      return Error{msg.str()};
    }
    const int n = count[std::size_t(j)];
    const double range = hi(j) - lo(j);
    const double step = n > 1 ? range / (n - 1) : range;
    for (int k = 0; k < n; ++k) {
      const double c = n > 1 ? lo(j) + k * step : 0.5 * (lo(j) + hi(j));
      Membership m;
      m.kind = kind;
      switch (kind) {
        case MembershipKind::GBell:
          m.p = {0.5 * step, 2.0, c, 0.0};  // 0.5 at the neighbours' midpoints
          break;
        case MembershipKind::Gauss:
          m.p = {0.5 * step / std::sqrt(2.0 * std::log(2.0)), c, 0.0, 0.0};
          break;
        case MembershipKind::Triangle:
          m.p = {c - step, c, c + step, 0.0};
          break;
        case MembershipKind::Trapezoid:
          m.p = {c - step, c - 0.25 * step, c + 0.25 * step, c + step};
          break;
      }
      mfs[std::size_t(j)].push_back(m);
    }
  }
  // Every combination, the last input's MF varying fastest (as MATLAB's genfis1).
  std::vector<Rule> rules;
  std::vector<int> index(std::size_t(inputs), 0);
  for (long long r = 0; r < size->rules; ++r) {
    rules.push_back({index, Eigen::VectorXd::Zero(inputs + 1)});
    for (int j = inputs - 1; j >= 0; --j) {
      if (++index[std::size_t(j)] < count[std::size_t(j)]) break;
      index[std::size_t(j)] = 0;
    }
  }
  Result<Anfis> a = fromParts(std::move(mfs), std::move(rules));
  if (a) {
    if (Status st = a->setRanges(lo, hi); !st) return Error{st.message()};
  }
  return a;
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

Result<Eigen::MatrixXd> Anfis::subtractiveClusters(const Eigen::MatrixXd& input, double radius) {
  if (!(radius > 0.0 && radius <= 1.0))
    return Error{"The clustering radius must be a share of the data range in (0, 1]."};
  if (input.rows() < 2) return Error{"Subtractive clustering needs at least two rows."};
  // Thin long records, then scale every input to [0, 1].
  const Eigen::Index step = std::max<Eigen::Index>(1, (input.rows() + 4999) / 5000);
  const Eigen::Index n = (input.rows() + step - 1) / step;
  Eigen::MatrixXd X(n, input.cols());
  for (Eigen::Index i = 0; i < n; ++i)
    X.row(i) = input.row(i * step);
  const Eigen::RowVectorXd lo = X.colwise().minCoeff(), hi = X.colwise().maxCoeff();
  Eigen::RowVectorXd span = hi - lo;
  for (Eigen::Index j = 0; j < span.size(); ++j)
    if (!(span(j) > 0.0)) span(j) = 1.0;
  for (Eigen::Index i = 0; i < n; ++i)
    X.row(i) = (X.row(i) - lo).cwiseQuotient(span);
  const double alpha = 4.0 / (radius * radius);
  const double beta = 4.0 / (1.25 * radius * 1.25 * radius);
  Eigen::VectorXd potential = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k)
      potential(i) += std::exp(-alpha * (X.row(i) - X.row(k)).squaredNorm());
  Eigen::Index first = 0;
  const double firstPotential = potential.maxCoeff(&first);
  std::vector<Eigen::RowVectorXd> centres;
  Eigen::Index best = first;
  double bestPotential = firstPotential;
  for (int guard = 0; guard < n && bestPotential > 0.0; ++guard) {
    bool accept = bestPotential > 0.5 * firstPotential;
    if (!accept && bestPotential >= 0.15 * firstPotential) {
      // The grey zone: accept when far enough from every centre (Chiu's relative distance).
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::RowVectorXd& c : centres)
        nearest = std::min(nearest, (X.row(best) - c).norm());
      accept = nearest / radius + bestPotential / firstPotential >= 1.0;
      if (!accept) {
        potential(best) = 0.0;  // try the next best point
        bestPotential = potential.maxCoeff(&best);
        continue;
      }
    }
    if (!accept) break;
    const Eigen::RowVectorXd centre = X.row(best);
    centres.push_back(centre);
    for (Eigen::Index i = 0; i < n; ++i)
      potential(i) -= bestPotential * std::exp(-beta * (X.row(i) - centre).squaredNorm());
    potential = potential.cwiseMax(0.0);
    bestPotential = potential.maxCoeff(&best);
  }
  Eigen::MatrixXd out(Eigen::Index(centres.size()), input.cols());
  for (std::size_t c = 0; c < centres.size(); ++c)
    out.row(Eigen::Index(c)) = centres[c].cwiseProduct(span) + lo;
  return out;
}

Result<Anfis> Anfis::clustered(const Eigen::MatrixXd& X, double radius) {
  Result<Eigen::MatrixXd> centres = subtractiveClusters(X, radius);
  if (!centres) return centres.error();
  const Eigen::Index inputs = X.cols();
  const Eigen::VectorXd lo = X.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = X.colwise().maxCoeff().transpose();
  std::vector<std::vector<Membership>> mfs(static_cast<std::size_t>(inputs));
  std::vector<Rule> rules;
  for (Eigen::Index r = 0; r < centres->rows(); ++r) {
    Rule rule;
    for (Eigen::Index j = 0; j < inputs; ++j) {
      const double range = hi(j) > lo(j) ? hi(j) - lo(j) : 1.0;
      mfs[std::size_t(j)].push_back(Membership{
          MembershipKind::Gauss, {radius * range / std::sqrt(8.0), (*centres)(r, j), 0, 0}});
      rule.mf.push_back(static_cast<int>(r));
    }
    rule.consequent = Eigen::VectorXd::Zero(inputs + 1);
    rules.push_back(std::move(rule));
  }
  Result<Anfis> a = fromParts(std::move(mfs), std::move(rules));
  if (!a) return a;
  Eigen::VectorXd rlo = lo, rhi = hi;
  for (Eigen::Index j = 0; j < inputs; ++j)
    if (!(rhi(j) > rlo(j))) rhi(j) = rlo(j) + 1.0;
  if (Status st = a->setRanges(rlo, rhi); !st) return Error{st.message()};
  return a;
}

}  // namespace airmotor
