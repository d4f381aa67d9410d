// SPDX-License-Identifier: Apache-2.0
#pragma once
// Turns the bytes of a lab text export into UTF-8. Instrument PCs write UTF-8 (with or
// without a byte-order mark) or the Windows "ANSI" code page; we accept UTF-8 when the bytes
// are valid UTF-8 and fall back to Latin-1 otherwise. Binary data and UTF-16 are refused
// with the line and column of the first offending byte.
#include <string>
#include <string_view>

namespace powdertwin::text {

enum class TextEncoding { Utf8, Utf8WithBom, Latin1 };

const char* encodingName(TextEncoding encoding);

struct DecodedText {
  std::string utf8;
  TextEncoding encoding = TextEncoding::Utf8;
};

// True when bytes form valid UTF-8 (no overlongs, no surrogates).
bool isValidUtf8(std::string_view bytes);

// Latin-1 (ISO-8859-1) bytes to UTF-8.
std::string latin1ToUtf8(std::string_view bytes);

// UTF-8 to Latin-1; characters outside Latin-1 become '?'. Writers use this for the
// "ANSI" dialect.
std::string utf8ToLatin1(std::string_view utf8);

// Decodes bytes; `file` only names the source in errors (powdertwin::InputError).
DecodedText decodeText(std::string_view bytes, const std::string& file);

}  // namespace powdertwin::text
