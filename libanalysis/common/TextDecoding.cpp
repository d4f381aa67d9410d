// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/TextDecoding.h"
#include "libanalysis/common/TextPosition.h"

#include <cstdio>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/TextLines.h"

namespace powdertwin::text {

const char* encodingName(TextEncoding encoding) {
  switch (encoding) {
    case TextEncoding::Utf8: return "UTF-8";
    case TextEncoding::Utf8WithBom: return "UTF-8 with BOM";
    case TextEncoding::Latin1: return "Latin-1";
  }
  return "?";
}

bool isValidUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;  // sequence cut off by the end of the file
    for (std::size_t k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    // Overlong forms, surrogates and values beyond U+10FFFF are not UTF-8.
    if ((n == 1 && cp < 0x80) || (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += n + 1;
  }
  return true;
}

std::string latin1ToUtf8(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size() + bytes.size() / 8);
  for (char ch : bytes) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out.push_back(ch);
    } else {
      out.push_back(static_cast<char>(0xC0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    }
  }
  return out;
}

std::string utf8ToLatin1(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out.push_back(s[i]);
      ++i;
    } else if ((c & 0xE0) == 0xC0 && i + 1 < s.size()) {
      const char32_t cp = ((c & 0x1F) << 6) | (static_cast<unsigned char>(s[i + 1]) & 0x3F);
      out.push_back(cp <= 0xFF ? static_cast<char>(cp) : '?');
      i += 2;
    } else {
      std::size_t n = (c & 0xF0) == 0xE0 ? 3 : ((c & 0xF8) == 0xF0 ? 4 : 1);
      out.push_back('?');
      i += n;
    }
  }
  return out;
}

DecodedText decodeText(std::string_view bytes, const std::string& file) {
  if (bytes.empty()) throw InputError(file, "the file is empty: expected a shear-test text export");
  if (bytes.size() >= 2 && ((bytes[0] == '\xFF' && bytes[1] == '\xFE') || (bytes[0] == '\xFE' && bytes[1] == '\xFF')))
    throw InputError(file, 1, 1, "the file is UTF-16 text: save the export as UTF-8 or ANSI (Latin-1)");
  DecodedText out;
  if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") {
    bytes.remove_prefix(3);
    out.encoding = TextEncoding::Utf8WithBom;
  }
  // Text exports hold printable characters, tabs and line breaks only; a NUL or other C0
  // control byte means a binary file (a spreadsheet, a zip, a corrupted transfer).
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f') {
      auto [line, column] = lineAndColumn(bytes, i);
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(c));
      throw InputError(file, line, column,
                       std::string("binary data (byte ") + hex + "): expected a text export (tab, semicolon or comma separated)");
    }
  }
  if (isValidUtf8(bytes)) {
    out.utf8.assign(bytes);
  } else {
    out.encoding = TextEncoding::Latin1;
    out.utf8 = latin1ToUtf8(bytes);
  }
  // Blank by the readers' own definition (no-break spaces count, as trim() strips them), so
  // a reader never meets a file without a single non-blank line.
  if (isBlank(out.utf8))
    throw InputError(file, "the file holds only white space: expected a shear-test text export");
  return out;
}

}  // namespace powdertwin::text
