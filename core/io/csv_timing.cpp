// The sample time of a CSV file from its time column (csv_timing.h).
#include "io/csv_timing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "io/csv_text.h"
#include "io/time_steps.h"

namespace airmotor::csv_detail {
namespace {

// Seconds per unit as (factor, divide): dividing by 1000 is exact where multiplying by 0.001
// is not.
std::optional<std::pair<double, bool>> timeScale(const std::string& unit) {
  if (unit.empty() || unit == "s") return std::pair{1.0, false};
  if (unit == "ms") return std::pair{1e3, true};
  if (unit == "us" || unit == "\xC2\xB5s") return std::pair{1e6, true};
  if (unit == "ns") return std::pair{1e9, true};
  if (unit == "min") return std::pair{60.0, false};
  if (unit == "h") return std::pair{3600.0, false};
  return std::nullopt;
}

}  // namespace

Result<Timing> timingFromColumn(const Head& head, const std::string& file,
                                const CsvReadOptions& options, int col, Eigen::VectorXd& t,
                                int firstLine) {
  const std::vector<std::string>& names = head.header.columns;
  const std::string& name = names[static_cast<std::size_t>(col)];
  const std::string ref = columnRef(names, col);
  auto lineOf = [&](Eigen::Index k) { return firstLine + static_cast<int>(k); };

  // Units: seconds unless the metadata or the name's suffix says otherwise.
  const std::string unit = columnUnit(head.header, name);
  const std::optional<std::pair<double, bool>> scale = timeScale(unit);
  if (!scale) {
    const auto meta = head.metadataLine.find("unit." + name);
    const int line = meta != head.metadataLine.end() ? meta->second : head.header.headerLine;
    return Error{at(file, line) + ref + "unit '" + unit +
                 "' is not a time unit (s, ms, us, ns, min, h)"};
  }
  if (scale->first != 1.0) {
    if (scale->second)
      t /= scale->first;
    else
      t *= scale->first;
  }

  const Eigen::Index n = t.size();
  for (Eigen::Index k = 1; k < n; ++k) {
    if (!(t[k] > t[k - 1]))
      return Error{at(file, lineOf(k)) + ref + "time " + number(t[k]) +
                   " s is not after the previous row's " + number(t[k - 1]) + " s (line " +
                   std::to_string(lineOf(k - 1)) + "); time must increase strictly"};
  }

  Timing timing;
  timing.t0 = t[0];
  // The sample time a caller or the file declares; checked against the column below.
  double declared = 0.0;
  std::string declaredWhere, declaredWhat;
  if (options.ts > 0.0) {
    declared = options.ts;
    declaredWhere = at(file, head.header.headerLine);
    declaredWhat =
        "the given sample time ts=" + number(options.ts) + " s (--ts / CsvReadOptions::ts)";
  } else if (head.ts) {
    declared = *head.ts;
    declaredWhere = at(file, head.metadataLine.at("ts"));
    declaredWhat = "'# ts=" + head.header.metadata.at("ts") + "'";
  }
  if (n < 2) {
    if (declared <= 0.0)
      return Error{at(file, firstLine) + ref +
                   "a single data row: the time column gives no sample time; give one (--ts S "
                   "on the command line or a '# ts=' line)"};
    timing.ts = declared;
    return timing;
  }

  const io_detail::TimeSteps steps = io_detail::timeSteps(t);
  const double median = steps.median, minStep = steps.min, maxStep = steps.max;
  const Eigen::Index worst = steps.worst;
  const double worstDeviation = steps.worstDeviation;
  const double tol = options.jitterTolerance;
  // On a regular grid the mean step equals the median step, but the mean is not biased by the
  // rounding of printed times (it only sees the first and last), so it is the sample time.
  const double mean = steps.mean;
  const bool disagrees = declared > 0.0 && std::abs(declared - mean) > tol * mean;

  if (options.resample && (worstDeviation > tol || disagrees)) {
    timing.ts = declared > 0.0 ? declared : median;
    timing.resample = true;
    return timing;
  }
  if (worstDeviation > tol) {
    return Error{at(file, lineOf(worst + 1)) + ref + "irregular time steps: they range from " +
                 number(minStep) + " s to " + number(maxStep) + " s around the median " +
                 number(median) + " s; the worst, on line " + std::to_string(lineOf(worst + 1)) +
                 ", deviates from the median by " + percent(worstDeviation) + " (tolerance " +
                 percent(tol) +
                 "). To read it, resample onto a regular grid: set CsvReadOptions::resample, or "
                 "tick \"Resample to a regular grid\" in the Open dialog"};
  }
  if (disagrees)
    return Error{declaredWhere + ref + declaredWhat +
                 " disagrees with the time column, whose step is " + number(mean) + " s (by " +
                 percent(std::abs(declared - mean) / mean) + ", tolerance " + percent(tol) + ")"};
  timing.ts = declared > 0.0 ? declared : mean;
  if (head.t0) {
    if (std::abs(*head.t0 - timing.t0) > tol * timing.ts)
      return Error{at(file, head.metadataLine.at("t0")) + ref +
                   "'# t0=" + head.header.metadata.at("t0") + "' disagrees with the first time " +
                   number(timing.t0) + " s"};
    timing.t0 = *head.t0;
  }
  return timing;
}

}  // namespace airmotor::csv_detail
