// The sample time of a CSV file from its time column (csv_timing.h).
#include "io/csv_timing.h"

#include <cmath>
#include <vector>

#include "io/csv_text.h"
#include "io/time_steps.h"

namespace airmotor::csv_detail {

Result<Timing> timingFromColumn(const Head& head, const std::string& file,
                                const CsvReadOptions& options, int col, Eigen::VectorXd& t,
                                int firstLine) {
  const std::vector<std::string>& names = head.header.columns;
  const std::string& name = names[static_cast<std::size_t>(col)];
  const std::string ref = columnRef(names, col);
  auto lineOf = [&](Eigen::Index k) { return firstLine + static_cast<int>(k); };

  // Units: seconds unless the metadata or the name's suffix says otherwise.
  const std::string unit = columnUnit(head.header, name);
  if (!io_detail::toSeconds(unit, t)) {
    const auto meta = head.metadataLine.find("unit." + name);
    const int line = meta != head.metadataLine.end() ? meta->second : head.header.headerLine;
    return Error{at(file, line) + ref + "unit '" + unit +
                 "' is not a time unit (s, ms, us, ns, min, h)"};
  }

  if (const Eigen::Index k = io_detail::firstNotAfter(t); k > 0)
    return Error{at(file, lineOf(k)) + ref + "time " + number(t[k]) +
                 " s is not after the previous row's " + number(t[k - 1]) + " s (line " +
                 std::to_string(lineOf(k - 1)) + "); time must increase strictly"};

  // The sample time a caller or the file declares; checked against the column.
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
  const double tol = options.jitterTolerance;
  const io_detail::StepJudgement judged =
      io_detail::judgeSteps(t, declared, head.t0, tol, options.resample != Resampling::Off);
  const io_detail::TimeSteps& steps = judged.steps;
  switch (judged.problem) {
    case io_detail::StepJudgement::None:
      return judged.timing;
    case io_detail::StepJudgement::NoSampleTime:
      return Error{at(file, firstLine) + ref +
                   "a single data row: the time column gives no sample time; give one (--ts S "
                   "on the command line or a '# ts=' line)"};
    case io_detail::StepJudgement::Irregular: {
      const int line = lineOf(steps.worst + 1);
      return Error{at(file, line) + ref + "irregular time steps: they range from " +
                   number(steps.min) + " s to " + number(steps.max) + " s around the median " +
                   number(steps.median) + " s; the worst, on line " + std::to_string(line) +
                   ", deviates from the median by " + percent(steps.worstDeviation) +
                   " (tolerance " + percent(tol) +
                   "). To read it, resample it onto a regular grid: give --resample linear "
                   "(interpolate) or --resample zoh (hold each sample) on the command line, or "
                   "tick \"Resample to a regular grid\" in the Open dialog"};
    }
    case io_detail::StepJudgement::Disagrees:
      return Error{declaredWhere + ref + declaredWhat +
                   " disagrees with the time column, whose step is " + number(steps.mean) +
                   " s (by " + percent(std::abs(declared - steps.mean) / steps.mean) +
                   ", tolerance " + percent(tol) + ")"};
    case io_detail::StepJudgement::FirstTimeDiffers:
      return Error{at(file, head.metadataLine.at("t0")) + ref +
                   "'# t0=" + head.header.metadata.at("t0") + "' disagrees with the first time " +
                   number(judged.timing.t0) + " s"};
  }
  return judged.timing;
}

}  // namespace airmotor::csv_detail
