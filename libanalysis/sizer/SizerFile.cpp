// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/sizer/SizerFile.h"

#include <algorithm>
#include <cmath>

#include "libanalysis/common/DelimitedFields.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/NumberParsing.h"
#include "libanalysis/common/TextDecoding.h"
#include "libanalysis/common/TextFile.h"
#include "libanalysis/common/TextLines.h"

namespace powdertwin::sizer {

namespace {

using text::Field;

struct Row {
  std::size_t line = 0;
  std::vector<Field> fields;
};

// "um" or "mm" for the unit texts a sizer or a user writes; "" when not a size unit.
std::string sizeUnit(std::string_view u) {
  u = text::trim(u);
  if (u == "um" || u == "µm" || u == "μm" || u == "micron" || u == "microns" || u == "micrometre" ||
      u == "micrometer")
    return "um";
  if (u == "mm" || u == "millimetre" || u == "millimeter") return "mm";
  return "";
}

// A header's name and unit: "xFmax [µm]", "xFmax (mm)", "Size/mm", "d in um", or a bare name.
struct HeaderText {
  std::string name, unit;
};
HeaderText splitHeader(const std::string& h) {
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const auto a = h.rfind(open);
    const auto b = h.rfind(close);
    if (a != std::string::npos && b != std::string::npos && b > a)
      return {std::string(text::trim(std::string_view(h).substr(0, a))), sizeUnit(std::string_view(h).substr(a + 1, b - a - 1))};
  }
  if (const auto slash = h.rfind('/'); slash != std::string::npos) {
    const std::string u = sizeUnit(std::string_view(h).substr(slash + 1));
    if (!u.empty()) return {std::string(text::trim(std::string_view(h).substr(0, slash))), u};
  }
  if (const auto in = h.rfind(" in "); in != std::string::npos) {
    const std::string u = sizeUnit(std::string_view(h).substr(in + 4));
    if (!u.empty()) return {std::string(text::trim(std::string_view(h).substr(0, in))), u};
  }
  return {h, ""};
}

bool allNumeric(const std::vector<Field>& fields) {
  return !fields.empty() &&
         std::all_of(fields.begin(), fields.end(), [](const Field& f) { return text::looksNumeric(f.text); });
}

std::string listNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

}  // namespace

