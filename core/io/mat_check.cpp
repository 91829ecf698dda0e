// The structure of a v4 or v5 .mat file checked before matio reads it (mat_detail.h, issue 17):
// every size a tag or header declares must fit in what holds it, so that matio, which
// allocates what a file declares, allocates no more than the file holds. Compressed variables
// are inflated as a stream into a small scratch buffer: nothing is kept.
#include <zlib.h>

#include <QFile>
#include <array>
#include <cstdint>
#include <cstring>

#include "io/csv_text.h"
#include "io/mat_detail.h"
#include "io/message_text.h"

namespace airmotor::mat_detail {
namespace {

// Limits no real file reaches: MATLAB's names have at most 63 characters, its arrays at most a
// few dimensions; nesting is what a struct of cells of structs ... goes to.
constexpr std::uint32_t kMaxNameBytes = 4096;
constexpr std::uint32_t kMaxDims = 32;
constexpr int kMaxDepth = 32;
constexpr std::size_t kMaxVariables = 100000;

// MAT-file data types (the tags' type field) and array classes (the array flags' low byte).
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miSINGLE = 7,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64 = 13,
  miMATRIX = 14,
  miCOMPRESSED = 15,
  miUTF8 = 16,
  miUTF16 = 17,
  miUTF32 = 18,
};
enum : std::uint32_t {
  mxCELL = 1,
  mxSTRUCT = 2,
  mxOBJECT = 3,
  mxCHAR = 4,
  mxSPARSE = 5,
  mxDOUBLE = 6,
  mxUINT64 = 15,
  mxFUNCTION = 16,
  mxOPAQUE = 17,
};

// Bytes per value of a numeric data type, 0 for another type.
std::uint64_t typeSize(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8:
    case miUTF8:
      return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
    case miUTF32:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

std::uint32_t swapped(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

// Where the bytes of an element come from: the file itself, or a compressed variable inflated
// as it is read.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// The next n bytes into `out`; false when the source ends (or fails) first.
  virtual bool read(unsigned char* out, std::uint64_t n) = 0;
  /// Passes over the next n bytes; false when the source ends first.
  virtual bool skip(std::uint64_t n) = 0;
};

class MemorySource : public ByteSource {
 public:
  MemorySource(const unsigned char* data, std::uint64_t size) : data_(data), size_(size) {}
  bool read(unsigned char* out, std::uint64_t n) override {
    if (n > size_ - at_) return false;
    std::memcpy(out, data_ + at_, n);
    at_ += n;
    return true;
  }
  bool skip(std::uint64_t n) override {
    if (n > size_ - at_) return false;
    at_ += n;
    return true;
  }

 private:
  const unsigned char* data_;
  std::uint64_t size_;
  std::uint64_t at_ = 0;
};

class InflateSource : public ByteSource {
 public:
  InflateSource(const unsigned char* data, std::uint64_t size) : data_(data), left_(size) {
    ok_ = inflateInit(&z_) == Z_OK;
  }
  ~InflateSource() override {
    if (ok_) inflateEnd(&z_);
  }
  InflateSource(const InflateSource&) = delete;
  InflateSource& operator=(const InflateSource&) = delete;

  bool read(unsigned char* out, std::uint64_t n) override {
    while (n > 0) {
      const auto chunk = static_cast<uInt>(std::min<std::uint64_t>(n, 1u << 30));
      if (!inflateInto(out, chunk)) return false;
      out += chunk;
      n -= chunk;
    }
    return true;
  }
  bool skip(std::uint64_t n) override {
    while (n > 0) {
      const auto chunk = static_cast<uInt>(std::min<std::uint64_t>(n, scratch_.size()));
      if (!inflateInto(scratch_.data(), chunk)) return false;
      n -= chunk;
    }
    return true;
  }

 private:
  // Exactly n bytes of output, or false.
  bool inflateInto(unsigned char* out, uInt n) {
    if (!ok_) return false;
    z_.next_out = out;
    z_.avail_out = n;
    while (z_.avail_out > 0) {
      if (z_.avail_in == 0) {
        if (left_ == 0) return false;
        const auto chunk = static_cast<uInt>(std::min<std::uint64_t>(left_, 1u << 30));
        z_.next_in = const_cast<Bytef*>(data_);
        z_.avail_in = chunk;
        data_ += chunk;
        left_ -= chunk;
      }
      const int rc = inflate(&z_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END && z_.avail_out > 0) return false;
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) return false;
      if (rc == Z_BUF_ERROR && z_.avail_in == 0 && left_ == 0) return false;
    }
    return true;
  }

  z_stream z_{};
  bool ok_ = false;
  const unsigned char* data_;
  std::uint64_t left_;
  std::array<unsigned char, 16384> scratch_{};
};

// A data element's tag: its type and byte count, and the data of a small element (at most 4
// bytes, kept in the tag itself).
struct Tag {
  const char* part = "";  // what it is, for messages: "name", "data", ...
  std::uint32_t type = 0;
  std::uint32_t bytes = 0;
  bool small = false;
  unsigned char inlined[4] = {};
};

// The checks of one file; the first failure is kept in `error` and ends them.
class Checker {
 public:
  Checker(std::string file, bool swap) : file_(std::move(file)), swap_(swap) {}

