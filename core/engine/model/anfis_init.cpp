// The initial ANFIS of a fit: the grid partition (genfis1) and subtractive clustering
// (genfis2/subclust), declared in model/anfis.h.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "model/anfis.h"

namespace airmotor {

Result<Anfis::Size> Anfis::gridSize(const std::vector<int>& count, MembershipKind kind, int inputs,
                                    long long maxRules, long long maxParameters) {
  if (inputs < 1 || count.size() != std::size_t(inputs))
    return Error{"give a number of membership functions for every input"};
  Membership probe;  // for its kind's parameter count
  probe.kind = kind;
  const int perMembership = probe.parameterCount();
  Size s;
  s.rules = 1;
  for (int c : count) {
    if (c < 1) return Error{"every input needs at least one membership function"};
    s.premise += static_cast<long long>(c) * perMembership;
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
