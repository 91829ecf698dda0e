#include "validate/correlation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <thread>

namespace airmotor {
namespace {

// A series is constant when its RMS deviation from the mean is at most this fraction of its
// largest magnitude. Rounding alone leaves a relative spread of about eps * |mean| / |spread|
// in u'^2 of a two-level input, far below this for any offset-to-spread ratio under ~1e6.
constexpr double kConstantTolerance = 1e-9;

// Samples per chunk: the unit of work of one thread, and of the order of summation (partial
// sums per chunk, added in chunk order), so that the result is the same for any thread count.
constexpr Eigen::Index kLagChunk = 1 << 16;
// Samples per block inside a chunk (at least): the derived series of a block and its margins are
// formed in small buffers that stay in the L1/L2 cache while every lag of every test runs over
// them. Nothing of the size of the record is allocated: on a 1,000,000-sample record fresh
// temporaries would cost more in page faults than the correlations themselves.
constexpr Eigen::Index kBlock = 2048;

// The means and sums of squares of the five series, from streaming passes over e and u.
struct Moments {
  double meanE = 0, meanU = 0;    // of e, u
  double meanUu = 0, meanEe = 0;  // of u'^2, e'^2
  double meanEu = 0;              // of e'u'
  double sumE = 0, sumU = 0;      // sums of squares of e', u'
  double sumUu = 0, sumEe = 0;    // of (u'^2)', (e'^2)'
  double sumEu = 0;               // of (e'u')'
  bool constantE = false, constantU = false, constantUu = false, constantEe = false;
  bool constantEu = false;
};

// Constant when the RMS deviation is within kConstantTolerance of the largest magnitude.
bool isConstant(double sumSquares, Eigen::Index n, double largest) {
  return !(std::sqrt(sumSquares / static_cast<double>(n)) > kConstantTolerance * largest);
}

Moments momentsOf(const Eigen::VectorXd& e, const Eigen::VectorXd& u) {
  const Eigen::Index n = e.size();
  const auto count = static_cast<double>(n);
  Moments m;
  m.meanE = e.mean();
  m.meanU = u.mean();
  const auto e1 = e.array() - m.meanE;
  const auto u1 = u.array() - m.meanU;
  m.sumE = e1.square().sum();
  m.sumU = u1.square().sum();
  m.meanUu = m.sumU / count;
  m.meanEe = m.sumE / count;
  m.meanEu = (e1 * u1).sum() / count;
  m.sumUu = (u1.square() - m.meanUu).square().sum();
  m.sumEe = (e1.square() - m.meanEe).square().sum();
  m.sumEu = (e1 * u1 - m.meanEu).square().sum();
  m.constantE = isConstant(m.sumE, n, e.cwiseAbs().maxCoeff());
  m.constantU = isConstant(m.sumU, n, u.cwiseAbs().maxCoeff());
  m.constantUu = isConstant(m.sumUu, n, u1.square().maxCoeff());
  m.constantEe = isConstant(m.sumEe, n, e1.square().maxCoeff());
  m.constantEu = isConstant(m.sumEu, n, (e1 * u1).abs().maxCoeff());
  return m;
}

// The five mean-removed series, formed over a window of samples.
enum Series { kE, kU, kUu, kEe, kEu, kSeriesCount };

// One cross-correlation: c(tau) = sum_t v(t) w(t + tau) for tau = minLag..maxLag, the sums going
// to out[offset + tau - minLag].
struct Job {
  Series v;
  Series w;
  int minLag;
  int maxLag;
  std::size_t offset;
};

class Accumulator {
 public:
  Accumulator(const Eigen::VectorXd& e, const Eigen::VectorXd& u, const Moments& m, int maxLag,
              const std::vector<Job>& jobs)
      : e_(e), u_(u), m_(m), margin_(maxLag + 1), jobs_(jobs) {
    block_ = std::max<Eigen::Index>(kBlock, 4 * margin_);
    for (Eigen::VectorXd& s : window_)
      s.resize(block_ + 2 * margin_);
  }