  std::string error;

  // Variable `index` (1-based) of the file: a miMATRIX element of `bytes` bytes in `s`.
  bool variable(ByteSource& s, std::uint64_t bytes, std::size_t index) {
    where_ = cat({"variable ", std::to_string(index)});
    name_.clear();
    return matrix(s, bytes, 0);
  }

  // Fails with "FILE: variable 2 ('u'): what; the file is damaged".
  bool fail(const std::string& what) {
    if (error.empty()) {
      // The name as the file holds it, shown as text (a damaged name's bytes escaped).
      const std::string name = printableText(name_, 80);
      error = cat({file_, ": ", where_, name.empty() ? "" : " ('", name, name.empty() ? "" : "')",
                   ": ", what, "; the file is damaged"});
    }
    return false;
  }

  std::uint32_t u32(const unsigned char* b) const {
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    return swap_ ? swapped(v) : v;
  }

  // The next tag within `room` bytes; `room` is reduced by what the element takes (tag, data and
  // padding to 8 bytes; a last element may leave its padding out).
  bool tag(ByteSource& s, std::uint64_t& room, Tag& t, const char* part) {
    unsigned char b[8];
    t.part = part;
    if (room < 8 || !s.read(b, 8)) return fail(cat({"its ", part, " is cut off"}));
    room -= 8;
    const std::uint32_t first = u32(b);
    if (first >> 16) {  // the small element format
      t.small = true;
      t.type = first & 0xFFFF;
      t.bytes = first >> 16;
      std::memcpy(t.inlined, b + 4, 4);
      if (t.bytes > 4)
        return fail(cat(
            {"its ", part, " says ", std::to_string(t.bytes), " bytes in a 4-byte small element"}));
      return true;
    }
    t.small = false;
    t.type = first;
    t.bytes = u32(b + 4);
    if (t.bytes > room)
      return fail(cat({"its ", part, " says ", std::to_string(t.bytes), " bytes, where ",
                       std::to_string(room), " are left"}));
    return true;
  }

  // The data of a tag (not small): read into `out` (at most out.size() bytes) or skipped, then
  // its padding.
  bool data(ByteSource& s, std::uint64_t& room, const Tag& t, std::string* out = nullptr) {
    if (t.small) {
      if (out) out->assign(reinterpret_cast<const char*>(t.inlined), t.bytes);
      return true;
    }
    bool ok = true;
    if (out) {
      out->resize(t.bytes);
      ok = s.read(reinterpret_cast<unsigned char*>(out->data()), t.bytes);
    } else {
      ok = s.skip(t.bytes);
    }
    if (!ok) return fail(cat({"the data of its ", t.part, " end before the size its tag says"}));
    room -= t.bytes;
    const std::uint64_t padding = std::min<std::uint64_t>((8 - t.bytes % 8) % 8, room);
    if (!s.skip(padding))
      return fail(cat({"the data of its ", t.part, " end before the size its tag says"}));
    room -= padding;
    return true;
  }

