// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/NumberParsing.h"

#include <charconv>
#include <cmath>

#include "libanalysis/common/InputError.h"

namespace powdertwin::text {

std::optional<double> parseNumber(std::string_view text, char decimalSeparator) {
  if (text.empty() || text.size() > 64) return std::nullopt;
  char buffer[65];
  std::size_t n = 0;
  bool seenDigit = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == decimalSeparator) {
      c = '.';
    } else if (c == '.' || c == ',') {
      return std::nullopt;  // the other separator: a thousands mark or a typo
    } else if (c >= '0' && c <= '9') {
      seenDigit = true;
    } else if (!(c == '+' || c == '-' || c == 'e' || c == 'E')) {
      return std::nullopt;  // letters (nan, inf, units) and anything else
    }
    if (c == '+' && i == 0) continue;  // from_chars does not take a leading '+'
    buffer[n++] = c;
  }
  if (!seenDigit) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(buffer, buffer + n, value);
  if (ec != std::errc() || end != buffer + n || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool looksNumeric(std::string_view text) {
  return parseNumber(text, '.').has_value() || parseNumber(text, ',').has_value();
}

char detectDecimalSeparator(const std::vector<std::vector<Field>>& rows, char delimiter) {
  if (delimiter == ',') return '.';
  for (const auto& row : rows)
    for (const auto& f : row)
      if (f.text.find(',') != std::string::npos && parseNumber(f.text, ',')) return ',';
  return '.';
}

double parseNumberField(const Field& f, char decimalSeparator, const std::string& file, std::size_t line,
                        const std::string& what) {
  if (auto v = parseNumber(f.text, decimalSeparator)) return *v;
  // Built with append: GCC 12 warns falsely (-Wrestrict) on chained string operator+ here.
  std::string message = "expected a number for ";
  message.append(what).append(", found ");
  if (f.text.empty()) {
    message.append("an empty cell");
  } else {
    message.append("'").append(f.text.substr(0, 40)).append("'");
  }
  const char other = decimalSeparator == '.' ? ',' : '.';
  if (!f.text.empty() && parseNumber(f.text, other))
    message.append(" (the file uses the decimal ")
        .append(decimalSeparator == '.' ? "point" : "comma")
        .append("; this cell uses the other one)");
  throw InputError(file, line, f.column, message);
}

}  // namespace powdertwin::text
