// Tests of the excitation generators against the theory they implement: m-sequence properties
// (period, window, balance, two-valued autocorrelation, primitive minimal polynomial) for the
// PRBS, the distributions of the APRBS, the switch index of the step and the line spectrum of the
// multisine (naive DFT).

#include <QString>
#include <QTest>
#include <algorithm>
#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

#include "common/random.h"
#include "signal/excitation.h"

Q_DECLARE_METATYPE(airmotor::PrbsOptions)
Q_DECLARE_METATYPE(airmotor::AprbsOptions)
Q_DECLARE_METATYPE(airmotor::StepOptions)
Q_DECLARE_METATYPE(airmotor::MultisineOptions)
Q_DECLARE_METATYPE(airmotor::MultilevelPrbsOptions)

using airmotor::AprbsOptions;
using airmotor::MultilevelPrbsOptions;
using airmotor::MultisineOptions;
using airmotor::PrbsOptions;
using airmotor::StepOptions;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t period(int n) {
  return (std::uint64_t{1} << n) - 1;
}

/// 1 for `high`, 0 for `low`, 2 for anything else (so that any later comparison fails).
std::vector<int> toBits(const Eigen::VectorXd& x, double low = -1.0, double high = 1.0) {
  std::vector<int> bits(static_cast<std::size_t>(x.size()));
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    bits[static_cast<std::size_t>(k)] = x[k] == high ? 1 : x[k] == low ? 0 : 2;
  }
  return bits;
}

std::vector<int> prbsBits(int n, Eigen::Index samples, std::uint64_t seed = 1) {
  PrbsOptions o;
  o.samples = samples;
  o.registerLength = n;
  o.seed = seed;
  auto x = airmotor::prbs(o);
  return x ? toBits(*x) : std::vector<int>{};
}

std::vector<std::uint64_t> primeFactors(std::uint64_t m) {
  std::vector<std::uint64_t> factors;
  for (std::uint64_t d = 2; d * d <= m; ++d) {
    if (m % d == 0) factors.push_back(d);
    while (m % d == 0)
      m /= d;
  }
  if (m > 1) factors.push_back(m);
  return factors;
}

std::vector<std::uint64_t> properDivisors(std::uint64_t m) {
  std::vector<std::uint64_t> divisors;
  for (std::uint64_t d = 1; d * d <= m; ++d) {
    if (m % d != 0) continue;
    if (d < m) divisors.push_back(d);
    if (m / d != d && m / d < m) divisors.push_back(m / d);
  }
  return divisors;
}

/// Product of two polynomials over GF(2) modulo p of degree n (bit i = coefficient of x^i).
std::uint64_t mulMod(std::uint64_t a, std::uint64_t b, std::uint64_t p, int n) {
  std::uint64_t r = 0;
  while (b != 0) {
    if ((b & 1u) != 0) r ^= a;
    b >>= 1;
    a <<= 1;
    if (((a >> n) & 1u) != 0) a ^= p;
  }
  return r;
}

/// x^e modulo p of degree n.
std::uint64_t powX(std::uint64_t e, std::uint64_t p, int n) {
  std::uint64_t result = 1;
  std::uint64_t base = 2;
  for (; e != 0; e >>= 1) {
    if ((e & 1u) != 0) result = mulMod(result, base, p, n);
    base = mulMod(base, base, p, n);
  }
  return result;
}

/// A degree-n polynomial with p(0) = 1 is primitive iff x has order exactly 2^n - 1 modulo p.
bool isPrimitive(std::uint64_t p, int n) {
  const std::uint64_t order = period(n);
  if (powX(order, p, n) != 1) return false;
  for (std::uint64_t q : primeFactors(order)) {
    if (powX(order / q, p, n) == 1) return false;
  }
  return true;
}

/// Berlekamp-Massey over GF(2): the shortest LFSR generating s. Returns its length L and fills
/// c with the connection polynomial 1 + c1 x + ... + cL x^L.
int berlekampMassey(const std::vector<int>& s, std::vector<int>& c) {
  const std::size_t size = s.size();
  c.assign(size + 1, 0);
  std::vector<int> b(size + 1, 0);
  c[0] = b[0] = 1;
  int length = 0;
  std::ptrdiff_t last = -1;
  for (std::size_t i = 0; i < size; ++i) {
    int d = s[i];
    for (int j = 1; j <= length; ++j)
      d ^= c[static_cast<std::size_t>(j)] & s[i - j];
    if (d == 0) continue;
    const std::vector<int> t = c;
    const auto shift = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) - last);
    for (std::size_t j = 0; j + shift <= size; ++j)
      c[j + shift] ^= b[j];
    if (2 * length <= static_cast<int>(i)) {
      length = static_cast<int>(i) + 1 - length;
      last = static_cast<std::ptrdiff_t>(i);
      b = t;
    }
  }
  c.resize(static_cast<std::size_t>(length) + 1);
  return length;
}

/// Lengths of the runs of equal consecutive values.
std::vector<Eigen::Index> runLengths(const Eigen::VectorXd& x) {
  std::vector<Eigen::Index> runs;
  Eigen::Index start = 0;
  for (Eigen::Index k = 1; k <= x.size(); ++k) {
    if (k == x.size() || x[k] != x[k - 1]) {
      runs.push_back(k - start);
      start = k;
    }
  }
  return runs;
}

/// Naive DFT bin m of x, with the argument reduced exactly as (m k) mod N.
std::complex<double> dft(const Eigen::VectorXd& x, Eigen::Index m) {
  const Eigen::Index n = x.size();
  std::complex<double> sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double angle =
        -2.0 * std::numbers::pi * static_cast<double>((m * k) % n) / static_cast<double>(n);
    sum += x[k] * std::complex<double>(std::cos(angle), std::sin(angle));
  }
  return sum;
}

/// Angle difference wrapped to [-pi, pi].
double angleDifference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

template <class Options, class Change>
Options with(Change change) {
  Options o;
  change(o);
  return o;
}

}  // namespace

class TestExcitation : public QObject {
  Q_OBJECT

 private slots:
  void defaultsAreValid();

