// The head of a CSV file (csv_head.h), and the public parseCsvHeader / readCsvHeader (io/csv.h).
#include "io/csv_head.h"

#include "io/message_text.h"

#include <QFile>
#include <algorithm>
#include <utility>

#include "io/csv_text.h"
#include "plant/actuator.h"

namespace airmotor {
namespace csv_detail {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

// One physical line at a time, counting them.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}
  bool next(std::string_view& line) {
    if (p_ >= end_) return false;
    line = takeLine(p_, end_);
    ++line_;
    return true;
  }
  int line() const { return line_; }
  std::string_view rest() const {
    return std::string_view(p_, static_cast<std::size_t>(end_ - p_));
  }

 private:
  const char* p_;
  const char* end_;
  int line_ = 0;
};

Result<double> metadataNumber(const std::string& file, int line, const std::string& key,
                              const std::string& value, bool positive, const char* meaning) {
  double v = 0.0;
  std::optional<std::string> problem = cellProblem(value, ',', v);
  if (!problem && positive && !(v > 0.0)) problem = shown(value) + " is not positive";
  if (problem)
    return Error{at(file, line) + "metadata '" + printableText(key, 80) + "': bad value in '# " +
                 printableText(key, 80) + "=" + printableText(value, 80) + "': " + *problem + " (" +
                 meaning + ")"};
  return v;
}

}  // namespace

Result<Head> scanHead(std::string_view text, const std::string& file) {
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  Head head;
  LineCursor lines(text);
  std::string_view line;
  bool found = false;
  bool anyLine = false;
  while (lines.next(line)) {
    if (isBlank(line)) continue;
    anyLine = true;
    const std::string_view content = trim(line);
    if (content.front() != '#') {
      found = true;
      break;
    }
    // '# key=value'; a '#' line without '=' is a comment.
    const std::string_view body = trim(content.substr(1));
    const std::size_t eq = body.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string key(trim(body.substr(0, eq)));
    const std::string value(trim(body.substr(eq + 1)));
    if (key.empty()) return Error{at(file, lines.line()) + "metadata line has no key before '='"};
    if (auto [it, inserted] = head.metadataLine.emplace(key, lines.line()); !inserted)
      return Error{at(file, lines.line()) + "metadata '" + printableText(key, 80) +
                   "' given again (first on line " + std::to_string(it->second) + ")"};
    head.header.metadata[key] = value;
    if (key == "ts") {
      Result<double> v =
          metadataNumber(file, lines.line(), key, value, true, "the sample time in seconds");
      if (!v) return v.error();
      head.ts = *v;
    } else if (key == "t0") {
      Result<double> v =
          metadataNumber(file, lines.line(), key, value, false, "the start time in seconds");
      if (!v) return v.error();
      head.t0 = *v;
    }
  }
  if (!found) {
    return Error{at(file, 0) + (anyLine ? "no header row (the file has only '#' lines)"
                                        : "empty file: expected a header row of column names")};
  }
  // The actuator the record was made with (plant/actuator.h): refused here when malformed, with
  // its line, rather than dropped without a word when a model is identified from the data.
  std::string faulty;
  if (Result<std::optional<Actuator>> a = readActuator(head.header.metadata, &faulty); !a) {
    int line = 0;  // the faulty key's line; for a missing key, the first actuator key's
    for (const char* key : {faulty.c_str(), kActuatorMinKey, kActuatorMaxKey, kActuatorRestKey})
      if (const auto it = head.metadataLine.find(key); line == 0 && it != head.metadataLine.end())
        line = it->second;
    return Error{at(file, line) + a.message()};
  }
  head.header.headerLine = lines.line();
  head.data = lines.rest();

  std::string_view firstRow;
  LineCursor peek(head.data);
  while (peek.next(firstRow) && isBlank(firstRow)) {
  }
  if (isBlank(firstRow)) firstRow = {};
  head.header.separator = detectSeparator(line, firstRow);
  if (std::optional<std::string> bad =
          splitQuoted(line, head.header.separator, head.header.columns))
    return Error{at(file, head.header.headerLine) + "header row: " + *bad};
  return head;
}

}  // namespace csv_detail

using csv_detail::fileError;

Result<CsvHeader> parseCsvHeader(std::string_view text, const std::string& fileName) {
  Result<csv_detail::Head> head = csv_detail::scanHead(text, fileName);
  if (!head) return head.error();
  return std::move(head->header);
}

Result<CsvHeader> readCsvHeader(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return fileError(path, "open", file.errorString());
  // The head of a file is small: read a first piece, ending at a line break, and all of it only
  // when the header row is not in that piece.
  constexpr qint64 kPiece = 1 << 20;
  QByteArray bytes = file.read(kPiece);
  if (!file.atEnd()) {
    const qsizetype lastBreak = bytes.lastIndexOf('\n');
    Result<CsvHeader> head = parseCsvHeader(
        std::string_view(bytes.constData(),
                         static_cast<std::size_t>(std::max<qsizetype>(lastBreak, 0))),
        path.toStdString());
    if (head) return head;
    bytes += file.readAll();
  }
  if (file.error() != QFileDevice::NoError) return fileError(path, "read", file.errorString());
  return parseCsvHeader(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                        path.toStdString());
}

}  // namespace airmotor
