#pragma once
// Text read from a file, made fit for a message (issue 17: an error is one line of text on
// stderr): what a damaged file holds is shown, never echoed raw.

#include <string>
#include <string_view>

namespace airmotor {

/// `raw` as printable UTF-8: its valid UTF-8 kept; a line feed, tab and carriage return shown as
/// \n, \t and \r; any other control character and every byte that is not part of valid UTF-8 as
/// \xNN. At most `max` bytes of `raw` are shown, then "...". One line, whatever `raw` holds.
inline std::string printableText(std::string_view raw, std::size_t max = std::string_view::npos) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  const auto escaped = [&out](unsigned char c) {
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
  };
  std::size_t i = 0;
  for (; i < raw.size() && i < max;) {
    const auto c = static_cast<unsigned char>(raw[i]);
    if (c == '\n' || c == '\t' || c == '\r') {
      out += c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\r";
      ++i;
      continue;
    }
    if (c < 0x20 || c == 0x7f) {
      escaped(c);
      ++i;
      continue;
    }
    if (c < 0x80) {
      out += char(c);
      ++i;
      continue;
    }
    // A UTF-8 sequence: its lead byte says its length; each following byte must be 10xxxxxx.
    const std::size_t length = c >= 0xc2 && c <= 0xdf   ? 2
                               : c >= 0xe0 && c <= 0xef ? 3
                               : c >= 0xf0 && c <= 0xf4 ? 4
                                                        : 0;
    bool valid = length > 0 && i + length <= raw.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = (static_cast<unsigned char>(raw[i + k]) & 0xc0) == 0x80;
    if (!valid) {
      escaped(c);
      ++i;
      continue;
    }
    out.append(raw.substr(i, length));
    i += length;
  }
  if (i < raw.size()) out += "...";
  return out;
}

}  // namespace airmotor