  // A miMATRIX element's contents (`room` bytes, its tag already read) at nesting `depth`.
  bool matrix(ByteSource& s, std::uint64_t room, int depth) {
    if (room == 0) return true;  // an empty element: [] in a struct field or a cell
    if (depth > kMaxDepth)
      return fail(cat({"it nests arrays more than ", std::to_string(kMaxDepth), " deep"}));
    Tag flagsTag;
    if (!tag(s, room, flagsTag, "array flags")) return false;
    std::string flags;
    if (flagsTag.type != miUINT32 || flagsTag.bytes != 8)
      return fail("its array flags are not 8 bytes of uint32");
    if (!data(s, room, flagsTag, &flags)) return false;
    const std::uint32_t word = u32(reinterpret_cast<const unsigned char*>(flags.data()));
    const std::uint32_t cls = word & 0xFF;
    const bool complex = (word & 0x800) != 0;

    Tag dimsTag;
    std::string dims;
    if (!tag(s, room, dimsTag, "dimensions")) return false;
    if (dimsTag.type != miINT32 || dimsTag.bytes % 4 != 0 || dimsTag.bytes < 8 ||
        dimsTag.bytes > 4 * kMaxDims)
      return fail(cat({"its dimensions are not 2 to ", std::to_string(kMaxDims), " int32 values"}));
    if (!data(s, room, dimsTag, &dims)) return false;
    std::uint64_t elements = 1;
    bool overflow = false;
    for (std::size_t i = 0; i < dims.size(); i += 4) {
      const auto d =
          static_cast<std::int32_t>(u32(reinterpret_cast<const unsigned char*>(dims.data() + i)));
      if (d < 0) return fail(cat({"its dimension ", std::to_string(i / 4 + 1), " is negative"}));
      if (d != 0 && elements > UINT64_MAX / std::uint64_t(d)) overflow = true;
      elements *= std::uint64_t(d);
    }
    if (overflow) return fail("its dimensions multiply beyond any array's size");

    Tag nameTag;
    if (!tag(s, room, nameTag, "name")) return false;
    if (nameTag.type != miINT8 || nameTag.bytes > kMaxNameBytes)
      return fail(
          cat({"its name is not text of at most ", std::to_string(kMaxNameBytes), " bytes"}));
    std::string name;
    if (!data(s, room, nameTag, &name)) return false;
    if (depth == 0) name_ = name;

    bool ok = true;
    if (cls >= mxDOUBLE && cls <= mxUINT64) {
      ok = numeric(s, room, elements, "data") &&
           (!complex || numeric(s, room, elements, "imaginary part"));
    } else if (cls == mxCHAR) {
      ok = numeric(s, room, elements, "text");
    } else if (cls == mxCELL) {
      ok = nested(s, room, elements, depth);
    } else if (cls == mxSTRUCT || cls == mxOBJECT) {
      ok = structure(s, room, elements, depth, cls == mxOBJECT);
    } else if (cls == mxSPARSE) {
      // Row indices, column starts, values (and their imaginary part): each must fit.
      ok = anyElement(s, room, "row indices") && anyElement(s, room, "column indices") &&
           anyElement(s, room, "data") && (!complex || anyElement(s, room, "imaginary part"));
    } else if (cls == mxFUNCTION || cls == mxOPAQUE) {
      ok = true;  // refused as signals before their data are read: only passed over
    } else {
      return fail(cat({"its class ", std::to_string(cls), " is not a MATLAB class"}));
    }
    if (!ok) return false;
    if (!s.skip(room)) return fail("its element ends before the size its tag says");
    return true;
  }

