#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/result.h"

namespace airmotor {

// Excitation signals for identification experiments. Every generator is deterministic for its
// options (including the seed), validates its options first and fails with a message that names
// the offending field, and returns one value per sample in the units of the plant's input.

/// Pseudo-random binary sequence from a maximum-length Fibonacci LFSR.
struct PrbsOptions {
  Eigen::Index samples = 1000;
  /// Shift-register length n, 2..32; the sequence repeats every (2^n - 1) * clockPeriod samples.
  /// 0 picks the shortest register whose period covers the record (at least 2).
  int registerLength = 0;
  /// Samples each register bit is held (the PRBS clock period in samples), >= 1.
  int clockPeriod = 1;
  /// Output when the register's output bit is 0 / 1 (for the study: -850 / -650 DAC counts).
  double low = -1.0;
  double high = 1.0;
  /// Chooses the non-zero initial register state: state = 1 + seed mod (2^n - 1).
  std::uint64_t seed = 1;

  /// Empty when valid; otherwise what is wrong, naming the field.
  std::string validate() const;
};

/// Register length that PrbsOptions::registerLength = 0 resolves to for these options.
int prbsRegisterLength(const PrbsOptions& options);

/// The PRBS; fails when the options are invalid.
Result<Eigen::VectorXd> prbs(const PrbsOptions& options);

/// Multi-level pseudo-random sequence (a q-level maximum-length sequence, Godfrey 1993): the
/// output of a linear recurrence over GF(q), q prime, a_k = c_1 a_(k-1) + ... + c_n a_(k-n)
/// mod q with a primitive characteristic polynomial, so that every non-zero n-tuple of symbols
/// occurs once per period q^n - 1 (each non-zero symbol q^(n-1) times, zero q^(n-1) - 1 times).
/// Symbol s maps to the level low + s (high - low) / (q - 1): q equally spaced levels, which a
/// nonlinear model needs between the two of a PRBS (issue 19).
struct MultilevelPrbsOptions {
  Eigen::Index samples = 1000;
  /// Levels q: a prime, 3, 5 or 7.
  int levels = 5;
  /// Register length n, 1..; q^n - 1 at most 2^24. 0 picks the shortest whose period covers the
  /// record (at least 2).
  int registerLength = 0;
  int clockPeriod = 1;  ///< samples each symbol is held, >= 1
  double low = -1.0;    ///< the level of symbol 0
  double high = 1.0;    ///< the level of symbol q - 1
  /// Chooses the non-zero initial state: its index 1 + seed mod (q^n - 1), digits base q.
  std::uint64_t seed = 1;

  std::string validate() const;
};

/// Register length that MultilevelPrbsOptions::registerLength = 0 resolves to.
int multilevelPrbsRegisterLength(const MultilevelPrbsOptions& options);

/// The coefficients c_1 .. c_n (each in 0..q-1, c_n != 0) of the first primitive recurrence of
/// degree n over GF(q) in lexicographic order of (c_n, ..., c_1), found by running each
/// candidate until its state returns: maximal period q^n - 1 is the definition of primitive.
/// Empty when q is not prime or q^n - 1 exceeds 2^24.
std::vector<int> primitiveRecurrence(int q, int n);

/// The sequence; fails when the options are invalid.
Result<Eigen::VectorXd> multilevelPrbs(const MultilevelPrbsOptions& options);

/// Amplitude-modulated pseudo-random steps (APRBS): a staircase whose levels are uniform in
/// [min, max] and whose hold times are uniform in [holdMin, holdMax] seconds (rounded to whole
/// samples, at least one). The study's training input: levels in [-5, 5] held 1 to 5 s.
struct AprbsOptions {
  Eigen::Index samples = 1000;
  double ts = 0.055;  ///< sample time, s
  double min = -1.0;
  double max = 1.0;
  double holdMin = 1.0;  ///< s
  double holdMax = 5.0;  ///< s
  std::uint64_t seed = 1;

  std::string validate() const;
};
Result<Eigen::VectorXd> aprbs(const AprbsOptions& options);

/// A step: `initial` until stepTime seconds, then `final`.
struct StepOptions {
  Eigen::Index samples = 1000;
  double ts = 0.055;  ///< s
  double initial = 0.0;
  double final = 1.0;
  double stepTime = 0.0;  ///< s after the first sample; samples with t >= stepTime take `final`

  std::string validate() const;
};
Result<Eigen::VectorXd> step(const StepOptions& options);

/// Sum of equal-amplitude sines at the harmonics of the record's base frequency 1/(samples*ts)
/// that lie in [fMin, fMax] Hz, with phases uniform in [0, 2 pi) drawn from the seed, then
/// scaled and shifted so that its minimum is `min` and its maximum is `max`.
struct MultisineOptions {
  Eigen::Index samples = 1000;
  double ts = 0.055;  ///< s
  double min = -1.0;
  double max = 1.0;
  double fMin = 0.0;  ///< Hz; 0 means the base frequency 1/(samples*ts)
  double fMax = 0.0;  ///< Hz; 0 means a quarter of the sampling frequency
  std::uint64_t seed = 1;

  std::string validate() const;
};
Result<Eigen::VectorXd> multisine(const MultisineOptions& options);

}  // namespace airmotor