  void prbsPeriod_data();
  void prbsPeriod();
  void prbsAutocorrelation_data();
  void prbsAutocorrelation();
  void prbsMinimalPolynomialIsPrimitive_data();
  void prbsMinimalPolynomialIsPrimitive();
  void prbsClockPeriod_data();
  void prbsClockPeriod();
  void prbsLevels();
  void prbsSeeds();
  void prbsRegisterLengthAuto_data();
  void prbsRegisterLengthAuto();
  void prbsValidation_data();
  void prbsValidation();

  void aprbsBounds_data();
  void aprbsBounds();
  void aprbsStatistics();
  void aprbsDeterminism();
  void aprbsReproducesDocumentedDraws();
  void aprbsValidation_data();
  void aprbsValidation();

  void stepSwitch_data();
  void stepSwitch();
  void stepValidation_data();
  void stepValidation();

  void multisineSpectrum_data();
  void multisineSpectrum();
  void multisineDeterminism();
  void multisineConstant();
  void multisineNoHarmonicInBand();
  void multisineValidation_data();
  void multisineValidation();

  void multilevelWindowProperty_data();
  void multilevelWindowProperty();
  void multilevelLevelsAndClock();
  void multilevelRegisterLengthAuto();
  void multilevelValidation_data();
  void multilevelValidation();
};

void TestExcitation::defaultsAreValid() {
  QCOMPARE(PrbsOptions{}.validate(), std::string{});
  QCOMPARE(AprbsOptions{}.validate(), std::string{});
  QCOMPARE(StepOptions{}.validate(), std::string{});
  QCOMPARE(MultisineOptions{}.validate(), std::string{});
  QVERIFY(airmotor::prbs({}).ok());
  QVERIFY(airmotor::aprbs({}).ok());
  QVERIFY(airmotor::step({}).ok());
  QVERIFY(airmotor::multisine({}).ok());
}

// ---------------------------------------------------------------------------------------------
// PRBS

void TestExcitation::prbsPeriod_data() {
  QTest::addColumn<int>("n");
  for (int n = 2; n <= 20; ++n)
    QTest::addRow("n=%d", n) << n;
}

void TestExcitation::prbsPeriod() {
  QFETCH(int, n);
  const std::uint64_t p = period(n);
  const std::vector<int> bits = prbsBits(n, static_cast<Eigen::Index>(2 * p));
  QCOMPARE(bits.size(), static_cast<std::size_t>(2 * p));
  QVERIFY(std::all_of(bits.begin(), bits.end(), [](int b) { return b == 0 || b == 1; }));

  // Period P ...
  for (std::uint64_t k = 0; k < p; ++k) {
    if (bits[k] != bits[k + p]) QFAIL(qPrintable(QString("bit %1 differs from bit %1 + P").arg(k)));
  }
  // ... and no shorter one: the least period divides every period, so it suffices to rule out
  // the proper divisors of P.
  for (std::uint64_t d : properDivisors(p)) {
    bool differs = false;
    for (std::uint64_t k = 0; k < p && !differs; ++k)
      differs = bits[k] != bits[k + d];
    QVERIFY2(differs, qPrintable(QString("the sequence also repeats every %1 samples").arg(d)));
  }

  // The n-bit windows of one period are the register states (for a Fibonacci LFSR the state is
  // the next n output bits): all 2^n - 1 non-zero states must appear, each exactly once.
  std::vector<bool> seen(std::size_t{1} << n, false);
  for (std::uint64_t k = 0; k < p; ++k) {
    std::size_t window = 0;
    for (int i = 0; i < n; ++i)
      window |= static_cast<std::size_t>(bits[k + i]) << i;
    QVERIFY2(window != 0, "the all-zero state appears");
    QVERIFY2(!seen[window], qPrintable(QString("state %1 appears twice").arg(window)));
    seen[window] = true;
  }

  // Balance: 2^(n-1) ones and 2^(n-1) - 1 zeros per period.
  const auto ones = std::count(bits.begin(), bits.begin() + static_cast<std::ptrdiff_t>(p), 1);
  QCOMPARE(static_cast<std::uint64_t>(ones), std::uint64_t{1} << (n - 1));
  QCOMPARE(p - static_cast<std::uint64_t>(ones), (std::uint64_t{1} << (n - 1)) - 1);
}

void TestExcitation::prbsAutocorrelation_data() {
  QTest::addColumn<int>("n");
  for (int n = 2; n <= 20; ++n)
    QTest::addRow("n=%d", n) << n;
}

void TestExcitation::prbsAutocorrelation() {
  // Circular autocorrelation of the +-1 sequence over one period, in integers:
  // P R(tau) = P - 2 * (number of positions where the sequence and its shift differ), which must
  // be P for tau = 0 and -1 for every other lag. The bits are packed 64 to a word; every lag is
  // checked up to n = 16, and the 256 first and last lags beyond (P^2 work otherwise).
  QFETCH(int, n);
  const std::uint64_t p = period(n);
  const std::vector<int> bits = prbsBits(n, static_cast<Eigen::Index>(2 * p));
  QCOMPARE(bits.size(), static_cast<std::size_t>(2 * p));
  std::vector<std::uint64_t> words((2 * p) / 64 + 2, 0);
  for (std::uint64_t k = 0; k < 2 * p; ++k) {
    words[k / 64] |= static_cast<std::uint64_t>(bits[k] & 1) << (k % 64);
  }
  const auto wordAt = [&](std::uint64_t bit) {
    const std::uint64_t i = bit / 64;
    const std::uint64_t s = bit % 64;
    return s == 0 ? words[i] : (words[i] >> s) | (words[i + 1] << (64 - s));
  };
  const auto correlation = [&](std::uint64_t lag) {
    std::int64_t differ = 0;
    for (std::uint64_t k = 0; k < p; k += 64) {
      std::uint64_t x = wordAt(k) ^ wordAt(k + lag);
      if (p - k < 64) x &= (std::uint64_t{1} << (p - k)) - 1;
      differ += std::popcount(x);
    }
    return static_cast<std::int64_t>(p) - 2 * differ;
  };

  QCOMPARE(correlation(0), static_cast<std::int64_t>(p));
  std::vector<std::uint64_t> lags;
  if (n <= 16) {
    for (std::uint64_t lag = 1; lag < p; ++lag)
      lags.push_back(lag);
  } else {
    for (std::uint64_t lag = 1; lag <= 256; ++lag)
      lags.push_back(lag);
    for (std::uint64_t lag = p - 256; lag < p; ++lag)
      lags.push_back(lag);
  }
  for (std::uint64_t lag : lags) {
    const std::int64_t r = correlation(lag);
    if (r != -1) QFAIL(qPrintable(QString("P R(%1) = %2, expected -1").arg(lag).arg(r)));
  }
}

