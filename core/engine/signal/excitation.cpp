#include "signal/excitation.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/random.h"

namespace airmotor {
namespace {

/// Longest record any generator produces; a guard against absurd allocations, not a physical limit.
constexpr Eigen::Index kMaxSamples = 1'000'000'000;
constexpr int kMinRegisterLength = 2;
constexpr int kMaxRegisterLength = 32;

/// Relative slack, in samples or harmonics, when a time or frequency given in decimal should land
/// exactly on the sample or harmonic grid: 0.187 * 893 < 166.991 in binary floating point, yet a
/// step at 166.991 s with ts = 0.187 s means sample 893.
constexpr double kGridTolerance = 1e-9;

/// Feedback taps of maximal-length LFSRs, numbered 1..n as in Xilinx XAPP052 (table 3); tap n is
/// the output stage, unused entries are 0. Each x^n + sum x^t + 1 is primitive over GF(2); the
/// tests check the period exhaustively up to n = 20 and primitivity (Berlekamp-Massey) up to 32.
constexpr std::array<std::array<int, 4>, kMaxRegisterLength + 1> kTaps = {{
    {0, 0, 0, 0},   {0, 0, 0, 0},    {2, 1, 0, 0},   {3, 2, 0, 0},   {4, 3, 0, 0},
    {5, 3, 0, 0},   {6, 5, 0, 0},    {7, 6, 0, 0},   {8, 6, 5, 4},   {9, 5, 0, 0},
    {10, 7, 0, 0},  {11, 9, 0, 0},   {12, 6, 4, 1},  {13, 4, 3, 1},  {14, 5, 3, 1},
    {15, 14, 0, 0}, {16, 15, 13, 4}, {17, 14, 0, 0}, {18, 11, 0, 0}, {19, 6, 2, 1},
    {20, 17, 0, 0}, {21, 19, 0, 0},  {22, 21, 0, 0}, {23, 18, 0, 0}, {24, 23, 22, 17},
    {25, 22, 0, 0}, {26, 6, 2, 1},   {27, 5, 2, 1},  {28, 25, 0, 0}, {29, 27, 0, 0},
    {30, 6, 4, 1},  {31, 28, 0, 0},  {32, 22, 2, 1},
}};

template <class... Args>
std::string concat(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}

/// The first non-empty message, or "" when all are empty.
std::string firstError(std::initializer_list<std::string> errors) {
  for (const std::string& e : errors) {
    if (!e.empty()) return e;
  }
  return {};
}

std::string checkSamples(Eigen::Index samples) {
  if (samples < 1 || samples > kMaxSamples) {
    return concat("samples must be between 1 and ", kMaxSamples, ", got ", samples);
  }
  return {};
}

std::string checkFinite(const char* name, double value) {
  if (!std::isfinite(value)) return concat(name, " must be finite, got ", value);
  return {};
}

std::string checkPositive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    return concat(name, " must be a positive finite number, got ", value);
  }
  return {};
}

std::string checkOrdered(const char* lowName, double low, const char* highName, double high) {
  if (low > high) {
    return concat(lowName, " (", low, ") must not exceed ", highName, " (", high, ")");
  }
  return {};
}

/// Register state mask of the taps: with the output at bit 0 and the register shifting right,
/// tap t reads bit n - t.
std::uint64_t tapMask(int n) {
  std::uint64_t mask = 0;
  for (int tap : kTaps[static_cast<std::size_t>(n)]) {
    if (tap > 0) mask |= std::uint64_t{1} << (n - tap);
  }
  return mask;
}

/// The harmonics m = first..last of the base frequency f0 = 1/(samples*ts) inside the resolved
/// band; empty when first > last. Assumes samples and ts are valid.
struct Harmonics {
  double f0 = 0.0;
  double fMin = 0.0;
  double fMax = 0.0;
  Eigen::Index first = 1;
  Eigen::Index last = 0;
};

