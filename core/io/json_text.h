#pragma once
// Small helpers the io readers of JSON files share (one definition: the library is a unity
// build, where two files' private helpers of one name clash).

#include <QByteArray>
#include <QString>
#include <string>

#include "io/message_text.h"

namespace airmotor {

/// The 1-based line of byte `offset` of `text`: where QJsonParseError::offset points.
inline int jsonErrorLine(const QByteArray& text, int offset) {
  return 1 + static_cast<int>(text.left(offset).count('\n'));
}

/// A key read from a file, for a message: printableText (io/message_text.h) of at most 80 bytes,
/// so that a message stays one line of text whatever a damaged file's key holds.
inline std::string keyText(const QString& key) {
  return printableText(key.toStdString(), 80);
}

}  // namespace airmotor
