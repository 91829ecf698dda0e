#pragma once

#include <set>
#include <string>

#include "cli/args.h"
#include "common/result.h"
#include "signal/excitation_spec.h"

namespace airmotor::cli {

/// The options that describe an excitation, shared by `excite` and `acquire`: --signal, --min,
/// --max, --hold-min, --hold-max, --seed, --register, --clock, --step-time, --fmin, --fmax.
const std::set<std::string>& signalOptionNames();

/// Sets every field of `spec` but samples and ts from those options (the caller's values are
/// the defaults); --signal is required. Errors name the option.
Status readSignalOptions(const Args& args, ExcitationSpec& spec);

/// Generates the excitation; a generator's complaint about a field is reported with the name
/// of the option that sets it ("--fmin: fMin (30 Hz) must not exceed ...").
Result<TimeSeries> generateSignal(const ExcitationSpec& spec, const std::string& name,
                                  const std::string& unit);

/// The usage lines of those options.
std::string signalOptionsUsage();

}  // namespace airmotor::cli
