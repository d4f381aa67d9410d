// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearExportReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <optional>

#include "libanalysis/common/DelimitedFields.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/NumberParsing.h"
#include "libanalysis/common/TextDecoding.h"
#include "libanalysis/common/TextFile.h"
#include "libanalysis/common/TextLines.h"

namespace powdertwin::shear {

namespace {

using text::Field;
using text::TextLine;

struct Column {
  ColumnRole role;
  std::size_t index = 0;  // 0-based field index
  double factor = 1.0;    // to SI
  std::string label;      // "shear stress [kPa]" for messages
};

std::string lowerAscii(std::string_view s) {
  std::string o(s);
  for (auto& c : o)
    if (static_cast<unsigned char>(c) < 0x80) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

std::string compact(std::string_view s) {
  std::string o;
  for (char c : lowerAscii(s))
    if (c != ' ' && c != '_' && c != '-' && c != '.' && c != ':') o += c;
  return o;
}

// ---- metadata ---------------------------------------------------------------------------

enum class MetaKey { Sample, Cell, ShearArea, Preshear, BulkDensity, Date, Other };

MetaKey metaKey(std::string_view name) {
  const std::string k = compact(name);
  auto any = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (k == n) return true;
    return false;
  };
  if (any({"sample", "samplename", "probe", "probenname", "material", "produkt", "product", "substance", "stoff",
           "bezeichnung", "name"}))
    return MetaKey::Sample;
  if (any({"cell", "celltype", "shearcell", "zelle", "messzelle", "scherzelle", "zellentyp", "zelltyp"})) return MetaKey::Cell;
  if (any({"sheararea", "area", "scherfläche", "scherflaeche", "fläche", "flaeche", "cellarea"})) return MetaKey::ShearArea;
  if (any({"preshearnormalstress", "preshearstress", "preshear", "anscherspannung", "anschernormalspannung",
           "normalspannunganscheren", "σpre", "sigmapre", "consolidationstress", "verfestigungsspannung",
           "normalstresspreshear"}))
    return MetaKey::Preshear;
  if (any({"bulkdensity", "density", "schüttdichte", "schuettdichte", "dichte"})) return MetaKey::BulkDensity;
  if (any({"date", "datum", "testdate", "messdatum"})) return MetaKey::Date;
  return MetaKey::Other;
}

// "4,0 kPa" -> value and unit; decimal separator as the file uses it (or either when unknown).
std::optional<std::pair<double, std::string>> valueWithUnit(std::string_view v, char decimal) {
  v = text::trim(v);
  std::size_t n = 0;
  while (n < v.size() && (std::isdigit(static_cast<unsigned char>(v[n])) || v[n] == '.' || v[n] == ',' || v[n] == '-' ||
                          v[n] == '+' || ((v[n] == 'e' || v[n] == 'E') && n > 0)))
    ++n;
  const std::string_view num = v.substr(0, n);
  auto parsed = text::parseNumber(num, decimal);
  if (!parsed) parsed = text::parseNumber(num, decimal == '.' ? ',' : '.');
  if (!parsed) return std::nullopt;
  return std::make_pair(*parsed, std::string(text::trim(v.substr(n))));
}

void storeMetadata(ShearMetadata& md, const std::string& file, const TextLine& line, const Field& keyField,
                   const std::string& value, std::size_t valueColumn, char decimal) {
  const ColumnHeader key = splitHeader(keyField.text);
  auto quantity = [&](Quantity q, const char* what) -> double {
    const auto vu = valueWithUnit(value, decimal);
    if (!vu)
      throw InputError(file, line.number, valueColumn,
                       std::string("expected a number for the ") + what + " in the metadata, found '" + value + "'");
    std::string unit = !vu->second.empty() ? vu->second : key.unit;
    if (unit.empty())
      throw InputError(file, line.number, valueColumn,
                       std::string("the ") + what + " has no unit: write e.g. '" + keyField.text + " [" +
                           (q == Quantity::Area ? "cm²" : q == Quantity::Stress ? "kPa" : "kg/m³") + "]'");
    const auto f = toSiFactor(q, unit);
    if (!f)
      throw InputError(file, line.number, valueColumn,
                       "unknown unit '" + unit + "' for the " + what + "; expected " + acceptedUnits(q));
    if (!(vu->first > 0))
      throw InputError(file, line.number, valueColumn, std::string("the ") + what + " must be positive");
    return vu->first * *f;
  };
  switch (metaKey(key.name)) {
    case MetaKey::Sample: md.sample = value; break;
    case MetaKey::Cell: md.cell = value; break;
    case MetaKey::ShearArea: md.shearArea = quantity(Quantity::Area, "shear area"); break;
    case MetaKey::Preshear: md.preshearNormalStress = quantity(Quantity::Stress, "pre-shear normal stress"); break;
    case MetaKey::BulkDensity: md.bulkDensity = quantity(Quantity::Density, "bulk density"); break;
    case MetaKey::Date: md.date = value; break;
    case MetaKey::Other: md.other[keyField.text] = value; break;
  }
}

// ---- header -----------------------------------------------------------------------------

bool isDataRow(const std::vector<Field>& fields) {
  std::size_t numeric = 0, nonEmpty = 0;
  for (const auto& f : fields) {
    if (f.text.empty()) continue;
    ++nonEmpty;
    if (text::looksNumeric(f.text)) ++numeric;
  }
  return nonEmpty >= 2 && numeric * 2 >= nonEmpty + 1;
}

std::size_t recognisedCount(const std::vector<Field>& fields) {
  std::size_t n = 0;
  for (const auto& f : fields)
    if (recognizeColumn(splitHeader(f.text).name)) ++n;
  return n;
}

std::string listHeaders(const std::vector<Field>& fields) {
  std::string s;
  for (const auto& f : fields) s += (s.empty() ? "'" : ", '") + f.text + "'";
  return s.empty() ? "none" : s;
}

ShearPhase parsePhase(std::string_view v) {
  const std::string k = compact(v);
  if (k.empty()) return ShearPhase::Unknown;
  for (const char* n : {"preshear", "pre", "p", "anscheren", "an", "consolidation", "steadystate", "vorscheren"})
    if (k == n) return ShearPhase::PreShear;
  for (const char* n : {"shear", "s", "sheartofailure", "abscheren", "ab", "failure", "shearpoint"})
    if (k == n) return ShearPhase::ShearToFailure;
  return ShearPhase::Unknown;
}

}  // namespace

namespace {

// ---- the table: its layout from the head of the file, then its rows one at a time ----------

// Non-empty lines the layout is read from: the metadata block, the header, and enough data rows
// to tell the decimal separator. The rows after them are parsed as they come and not kept, so
// an export of any length is read in memory proportional to its samples.
constexpr std::size_t kHeadLines = 2000;

struct Layout {
  char delimiter = ';';
  char decimal = '.';
  std::vector<Column> used;  // time, normal, shear (, lid) — or the four point columns (, steady)
  std::optional<Column> phase, test;
  std::size_t required = 0;  // fields a row needs
  std::string expectedNames;
  std::size_t firstData = 0;  // index of the first data row among the head's non-empty lines
  double area = 0.0;          // m², for force columns
};

// Reads the layout from the head's non-empty lines (metadata and dialect into `out`).
// `headComplete`: the head holds the whole file.
Layout layoutOf(const std::vector<TextLine>& nonEmpty, bool headComplete, ShearExport& out, const std::string& file,
                const ReadOptions& options) {
  const char delimiter = text::detectDelimiter(nonEmpty);
  if (delimiter == '\0')
    throw InputError(file, nonEmpty.front().number, 1,
                     "no table found: expected columns separated by tabs, semicolons or commas");
  out.dialect.delimiter = text::delimiterName(delimiter);

  std::vector<std::vector<Field>> split;
  split.reserve(nonEmpty.size());
  for (const auto& l : nonEmpty) split.push_back(text::splitFields(l.text, delimiter));

  // The header is the first row naming at least two known columns (or holding a mapped
  // header text); with a mapping by column numbers alone, data start at the first numeric row.
  const bool mappingByNumber =
      !options.columns.empty() && std::all_of(options.columns.entries.begin(), options.columns.entries.end(),
                                              [](const auto& e) { return e.second.index > 0; });
  std::optional<std::size_t> header;
  for (std::size_t i = 0; i < split.size(); ++i) {
    if (isDataRow(split[i])) {
      if (mappingByNumber) break;
      continue;
    }
    bool mapped = false;
    for (const auto& [role, e] : options.columns.entries)
      for (const auto& f : split[i])
        if (!e.header.empty() && f.text == e.header) mapped = true;
    if (recognisedCount(split[i]) >= 2 || mapped) {
      header = i;
      break;
    }
  }
  std::size_t firstData = 0;
  if (header) {
    firstData = *header + 1;
  } else if (mappingByNumber) {
    while (firstData < split.size() && !isDataRow(split[firstData])) ++firstData;
  } else {
    std::size_t firstNumeric = 0;
    while (firstNumeric < split.size() && !isDataRow(split[firstNumeric])) ++firstNumeric;
    const std::size_t at = firstNumeric < split.size() && firstNumeric > 0 ? firstNumeric - 1 : 0;
    throw InputError(file, nonEmpty[at].number, 1,
                     "no header row naming the columns: expected e.g. 'Time [s]" + std::string(1, delimiter) +
                         "Normal stress [Pa]" + std::string(1, delimiter) +
                         "Shear stress [Pa]' (or German Zeit, Normalspannung, Schubspannung), found " +
                         listHeaders(split[at]) + "; for other layouts pass a column mapping (--columns)");
  }
  // A units row right below the header ("[s];[kPa];[kPa]").
  std::vector<std::string> unitRow;
  if (header && firstData < split.size() && !isDataRow(split[firstData])) {
    bool allUnits = true;
    for (const auto& f : split[firstData]) {
      std::string t = f.text;
      if (t.size() >= 2 && (t.front() == '[' || t.front() == '(')) t = t.substr(1, t.size() - 2);
      unitRow.push_back(t);
      if (!f.text.empty() && f.text.front() != '[' && f.text.front() != '(') allUnits = false;
    }
    if (allUnits) ++firstData;
    else unitRow.clear();
  }

  // Decimal separator from the data rows (the metadata is parsed with it too).
  std::vector<std::vector<Field>> dataRows(split.begin() + static_cast<std::ptrdiff_t>(std::min(firstData, split.size())), split.end());
  const char decimal = text::detectDecimalSeparator(dataRows, delimiter);
  out.dialect.decimalSeparator = decimal;

  // Metadata: every line before the header.
  const std::size_t metaEnd = header ? *header : firstData;
  for (std::size_t i = 0; i < metaEnd; ++i) {
    const auto& fields = split[i];
    Field key;
    std::string value;
    std::size_t valueColumn = 1;
    if (fields.size() >= 2) {
      key = fields[0];
      for (std::size_t k = 1; k < fields.size(); ++k)
        if (!fields[k].text.empty()) {
          if (value.empty()) valueColumn = fields[k].column;
          value += (value.empty() ? "" : " ") + fields[k].text;
        }
    } else {
      const std::string t = fields.empty() ? std::string() : fields[0].text;
      const auto at = t.find_first_of(":=");
      if (at == std::string::npos) {
        out.metadata.other["line " + std::to_string(nonEmpty[i].number)] = t;
        continue;
      }
      key.text = std::string(text::trim(t.substr(0, at)));
      key.column = fields[0].column;
      value = std::string(text::trim(t.substr(at + 1)));
      valueColumn = fields[0].column + at + 1;
    }
    if (!key.text.empty() && key.text.back() == ':') key.text.pop_back();
    if (key.text.empty()) continue;
    storeMetadata(out.metadata, file, nonEmpty[i], key, value, valueColumn, decimal);
  }
  if (options.shearArea) out.metadata.shearArea = options.shearArea;

  // Columns.
  std::vector<Column> columns;
  const std::vector<Field> headerFields = header ? split[*header] : std::vector<Field>{};
  const std::size_t headerLineNo = header ? nonEmpty[*header].number : 0;
  out.dialect.headerLine = headerLineNo;
  auto addColumn = [&](ColumnRole role, std::size_t index, std::string unit, std::size_t column, const std::string& title) {
    for (const auto& c : columns)
      if (c.role == role) return;  // the first column of a role wins (e.g. two "Zeit" columns)
    Column c{role, index, 1.0, title};
    if (const auto q = roleQuantity(role)) {
      if (unit.empty())
        throw InputError(file, headerLineNo, column,
                         "the " + std::string(roleName(role)) + " column '" + title + "' has no unit: write it as '" +
                             title + " [" + (q == Quantity::Time ? "s" : q == Quantity::Force ? "N" : q == Quantity::Length ? "mm" : "Pa") +
                             "]' or give it in the column mapping (--columns " + roleKeyword(role) + "=" +
                             std::to_string(index + 1) + ":UNIT)");
      const auto f = toSiFactor(*q, unit);
      if (!f)
        throw InputError(file, headerLineNo, column,
                         "unknown unit '" + unit + "' for " + roleName(role) + " in column '" + title + "'; expected " +
                             acceptedUnits(*q));
      c.factor = *f;
      c.label = std::string(roleName(role)) + " [" + unit + "]";
    } else {
      c.label = roleName(role);
    }
    columns.push_back(c);
  };
  if (!options.columns.empty()) {
    for (const auto& [role, e] : options.columns.entries) {
      std::size_t index = e.index ? e.index - 1 : headerFields.size();
      if (!e.index)
        for (std::size_t k = 0; k < headerFields.size(); ++k)
          if (headerFields[k].text == e.header) index = k;
      if (index >= headerFields.size() && !e.index)
        throw InputError(file, headerLineNo, 1,
                         "the column mapping names '" + e.header + "' but the header has " + listHeaders(headerFields));
      std::string unit = e.unit;
      std::string title = index < headerFields.size() ? headerFields[index].text : "column " + std::to_string(index + 1);
      if (unit.empty() && index < headerFields.size()) unit = splitHeader(headerFields[index].text).unit;
      if (unit.empty() && index < unitRow.size()) unit = unitRow[index];
      addColumn(role, index, unit, index < headerFields.size() ? headerFields[index].column : 1, title);
    }
  }
  for (std::size_t k = 0; k < headerFields.size(); ++k) {
    const ColumnHeader h = splitHeader(headerFields[k].text);
    const auto role = recognizeColumn(h.name);
    if (!role) continue;
    bool mappedElsewhere = options.columns.entries.count(*role) > 0;
    if (mappedElsewhere) continue;
    std::string unit = h.unit;
    if (unit.empty() && k < unitRow.size()) unit = unitRow[k];
    addColumn(*role, k, unit, headerFields[k].column, headerFields[k].text);
  }
  auto find = [&](ColumnRole r) -> const Column* {
    for (const auto& c : columns)
      if (c.role == r) return &c;
    return nullptr;
  };
  for (const auto& c : columns) out.dialect.columns.push_back(c.label);

  const bool points = find(ColumnRole::PreshearSigma) || find(ColumnRole::ShearSigma);
  const std::size_t headerColumnForErrors = 1;
  std::vector<const Column*> used;
  if (points) {
    out.kind = ShearExport::Kind::EvaluatedPoints;
    for (ColumnRole r : {ColumnRole::PreshearSigma, ColumnRole::PreshearTau, ColumnRole::ShearSigma, ColumnRole::ShearTau}) {
      if (!find(r))
        throw InputError(file, headerLineNo, headerColumnForErrors,
                         "a table of evaluated points needs σ_pre, τ_pre, σ_sh and τ_sh columns; the " +
                             std::string(roleName(r)) + " column is missing (found " + listHeaders(headerFields) + ")");
      used.push_back(find(r));
    }
    if (auto* c = find(ColumnRole::ShearTauSteady)) used.push_back(c);
  } else {
    const Column* shear = find(ColumnRole::ShearStress);
    const Column* shearForce = find(ColumnRole::ShearForce);
    const Column* normal = find(ColumnRole::NormalStress);
    const Column* normalForce = find(ColumnRole::NormalForce);
    if (!shear && !shearForce)
      throw InputError(file, headerLineNo, headerColumnForErrors,
                       "no shear stress column: expected 'Shear stress [Pa]' / 'Schubspannung [Pa]' (or a shear force "
                       "column with the shear area in the metadata), found " + listHeaders(headerFields));
    if (!normal && !normalForce)
      throw InputError(file, headerLineNo, headerColumnForErrors,
                       "no normal stress column: expected 'Normal stress [Pa]' / 'Normalspannung [Pa]' (or a normal "
                       "force column with the shear area), found " + listHeaders(headerFields));
    if (!find(ColumnRole::Time))
      throw InputError(file, headerLineNo, headerColumnForErrors,
                       "no time column: expected 'Time [s]' / 'Zeit [s]', found " + listHeaders(headerFields));
    if ((!shear || !normal) && !out.metadata.shearArea)
      throw InputError(file, headerLineNo, (shear ? normalForce : shearForce) ? 1 : 1,
                       "force columns need the cell's shear area: add a metadata line 'Shear area [cm²]" +
                           std::string(1, delimiter) + "...' or pass --shear-area-cm2");
    used.push_back(find(ColumnRole::Time));
    used.push_back(normal ? normal : normalForce);
    used.push_back(shear ? shear : shearForce);
    if (auto* c = find(ColumnRole::LidHeight)) used.push_back(c);
  }
  std::size_t required = 0;
  for (const auto* c : used) required = std::max(required, c->index + 1);
  const Column* phaseColumn = out.kind == ShearExport::Kind::TimeSeries ? find(ColumnRole::Phase) : nullptr;
  const Column* testColumn = out.kind == ShearExport::Kind::EvaluatedPoints ? find(ColumnRole::Test) : nullptr;
  std::string expectedNames;
  for (const auto* c : used) expectedNames += (expectedNames.empty() ? "" : ", ") + std::string(roleName(c->role));

  if (firstData >= split.size())
    throw InputError(file, headerLineNo ? headerLineNo : nonEmpty.back().number, 1,
                     headComplete ? "the header is not followed by any data rows"
                                  : "no data row in the first " + std::to_string(kHeadLines) + " lines after the header");

  Layout L;
  L.delimiter = delimiter;
  L.decimal = decimal;
  for (const auto* c : used) L.used.push_back(*c);
  if (phaseColumn) L.phase = *phaseColumn;
  if (testColumn) L.test = *testColumn;
  L.required = required;
  L.expectedNames = expectedNames;
  L.firstData = firstData;
  L.area = out.metadata.shearArea.value_or(0.0);
  return L;

}

// Turns the data rows into the series or the points, one row at a time.
class RowReader {
 public:
  RowReader(const Layout& layout, ShearExport& out, const std::string& file, const SeriesDrain& drain)
      : L_(layout), out_(out), file_(file), drain_(drain), nextDrain_(drain.batch) {}