  // Adds the terms with t in [begin, end) of every job's sums into out.
  void run(Eigen::Index begin, Eigen::Index end, double* out) {
    const Eigen::Index n = e_.size();
    for (Eigen::Index b = begin; b < end; b += block_) {
      const Eigen::Index blockEnd = std::min(end, b + block_);
      // Every w(t + tau) of the block lies in [b - L, blockEnd + L + 1).
      const Eigen::Index w0 = std::max<Eigen::Index>(0, b - margin_);
      const Eigen::Index w1 = std::min<Eigen::Index>(n, blockEnd + margin_);
      fill(w0, w1 - w0);
      for (const Job& job : jobs_) {
        const Eigen::VectorXd& v = window_[job.v];
        const Eigen::VectorXd& w = window_[job.w];
        for (int tau = job.minLag; tau <= job.maxLag; ++tau) {
          const Eigen::Index t0 = std::max<Eigen::Index>(b, -tau);
          const Eigen::Index t1 = std::min<Eigen::Index>(blockEnd, n - tau);
          if (t0 < t1) {
            out[job.offset + static_cast<std::size_t>(tau - job.minLag)] +=
                v.segment(t0 - w0, t1 - t0).dot(w.segment(t0 + tau - w0, t1 - t0));
          }
        }
      }
    }
  }

 private:
  // The series over samples [first, first + length) into the start of the window buffers,
  // computed exactly as momentsOf does, so that they agree with its sums of squares.
  void fill(Eigen::Index first, Eigen::Index length) {
    const auto e1 = e_.segment(first, length).array() - m_.meanE;
    const auto u1 = u_.segment(first, length).array() - m_.meanU;
    window_[kE].head(length) = e1.matrix();
    window_[kU].head(length) = u1.matrix();
    window_[kUu].head(length) = (u1.square() - m_.meanUu).matrix();
    window_[kEe].head(length) = (e1.square() - m_.meanEe).matrix();
    window_[kEu].head(length) = (e1 * u1 - m_.meanEu).matrix();
  }

