// SPDX-License-Identifier: Apache-2.0
#pragma once
// Strict number parsing for measurement tables: a decimal point or a decimal comma (one per
// file), optional sign and exponent, nothing else. NaN, infinity, thousands separators and
// trailing text are refused, so a bad cell never turns into a number.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libanalysis/common/DelimitedFields.h"

namespace powdertwin::text {

// The value of `text`, or nothing when it is not a finite number in that notation.
std::optional<double> parseNumber(std::string_view text, char decimalSeparator = '.');

// True when `text` looks like a number in either notation (used to tell data from headers).
bool looksNumeric(std::string_view text);

// '.' or ',': a comma-delimited table always uses the point; otherwise ',' when some cell
// is written with a decimal comma.
char detectDecimalSeparator(const std::vector<std::vector<Field>>& rows, char delimiter);

// Parses field `f` of line `line` or throws InputError at its line and column saying that
// a number for `what` was expected and what was found.
double parseNumberField(const Field& f, char decimalSeparator, const std::string& file, std::size_t line,
                        const std::string& what);

}  // namespace powdertwin::text