  // A non-empty line after the header; `blankBefore`: a blank line came since the last one.
  void take(const TextLine& line, bool blankBefore) {
    if (inTrailer_) {
      trailer_ += std::string(line.text) + "\n";
      return;
    }
    text::splitFieldsInto(line.text, L_.delimiter, row_);
    const std::size_t lineNo = line.number;
    const bool blankBetween = previousLine_ && (blankBefore || blankSinceRow_);
    // Instrument software may append a block of results after a blank line ("Ergebnisse",
    // "Results ..."): the series ends there, and the block is kept as metadata text.
    if (out_.kind == ShearExport::Kind::TimeSeries && blankBetween && !isDataRow(row_) && !row_.empty() &&
        !text::looksNumeric(row_.front().text)) {
      inTrailer_ = true;
      trailerLine_ = lineNo;
      trailer_ = std::string(line.text) + "\n";
      return;
    }
    if (row_.size() < L_.required) {
      const std::size_t endColumn = text::characterColumn(line.text, line.text.size());
      throw InputError(file_, lineNo, endColumn,
                       "truncated row: it has " + std::to_string(row_.size()) + " field(s), expected at least " +
                           std::to_string(L_.required) + " (" + L_.expectedNames + ")");
    }
    const auto& used = L_.used;
    if (out_.kind == ShearExport::Kind::TimeSeries) {
      auto& s = out_.series;
      const double t = valueOf(used[0], lineNo);
      if (!s.time.empty() && t < s.time.back()) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "time goes backwards: %g s here after %g s on line %zu", t, s.time.back(), previousLine_);
        throw InputError(file_, lineNo, row_[used[0].index].column, buf);
      }
      s.time.push_back(t);
      s.normalStress.push_back(valueOf(used[1], lineNo));
      s.shearStress.push_back(valueOf(used[2], lineNo));
      if (used.size() > 3) s.lidHeight.push_back(valueOf(used[3], lineNo));
      if (L_.phase) s.phase.push_back(L_.phase->index < row_.size() ? parsePhase(row_[L_.phase->index].text) : ShearPhase::Unknown);
      if (drain_.batch && s.size() >= nextDrain_) {
        drain_.take(s);
        nextDrain_ = s.size() + drain_.batch;
      }
    } else {
      const StressPoint pre{valueOf(used[0], lineNo), valueOf(used[1], lineNo)};
      ShearToFailure f;
      f.sigma = valueOf(used[2], lineNo);
      f.tauPeak = valueOf(used[3], lineNo);
      f.preshear = pre;
      if (used.size() > 4 && !row_[used[4].index].text.empty()) {
        f.tauSteady = valueOf(used[4], lineNo);
        f.hasSteady = true;
      }
      const std::string test = L_.test && L_.test->index < row_.size() ? row_[L_.test->index].text : "";
      bool newLocus = out_.loci.empty() || blankBetween;
      if (!newLocus && L_.test) newLocus = test != previousTest_;
      if (!newLocus && !L_.test) {
        const double level = out_.loci.back().preshears.front().sigma;
        newLocus = std::abs(pre.sigma - level) > 0.04 * std::max(std::abs(level), std::abs(pre.sigma));
      }
      if (newLocus) out_.loci.emplace_back();
      out_.loci.back().preshears.push_back(pre);
      out_.loci.back().preshearTimes.push_back(0.0);
      out_.loci.back().preshearChecks.emplace_back();  // a table cannot tell whether it was steady
      out_.loci.back().points.push_back(f);
      previousTest_ = test;
      if (!(f.sigma > 0 && pre.sigma > 0))
        throw InputError(file_, lineNo, row_[used[0].index].column, "normal stresses must be positive");
      if (!(f.sigma < pre.sigma))
        throw InputError(file_, lineNo, row_[used[2].index].column,
                         "the shear point's normal stress must be below its pre-shear normal stress");
    }
    previousLine_ = lineNo;
    blankSinceRow_ = false;
    ++out_.dialect.rows;
  }
  // A blank line (it separates the loci of a typed table, or a trailer from the series).
  void blank() { blankSinceRow_ = previousLine_ != 0; }

