// MATLAB .mat data files through matio (io/mat_file.h): what the reader (mat_read.cpp,
// mat_variables.cpp) and the writer (mat_write.cpp) share.
#include "io/mat_file.h"

#include <cctype>
#include <mutex>

#include "io/mat_detail.h"

namespace airmotor {

bool isMatPath(const QString& path) {
  return path.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive);
}

namespace mat_detail {
namespace {

// matio reports problems through a global log function that prints to stderr by default; ours
// keeps the last message of the thread instead, for the error it leads to.
thread_local std::string lastMatioMessage;

void keepMatioMessage(int /*level*/, char* message) {
  lastMatioMessage = message ? oneLine(message) : std::string();
}

}  // namespace

std::string oneLine(std::string_view text) {
  std::string out;
  bool space = false;
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out.push_back(' ');
    space = false;
    out.push_back(c);
  }
  return out;
}

void quietMatio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("airmotor", &keepMatioMessage); });
  lastMatioMessage.clear();
}

std::string matioDetail() {
  if (lastMatioMessage.empty()) return {};
  std::string out = " (";
  out.append(lastMatioMessage);
  out.append(")");
  return out;
}

std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts)
    out.append(p);
  return out;
}

std::string matlabName(const std::string& key) {
  std::string out;
  for (char c : key)
    out.push_back((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ? c
                                                                                             : '_');
  if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z')))
    out.insert(out.begin(), 'x');
  if (out.size() > 63) out.resize(63);
  return out;
}

}  // namespace mat_detail

}  // namespace airmotor
