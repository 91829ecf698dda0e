#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

enum class SignalKind { Prbs, Aprbs, Step, Multisine, MultilevelPrbs };

/// "prbs", "aprbs", "step", "multisine", "mlprbs".
std::string_view signalKindName(SignalKind kind);
std::optional<SignalKind> parseSignalKind(std::string_view name);

/// Every parameter any excitation takes, as the CLI (`airmotor excite`) and the excitation
/// designer present them; generateExcitation() passes the ones a kind uses to its generator in
/// excitation.h. Levels are in the plant's input units.
struct ExcitationSpec {
  SignalKind kind = SignalKind::Prbs;
  Eigen::Index samples = 1000;
  double ts = 0.055;  ///< s
  double min = -1.0;  ///< PRBS low level, APRBS/multisine/multi-level minimum, step initial level
  double max = 1.0;   ///< PRBS high level, APRBS/multisine/multi-level maximum, step final level
  double holdMin = 1.0;    ///< APRBS shortest hold, s
  double holdMax = 5.0;    ///< APRBS longest hold, s
  double stepTime = -1;    ///< step time in s; negative = a tenth of the record
  int registerLength = 0;  ///< PRBS register length; 0 = shortest covering the record
  int clockPeriod = 1;     ///< PRBS samples per bit (multi-level PRBS: per symbol)
  int levels = 5;          ///< multi-level PRBS levels: 3, 5 or 7
  double fMin = 0.0;       ///< multisine band, Hz (0 = defaults of MultisineOptions)
  double fMax = 0.0;
  std::uint64_t seed = 1;
};

/// The register length and period in samples of the PRBS that `spec` describes (kind Prbs or
/// MultilevelPrbs).
struct PrbsPeriod {
  int registerLength = 0;
  double samples = 0.0;
};
PrbsPeriod prbsPeriod(const ExcitationSpec& spec);

/// The excitation as a series with one input channel (`name`, `unit`) and no outputs; its
/// metadata records the kind and the seed. Fails, naming the parameter, when the spec is invalid.
Result<TimeSeries> generateExcitation(const ExcitationSpec& spec, const std::string& name = "u",
                                      const std::string& unit = "");

}  // namespace airmotor