  void finish(std::size_t lastLine) {
    if (inTrailer_) out_.metadata.other["trailer (line " + std::to_string(trailerLine_) + ")"] = trailer_;
    if (out_.kind == ShearExport::Kind::EvaluatedPoints) {
      for (auto& l : out_.loci) l.preshear = meanOf(l.preshears);
    } else if (out_.dialect.rows < 3) {  // every row read, those drained included
      throw InputError(file_, lastLine, 1,
                       "only " + std::to_string(out_.dialect.rows) + " data row(s): a shear test needs a time series");
    }
  }

 private:
  double valueOf(const Column& c, std::size_t lineNo) const {
    double v = text::parseNumberField(row_[c.index], L_.decimal, file_, lineNo, c.label) * c.factor;
    if (c.role == ColumnRole::ShearForce || c.role == ColumnRole::NormalForce) v /= L_.area;
    return v;
  }

  const Layout& L_;
  ShearExport& out_;
  const std::string& file_;
  const SeriesDrain& drain_;
  std::size_t nextDrain_ = 0;  // the series' size at which the drain is called next
  std::vector<Field> row_;  // reused: a row allocates nothing once the fields have grown
  std::size_t previousLine_ = 0;
  bool blankSinceRow_ = false;
  std::string previousTest_;
  bool inTrailer_ = false;
  std::size_t trailerLine_ = 0;
  std::string trailer_;
};

