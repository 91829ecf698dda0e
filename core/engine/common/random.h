#pragma once

#include <cstdint>
#include <random>

namespace airmotor {

/// A seeded random source whose sequence is the same on every platform and standard library:
/// it uses std::mt19937_64 (fully specified by the standard) and its own conversions, not
/// std::uniform_*_distribution (whose algorithms are implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

  /// Raw 64 random bits.
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace airmotor