void TestExcitation::prbsMinimalPolynomialIsPrimitive_data() {
  QTest::addColumn<int>("n");
  for (int n = 2; n <= 32; ++n)
    QTest::addRow("n=%d", n) << n;
}

void TestExcitation::prbsMinimalPolynomialIsPrimitive() {
  // Independent of the tap table: Berlekamp-Massey recovers the shortest LFSR that produces the
  // output. An m-sequence of an n-stage register has linear complexity n and a primitive minimal
  // polynomial, and a primitive polynomial of degree n implies period 2^n - 1. This reaches the
  // register lengths whose period is too long to check by enumeration.
  QFETCH(int, n);
  const std::vector<int> head = prbsBits(n, 4 * n);
  std::vector<int> c;
  QCOMPARE(berlekampMassey(head, c), n);
  QCOMPARE(c[static_cast<std::size_t>(n)], 1);  // degree n: no factor x in the minimal polynomial
  std::uint64_t poly = 0;
  for (int i = 0; i <= n; ++i)
    poly |= static_cast<std::uint64_t>(c[static_cast<std::size_t>(i)]) << i;
  QVERIFY2(isPrimitive(poly, n), "the minimal polynomial of the output is not primitive");

  // The same recurrence must hold far beyond the bits it was fitted to.
  const std::vector<int> bits = prbsBits(n, 100'000);
  for (std::size_t k = static_cast<std::size_t>(n); k < bits.size(); ++k) {
    int next = 0;
    for (int i = 1; i <= n; ++i)
      next ^= c[static_cast<std::size_t>(i)] & bits[k - i];
    if (next != bits[k]) QFAIL(qPrintable(QString("recurrence broken at bit %1").arg(k)));
  }
}

void TestExcitation::prbsClockPeriod_data() {
  QTest::addColumn<int>("n");
  QTest::addColumn<int>("clockPeriod");
  QTest::newRow("n=5 clock=1") << 5 << 1;
  QTest::newRow("n=5 clock=3") << 5 << 3;
  QTest::newRow("n=7 clock=10") << 7 << 10;
  QTest::newRow("n=4 clock=7") << 4 << 7;
}

void TestExcitation::prbsClockPeriod() {
  QFETCH(int, n);
  QFETCH(int, clockPeriod);
  // A record that ends inside a bit, to cover the truncated last hold.
  const auto samples = static_cast<Eigen::Index>(2 * period(n)) * clockPeriod + clockPeriod / 2 + 1;
  PrbsOptions o;
  o.samples = samples;
  o.registerLength = n;
  o.clockPeriod = clockPeriod;
  auto held = airmotor::prbs(o);
  QVERIFY2(held, held ? "" : held.message().c_str());
  const std::vector<int> bits = prbsBits(n, samples / clockPeriod + 1);
  for (Eigen::Index k = 0; k < samples; ++k) {
    const int expected = bits[static_cast<std::size_t>(k / clockPeriod)] == 1 ? 1 : -1;
    if ((*held)[k] != expected) QFAIL(qPrintable(QString("sample %1 is not bit k / clock").arg(k)));
  }
  // Period (2^n - 1) * clockPeriod.
  const auto p = static_cast<Eigen::Index>(period(n)) * clockPeriod;
  QVERIFY(held->head(samples - p) == held->tail(samples - p));
}

void TestExcitation::prbsLevels() {
  PrbsOptions o;
  o.samples = 5000;
  o.registerLength = 10;
  o.low = -850.0;
  o.high = -650.0;
  auto x = airmotor::prbs(o);
  QVERIFY(x);
  std::set<double> values(x->begin(), x->end());
  QCOMPARE(values, (std::set<double>{-850.0, -650.0}));
  QCOMPARE(std::count(x->begin(), x->begin() + 1023, -650.0), std::ptrdiff_t{512});
  QCOMPARE(std::count(x->begin(), x->begin() + 1023, -850.0), std::ptrdiff_t{511});
}

void TestExcitation::prbsSeeds() {
  const int n = 7;
  const std::uint64_t p = period(n);
  const auto samples = static_cast<Eigen::Index>(p);

  // Deterministic, and the seed only matters modulo 2^n - 1.
  QCOMPARE(prbsBits(n, 3 * samples, 42), prbsBits(n, 3 * samples, 42));
  QCOMPARE(prbsBits(n, samples, 5), prbsBits(n, samples, 5 + p));
  QCOMPARE(prbsBits(n, samples, 0), prbsBits(n, samples, 3 * p));
  const std::uint64_t maxSeed = std::numeric_limits<std::uint64_t>::max();
  QCOMPARE(prbsBits(n, samples, maxSeed), prbsBits(n, samples, maxSeed % p));

  // The first n output bits are the initial state 1 + seed mod (2^n - 1), least significant bit
  // first (the mapping documented in excitation.cpp).
  for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{77}, maxSeed}) {
    const std::vector<int> bits = prbsBits(n, n, seed);
    std::uint64_t state = 0;
    for (int i = 0; i < n; ++i)
      state |= static_cast<std::uint64_t>(bits[static_cast<std::size_t>(i)]) << i;
    QCOMPARE(state, 1 + seed % p);
  }

  // The 2^n - 1 distinct seeds give the 2^n - 1 distinct cyclic shifts of one sequence.
  const std::vector<int> reference = prbsBits(n, samples, 0);
  std::set<std::uint64_t> shifts;
  for (std::uint64_t seed = 0; seed < p; ++seed) {
    const std::vector<int> bits = prbsBits(n, samples, seed);
    std::uint64_t shift = 0;
    for (; shift < p; ++shift) {
      bool match = true;
      for (std::uint64_t k = 0; k < p && match; ++k)
        match = bits[k] == reference[(k + shift) % p];
      if (match) break;
    }
    QVERIFY2(shift < p, qPrintable(QString("seed %1 is not a shift of seed 0").arg(seed)));
    shifts.insert(shift);
  }
  QCOMPARE(shifts.size(), static_cast<std::size_t>(p));
}