// Reads a table from its decoded lines, given in order: the head is kept until the layout is
// known, every line after it goes straight to the rows.
class TableReader {
 public:
  TableReader(const std::string& file, const ReadOptions& options, ShearExport& out, const SeriesDrain& drain)
      : file_(file), options_(options), out_(out), drain_(drain) {}

  void line(const TextLine& l) {
    const bool isBlank = text::trim(l.text).empty();
    if (!isBlank) lastNonEmpty_ = l.number;
    if (rows_) {
      if (isBlank) rows_->blank();
      else rows_->take(l, false);
      return;
    }
    if (isBlank) {
      pendingBlank_ = true;
      return;
    }
    headText_.emplace_back(l.text);
    head_.push_back({l.number, {}});
    blankBefore_.push_back(pendingBlank_);
    pendingBlank_ = false;
    if (head_.size() >= kHeadLines) startRows(false);
  }

  void finish() {
    if (!rows_) {
      // decodeText refuses blank text by the same rule; kept so that no path below meets an
      // empty table.
      if (head_.empty()) throw InputError(file_, "the file holds only white space: expected a shear-test text export");
      startRows(true);
    }
    rows_->finish(lastNonEmpty_);
  }

 private:
  void startRows(bool headComplete) {
    for (std::size_t i = 0; i < head_.size(); ++i) head_[i].text = headText_[i];
    layout_ = layoutOf(head_, headComplete, out_, file_, options_);
    rows_.emplace(layout_, out_, file_, drain_);
    for (std::size_t i = layout_.firstData; i < head_.size(); ++i) {
      if (blankBefore_[i]) rows_->blank();
      rows_->take(head_[i], false);
    }
    if (pendingBlank_) rows_->blank();
    head_.clear(), headText_.clear(), blankBefore_.clear();
  }

