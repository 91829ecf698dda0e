#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/result.h"

namespace airmotor::cli {

/// The options one command accepts: those that take a value and those that are flags.
struct OptionSpec {
  std::set<std::string> values;  ///< names without "--", e.g. "samples"
  std::set<std::string> flags;   ///< e.g. "json", "help"
  /// Value options that may be given more than once and whose value may run on over the next
  /// arguments that do not start with "--" ("--data a.csv b.csv", as the shell expands
  /// "--data run*.csv"): several records (issue 22). Each must be in `values` too.
  std::set<std::string> lists{};
};

/// Parsed "--name value", "--name=value" and "--flag" arguments of one command. A value option
/// always takes the next argument, so negative numbers ("--min -850") need no '='.
/// Every error message is one line naming the option, without the command prefix.
class Args {
 public:
  /// Fails on an unknown option, a missing value, a repeated option (other than a list's) or a
  /// stray argument.
  static Result<Args> parse(const std::vector<std::string>& arguments, const OptionSpec& spec);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  /// The option's value (a list option's first).
  std::optional<std::string> value(const std::string& name) const;
  /// Every value of the option in the order given (empty when absent; one for a plain option).
  std::vector<std::string> values(const std::string& name) const;

  /// The option as a finite number / a whole number in [min, max] / a non-empty string,
  /// `fallback` when absent; an error "--name: expected ..., got 'text'" otherwise.
  Result<double> number(const std::string& name, double fallback) const;
  Result<long long> integer(const std::string& name, long long fallback, long long min,
                            long long max) const;
  Result<std::string> text(const std::string& name, const std::string& fallback) const;
  /// The option's text; fails when it is absent or empty.
  Result<std::string> required(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> lists_;  // every value of a list option
  std::set<std::string> flags_;
};

}  // namespace airmotor::cli