SizerMeasurement readSizerFile(const std::filesystem::path& path, const SizerReadOptions& options) {
  const std::string file = path.string();
  SizerMeasurement m;
  m.file = file;
  const text::DecodedText decoded = text::decodeText(text::readFileBytes(path), file);
  m.encoding = text::encodingName(decoded.encoding);
  std::vector<text::TextLine> lines;
  for (const auto& l : text::splitLines(decoded.utf8))
    if (!text::isBlank(l.text)) lines.push_back(l);
  if (lines.empty()) throw InputError(file, "the file holds no sizes");

  // One column has no delimiter to find: every line is then a single field.
  const char delimiter = text::detectDelimiter(lines);
  m.delimiter = delimiter == '\0' ? "none" : text::delimiterName(delimiter);
  std::vector<Row> rows;
  for (const auto& l : lines) {
    Row r{l.number, {}};
    if (delimiter == '\0')
      r.fields.push_back({std::string(text::trim(l.text)), 1});
    else
      r.fields = text::splitFields(l.text, delimiter);
    rows.push_back(std::move(r));
  }

  // A header row (any field not a number), then perhaps a units row ("[µm]").
  std::size_t first = 0;
  std::vector<std::string> headers;
  std::vector<std::string> headerUnits;
  if (!allNumeric(rows.front().fields)) {
    for (const auto& f : rows.front().fields) {
      const HeaderText h = splitHeader(f.text);
      headers.push_back(f.text);
      headerUnits.push_back(h.unit);
    }
    first = 1;
    if (first < rows.size() && !allNumeric(rows[first].fields)) {
      bool units = true;
      std::vector<std::string> found;
      for (const auto& f : rows[first].fields) {
        std::string t = f.text;
        if (t.size() >= 2 && (t.front() == '[' || t.front() == '(')) t = t.substr(1, t.size() - 2);
        found.push_back(sizeUnit(t));
        units = units && (f.text.empty() || f.text.front() == '[' || f.text.front() == '(');
      }
      if (units) {
        for (std::size_t k = 0; k < found.size() && k < headerUnits.size(); ++k)
          if (headerUnits[k].empty()) headerUnits[k] = found[k];
        ++first;
      }
    }
  }
  if (first >= rows.size()) throw InputError(file, rows.back().line, 1, "no sizes below the header");
  std::vector<std::vector<Field>> dataFields;
  for (std::size_t i = first; i < rows.size(); ++i) dataFields.push_back(rows[i].fields);
  m.decimalSeparator = text::detectDecimalSeparator(dataFields, delimiter == '\0' ? ';' : delimiter);
  const char decimal = m.decimalSeparator;
  const std::size_t columns = rows[first].fields.size();

  // The column: by name (with or without its unit), by number, or the one that is not an index.
  std::size_t col = 0;  // 0-based
  if (!options.column.empty()) {
    bool found = false;
    for (std::size_t k = 0; k < headers.size() && !found; ++k)
      if (headers[k] == options.column || splitHeader(headers[k]).name == options.column) col = k, found = true;
    if (!found) {
      const auto number = text::parseNumber(options.column);
      if (number && *number >= 1 && *number == std::floor(*number) && *number <= static_cast<double>(columns)) {
        col = static_cast<std::size_t>(*number) - 1;
      } else {
        throw InputError(file, headers.empty() ? 0 : rows.front().line, 0,
                         "no column '" + options.column + "'" +
                             (headers.empty() ? std::string(" (the file has no header; give the column's number)")
                                              : " (the columns are " + listNames(headers) + ")"));
      }
    }
  } else if (columns > 1) {
    // A running index (1, 2, 3, ...) is not a size; of the other columns there must be one.
    std::vector<std::size_t> candidates;
    for (std::size_t k = 0; k < columns; ++k) {
      bool index = true;
      std::optional<double> previous;
      for (std::size_t i = first; i < rows.size() && index; ++i) {
        const auto v = k < rows[i].fields.size() ? text::parseNumber(rows[i].fields[k].text, decimal) : std::nullopt;
        index = v && *v == std::floor(*v) && (!previous || *v == *previous + 1.0);
        previous = v;
      }
      if (!index) candidates.push_back(k);
    }
    if (candidates.size() != 1) {
      std::vector<std::string> names;
      for (std::size_t k = 0; k < columns; ++k)
        names.push_back(k < headers.size() ? headers[k] : "column " + std::to_string(k + 1));
      throw InputError(file, rows.front().line, 0,
                       "the file has " + std::to_string(columns) + " columns (" + listNames(names) +
                           "): name the one holding the sizes with --column");
    }
    col = candidates.front();
  }
  m.columnNumber = col + 1;
  m.column = col < headers.size() ? headers[col] : "";

  if (!options.unit.empty()) {
    m.unit = sizeUnit(options.unit);
    if (m.unit.empty()) throw InputError("--unit", "expected um or mm, got '" + options.unit + "'");
    m.unitFrom = "option";
    if (col < headerUnits.size() && !headerUnits[col].empty() && headerUnits[col] != m.unit)
      m.notes.push_back("the header names " + headerUnits[col] + "; read as " + m.unit + " as --unit says");
  } else if (col < headerUnits.size() && !headerUnits[col].empty()) {
    m.unit = headerUnits[col];
    m.unitFrom = "header";
  } else {
    m.unit = "um";
    m.unitFrom = "default";
    m.notes.push_back("the header names no unit: sizes read as µm (--unit mm for millimetres)");
  }
  const double factor = m.unit == "mm" ? 1e-3 : 1e-6;

  const std::string what = m.column.empty() ? "a size" : "a size in '" + m.column + "'";
  for (std::size_t i = first; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (col >= r.fields.size())
      throw InputError(file, r.line, r.fields.empty() ? 1 : r.fields.back().column,
                       "the row has " + std::to_string(r.fields.size()) + " fields, the sizes are in column " +
                           std::to_string(col + 1));
    const double v = text::parseNumberField(r.fields[col], decimal, file, r.line, what);
    if (!(v > 0.0)) throw InputError(file, r.line, r.fields[col].column, "a size must be positive, found " + r.fields[col].text);
    m.sizes.push_back(v * factor);
  }
  return m;
}

}  // namespace powdertwin::sizer