  // The values of an array of `elements` values: a tag whose byte count is elements x the size
  // of its type (UTF-8 text: at least one byte per character).
  bool numeric(ByteSource& s, std::uint64_t& room, std::uint64_t elements, const char* part) {
    if (elements == 0 && room == 0) return true;  // an empty array without a data element
    Tag t;
    if (!tag(s, room, t, part)) return false;
    const std::uint64_t size = typeSize(t.type);
    if (size == 0)
      return fail(cat(
          {"its ", part, " has the data type ", std::to_string(t.type), ", not a number type"}));
    const bool fits = t.type == miUTF8 ? elements <= t.bytes
                                       : elements <= t.bytes / size && elements * size == t.bytes;
    if (!fits)
      return fail(cat({"its ", part, " holds ", std::to_string(t.bytes), " bytes for ",
                       std::to_string(elements), " values of ", std::to_string(size), " bytes"}));
    return data(s, room, t);
  }

  // One element of any type that must fit in `room` (its contents unchecked).
  bool anyElement(ByteSource& s, std::uint64_t& room, const char* part) {
    Tag t;
    return tag(s, room, t, part) && data(s, room, t);
  }

  // `count` miMATRIX elements one after the other (a cell's, a struct's fields).
  bool nested(ByteSource& s, std::uint64_t& room, std::uint64_t count, int depth) {
    if (count > room / 8)
      return fail(cat({"it says ", std::to_string(count), " elements, where ", std::to_string(room),
                       " bytes are left"}));
    for (std::uint64_t i = 0; i < count; ++i) {
      Tag t;
      if (!tag(s, room, t, "element")) return false;
      if (t.small || t.type != miMATRIX) return fail("an element of it is not an array");
      if (!matrix(s, t.bytes, depth + 1)) return false;
      room -= t.bytes;
    }
    return true;
  }

  // A struct's (or an object's) field names, then elements x fields arrays.
  bool structure(ByteSource& s, std::uint64_t& room, std::uint64_t elements, int depth,
                 bool object) {
    Tag t;
    if (object) {
      if (!tag(s, room, t, "class name")) return false;
      if (t.type != miINT8 || t.bytes > kMaxNameBytes) return fail("its class name is not a name");
      if (!data(s, room, t)) return false;
    }
    std::string length;
    if (!tag(s, room, t, "field name length")) return false;
    if (t.type != miINT32 || t.bytes != 4) return fail("its field name length is not one int32");
    if (!data(s, room, t, &length)) return false;
    const std::uint32_t width = u32(reinterpret_cast<const unsigned char*>(length.data()));
    if (!tag(s, room, t, "field names")) return false;
    if (t.type != miINT8 || width > kMaxNameBytes ||
        (width == 0 ? t.bytes != 0 : t.bytes % width != 0))
      return fail(cat({"its field names (", std::to_string(t.bytes),
                       " bytes) are not names of the field name length ", std::to_string(width)}));
    const std::uint64_t fields = width == 0 ? 0 : t.bytes / width;
    if (!data(s, room, t)) return false;
    if (fields != 0 && elements > room / 8 / fields)
      return fail(
          cat({"it says ", std::to_string(elements), " elements of ", std::to_string(fields),
               " fields, where ", std::to_string(room), " bytes are left"}));
    return nested(s, room, elements * fields, depth);
  }

