// Reading a data file (io/csv.h): parseCsv runs the steps — head (csv_head.h), columns
// (csv_columns.h), rows (csv_rows.h), timing (csv_timing.h) — and builds the series.
#include <QFile>
#include <cmath>
#include <utility>
#include <vector>

#include "io/csv.h"
#include "io/csv_columns.h"
#include "io/csv_head.h"
#include "io/csv_rows.h"
#include "io/csv_text.h"
#include "io/csv_timing.h"
#include "signal/resample.h"

namespace airmotor {

using csv_detail::at;
using csv_detail::fileError;
using csv_detail::Head;
using csv_detail::isReservedKey;
using csv_detail::number;
using csv_detail::readRows;
using csv_detail::scanHead;
using csv_detail::selectColumns;
using csv_detail::Selection;
using csv_detail::Table;
using csv_detail::Timing;
using csv_detail::timingFromColumn;

Result<TimeSeries> parseCsv(std::string_view text, const std::string& fileName,
                            const CsvReadOptions& options) {
  if (!std::isfinite(options.ts) || options.ts < 0.0)
    return Error{at(fileName, 0) +
                 "CsvReadOptions::ts must be 0 (not given) or a positive number of seconds, got " +
                 number(options.ts)};
  if (!std::isfinite(options.jitterTolerance) || options.jitterTolerance < 0.0)
    return Error{at(fileName, 0) +
                 "CsvReadOptions::jitterTolerance must be a non-negative fraction, got " +
                 number(options.jitterTolerance)};

  Result<Head> scanned = scanHead(text, fileName);
  if (!scanned) return scanned.error();
  const Head& head = *scanned;
  Result<Selection> sel = selectColumns(head, fileName, options);
  if (!sel) return sel.error();

  // Table slots: inputs, outputs, then the time column.
  std::vector<int> slotOf(head.header.columns.size(), -1);
  int slotCount = 0;
  for (int i : sel->inputs)
    slotOf[static_cast<std::size_t>(i)] = slotCount++;
  for (int i : sel->outputs)
    slotOf[static_cast<std::size_t>(i)] = slotCount++;
  if (sel->time >= 0) slotOf[static_cast<std::size_t>(sel->time)] = slotCount++;
  Result<Table> table = readRows(head, fileName, slotOf, slotCount);
  if (!table) return table.error();
  std::vector<Eigen::VectorXd>& data = table->columns;

  Timing timing;
  if (sel->time >= 0) {
    Result<Timing> fromColumn =
        timingFromColumn(head, fileName, options, sel->time, data.back(), table->firstLine);
    if (!fromColumn) return fromColumn.error();
    timing = *fromColumn;
  } else {
    timing.ts = options.ts > 0.0 ? options.ts : head.ts.value_or(0.0);
    timing.t0 = head.t0.value_or(0.0);
    if (timing.ts <= 0.0)
      return Error{at(fileName, head.header.headerLine) +
                   "no time column ('t' is not in the header and none was selected) and no "
                   "sample time: give one (--ts S on the command line or a '# ts=' line), or "
                   "select the time column"};
  }

  if (timing.resample) {
    Eigen::MatrixXd values(table->rows, slotCount - 1);
    for (int j = 0; j + 1 < slotCount; ++j)
      values.col(j) = data[static_cast<std::size_t>(j)];
    Result<Eigen::MatrixXd> grid = options.resample == Resampling::ZeroOrderHold
                                       ? holdOnGrid(data.back(), values, timing.ts)
                                       : interpolateOnGrid(data.back(), values, timing.ts);
    if (!grid)
      return Error{at(fileName, head.header.headerLine) + "cannot resample: " + grid.message()};
    for (int j = 0; j + 1 < slotCount; ++j)
      data[static_cast<std::size_t>(j)] = grid->col(j);
  }

  auto channel = [&](int col) {
    const std::string& name = head.header.columns[static_cast<std::size_t>(col)];
    return Channel{
        name, columnUnit(head.header, name),
        std::move(data[static_cast<std::size_t>(slotOf[static_cast<std::size_t>(col)])])};
  };
  std::vector<Channel> inputs, outputs;
  for (int i : sel->inputs)
    inputs.push_back(channel(i));
  for (int i : sel->outputs)
    outputs.push_back(channel(i));

  // Metadata first on an empty series, so that each withMetadata copies no samples.
  Result<TimeSeries> base = TimeSeries::create(timing.ts, {}, {}, timing.t0);
  if (!base) return Error{at(fileName, 0) + base.message()};
  TimeSeries series = std::move(*base);
  for (const auto& [key, value] : head.header.metadata)
    if (!isReservedKey(key)) series = series.withMetadata(key, value);
  Result<TimeSeries> made = series.withChannels(std::move(inputs), std::move(outputs));
  if (!made) return Error{at(fileName, 0) + made.message()};
  return made;
}

Result<TimeSeries> readCsv(const QString& path, const CsvReadOptions& options) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return fileError(path, "open", file.errorString());
  const qint64 size = file.size();
  if (size > 0) {
    // Mapping avoids a copy of the whole file; fall back to reading where it is not possible.
    if (const uchar* mapped = file.map(0, size)) {
      Result<TimeSeries> r = parseCsv(
          std::string_view(reinterpret_cast<const char*>(mapped), static_cast<std::size_t>(size)),
          path.toStdString(), options);
      file.unmap(const_cast<uchar*>(mapped));
      return r;
    }
  }
  const QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError) return fileError(path, "read", file.errorString());
  return parseCsv(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                  path.toStdString(), options);
}

}  // namespace airmotor
