#pragma once
// Small helpers the io readers of JSON files share (one definition: the library is a unity
// build, where two files' private helpers of one name clash).

#include <QByteArray>
#include <QString>
#include <string>

namespace airmotor {

/// The 1-based line of byte `offset` of `text`: where QJsonParseError::offset points.
inline int jsonErrorLine(const QByteArray& text, int offset) {
  return 1 + static_cast<int>(text.left(offset).count('\n'));
}

/// A key read from a file, for a message: control characters escaped as JSON writes them (\n,
/// \t, \u0001, ...) and at most 80 characters (then "..."), so that a message stays one line
/// whatever a damaged file's key holds.
inline std::string keyText(const QString& key) {
  std::string out;
  const std::string utf8 = key.toStdString();
  for (const char c : utf8) {
    const auto u = static_cast<unsigned char>(c);
    if (out.size() >= 80) {
      out += "...";
      break;
    }
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (u < 0x20 || u == 0x7f) {
      static const char* const hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace airmotor
