// Writing a data file (io/csv.h).
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "io/csv.h"
#include "io/csv_text.h"

namespace airmotor {
namespace {

using csv_detail::appendNumber;
using csv_detail::fileError;
using csv_detail::isReservedKey;
using csv_detail::isSpace;
using csv_detail::trim;

std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace

namespace csv_detail {

std::string headerName(const std::string& raw) {
  const std::string name = oneLine(raw);
  const bool quote =
      name.find_first_of(",;\t\"") != std::string::npos ||
      (!name.empty() && (name.front() == '#' || isSpace(name.front()) || isSpace(name.back())));
  if (!quote) return name;
  std::string out = "\"";
  for (char c : name) {
    if (c == '"') out += '"';  // a quote is doubled
    out += c;
  }
  return out + "\"";
}

void appendCsvHead(std::string& out, const TimeSeries& series) {
  std::vector<const Channel*> channels;
  for (const Channel& c : series.inputs())
    channels.push_back(&c);
  for (const Channel& c : series.outputs())
    channels.push_back(&c);

  out += "# ts=";
  appendNumber(out, series.ts());
  out += '\n';
  if (series.t0() != 0.0 || std::signbit(series.t0())) {
    out += "# t0=";
    appendNumber(out, series.t0());
    out += '\n';
  }
  for (const Channel* c : channels)
    if (!c->unit.empty()) out += "# unit." + oneLine(c->name) + "=" + oneLine(c->unit) + "\n";
  for (const auto& [rawKey, value] : series.metadata()) {
    std::string key = oneLine(rawKey);
    std::replace(key.begin(), key.end(), '=', '_');
    const std::string_view trimmed = trim(key);
    if (trimmed.empty() || isReservedKey(std::string(trimmed))) continue;
    out += "# " + key + "=" + oneLine(value) + "\n";
  }
  // The time column is "t" unless a channel has that name; the reader then finds ts and t0 in
  // the metadata lines instead.
  std::string timeName = "t";
  while (series.find(timeName))
    timeName += "_s";
  out += timeName;
  for (const Channel* c : channels) {
    out += ',';
    out += headerName(c->name);
  }
  out += '\n';
}

}  // namespace csv_detail

namespace {

// Produces the file text in pieces: `flush(buffer)` is called whenever the buffer passes
// `chunk` bytes and once at the end; it returns false to stop.
bool produceCsv(const TimeSeries& series, std::size_t chunk,
                const std::function<bool(std::string&)>& flush) {
  std::vector<const Channel*> channels;
  for (const Channel& c : series.inputs())
    channels.push_back(&c);
  for (const Channel& c : series.outputs())
    channels.push_back(&c);

  std::string out;
  csv_detail::appendCsvHead(out, series);
  for (Eigen::Index k = 0; k < series.size(); ++k) {
    appendNumber(out, series.time(k));
    for (const Channel* c : channels) {
      out += ',';
      appendNumber(out, c->values[k]);
    }
    out += '\n';
    if (out.size() >= chunk) {
      if (!flush(out)) return false;
      out.clear();
    }
  }
  return flush(out);
}

}  // namespace

Status writeCsv(const QString& path, const TimeSeries& series) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fileError(path, "write", file.errorString());
  const bool written = produceCsv(series, std::size_t{1} << 20, [&file](std::string& chunk) {
    return file.write(chunk.data(), static_cast<qint64>(chunk.size())) ==
           static_cast<qint64>(chunk.size());
  });
  if (!written) {
    Error error = fileError(path, "write", file.errorString());  // before cancelWriting resets it
    file.cancelWriting();
    return error;
  }
  if (!file.commit()) return fileError(path, "write", file.errorString());
  return {};
}

std::string formatCsv(const TimeSeries& series) {
  std::string text;
  (void)produceCsv(series, std::string::npos, [&text](std::string& chunk) {
    text = std::move(chunk);
    return true;
  });
  return text;
}

}  // namespace airmotor
