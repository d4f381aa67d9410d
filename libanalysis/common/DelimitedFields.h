// SPDX-License-Identifier: Apache-2.0
#pragma once
// Splitting one line of a delimited table into fields, remembering where each field starts
// so that an error can point at the column. Also guesses the delimiter of a table.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "libanalysis/common/TextLines.h"

namespace powdertwin::text {

struct Field {
  std::string text;        // trimmed, quotes removed
  std::size_t column = 1;  // 1-based character column where the field's text starts
};

// Splits at `delimiter`; double-quoted fields may hold the delimiter ("" is a quote).
std::vector<Field> splitFields(std::string_view line, char delimiter);
// The same into `fields`, reusing its storage (a reader of many rows allocates nothing per row).
void splitFieldsInto(std::string_view line, char delimiter, std::vector<Field>& fields);

// Picks tab, semicolon or comma: the candidate that splits the most of `lines` into the same
// number (>= 2) of fields. Returns '\0' when none does.
char detectDelimiter(const std::vector<TextLine>& lines);

const char* delimiterName(char delimiter);

}  // namespace powdertwin::text
