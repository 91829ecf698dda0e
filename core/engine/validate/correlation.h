#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"

namespace airmotor {

// The five residual correlation tests of Billings & Voon (1986) for nonlinear models; exact
// formulas, sources and how other tools differ are in docs/validation.md.
//
// Every series is mean-removed first: e' = e - mean(e), u' = u - mean(u), and the derived series
// are formed from those and mean-removed again: (u'^2)' = u'^2 - mean(u'^2),
// (e'^2)' = e'^2 - mean(e'^2), (e'u')' = e'u' - mean(e'u'). For two such series v, w of length N
//   phi_vw(tau) = sum_t v(t) w(t + tau) / sqrt(sum_t v(t)^2 * sum_t w(t)^2),
// the numerator over the t where both samples exist, the denominator over the whole series.
// Sign convention: a positive lag pairs v with a LATER w, so phi_ue(tau) = corr(u(t), e(t + tau))
// and tau > 0 asks whether past inputs predict the residual (the study's E[u(t - tau) e(t)]).

enum class CorrelationKind {
  Ee,    ///< phi_e'e'(tau), tau = -L..L; ideally delta(tau) (lag 0 is 1, left out of the verdict)
  Ue,    ///< phi_u'e'(tau), tau = -L..L
  U2e,   ///< phi_(u'^2)'e'(tau), tau = -L..L
  U2e2,  ///< phi_(u'^2)'(e'^2)'(tau), tau = -L..L
  Eeu,   ///< corr(e'(t), (e'u')'(t - 1 - tau)), tau = 0..L, i.e. phi_(e'u')'e'(1 + tau)
};

/// "ee", "ue", "u2e", "u2e2", "eeu": the keys of the tests in files and on the command line.
std::string_view correlationKindName(CorrelationKind kind);

/// One test: the normalised correlation at each lag and the verdict against the band.
struct CorrelationTest {
  CorrelationKind kind = CorrelationKind::Ee;
  std::vector<int> lags;       ///< -L..L, or 0..L for Eeu
  std::vector<double> values;  ///< values[i] is the correlation at lags[i], in [-1, 1]
  double band = 0;             ///< criticalZ / sqrt(N)
  /// No more lags outside the band than `allowed` and none beyond `limit` (see
  /// CorrelationOptions::strict); for Ee, lag 0 is not judged and +-tau (equal values) count once.
  /// False whatever the values when `failedBecause` is set.
  bool pass = true;
  std::vector<int> outside;  ///< the lags whose |value| > band, ascending
  int allowed = 0;           ///< lags that may lie outside the band by chance
  double limit = 0;          ///< no lag may exceed this, even alone (= band when strict)
  /// Empty when the test ran. Otherwise a sentence saying why it cannot be computed: a derived
  /// series is constant, e.g. u'^2 for a two-level input with as many samples at each level.
  /// values are then all 0, pass is true and outside empty: the test gives no evidence either
  /// way, and a display should say so. (An unbalanced two-level input such as a maximum-length
  /// PRBS is not constant in u'^2, but its u2e test is then the ue test up to the sign.)
  std::string notApplicable;
  /// Empty unless the test was failed whatever its values (CorrelationSuite::failAll): the
  /// sentence saying why, e.g. the residual is that of a free run that diverged, which is no
  /// prediction to judge (validate/validation.h). pass is then false; the values, band and
  /// outside lags are kept as computed (none when there was nothing to compute).
  std::string failedBecause;
};

/// The five tests, in the order of CorrelationKind.
struct CorrelationSuite {
  std::array<CorrelationTest, 5> tests;

  /// True when every test passes (tests that are not applicable count as passing).
  bool allPass() const;
  /// Fails all five tests with `reason` (a sentence; CorrelationTest::failedBecause), the
  /// applicable or not. Kinds that were never computed (a default suite) are set in order.
  void failAll(const std::string& reason);
  const CorrelationTest& test(CorrelationKind kind) const {
    return tests[static_cast<std::size_t>(kind)];
  }
};

struct CorrelationOptions {
  int maxLag = 20;  ///< L, in samples; >= 0
  /// The band is +-criticalZ / sqrt(N): 1.96, the two-sided 95 % quantile of the standard normal
  /// distribution, is the usual choice (2.576 for 99 %).
  double criticalZ = 1.96;
  int threads = 0;  ///< worker threads: 0 = all cores; the result does not depend on it
  /// The verdict. false (default): a test of m judged lags, each outside the band with
  /// probability alpha = erfc(criticalZ / sqrt 2) (5 %) for a valid model, passes when (a) at
  /// most k of them are outside the band, k the smallest count with P(Binomial(m, alpha) > k) <=
  /// alpha / 2, and (b) none exceeds the Bonferroni limit z_m / sqrt(N), erfc(z_m / sqrt 2) =
  /// alpha / (2 m): (a) catches many small excursions, (b) one large one, and together they err
  /// on a valid model at most alpha of the time, as one lag does. true: any lag outside the band
  /// fails the test (false alarms on most valid models at L = 20, docs/validation.md).
  bool strict = false;

  /// Empty when the options are valid, else a sentence naming the field at fault.
  std::string validate() const;
};

/// The five tests of the residual e of a model against its input u (same length N, the same
/// samples the residual was computed on). Cost (8 L + 5) N multiply-adds. Fails, with a
/// message naming the argument, when the options are invalid, e and u differ in length,
/// N <= maxLag + 1, a value is not finite, or e or u is constant (zero variance, up to a relative
/// 1e-9 of its largest magnitude). A constant derived series makes only the tests that use it
/// not applicable (see CorrelationTest::notApplicable).
///
/// Several records (issue 22; docs/validation.md section 6): `records` lists the lengths of the
/// records that e and u hold end to end (they must add up to N; empty: one record). The means
/// and the sums of squares in the denominators are then those of all N samples, and the sum of
/// each numerator runs over the pairs of samples that lie in one record: no lag pairs the end of
/// one record with the start of the next. The band is criticalZ / sqrt(N). With one record (or
/// none listed) the result is exactly the single record's.
Result<CorrelationSuite> correlationTests(const Eigen::VectorXd& e, const Eigen::VectorXd& u,
                                          CorrelationOptions options = {},
                                          const std::vector<Eigen::Index>& records = {});

}  // namespace airmotor
