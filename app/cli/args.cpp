#include "cli/args.h"

#include <charconv>
#include <cmath>

namespace airmotor::cli {

Result<Args> Args::parse(const std::vector<std::string>& arguments, const OptionSpec& spec) {
  Args args;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    if (a.rfind("--", 0) != 0 || a.size() == 2)
      return Error{"unexpected argument '" + a + "' (options start with --)"};
    std::string name = a.substr(2);
    std::optional<std::string> inlineValue;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name.resize(eq);
    }
    if (spec.flags.count(name)) {
      if (inlineValue) return Error{"--" + name + " takes no value"};
      args.flags_.insert(name);
      continue;
    }
    if (!spec.values.count(name)) return Error{"unknown option --" + name};
    const bool list = spec.lists.count(name) > 0;
    if (args.values_.count(name) && !list) return Error{"--" + name + " is given twice"};
    if (!inlineValue) {
      // A value never starts with "--" (negative numbers have one dash), so "--ts --out f"
      // reports the missing value of --ts rather than taking "--out" for it.
      if (i + 1 >= arguments.size() || arguments[i + 1].rfind("--", 0) == 0)
        return Error{"--" + name + " needs a value"};
      inlineValue = arguments[++i];
    }
    if (!args.values_.count(name)) args.values_[name] = *inlineValue;
    if (list) {
      std::vector<std::string>& all = args.lists_[name];
      all.push_back(*inlineValue);
      // The shell's expansion of a pattern: the further words up to the next option.
      while (i + 1 < arguments.size() && arguments[i + 1].rfind("--", 0) != 0)
        all.push_back(arguments[++i]);
    }
  }
  return args;
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::values(const std::string& name) const {
  if (const auto it = lists_.find(name); it != lists_.end()) return it->second;
  if (const std::optional<std::string> v = value(name)) return {*v};
  return {};
}

Result<double> Args::number(const std::string& name, double fallback) const {
  const std::optional<std::string> v = value(name);
  if (!v) return fallback;
  double x = 0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, x);
  if (ec != std::errc() || ptr != end || !std::isfinite(x))
    return Error{"--" + name + ": expected a number, got '" + *v + "'"};
  return x;
}

Result<long long> Args::integer(const std::string& name, long long fallback, long long min,
                                long long max) const {
  const std::optional<std::string> v = value(name);
  if (!v) return fallback;
  long long x = 0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, x);
  if (ec != std::errc() || ptr != end || x < min || x > max) {
    return Error{"--" + name + ": expected a whole number from " + std::to_string(min) + " to " +
                 std::to_string(max) + ", got '" + *v + "'"};
  }
  return x;
}

Result<std::string> Args::text(const std::string& name, const std::string& fallback) const {
  const std::optional<std::string> v = value(name);
  if (!v) return fallback;
  if (v->empty()) return Error{"--" + name + ": the value is empty"};
  return *v;
}

Result<std::string> Args::required(const std::string& name) const {
  if (!has(name)) return Error{"--" + name + " is required"};
  return text(name, {});
}

}  // namespace airmotor::cli