 private:
  std::string file_;
  bool swap_;
  std::string where_;
  std::string name_;
};

Status checkV5(const unsigned char* data, std::uint64_t size, bool swap, const std::string& file) {
  Checker check(file, swap);
  std::uint64_t at = 128;
  std::size_t index = 0;
  while (size - at >= 8) {
    const std::uint32_t type = check.u32(data + at);
    const std::uint32_t bytes = check.u32(data + at + 4);
    ++index;
    if (index > kMaxVariables)
      return Error{cat({file, ": has more than ", std::to_string(kMaxVariables),
                        " variables; the file is damaged"})};
    if (bytes > size - at - 8)
      return Error{cat({file, ": variable ", std::to_string(index), ": its tag says ",
                        std::to_string(bytes), " bytes, where the file has ",
                        std::to_string(size - at - 8), " left; the file is damaged"})};
    const unsigned char* body = data + at + 8;
    if (type == miMATRIX) {
      MemorySource s(body, bytes);
      if (!check.variable(s, bytes, index)) return Error{check.error};
    } else if (type == miCOMPRESSED) {
      InflateSource s(body, bytes);
      unsigned char b[8];
      if (!s.read(b, 8) || check.u32(b) != miMATRIX)
        return Error{cat({file, ": variable ", std::to_string(index),
                          ": its compressed data are not an array; the file is damaged"})};
      if (!check.variable(s, check.u32(b + 4), index)) return Error{check.error};
    }
    // Other elements at the top level are passed over, as matio does.
    at += 8 + std::uint64_t(bytes);
  }
  return {};
}

// Version 4: a header of five int32 (type MOPT, rows, columns, imaginary flag, name length),
// the name, the real part, the imaginary part; variable after variable.
Status checkV4(const unsigned char* data, std::uint64_t size, const std::string& file) {
  const Error notMat{cat({file, ": not a MATLAB .mat file (v4, v5/v7 or v7.3)"})};
  std::uint64_t at = 0;
  std::size_t index = 0;
  while (at < size) {
    ++index;
    const auto bad = [&](const std::string& what) {
      return Error{
          cat({file, ": variable ", std::to_string(index), ": ", what, "; the file is damaged"})};
    };
    if (index > kMaxVariables) return bad("the file has too many variables");
    if (size - at < 20) return index == 1 ? notMat : bad("its header is cut off");
    std::int32_t h[5];
    std::memcpy(h, data + at, sizeof h);
    // Little-endian (M = 0) or big-endian (M = 1) by the type's plausible value.
    if (h[0] < 0 || h[0] > 4999) {
      for (std::int32_t& v : h)
        v = static_cast<std::int32_t>(swapped(static_cast<std::uint32_t>(v)));
    }
    const std::int32_t type = h[0];
    const int m = type / 1000, o = type / 100 % 10, p = type / 10 % 10, t = type % 10;
    if (type < 0 || m > 1 || o != 0 || p > 5 || t > 2)
      return index == 1 ? notMat
                        : bad(cat({"its type ", std::to_string(type), " is not a v4 type"}));
    const std::uint64_t valueSize[] = {8, 4, 4, 2, 2, 1};
    if (h[1] < 0 || h[2] < 0) return bad("its dimensions are negative");
    if (h[3] != 0 && h[3] != 1) return bad("its imaginary flag is not 0 or 1");
    if (h[4] < 1 || std::uint32_t(h[4]) > kMaxNameBytes)
      return bad("its name length is not 1 to 4096");
    const std::uint64_t values = std::uint64_t(h[1]) * std::uint64_t(h[2]) * (h[3] ? 2 : 1);
    const std::uint64_t left = size - at - 20;
    if (std::uint64_t(h[4]) > left || values > (left - std::uint64_t(h[4])) / valueSize[p])
      return bad(cat({"its header says ", std::to_string(h[1]), "x", std::to_string(h[2]),
                      " values, where the file has ", std::to_string(left), " bytes left"}));
    at += 20 + std::uint64_t(h[4]) + values * valueSize[p];
  }
  return {};
}

}  // namespace

Result<MatFormat> checkMatStructure(const QString& path, const std::string& file) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return csv_detail::fileError(path, "open", f.errorString());
  const qint64 size = f.size();
  if (size == 0) return Error{cat({file, ": the file is empty, not a MATLAB .mat file"})};
  const uchar* data = f.map(0, size);
  if (!data) return csv_detail::fileError(path, "read", f.errorString());
  if (size >= 128) {
    const char endian[2] = {char(data[126]), char(data[127])};
    const bool native = endian[0] == 'I' && endian[1] == 'M';
    const bool swap = endian[0] == 'M' && endian[1] == 'I';
    if (native || swap) {
      const unsigned version =
          swap ? unsigned(data[124]) << 8 | data[125] : unsigned(data[125]) << 8 | data[124];
      if (version == 0x0200) return MatFormat::V73;
      if (version == 0x0100) {
        if (Status st = checkV5(data, std::uint64_t(size), swap, file); !st)
          return Error{st.message()};
        return MatFormat::V5;
      }
    }
  }
  if (Status st = checkV4(data, std::uint64_t(size), file); !st) return Error{st.message()};
  return MatFormat::V4;
}

}  // namespace airmotor::mat_detail
