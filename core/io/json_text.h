#pragma once
// Small helpers the io readers of JSON files share (one definition: the library is a unity
// build, where two files' private helpers of one name clash).

#include <QByteArray>

namespace airmotor {

/// The 1-based line of byte `offset` of `text`: where QJsonParseError::offset points.
inline int jsonErrorLine(const QByteArray& text, int offset) {
  return 1 + static_cast<int>(text.left(offset).count('\n'));
}

}  // namespace airmotor
