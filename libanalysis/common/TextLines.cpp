// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/TextLines.h"

namespace powdertwin::text {

std::vector<TextLine> splitLines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0, number = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      lines.push_back({number++, text.substr(start, i - start)});
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  if (start < text.size()) lines.push_back({number, text.substr(start)});
  return lines;
}

const char* dominantLineEnding(std::string_view text) {
  std::size_t lf = 0, crlf = 0, cr = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') {
        ++crlf;
        ++i;
      } else {
        ++cr;
      }
    } else if (text[i] == '\n') {
      ++lf;
    }
  }
  if (crlf >= lf && crlf >= cr && crlf > 0) return "CRLF";
  if (cr > lf) return "CR";
  return "LF";
}

std::size_t characterColumn(std::string_view line, std::size_t byteOffset) {
  std::size_t column = 1;
  for (std::size_t i = 0; i < byteOffset && i < line.size(); ++i) {
    // Continuation bytes (10xxxxxx) belong to the previous character.
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++column;
  }
  return column;
}

std::string_view trim(std::string_view s) {
  auto blankAtFront = [](std::string_view v) -> std::size_t {
    if (!v.empty() && (v[0] == ' ' || v[0] == '\t' || v[0] == '\f')) return 1;
    if (v.size() >= 2 && v[0] == '\xC2' && v[1] == '\xA0') return 2;  // no-break space U+00A0
    return 0;
  };
  auto blankAtBack = [](std::string_view v) -> std::size_t {
    const std::size_t n = v.size();
    if (n >= 1 && (v[n - 1] == ' ' || v[n - 1] == '\t' || v[n - 1] == '\f')) return 1;
    if (n >= 2 && v[n - 2] == '\xC2' && v[n - 1] == '\xA0') return 2;
    return 0;
  };
  while (std::size_t k = blankAtFront(s)) s.remove_prefix(k);
  while (std::size_t k = blankAtBack(s)) s.remove_suffix(k);
  return s;
}

bool isBlank(std::string_view s) {
  while (!s.empty()) {
    const std::size_t end = s.find_first_of("\r\n");
    if (!trim(s.substr(0, end)).empty()) return false;
    if (end == std::string_view::npos) break;
    s.remove_prefix(end + 1);
  }
  return true;
}

}  // namespace powdertwin::text