  const Eigen::VectorXd& e_;
  const Eigen::VectorXd& u_;
  const Moments& m_;
  Eigen::Index margin_;
  Eigen::Index block_ = kBlock;
  const std::vector<Job>& jobs_;
  std::array<Eigen::VectorXd, kSeriesCount> window_;
};

// All jobs' sums over all samples, chunk by chunk on up to `threads` threads.
std::vector<double> runJobs(const Eigen::VectorXd& e, const Eigen::VectorXd& u, const Moments& m,
                            int maxLag, const std::vector<Job>& jobs, std::size_t values,
                            int threads) {
  const Eigen::Index n = e.size();
  const auto chunks = static_cast<std::size_t>((n + kLagChunk - 1) / kLagChunk);
  std::vector<double> partial(chunks * values, 0.0);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    Accumulator accumulator(e, u, m, maxLag, jobs);
    for (std::size_t c = next++; c < chunks; c = next++) {
      const Eigen::Index begin = static_cast<Eigen::Index>(c) * kLagChunk;
      accumulator.run(begin, std::min(n, begin + kLagChunk), partial.data() + c * values);
    }
  };
  const std::size_t workers = std::min<std::size_t>(
      chunks, threads > 0 ? static_cast<std::size_t>(threads)
                          : std::max(1u, std::thread::hardware_concurrency()));
  {
    std::vector<std::jthread> pool;
    for (std::size_t i = 1; i < workers; ++i)
      pool.emplace_back(work);
    work();
  }
  std::vector<double> sums(values, 0.0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (std::size_t i = 0; i < values; ++i)
      sums[i] += partial[c * values + i];
  return sums;
}

// The smallest k with P(Binomial(m, p) > k) <= level: how many of m independent lags may lie
// outside their band by chance.
int allowedOutside(int m, double p, double level) {
  double pmf = std::pow(1.0 - p, m);  // P(X = 0)
  double cdf = pmf;
  int k = 0;
  while (k < m && 1.0 - cdf > level) {
    pmf *= static_cast<double>(m - k) / static_cast<double>(k + 1) * p / (1.0 - p);
    cdf += pmf;
    ++k;
  }
  return k;
}

// z with erfc(z / sqrt 2) = p (the two-sided standard normal quantile), by bisection.
double twoSidedQuantile(double p) {
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Error notFinite(const char* what, const Eigen::VectorXd& x) {
  Eigen::Index k = 0;
  while (k < x.size() && std::isfinite(x(k)))
    ++k;
  std::ostringstream msg;
  msg << what << " has a non-finite value (" << x(k) << ") at sample " << k << '.';
  return Error{msg.str()};
}

}  // namespace

std::string_view correlationKindName(CorrelationKind kind) {
  switch (kind) {
    case CorrelationKind::Ee:
      return "ee";
    case CorrelationKind::Ue:
      return "ue";
    case CorrelationKind::U2e:
      return "u2e";
    case CorrelationKind::U2e2:
      return "u2e2";
    case CorrelationKind::Eeu:
      return "eeu";
  }
  return "ee";
}

bool CorrelationSuite::allPass() const {
  return std::all_of(tests.begin(), tests.end(), [](const CorrelationTest& t) { return t.pass; });
}

void CorrelationSuite::failAll(const std::string& reason) {
  for (std::size_t i = 0; i < tests.size(); ++i) {
    tests[i].kind = static_cast<CorrelationKind>(i);
    tests[i].pass = false;
    tests[i].failedBecause = reason;
  }
}

std::string CorrelationOptions::validate() const {
  std::ostringstream msg;
  if (maxLag < 0) {
    msg << "The maximum lag maxLag must be at least 0 samples; got " << maxLag << '.';
  } else if (!(std::isfinite(criticalZ) && criticalZ > 0.0)) {
    msg << "The band's critical value criticalZ must be a positive finite number; got " << criticalZ
        << '.';
  } else if (threads < 0) {
    msg << "The thread count threads must be 0 (all cores) or positive; got " << threads << '.';
  }
  return msg.str();
}

Result<CorrelationSuite> correlationTests(const Eigen::VectorXd& e, const Eigen::VectorXd& u,
                                          CorrelationOptions options,
                                          const std::vector<Eigen::Index>& records) {
  if (std::string invalid = options.validate(); !invalid.empty()) return Error{invalid};
  if (e.size() != u.size()) {
    std::ostringstream msg;
    msg << "The residual e and the input u differ in length: " << e.size() << " and " << u.size()
        << " samples.";
    return Error{msg.str()};
  }
  Eigen::Index listed = 0;
  for (Eigen::Index length : records) {
    if (length < 0) return Error{"A record length is negative."};
    listed += length;
  }
  if (!records.empty() && listed != e.size()) {
    std::ostringstream msg;
    msg << "The record lengths add up to " << listed << " samples, but e and u have " << e.size()
        << '.';
    return Error{msg.str()};
  }
  const Eigen::Index n = e.size();
  const int maxLag = options.maxLag;
  if (n <= static_cast<Eigen::Index>(maxLag) + 1) {
    std::ostringstream msg;
    msg << "The correlation tests at maxLag = " << maxLag << " need more than "
        << static_cast<long long>(maxLag) + 1
        << " samples of e and u (the e(eu) test reaches lag maxLag + 1); got " << n << '.';
    return Error{msg.str()};
  }
  if (!e.allFinite()) return notFinite("The residual e", e);
  if (!u.allFinite()) return notFinite("The input u", u);

  const Moments m = momentsOf(e, u);
  if (m.constantE)
    return Error{"The residual e is constant (zero variance): the tests need a varying residual."};
  if (m.constantU)
    return Error{"The input u is constant (zero variance): the tests need a varying input."};
  for (double sum : {m.sumE, m.sumU, m.sumUu, m.sumEe, m.sumEu}) {
    if (!std::isfinite(sum))
      return Error{"The values of e or u are too large to correlate: their squares overflow."};
  }

  const int width = 2 * maxLag + 1;
  CorrelationSuite suite;
  for (std::size_t i = 0; i < suite.tests.size(); ++i) {
    CorrelationTest& t = suite.tests[i];
    t.kind = static_cast<CorrelationKind>(i);
    const int first = t.kind == CorrelationKind::Eeu ? 0 : -maxLag;
    for (int tau = first; tau <= maxLag; ++tau)
      t.lags.push_back(tau);
    t.values.assign(t.lags.size(), 0.0);
    t.band = options.criticalZ / std::sqrt(static_cast<double>(n));
  }
  auto& ue = suite.tests[static_cast<std::size_t>(CorrelationKind::Ue)];
  auto& u2e = suite.tests[static_cast<std::size_t>(CorrelationKind::U2e)];
  auto& u2e2 = suite.tests[static_cast<std::size_t>(CorrelationKind::U2e2)];
  auto& eeu = suite.tests[static_cast<std::size_t>(CorrelationKind::Eeu)];
  if (m.constantUu) {
    const char* why =
        "The squared input deviation u'^2 is constant (as for a two-level input with as many "
        "samples at each level), so the u^2 tests cannot be computed.";
    u2e.notApplicable = why;
    u2e2.notApplicable = why;
  } else if (m.constantEe) {
    u2e2.notApplicable =
        "The squared residual deviation e'^2 is constant, so the u2e2 test cannot be computed.";
  }
  if (m.constantEu)
    eeu.notApplicable = "The product e'u' is constant, so the eeu test cannot be computed.";

  // The raw sums. phi_ee is even, so only lags 0..L are summed; eeu is phi_(e'u')'e' at 1..L+1.
  struct Planned {
    CorrelationTest* test;
    std::size_t offset;
    double denominator;
  };
  std::vector<Job> jobs;
  std::vector<Planned> planned;
  std::size_t values = 0;
  auto plan = [&](CorrelationTest& test, Series v, double sumV, Series w, double sumW, int minLag,
                  int lagCount) {
    if (!test.notApplicable.empty()) return;
    jobs.push_back({v, w, minLag, minLag + lagCount - 1, values});
    planned.push_back({&test, values, std::sqrt(sumV) * std::sqrt(sumW)});
    values += static_cast<std::size_t>(lagCount);
  };
  plan(suite.tests[static_cast<std::size_t>(CorrelationKind::Ee)], kE, m.sumE, kE, m.sumE, 0,
       maxLag + 1);
  plan(ue, kU, m.sumU, kE, m.sumE, -maxLag, width);
  plan(u2e, kUu, m.sumUu, kE, m.sumE, -maxLag, width);
  plan(u2e2, kUu, m.sumUu, kEe, m.sumEe, -maxLag, width);
  plan(eeu, kEu, m.sumEu, kE, m.sumE, 1, maxLag + 1);
  std::vector<double> sums;
  if (records.size() <= 1) {
    sums = runJobs(e, u, m, maxLag, jobs, values, options.threads);
  } else {
    // Each record's lag products alone, with the means of all records; added in record order.
    sums.assign(values, 0.0);
    Eigen::Index at = 0;
    for (Eigen::Index length : records) {
      if (length > 0) {
        const Eigen::VectorXd er = e.segment(at, length), ur = u.segment(at, length);
        const std::vector<double> part = runJobs(er, ur, m, maxLag, jobs, values, options.threads);
        for (std::size_t i = 0; i < values; ++i)
          sums[i] += part[i];
      }
      at += length;
    }
  }

  for (const Planned& pl : planned) {
    CorrelationTest& t = *pl.test;
    if (t.kind == CorrelationKind::Ee) {
      for (int tau = 0; tau <= maxLag; ++tau) {
        const double value = sums[pl.offset + static_cast<std::size_t>(tau)] / pl.denominator;
        t.values[static_cast<std::size_t>(maxLag + tau)] = value;
        t.values[static_cast<std::size_t>(maxLag - tau)] = value;
      }
    } else {
      for (std::size_t i = 0; i < t.values.size(); ++i)
        t.values[i] = sums[pl.offset + i] / pl.denominator;
    }
  }
  const double alpha = std::erfc(options.criticalZ / std::sqrt(2.0));
  for (CorrelationTest& t : suite.tests) {
    int judged = 0, out = 0;
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      if (t.kind == CorrelationKind::Ee && t.lags[i] == 0) continue;
      const bool counts = t.kind != CorrelationKind::Ee || t.lags[i] > 0;  // ee: +-tau once
      const bool isOutside = std::abs(t.values[i]) > t.band;
      if (isOutside) t.outside.push_back(t.lags[i]);
      judged += counts;
      out += counts && isOutside;
    }
    if (options.strict) {
      t.allowed = 0;
      t.limit = t.band;
    } else {
      t.allowed = allowedOutside(judged, alpha, alpha / 2);
      t.limit =
          twoSidedQuantile(alpha / (2.0 * std::max(judged, 1))) / std::sqrt(static_cast<double>(n));
    }
    bool beyond = false;
    for (double v : t.values)
      beyond = beyond || std::abs(v) > t.limit;
    if (t.kind == CorrelationKind::Ee) beyond = false;  // lag 0 is 1; checked below without it
    if (t.kind == CorrelationKind::Ee)
      for (std::size_t i = 0; i < t.values.size(); ++i)
        beyond = beyond || (t.lags[i] != 0 && std::abs(t.values[i]) > t.limit);
    t.pass = out <= t.allowed && !beyond;
  }
  return suite;
}

}  // namespace airmotor