  const std::string& file_;
  const ReadOptions& options_;
  ShearExport& out_;
  const SeriesDrain& drain_;
  std::deque<std::string> headText_;  // stable storage for the head's views
  std::vector<TextLine> head_;
  std::vector<bool> blankBefore_;
  bool pendingBlank_ = false;
  std::size_t lastNonEmpty_ = 0;
  Layout layout_;
  std::optional<RowReader> rows_;
};

// Feeds the lines of decoded text to a reader, numbered as splitLines numbers them.
void feedLines(std::string_view text, std::size_t& number, TableReader& reader) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      reader.line({number++, text.substr(start, i - start)});
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  if (start < text.size()) reader.line({number++, text.substr(start)});
}

// The file in blocks that end after a line break (so no line and no UTF-8 sequence is cut).
class LineBlocks {
 public:
  explicit LineBlocks(const std::filesystem::path& path, std::size_t blockBytes) : in_(path, std::ios::binary), block_(blockBytes) {}
  bool good() const { return static_cast<bool>(in_); }
  // The next block, or false at the end.
  bool next(std::string& out) {
    out.swap(carry_);
    carry_.clear();
    while (true) {
      const std::size_t had = out.size();
      out.resize(had + block_);
      in_.read(out.data() + had, static_cast<std::streamsize>(block_));
      out.resize(had + static_cast<std::size_t>(in_.gcount()));
      if (!in_) return !out.empty();  // the end: the rest, line break or not
      // Cut after the last LF; in a file of lone CRs, after the last CR that is not the final byte
      // (which could be the first half of a CRLF).
      std::size_t cut = out.rfind('\n');
      if (cut == std::string::npos && out.size() >= 2) {
        cut = out.rfind('\r', out.size() - 2);
      }
      if (cut != std::string::npos) {
        carry_.assign(out, cut + 1, std::string::npos);
        out.resize(cut + 1);
        return true;
      }
      // A line longer than a block: read on.
    }
  }

