// SPDX-License-Identifier: Apache-2.0
#pragma once
// The tolerant reader for ring-shear-tester text exports (Schulze RST-01 / RST-CONTROL and
// what labs make of them): an optional metadata block (key, delimiter, value), a header row,
// numeric rows. English or German column names, units in [] or () converted to SI, tab /
// semicolon / comma delimiters, decimal point or comma, UTF-8 (± BOM) or Latin-1, LF or CRLF.
// Also reads a typed table of evaluated points (σ_pre, τ_pre, σ_sh, τ_sh per row).
// Any problem throws powdertwin::InputError with file, line, column and what was expected.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libanalysis/shear/ShearColumns.h"
#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

struct ReadOptions {
  ColumnMapping columns;              // empty: recognise the columns by their names
  std::optional<double> shearArea;    // m²; overrides the metadata (for force columns)
  // A file larger than this is read in blocks of `blockBytes` whole lines, its rows parsed as
  // they come: memory grows with the samples, not with the text (the result is the same).
  std::uintmax_t streamAbove = std::uintmax_t(8) << 20;
  std::size_t blockBytes = std::size_t(4) << 20;
};

// How a file was read, for the record and for error hints.
struct ExportDialect {
  std::string encoding;    // "UTF-8", "UTF-8 with BOM", "Latin-1"
  std::string lineEnding;  // "LF", "CRLF", "CR"
  std::string delimiter;   // "tab", "semicolon", "comma"
  char decimalSeparator = '.';
  std::size_t headerLine = 0;  // 0: no header (column mapping by number)
  std::vector<std::string> columns;  // recognised columns, "shear stress [kPa]"
  std::size_t rows = 0;              // data rows read
};

struct ShearExport {
  enum class Kind { TimeSeries, EvaluatedPoints };
  std::string file;
  Kind kind = Kind::TimeSeries;
  ShearMetadata metadata;
  ShearSeries series;             // Kind::TimeSeries
  std::vector<ShearPoints> loci;  // Kind::EvaluatedPoints (one per pre-shear level or test)
  ExportDialect dialect;
};

// Takes over the samples of a long series while it is read, so that they need not all be held at
// once: each time `batch` more samples have come, `take` is given the series and may erase any
// leading part of it (of every column alike, never the last sample). What is left at the end is
// the returned export's series; its dialect still counts every row read.
struct SeriesDrain {
  std::size_t batch = 0;  // 0: never called
  std::function<void(ShearSeries&)> take;
};

ShearExport readShearExport(const std::filesystem::path& path, const ReadOptions& options = {},
                            const SeriesDrain& drain = {});

// The same from bytes in memory; `file` names the source in errors.
ShearExport parseShearExport(std::string_view bytes, const std::string& file, const ReadOptions& options = {},
                             const SeriesDrain& drain = {});

}  // namespace powdertwin::shear
