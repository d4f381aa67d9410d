// SPDX-License-Identifier: Apache-2.0
#pragma once
// Splits decoded text into numbered lines; LF, CRLF and lone CR all end a line.
#include <cstddef>
#include <string_view>
#include <vector>

namespace powdertwin::text {

struct TextLine {
  std::size_t number = 0;  // 1-based, as an editor shows it
  std::string_view text;   // without the line ending
};

std::vector<TextLine> splitLines(std::string_view text);

// Which line ending the text uses most ("LF", "CRLF", "CR"); "LF" for a single line.
const char* dominantLineEnding(std::string_view text);

// 1-based column (in characters, not bytes) of byte offset `byteOffset` within a UTF-8 line.
std::size_t characterColumn(std::string_view line, std::size_t byteOffset);

// Strips spaces, tabs, form feeds and no-break spaces (U+00A0) at both ends.
std::string_view trim(std::string_view s);

// True when `s` holds nothing but line breaks and what trim() strips: the one definition of
// a blank line or a blank file, so that the decoder and the readers agree on it.
bool isBlank(std::string_view s);

}  // namespace powdertwin::text
