#include "io/csv_stream.h"

#include "io/csv_text.h"

namespace airmotor {

using csv_detail::appendNumber;
using csv_detail::fileError;

CsvStreamWriter::CsvStreamWriter(const QString& path, std::size_t columns, double flushInterval)
    : file_(path),
      path_(path),
      columns_(columns),
      flushInterval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(flushInterval))),
      lastFlush_(std::chrono::steady_clock::now()) {}

Result<std::unique_ptr<CsvStreamWriter>> CsvStreamWriter::open(const QString& path,
                                                               const TimeSeries& layout,
                                                               double flushInterval) {
  const std::size_t columns = layout.inputs().size() + layout.outputs().size();
  std::unique_ptr<CsvStreamWriter> writer(new CsvStreamWriter(path, columns, flushInterval));
  if (!writer->file_.open(QIODevice::WriteOnly | QIODevice::Truncate))
    return fileError(path, "write", writer->file_.errorString());
  csv_detail::appendCsvHead(writer->buffer_, layout.slice(0, 0));
  if (Status s = writer->flush(); !s) return Error{s.message()};
  return writer;
}

CsvStreamWriter::~CsvStreamWriter() {
  (void)close();
}

Status CsvStreamWriter::append(double t, std::span<const double> values) {
  if (!file_.isOpen()) return fileError(path_, "write", QStringLiteral("the file is closed"));
  if (values.size() != columns_) {
    return Error{path_.toStdString() + ": a row needs " + std::to_string(columns_) +
                 " values after the time, got " + std::to_string(values.size())};
  }
  appendNumber(buffer_, t);
  for (double v : values) {
    buffer_ += ',';
    appendNumber(buffer_, v);
  }
  buffer_ += '\n';
  ++rows_;
  if (std::chrono::steady_clock::now() - lastFlush_ >= flushInterval_) return flush();
  return {};
}

Status CsvStreamWriter::flush() {
  if (!file_.isOpen()) return {};
  lastFlush_ = std::chrono::steady_clock::now();
  if (!buffer_.empty()) {
    const auto n = static_cast<qint64>(buffer_.size());
    if (file_.write(buffer_.data(), n) != n) return fileError(path_, "write", file_.errorString());
    buffer_.clear();
  }
  if (!file_.flush()) return fileError(path_, "write", file_.errorString());
  return {};
}

Status CsvStreamWriter::close() {
  if (!file_.isOpen()) return {};
  Status s = flush();
  file_.close();
  return s;
}

}  // namespace airmotor