 private:
  std::ifstream in_;
  std::size_t block_;
  std::string carry_;
};

// What decodeText decides for a whole file, from its blocks: binary bytes and UTF-16 refused
// (with the line and column), the encoding (UTF-8 when every block is, else Latin-1), the
// dominant line ending.
struct FileText {
  text::TextEncoding encoding = text::TextEncoding::Utf8;
  bool bom = false;  // a UTF-8 byte-order mark, dropped (even when the rest turns out Latin-1)
  const char* lineEnding = "LF";
};

FileText scanFile(const std::filesystem::path& path, const std::string& file, std::size_t blockBytes) {
  LineBlocks blocks(path, blockBytes);
  if (!blocks.good()) throw InputError(file, "cannot open the file for reading");
  FileText ft;
  std::string b;
  std::size_t line = 1, column = 1, lf = 0, crlf = 0, cr = 0;
  bool first = true, utf8 = true;
  while (blocks.next(b)) {
    std::string_view v(b);
    if (first) {
      if (v.size() >= 2 && ((v[0] == '\xFF' && v[1] == '\xFE') || (v[0] == '\xFE' && v[1] == '\xFF')))
        throw InputError(file, 1, 1, "the file is UTF-16 text: save the export as UTF-8 or ANSI (Latin-1)");
      if (v.substr(0, 3) == "\xEF\xBB\xBF") {
        v.remove_prefix(3);
        ft.encoding = text::TextEncoding::Utf8WithBom;
        ft.bom = true;
      }
      first = false;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto c = static_cast<unsigned char>(v[i]);
      if (c == '\r') {
        if (i + 1 < v.size() && v[i + 1] == '\n') ++crlf;
        else ++cr;
      } else if (c == '\n') {
        if (!(i > 0 && v[i - 1] == '\r')) ++lf;
      } else if (c < 0x20 && c != '\t' && c != '\f') {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(c));
        throw InputError(file, line, column,
                         std::string("binary data (byte ") + hex + "): expected a text export (tab, semicolon or comma separated)");
      }
      // Counted as decodeText counts (lineAndColumn): LF ends a line, every other byte is a column.
      if (c == '\n') ++line, column = 1;
      else ++column;
    }
    if (utf8 && !text::isValidUtf8(v)) utf8 = false;
  }
  if (!utf8) ft.encoding = text::TextEncoding::Latin1;
  if (crlf >= lf && crlf >= cr && crlf > 0) ft.lineEnding = "CRLF";
  else if (cr > lf) ft.lineEnding = "CR";
  return ft;
}

}  // namespace