Harmonics harmonics(const MultisineOptions& o) {
  Harmonics h;
  const double n = static_cast<double>(o.samples);
  h.f0 = 1.0 / (n * o.ts);
  h.fMin = o.fMin > 0.0 ? o.fMin : h.f0;
  h.fMax = o.fMax > 0.0 ? o.fMax : 0.25 / o.ts;
  // A sampled sine at the Nyquist frequency has an amplitude that depends on its phase, so the
  // highest usable harmonic lies strictly below samples/2.
  const double below = static_cast<double>((o.samples - 1) / 2);
  const double first = std::max(1.0, std::ceil(h.fMin / h.f0 - kGridTolerance));
  const double last = std::min(below, std::floor(h.fMax / h.f0 + kGridTolerance));
  if (first <= last) {
    h.first = static_cast<Eigen::Index>(first);
    h.last = static_cast<Eigen::Index>(last);
  }
  return h;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// PRBS

std::string PrbsOptions::validate() const {
  return firstError({
      checkSamples(samples),
      registerLength != 0 &&
              (registerLength < kMinRegisterLength || registerLength > kMaxRegisterLength)
          ? concat("registerLength must be between ", kMinRegisterLength, " and ",
                   kMaxRegisterLength, " (or 0 for automatic), got ", registerLength)
          : std::string{},
      clockPeriod < 1 ? concat("clockPeriod must be at least 1 sample, got ", clockPeriod)
                      : std::string{},
      checkFinite("low", low),
      checkFinite("high", high),
  });
}

int prbsRegisterLength(const PrbsOptions& options) {
  if (options.registerLength != 0) return options.registerLength;
  const auto samples = static_cast<std::uint64_t>(std::max<Eigen::Index>(options.samples, 1));
  const auto clock = static_cast<std::uint64_t>(std::max(options.clockPeriod, 1));
  const std::uint64_t bits = (samples + clock - 1) / clock;  // register bits the record needs
  for (int n = kMinRegisterLength; n < kMaxRegisterLength; ++n) {
    if ((std::uint64_t{1} << n) - 1 >= bits) return n;
  }
  return kMaxRegisterLength;
}

Result<Eigen::VectorXd> prbs(const PrbsOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  const int n = prbsRegisterLength(options);
  const std::uint64_t period = (std::uint64_t{1} << n) - 1;
  const std::uint64_t mask = tapMask(n);
  // Bit 0 is the output stage; the first n output bits are the initial state, least significant
  // bit first.
  std::uint64_t state = 1 + options.seed % period;
  Eigen::VectorXd out(options.samples);
  for (Eigen::Index k = 0; k < options.samples; k += options.clockPeriod) {
    const Eigen::Index length = std::min<Eigen::Index>(options.clockPeriod, options.samples - k);
    out.segment(k, length).setConstant((state & 1u) != 0 ? options.high : options.low);
    const std::uint64_t feedback = static_cast<std::uint64_t>(std::popcount(state & mask)) & 1u;
    state = (state >> 1) | (feedback << (n - 1));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Multi-level PRBS

namespace {

constexpr std::uint64_t kMaxMultilevelPeriod = std::uint64_t{1} << 24;

bool isSupportedLevelCount(int q) {
  return q == 3 || q == 5 || q == 7;
}

// q^n - 1, or 0 when it exceeds kMaxMultilevelPeriod.
std::uint64_t multilevelPeriod(int q, int n) {
  std::uint64_t p = 1;
  for (int i = 0; i < n; ++i) {
    p *= static_cast<std::uint64_t>(q);
    if (p - 1 > kMaxMultilevelPeriod) return 0;
  }
  return p - 1;
}

// One step of the recurrence on the state a_(k-1) .. a_(k-n) (state[0] the newest): returns the
// new symbol and shifts it in.
int advance(std::vector<int>& state, const std::vector<int>& c, int q) {
  int next = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    next = (next + c[i] * state[i]) % q;
  for (std::size_t i = state.size() - 1; i > 0; --i)
    state[i] = state[i - 1];
  state[0] = next;
  return next;
}

}  // namespace

std::string MultilevelPrbsOptions::validate() const {
  const int n = registerLength;
  return firstError({
      checkSamples(samples),
      !isSupportedLevelCount(levels)
          ? concat("levels must be 3, 5 or 7 (a prime: the sequence is over GF(levels)), got ",
                   levels)
          : std::string{},
      registerLength < 0 || (n > 0 && isSupportedLevelCount(levels) &&
                             (n > 64 || multilevelPeriod(levels, n) == 0))
          ? concat("registerLength must be 0 (automatic) or 1 .. the largest with levels^n - 1 <= ",
                   kMaxMultilevelPeriod, ", got ", registerLength)
          : std::string{},
      clockPeriod < 1 ? concat("clockPeriod must be at least 1 sample, got ", clockPeriod)
                      : std::string{},
      checkFinite("low", low),
      checkFinite("high", high),
  });
}

int multilevelPrbsRegisterLength(const MultilevelPrbsOptions& options) {
  if (options.registerLength != 0) return options.registerLength;
  const auto samples = static_cast<std::uint64_t>(std::max<Eigen::Index>(options.samples, 1));
  const auto clock = static_cast<std::uint64_t>(std::max(options.clockPeriod, 1));
  const std::uint64_t symbols = (samples + clock - 1) / clock;
  int n = 2;
  while (multilevelPeriod(options.levels, n + 1) != 0 &&
         multilevelPeriod(options.levels, n) < symbols)
    ++n;
  return n;
}

std::vector<int> primitiveRecurrence(int q, int n) {
  if (!isSupportedLevelCount(q) || n < 1) return {};
  const std::uint64_t period = multilevelPeriod(q, n);
  if (period == 0) return {};
  std::vector<int> c(static_cast<std::size_t>(n), 0);
  c.back() = 1;
  for (;;) {
    std::vector<int> state(static_cast<std::size_t>(n), 0);
    state[0] = 1;
    const std::vector<int> start = state;
    std::uint64_t steps = 0;
    do {
      advance(state, c, q);
      ++steps;
    } while (state != start && steps <= period);
    if (steps == period) return c;
    // The next candidate: c_1 counts fastest, c_n (never 0) slowest.
    std::size_t i = 0;
    while (i < c.size()) {
      if (++c[i] < q) break;
      c[i] = 0;
      ++i;
    }
    if (i == c.size()) return {};  // not reached: a primitive polynomial exists for every n
    if (c.back() == 0) c.back() = 1;
  }
}

Result<Eigen::VectorXd> multilevelPrbs(const MultilevelPrbsOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  const int q = options.levels;
  const int n = multilevelPrbsRegisterLength(options);
  const std::vector<int> c = primitiveRecurrence(q, n);
  if (c.empty()) return Error{concat("no primitive recurrence of degree ", n, " over GF(", q, ")")};
  const std::uint64_t period = multilevelPeriod(q, n);
  std::vector<int> state(static_cast<std::size_t>(n), 0);
  std::uint64_t index = 1 + options.seed % period;
  for (int i = 0; i < n; ++i, index /= static_cast<std::uint64_t>(q))
    state[static_cast<std::size_t>(i)] = static_cast<int>(index % static_cast<std::uint64_t>(q));
  const double step = (options.high - options.low) / static_cast<double>(q - 1);
  Eigen::VectorXd out(options.samples);
  for (Eigen::Index k = 0; k < options.samples; k += options.clockPeriod) {
    const Eigen::Index length = std::min<Eigen::Index>(options.clockPeriod, options.samples - k);
    const int symbol = advance(state, c, q);
    out.segment(k, length).setConstant(symbol == q - 1 ? options.high
                                                       : options.low + step * symbol);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// APRBS

std::string AprbsOptions::validate() const {
  return firstError({
      checkSamples(samples),
      checkPositive("ts", ts),
      checkFinite("min", min),
      checkFinite("max", max),
      checkOrdered("min", min, "max", max),
      checkPositive("holdMin", holdMin),
      checkPositive("holdMax", holdMax),
      checkOrdered("holdMin", holdMin, "holdMax", holdMax),
  });
}

Result<Eigen::VectorXd> aprbs(const AprbsOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  // Each segment draws its level, then its hold time, from one generator; this order is part of
  // the reproducibility contract (a recorded experiment can be regenerated from its seed).
  Random random(options.seed);
  Eigen::VectorXd out(options.samples);
  Eigen::Index k = 0;
  while (k < options.samples) {
    // Clamped because a + (b - a) * u can round just past b.
    const double level =
        std::clamp(random.uniform(options.min, options.max), options.min, options.max);
    const double hold = std::clamp(random.uniform(options.holdMin, options.holdMax),
                                   options.holdMin, options.holdMax);
    const double holdSamples = std::max(1.0, std::round(hold / options.ts));
    const Eigen::Index remaining = options.samples - k;
    const Eigen::Index length = holdSamples >= static_cast<double>(remaining)
                                    ? remaining
                                    : static_cast<Eigen::Index>(holdSamples);
    out.segment(k, length).setConstant(level);
    k += length;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Step

std::string StepOptions::validate() const {
  return firstError({
      checkSamples(samples),
      checkPositive("ts", ts),
      checkFinite("initial", initial),
      checkFinite("final", final),
      checkFinite("stepTime", stepTime),
  });
}

Result<Eigen::VectorXd> step(const StepOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  // The first sample at `final`, clamped while still a double, where a far stepTime cannot
  // overflow the conversion.
  const double index = std::clamp(std::ceil(options.stepTime / options.ts - kGridTolerance), 0.0,
                                  static_cast<double>(options.samples));
  const auto first = static_cast<Eigen::Index>(index);
  Eigen::VectorXd out(options.samples);
  out.head(first).setConstant(options.initial);
  out.tail(options.samples - first).setConstant(options.final);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Multisine

std::string MultisineOptions::validate() const {
  if (std::string e = firstError({
          checkSamples(samples),
          checkPositive("ts", ts),
          checkFinite("min", min),
          checkFinite("max", max),
          checkOrdered("min", min, "max", max),
          fMin < 0.0 || !std::isfinite(fMin)
              ? concat(
                    "fMin must be 0 (the base frequency) or a positive finite number of Hz, got ",
                    fMin)
              : std::string{},
          fMax < 0.0 || !std::isfinite(fMax)
              ? concat("fMax must be 0 (a quarter of the sampling frequency) or a positive finite "
                       "number of Hz, got ",
                       fMax)
              : std::string{},
      });
      !e.empty()) {
    return e;
  }
  const double nyquist = 0.5 / ts;
  if (fMax > nyquist * (1.0 + kGridTolerance)) {
    return concat("fMax must not exceed the Nyquist frequency 1/(2 ts) = ", nyquist, " Hz, got ",
                  fMax, " Hz");
  }
  const Harmonics h = harmonics(*this);
  if (fMin > 0.0 && fMin > h.fMax) {
    return concat("fMin (", fMin, " Hz) must not exceed fMax (", h.fMax, " Hz)");
  }
  if (h.first > h.last) {
    return concat("no harmonic of the record lies in the band [fMin, fMax] = [", h.fMin, ", ",
                  h.fMax, "] Hz below the Nyquist frequency; the frequency resolution is ",
                  "1/(samples*ts) = ", h.f0, " Hz, so widen the band or lengthen the record");
  }
  return {};
}

Result<Eigen::VectorXd> multisine(const MultisineOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  const Eigen::Index n = options.samples;
  const Harmonics h = harmonics(options);
  if (options.min == options.max) return Eigen::VectorXd(Eigen::VectorXd::Constant(n, options.min));

  // sin and cos of 2 pi j / n: harmonic m at sample k needs j = (m k) mod n, which keeps the
  // argument exact however long the record.
  std::vector<double> sinTable(static_cast<std::size_t>(n));
  std::vector<double> cosTable(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
    sinTable[static_cast<std::size_t>(j)] = std::sin(angle);
    cosTable[static_cast<std::size_t>(j)] = std::cos(angle);
  }

  // One phase per harmonic, drawn in ascending order of frequency.
  Random random(options.seed);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (Eigen::Index m = h.first; m <= h.last; ++m) {
    const double phase = random.uniform(0.0, 2.0 * std::numbers::pi);
    const double c = std::cos(phase);
    const double s = std::sin(phase);
    Eigen::Index j = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      // sin(a + phase) = sin(a) cos(phase) + cos(a) sin(phase)
      x[k] += sinTable[static_cast<std::size_t>(j)] * c + cosTable[static_cast<std::size_t>(j)] * s;
      j += m;
      if (j >= n) j -= n;  // m < n / 2, so one subtraction suffices
    }
  }

  Eigen::Index argMin = 0;
  Eigen::Index argMax = 0;
  const double xMin = x.minCoeff(&argMin);
  const double xMax = x.maxCoeff(&argMax);
  // xMax > xMin: a sum of sines at distinct harmonics below Nyquist is never constant.
  const double scale = (options.max - options.min) / (xMax - xMin);
  for (Eigen::Index k = 0; k < n; ++k) {
    x[k] = std::clamp(options.min + (x[k] - xMin) * scale, options.min, options.max);
  }
  // Exact extremes, whatever the rounding of the affine map.
  x[argMin] = options.min;
  x[argMax] = options.max;
  return x;
}

}  // namespace airmotor