void TestExcitation::prbsRegisterLengthAuto_data() {
  QTest::addColumn<qint64>("samples");
  QTest::addColumn<int>("clockPeriod");
  QTest::addColumn<int>("expected");
  // Smallest n >= 2 with (2^n - 1) * clockPeriod >= samples.
  QTest::newRow("1 sample") << qint64{1} << 1 << 2;
  QTest::newRow("3 = 2^2 - 1") << qint64{3} << 1 << 2;
  QTest::newRow("4") << qint64{4} << 1 << 3;
  QTest::newRow("7 = 2^3 - 1") << qint64{7} << 1 << 3;
  QTest::newRow("8") << qint64{8} << 1 << 4;
  QTest::newRow("1000") << qint64{1000} << 1 << 10;
  QTest::newRow("1023") << qint64{1023} << 1 << 10;
  QTest::newRow("1024") << qint64{1024} << 1 << 11;
  QTest::newRow("1000 clock 10") << qint64{1000} << 10 << 7;
  QTest::newRow("1270 clock 10") << qint64{1270} << 10 << 7;
  QTest::newRow("1271 clock 10") << qint64{1271} << 10 << 8;
  QTest::newRow("1e9") << qint64{1'000'000'000} << 1 << 30;
  QTest::newRow("capped at 32") << (qint64{1} << 40) << 1 << 32;
}

void TestExcitation::prbsRegisterLengthAuto() {
  QFETCH(qint64, samples);
  QFETCH(int, clockPeriod);
  QFETCH(int, expected);
  PrbsOptions o;
  o.samples = samples;
  o.clockPeriod = clockPeriod;
  QCOMPARE(airmotor::prbsRegisterLength(o), expected);
  o.registerLength = 17;
  QCOMPARE(airmotor::prbsRegisterLength(o), 17);  // an explicit length is kept

  // The automatic register produces the same sequence as the explicit one.
  if (samples <= 100'000) {
    PrbsOptions automatic;
    automatic.samples = samples;
    automatic.clockPeriod = clockPeriod;
    PrbsOptions explicitLength = automatic;
    explicitLength.registerLength = expected;
    auto a = airmotor::prbs(automatic);
    auto b = airmotor::prbs(explicitLength);
    QVERIFY(a && b);
    QCOMPARE(*a, *b);
  }
}

void TestExcitation::prbsValidation_data() {
  QTest::addColumn<PrbsOptions>("options");
  QTest::addColumn<QString>("field");
  using O = PrbsOptions;
  QTest::newRow("no samples") << with<O>([](O& o) { o.samples = 0; }) << "samples";
  QTest::newRow("negative samples") << with<O>([](O& o) { o.samples = -5; }) << "samples";
  QTest::newRow("absurd samples") << with<O>([](O& o) { o.samples = 2'000'000'000; }) << "samples";
  QTest::newRow("register 1") << with<O>([](O& o) { o.registerLength = 1; }) << "registerLength";
  QTest::newRow("register 33") << with<O>([](O& o) { o.registerLength = 33; }) << "registerLength";
  QTest::newRow("register 40") << with<O>([](O& o) { o.registerLength = 40; }) << "registerLength";
  QTest::newRow("register -1") << with<O>([](O& o) { o.registerLength = -1; }) << "registerLength";
  QTest::newRow("clock 0") << with<O>([](O& o) { o.clockPeriod = 0; }) << "clockPeriod";
  QTest::newRow("low nan") << with<O>([](O& o) { o.low = kNan; }) << "low";
  QTest::newRow("high inf") << with<O>([](O& o) { o.high = kInf; }) << "high";
}

void TestExcitation::prbsValidation() {
  QFETCH(PrbsOptions, options);
  QFETCH(QString, field);
  const QString message = QString::fromStdString(options.validate());
  QVERIFY2(message.startsWith(field + " "), qPrintable(message));
  auto result = airmotor::prbs(options);
  QVERIFY(!result);
  QCOMPARE(QString::fromStdString(result.message()), message);
  if (options.registerLength == 40) {
    QVERIFY2(message.contains("between 2 and 32") && message.endsWith("got 40"),
             qPrintable(message));
  }
}

// ---------------------------------------------------------------------------------------------
// APRBS

void TestExcitation::aprbsBounds_data() {
  QTest::addColumn<AprbsOptions>("options");
  using O = AprbsOptions;
  QTest::newRow("study") << with<O>([](O& o) {
    o.samples = 20000;
    o.ts = 0.055;
    o.min = -5.0;
    o.max = 5.0;
    o.holdMin = 1.0;
    o.holdMax = 5.0;
  });
  QTest::newRow("asymmetric") << with<O>([](O& o) {
    o.samples = 5000;
    o.ts = 0.01;
    o.min = 2.0;
    o.max = 8.0;
    o.holdMin = 0.05;
    o.holdMax = 0.2;
    o.seed = 7;
  });
  QTest::newRow("fixed hold") << with<O>([](O& o) {
    o.samples = 1000;
    o.ts = 0.1;
    o.holdMin = 0.5;
    o.holdMax = 0.5;
    o.seed = 3;
  });
  QTest::newRow("hold below a sample") << with<O>([](O& o) {
    o.samples = 200;
    o.ts = 0.1;
    o.holdMin = 0.01;
    o.holdMax = 0.04;
    o.seed = 4;
  });
  QTest::newRow("holds round to 3 samples") << with<O>([](O& o) {
    o.samples = 301;
    o.ts = 0.1;
    o.holdMin = 0.26;
    o.holdMax = 0.34;
    o.seed = 5;
  });
  QTest::newRow("one sample") << with<O>([](O& o) { o.samples = 1; });
}

void TestExcitation::aprbsBounds() {
  QFETCH(AprbsOptions, options);
  auto x = airmotor::aprbs(options);
  QVERIFY2(x, x ? "" : x.message().c_str());
  QCOMPARE(x->size(), options.samples);
  QVERIFY(x->minCoeff() >= options.min);
  QVERIFY(x->maxCoeff() <= options.max);

  const Eigen::Index lo = std::max<Eigen::Index>(1, std::lround(options.holdMin / options.ts));
  const Eigen::Index hi = std::max<Eigen::Index>(1, std::lround(options.holdMax / options.ts));
  const std::vector<Eigen::Index> runs = runLengths(*x);
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    QVERIFY2(runs[i] >= lo && runs[i] <= hi,
             qPrintable(QString("run %1 lasts %2 samples, outside [%3, %4]")
                            .arg(i)
                            .arg(runs[i])
                            .arg(lo)
                            .arg(hi)));
  }
  QVERIFY(runs.back() >= 1 && runs.back() <= hi);  // the last hold may be cut by the record end
}

void TestExcitation::aprbsStatistics() {
  // Levels uniform in [2, 8]: mean 5, variance 36/12 = 3. Holds uniform in [0.02, 0.1] s at
  // ts = 0.01 s are U(2, 10) samples rounded: 2 and 10 with probability 1/16, 3..9 with 1/8 each.
  AprbsOptions o;
  o.samples = 120'000;
  o.ts = 0.01;
  o.min = 2.0;
  o.max = 8.0;
  o.holdMin = 0.02;
  o.holdMax = 0.1;
  o.seed = 2024;
  auto x = airmotor::aprbs(o);
  QVERIFY(x);

  std::vector<double> levels;
  std::vector<Eigen::Index> holds = runLengths(*x);
  holds.pop_back();  // truncated
  Eigen::Index k = 0;
  for (Eigen::Index h : holds) {
    levels.push_back((*x)[k]);
    k += h;
  }
  const auto m = static_cast<double>(levels.size());
  QVERIFY(m > 15'000);  // about 120000 / 6

  double mean = 0.0;
  for (double v : levels)
    mean += v / m;
  double variance = 0.0;
  for (double v : levels)
    variance += (v - mean) * (v - mean) / (m - 1);
  // Standard errors: sqrt(3 / m) ~ 0.013 for the mean, sqrt((16.2 - 9) / m) ~ 0.021 for the
  // variance (fourth central moment of U(2, 8) is 6^4 / 80). Tolerances are about 6 of them.
  QVERIFY2(std::abs(mean - 5.0) < 0.08, qPrintable(QString("mean level %1").arg(mean)));
  QVERIFY2(std::abs(variance - 3.0) < 0.13, qPrintable(QString("level variance %1").arg(variance)));
  QVERIFY(*std::min_element(levels.begin(), levels.end()) < 2.01);
  QVERIFY(*std::max_element(levels.begin(), levels.end()) > 7.99);

  std::vector<double> count(11, 0.0);
  for (Eigen::Index h : holds) {
    QVERIFY(h >= 2 && h <= 10);
    count[static_cast<std::size_t>(h)] += 1.0;
  }
  for (int h = 2; h <= 10; ++h) {
    const double prob = (h == 2 || h == 10) ? 1.0 / 16.0 : 1.0 / 8.0;
    const double sigma = std::sqrt(m * prob * (1.0 - prob));
    QVERIFY2(
        std::abs(count[static_cast<std::size_t>(h)] - m * prob) < 6.0 * sigma,
        qPrintable(QString("hold %1: %2 times, expected %3").arg(h).arg(count[h]).arg(m * prob)));
  }
}

void TestExcitation::aprbsDeterminism() {
  AprbsOptions o;
  o.samples = 3000;
  o.seed = 11;
  auto a = airmotor::aprbs(o);
  auto b = airmotor::aprbs(o);
  QVERIFY(a && b);
  QCOMPARE(*a, *b);
  o.seed = 12;
  auto c = airmotor::aprbs(o);
  QVERIFY(c);
  QVERIFY((*a)[0] != (*c)[0]);
  QVERIFY(*a != *c);
}

void TestExcitation::aprbsReproducesDocumentedDraws() {
  // Pins the reproducibility contract of excitation.cpp: per segment, one level then one hold
  // time from airmotor::Random(seed), the hold rounded to whole samples (at least one). A change
  // here would make recorded experiments impossible to regenerate from their seed.
  AprbsOptions o;
  o.samples = 2000;
  o.ts = 0.055;
  o.min = -5.0;
  o.max = 5.0;
  o.seed = 99;
  auto x = airmotor::aprbs(o);
  QVERIFY(x);
  airmotor::Random random(o.seed);
  Eigen::Index k = 0;
  while (k < o.samples) {
    const double level = random.uniform(o.min, o.max);
    const double hold = random.uniform(o.holdMin, o.holdMax);
    const Eigen::Index length =
        std::min<Eigen::Index>(std::max<Eigen::Index>(1, std::lround(hold / o.ts)), o.samples - k);
    for (Eigen::Index i = k; i < k + length; ++i)
      QVERIFY2((*x)[i] == level, qPrintable(QString("sample %1").arg(i)));
    k += length;
  }
}

void TestExcitation::aprbsValidation_data() {
  QTest::addColumn<AprbsOptions>("options");
  QTest::addColumn<QString>("field");
  using O = AprbsOptions;
  QTest::newRow("no samples") << with<O>([](O& o) { o.samples = 0; }) << "samples";
  QTest::newRow("absurd samples") << with<O>([](O& o) { o.samples = 1'000'000'001; }) << "samples";
  QTest::newRow("ts 0") << with<O>([](O& o) { o.ts = 0.0; }) << "ts";
  QTest::newRow("ts negative") << with<O>([](O& o) { o.ts = -0.1; }) << "ts";
  QTest::newRow("ts nan") << with<O>([](O& o) { o.ts = kNan; }) << "ts";
  QTest::newRow("min nan") << with<O>([](O& o) { o.min = kNan; }) << "min";
  QTest::newRow("max inf") << with<O>([](O& o) { o.max = kInf; }) << "max";
  QTest::newRow("min > max") << with<O>([](O& o) { o.min = 2.0; }) << "min";
  QTest::newRow("holdMin 0") << with<O>([](O& o) { o.holdMin = 0.0; }) << "holdMin";
  QTest::newRow("holdMin negative") << with<O>([](O& o) { o.holdMin = -1.0; }) << "holdMin";
  QTest::newRow("holdMax inf") << with<O>([](O& o) { o.holdMax = kInf; }) << "holdMax";
  QTest::newRow("holdMin > holdMax") << with<O>([](O& o) { o.holdMin = 6.0; }) << "holdMin";
}

void TestExcitation::aprbsValidation() {
  QFETCH(AprbsOptions, options);
  QFETCH(QString, field);
  const QString message = QString::fromStdString(options.validate());
  QVERIFY2(message.startsWith(field + " "), qPrintable(message));
  auto result = airmotor::aprbs(options);
  QVERIFY(!result);
  QCOMPARE(QString::fromStdString(result.message()), message);
}

// ---------------------------------------------------------------------------------------------
// Step

void TestExcitation::stepSwitch_data() {
  QTest::addColumn<qint64>("samples");
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("stepTime");
  QTest::addColumn<qint64>("first");  // first sample at `final`
  QTest::newRow("on a sample") << qint64{100} << 0.25 << 1.0 << qint64{4};
  QTest::newRow("just after a sample") << qint64{100} << 0.25 << 1.01 << qint64{5};
  QTest::newRow("just before a sample") << qint64{100} << 0.25 << 0.99 << qint64{4};
  QTest::newRow("study ts") << qint64{100} << 0.055 << 1.1 << qint64{20};
  // 893 * 0.187 < 166.991 in binary floating point; the intended sample is still 893.
  QTest::newRow("decimal rounding") << qint64{1000} << 0.187 << 166.991 << qint64{893};
  QTest::newRow("at the start") << qint64{100} << 0.1 << 0.0 << qint64{0};
  QTest::newRow("before the start") << qint64{100} << 0.1 << -3.0 << qint64{0};
  QTest::newRow("last sample") << qint64{100} << 0.1 << 9.9 << qint64{99};
  QTest::newRow("after the record") << qint64{100} << 0.1 << 10.0 << qint64{100};
  QTest::newRow("far after") << qint64{100} << 0.1 << 1e300 << qint64{100};
  QTest::newRow("one sample") << qint64{1} << 0.1 << 0.05 << qint64{1};
}

void TestExcitation::stepSwitch() {
  QFETCH(qint64, samples);
  QFETCH(double, ts);
  QFETCH(double, stepTime);
  QFETCH(qint64, first);
  StepOptions o;
  o.samples = samples;
  o.ts = ts;
  o.stepTime = stepTime;
  o.initial = -850.0;
  o.final = -650.0;
  auto x = airmotor::step(o);
  QVERIFY2(x, x ? "" : x.message().c_str());
  QCOMPARE(x->size(), static_cast<Eigen::Index>(samples));
  for (Eigen::Index k = 0; k < samples; ++k)
    QVERIFY2((*x)[k] == (k < first ? -850.0 : -650.0), qPrintable(QString("sample %1").arg(k)));
}

void TestExcitation::stepValidation_data() {
  QTest::addColumn<StepOptions>("options");
  QTest::addColumn<QString>("field");
  using O = StepOptions;
  QTest::newRow("no samples") << with<O>([](O& o) { o.samples = 0; }) << "samples";
  QTest::newRow("absurd samples") << with<O>([](O& o) { o.samples = 1'000'000'001; }) << "samples";
  QTest::newRow("ts 0") << with<O>([](O& o) { o.ts = 0.0; }) << "ts";
  QTest::newRow("ts inf") << with<O>([](O& o) { o.ts = kInf; }) << "ts";
  QTest::newRow("initial nan") << with<O>([](O& o) { o.initial = kNan; }) << "initial";
  QTest::newRow("final inf") << with<O>([](O& o) { o.final = -kInf; }) << "final";
  QTest::newRow("stepTime nan") << with<O>([](O& o) { o.stepTime = kNan; }) << "stepTime";
}

void TestExcitation::stepValidation() {
  QFETCH(StepOptions, options);
  QFETCH(QString, field);
  const QString message = QString::fromStdString(options.validate());
  QVERIFY2(message.startsWith(field + " "), qPrintable(message));
  auto result = airmotor::step(options);
  QVERIFY(!result);
  QCOMPARE(QString::fromStdString(result.message()), message);
}

// ---------------------------------------------------------------------------------------------
// Multisine

void TestExcitation::multisineSpectrum_data() {
  QTest::addColumn<MultisineOptions>("options");
  QTest::addColumn<qint64>("firstHarmonic");
  QTest::addColumn<qint64>("lastHarmonic");
  using O = MultisineOptions;
  // Harmonic m has frequency m / (samples * ts); the band is inclusive, Nyquist excluded.
  QTest::newRow("defaults: base to fs/4") << with<O>([](O& o) {
    o.samples = 400;
    o.ts = 0.055;
  }) << qint64{1} << qint64{100};
  QTest::newRow("band on the grid") << with<O>([](O& o) {
    o.samples = 1000;
    o.ts = 0.01;
    o.fMin = 0.3;  // 0.3 / 0.1 = 2.9999999999999996 in floating point
    o.fMax = 2.0;
    o.min = -850.0;
    o.max = -650.0;
    o.seed = 3;
  }) << qint64{3} << qint64{20};
  QTest::newRow("band off the grid") << with<O>([](O& o) {
    o.samples = 1000;
    o.ts = 0.01;
    o.fMin = 0.25;
    o.fMax = 2.05;
    o.seed = 4;
  }) << qint64{3} << qint64{20};
  QTest::newRow("study band") << with<O>([](O& o) {
    o.samples = 500;
    o.ts = 0.055;  // base frequency 1 / 27.5 s
    o.fMin = 0.2;
    o.fMax = 2.0;
    o.min = -5.0;
    o.max = 5.0;
  }) << qint64{6} << qint64{55};
  QTest::newRow("up to Nyquist, even record") << with<O>([](O& o) {
    o.samples = 100;
    o.ts = 0.01;
    o.fMax = 50.0;
    o.seed = 8;
  }) << qint64{1} << qint64{49};
  QTest::newRow("up to Nyquist, odd record") << with<O>([](O& o) {
    o.samples = 101;
    o.ts = 0.01;
    o.fMax = 50.0;
    o.seed = 9;
  }) << qint64{1} << qint64{50};
  QTest::newRow("single harmonic") << with<O>([](O& o) {
    o.samples = 200;
    o.ts = 0.1;
    o.fMin = 0.5;
    o.fMax = 0.5;
    o.min = 0.0;
    o.max = 10.0;
  }) << qint64{10} << qint64{10};
}

void TestExcitation::multisineSpectrum() {
  QFETCH(MultisineOptions, options);
  QFETCH(qint64, firstHarmonic);
  QFETCH(qint64, lastHarmonic);
  auto x = airmotor::multisine(options);
  QVERIFY2(x, x ? "" : x.message().c_str());
  const Eigen::Index n = options.samples;
  QCOMPARE(x->size(), n);
  // Exactly, not QCOMPARE's fuzzy comparison of doubles.
  QVERIFY2(x->minCoeff() == options.min, qPrintable(QString::number(x->minCoeff(), 'g', 17)));
  QVERIFY2(x->maxCoeff() == options.max, qPrintable(QString::number(x->maxCoeff(), 'g', 17)));

  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(n / 2 + 1));
  double amplitude = 0.0;  // of the first in-band line
  for (Eigen::Index m = 1; m <= n / 2; ++m) {
    spectrum[static_cast<std::size_t>(m)] = dft(*x, m);
    if (m == firstHarmonic) amplitude = std::abs(spectrum[static_cast<std::size_t>(m)]);
  }
  QVERIFY(amplitude > 0.0);

  // Lines of equal amplitude at the in-band harmonics, nothing elsewhere (DC aside: the affine
  // rescaling sets the mean).
  airmotor::Random random(options.seed);
  for (Eigen::Index m = 1; m <= n / 2; ++m) {
    const double a = std::abs(spectrum[static_cast<std::size_t>(m)]);
    if (m >= firstHarmonic && m <= lastHarmonic) {
      QVERIFY2(
          std::abs(a / amplitude - 1.0) < 1e-9,
          qPrintable(QString("harmonic %1 has relative amplitude %2").arg(m).arg(a / amplitude)));
      // x = A sin(2 pi m k / N + phi) has X[m] = (A N / 2) exp(i (phi - pi / 2)); the phases are
      // the seed's uniform draws in ascending order of frequency.
      const double phase = random.uniform(0.0, 2.0 * std::numbers::pi);
      const double measured =
          std::arg(spectrum[static_cast<std::size_t>(m)]) + std::numbers::pi / 2;
      QVERIFY2(
          std::abs(angleDifference(measured, phase)) < 1e-9,
          qPrintable(
              QString("harmonic %1 has phase %2, expected %3").arg(m).arg(measured).arg(phase)));
    } else {
      QVERIFY2(a < 1e-9 * amplitude,
               qPrintable(QString("out-of-band harmonic %1 has relative amplitude %2")
                              .arg(m)
                              .arg(a / amplitude)));
    }
  }
}

void TestExcitation::multisineDeterminism() {
  MultisineOptions o;
  o.samples = 600;
  o.seed = 21;
  auto a = airmotor::multisine(o);
  auto b = airmotor::multisine(o);
  QVERIFY(a && b);
  QCOMPARE(*a, *b);
  o.seed = 22;
  auto c = airmotor::multisine(o);
  QVERIFY(c);
  QVERIFY(*a != *c);
}

void TestExcitation::multisineConstant() {
  MultisineOptions o;
  o.samples = 50;
  o.min = 3.5;
  o.max = 3.5;
  auto x = airmotor::multisine(o);
  QVERIFY(x);
  QVERIFY(*x == Eigen::VectorXd::Constant(50, 3.5));
}

void TestExcitation::multisineNoHarmonicInBand() {
  MultisineOptions o;
  o.samples = 100;
  o.ts = 0.1;  // resolution 0.1 Hz
  o.fMin = 0.12;
  o.fMax = 0.18;
  const QString message = QString::fromStdString(o.validate());
  QVERIFY2(message.contains("fMin") && message.contains("fMax"), qPrintable(message));
  QVERIFY2(message.contains("[0.12, 0.18] Hz"), qPrintable(message));
  QVERIFY2(message.contains("1/(samples*ts) = 0.1 Hz"), qPrintable(message));
  auto result = airmotor::multisine(o);
  QVERIFY(!result);
  QCOMPARE(QString::fromStdString(result.message()), message);

  // Records too short for any harmonic below Nyquist.
  for (Eigen::Index samples : {Eigen::Index{1}, Eigen::Index{2}}) {
    MultisineOptions tiny;
    tiny.samples = samples;
    QVERIFY2(QString::fromStdString(tiny.validate()).startsWith("no harmonic"),
             tiny.validate().c_str());
  }
}

void TestExcitation::multisineValidation_data() {
  QTest::addColumn<MultisineOptions>("options");
  QTest::addColumn<QString>("field");
  using O = MultisineOptions;
  QTest::newRow("no samples") << with<O>([](O& o) { o.samples = 0; }) << "samples";
  QTest::newRow("absurd samples") << with<O>([](O& o) { o.samples = 1'000'000'001; }) << "samples";
  QTest::newRow("ts 0") << with<O>([](O& o) { o.ts = 0.0; }) << "ts";
  QTest::newRow("ts negative") << with<O>([](O& o) { o.ts = -1.0; }) << "ts";
  QTest::newRow("min inf") << with<O>([](O& o) { o.min = -kInf; }) << "min";
  QTest::newRow("max nan") << with<O>([](O& o) { o.max = kNan; }) << "max";
  QTest::newRow("min > max") << with<O>([](O& o) { o.min = 2.0; }) << "min";
  QTest::newRow("fMin negative") << with<O>([](O& o) { o.fMin = -1.0; }) << "fMin";
  QTest::newRow("fMin nan") << with<O>([](O& o) { o.fMin = kNan; }) << "fMin";
  QTest::newRow("fMax nan") << with<O>([](O& o) { o.fMax = kNan; }) << "fMax";
  QTest::newRow("fMax above Nyquist") << with<O>([](O& o) {
    o.ts = 0.01;
    o.fMax = 60.0;
  }) << "fMax";
  QTest::newRow("fMin > fMax") << with<O>([](O& o) {
    o.fMin = 3.0;
    o.fMax = 2.0;
  }) << "fMin";
  QTest::newRow("fMin > default fMax") << with<O>([](O& o) {
    o.ts = 0.1;  // default fMax 2.5 Hz
    o.fMin = 3.0;
  }) << "fMin";
}

void TestExcitation::multisineValidation() {
  QFETCH(MultisineOptions, options);
  QFETCH(QString, field);
  const QString message = QString::fromStdString(options.validate());
  QVERIFY2(message.startsWith(field + " "), qPrintable(message));
  auto result = airmotor::multisine(options);
  QVERIFY(!result);
  QCOMPARE(QString::fromStdString(result.message()), message);
}

// ---------------------------------------------------------------------------------------------
// Multi-level PRBS

void TestExcitation::multilevelWindowProperty_data() {
  QTest::addColumn<int>("q");
  QTest::addColumn<int>("n");
  for (auto [q, n] :
       {std::pair{3, 2}, {3, 3}, {3, 5}, {3, 7}, {5, 2}, {5, 3}, {5, 4}, {7, 2}, {7, 3}})
    QTest::addRow("q=%d n=%d", q, n) << q << n;
}

// The defining property of a q-level maximum-length sequence, checked on the output alone (not
// on the recurrence): over one period q^n - 1, read cyclically, every non-zero n-tuple of
// symbols occurs exactly once and the zero tuple never; so each non-zero symbol occurs q^(n-1)
// times and zero q^(n-1) - 1 times, and the sequence repeats with that period.
void TestExcitation::multilevelWindowProperty() {
  QFETCH(int, q);
  QFETCH(int, n);
  std::uint64_t p = 1;
  for (int i = 0; i < n; ++i)
    p *= static_cast<std::uint64_t>(q);
  const auto period = static_cast<Eigen::Index>(p - 1);
  MultilevelPrbsOptions o;
  o.levels = q;
  o.registerLength = n;
  o.low = 0.0;
  o.high = q - 1.0;  // the level is the symbol
  o.samples = 2 * period;
  o.seed = 12345;
  auto x = airmotor::multilevelPrbs(o);
  QVERIFY2(x.ok(), x.ok() ? "" : x.message().c_str());
  std::vector<int> symbol(static_cast<std::size_t>(x->size()));
  for (Eigen::Index k = 0; k < x->size(); ++k) {
    const double v = (*x)(k);
    QCOMPARE(v, std::round(v));
    symbol[std::size_t(k)] = int(v);
  }
  for (Eigen::Index k = 0; k < period; ++k)
    QCOMPARE(symbol[std::size_t(k + period)], symbol[std::size_t(k)]);
  std::set<std::uint64_t> windows;
  std::vector<Eigen::Index> count(static_cast<std::size_t>(q), 0);
  for (Eigen::Index k = 0; k < period; ++k) {
    ++count[std::size_t(symbol[std::size_t(k)])];
    std::uint64_t w = 0;
    for (int i = 0; i < n; ++i)
      w = w * std::uint64_t(q) + std::uint64_t(symbol[std::size_t((k + i) % period)]);
    QVERIFY2(w != 0, "the zero window occurs");
    QVERIFY2(windows.insert(w).second, qPrintable(QString("window %1 occurs twice").arg(w)));
  }
  QCOMPARE(Eigen::Index(windows.size()), period);
  QCOMPARE(count[0], Eigen::Index(p / std::uint64_t(q)) - 1);
  for (int s = 1; s < q; ++s)
    QCOMPARE(count[std::size_t(s)], Eigen::Index(p / std::uint64_t(q)));
  // The recurrence found is of degree n with c_n != 0.
  const std::vector<int> c = airmotor::primitiveRecurrence(q, n);
  QCOMPARE(int(c.size()), n);
  QVERIFY(c.back() != 0);
}

// q equally spaced levels from low to high, each symbol held clockPeriod samples; seeds start
// elsewhere in the sequence.
void TestExcitation::multilevelLevelsAndClock() {
  MultilevelPrbsOptions o;
  o.levels = 5;
  o.low = -850;
  o.high = -650;
  o.clockPeriod = 5;
  o.samples = 2003;  // ends inside a hold
  auto x = airmotor::multilevelPrbs(o);
  QVERIFY(x.ok());
  std::set<double> levels(x->data(), x->data() + x->size());
  QCOMPARE(levels, (std::set<double>{-850, -800, -750, -700, -650}));
  for (Eigen::Index k = 0; k < x->size(); ++k)
    QCOMPARE((*x)(k), (*x)(k - k % 5));
  o.seed = 2;
  auto y = airmotor::multilevelPrbs(o);
  QVERIFY(y.ok());
  QVERIFY(*x != *y);
  o.seed = 1;
  QCOMPARE(*airmotor::multilevelPrbs(o), *x);  // same seed, same sequence
}

void TestExcitation::multilevelRegisterLengthAuto() {
  MultilevelPrbsOptions o;
  o.levels = 5;
  o.clockPeriod = 5;
  o.samples = 2000;  // 400 symbols: 5^3 - 1 = 124 is too short, 5^4 - 1 = 624 covers them
  QCOMPARE(airmotor::multilevelPrbsRegisterLength(o), 4);
  o.levels = 3;  // 3^5 - 1 = 242, 3^6 - 1 = 728
  QCOMPARE(airmotor::multilevelPrbsRegisterLength(o), 6);
}

void TestExcitation::multilevelValidation_data() {
  QTest::addColumn<MultilevelPrbsOptions>("options");
  QTest::addColumn<QString>("field");
  MultilevelPrbsOptions o;
  MultilevelPrbsOptions four = o;
  four.levels = 4;
  QTest::newRow("4 levels (not prime)") << four << "levels";
  MultilevelPrbsOptions two = o;
  two.levels = 2;
  QTest::newRow("2 levels (the PRBS)") << two << "levels";
  MultilevelPrbsOptions longRegister = o;
  longRegister.registerLength = 11;  // 5^11 - 1 > 2^24
  QTest::newRow("register too long") << longRegister << "registerLength";
  MultilevelPrbsOptions clock = o;
  clock.clockPeriod = 0;
  QTest::newRow("clock 0") << clock << "clockPeriod";
  MultilevelPrbsOptions low = o;
  low.low = kNan;
  QTest::newRow("low NaN") << low << "low";
}

void TestExcitation::multilevelValidation() {
  QFETCH(MultilevelPrbsOptions, options);
  QFETCH(QString, field);
  const std::string e = options.validate();
  QVERIFY2(QString::fromStdString(e).startsWith(field), e.c_str());
  QVERIFY(!airmotor::multilevelPrbs(options).ok());
}

QTEST_APPLESS_MAIN(TestExcitation)
#include "test_excitation.moc"