ShearExport parseShearExport(std::string_view bytes, const std::string& file, const ReadOptions& options,
                             const SeriesDrain& drain) {
  ShearExport out;
  out.file = file;
  const text::DecodedText decoded = text::decodeText(bytes, file);
  out.dialect.encoding = text::encodingName(decoded.encoding);
  out.dialect.lineEnding = text::dominantLineEnding(decoded.utf8);
  TableReader reader(file, options, out, drain);
  std::size_t number = 1;
  feedLines(decoded.utf8, number, reader);
  reader.finish();
  return out;
}

ShearExport readShearExport(const std::filesystem::path& path, const ReadOptions& options, const SeriesDrain& drain) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size <= options.streamAbove || options.blockBytes == 0)
    return parseShearExport(text::readFileBytes(path), path.string(), options, drain);
  // A large export: scanned once for its encoding, then decoded and parsed block by block.
  const std::string file = path.string();
  const std::size_t blockBytes = options.blockBytes;
  const FileText ft = scanFile(path, file, blockBytes);
  ShearExport out;
  out.file = file;
  out.dialect.encoding = text::encodingName(ft.encoding);
  out.dialect.lineEnding = ft.lineEnding;
  TableReader reader(file, options, out, drain);
  LineBlocks blocks(path, blockBytes);
  std::string b, utf8;
  std::size_t number = 1;
  bool first = true;
  while (blocks.next(b)) {
    std::string_view v(b);
    if (first && ft.bom) v.remove_prefix(3);
    first = false;
    if (ft.encoding == text::TextEncoding::Latin1) {
      utf8 = text::latin1ToUtf8(v);
      v = utf8;
    }
    feedLines(v, number, reader);
  }
  reader.finish();
  return out;
}

}  // namespace powdertwin::shear
