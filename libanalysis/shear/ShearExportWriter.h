// SPDX-License-Identifier: Apache-2.0
#pragma once
// Writes shear tests in the text dialects labs hand over, so that the reader can be tested
// against every one of them and sample data can be made. Each dialect is a set of choices;
// the named presets are the ones the bundled data use.
#include <string>
#include <vector>

#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

struct ExportStyle {
  enum class Language { English, German };
  enum class Encoding { Utf8, Utf8WithBom, Latin1 };
  std::string name;                  // preset name, for the record
  Language language = Language::English;
  Encoding encoding = Encoding::Utf8;
  char delimiter = '\t';
  char decimalSeparator = '.';
  bool crlf = false;
  bool brackets = true;              // "[kPa]" or "(kPa)"
  std::string timeUnit = "s";        // s or min
  std::string stressUnit = "Pa";     // Pa or kPa
  bool forces = false;               // normal and shear force [N] with the shear area in the metadata
  bool lidHeight = false;            // a lid height column [mm]
  bool phaseColumn = false;          // the phase label column (when the series has labels)
  bool metadata = true;              // key/value block before the header
  bool shearArea = false;            // the shear area in the metadata even without force columns
};

// German RST-CONTROL style: semicolon, decimal comma, Latin-1, CRLF, Pa, lid height.
ExportStyle germanSemicolonStyle();
// English, tab separated, UTF-8, LF, Pa.
ExportStyle englishTabStyle();
// Comma separated, kPa and minutes, UTF-8 with BOM, CRLF, "(unit)".
ExportStyle commaKpaMinutesStyle();
// Forces in N and lid height in mm, semicolon, UTF-8, LF; the metadata holds the shear area.
ExportStyle forceColumnsStyle();

std::string writeShearSeries(const ShearSeries& series, const ExportStyle& style);

// A typed table of evaluated points: per row σ_pre, τ_pre, σ_sh, τ_sh, τ_steady (stress unit
// of the style), loci separated by a test number column.
std::string writeShearPointsTable(const std::vector<ShearPoints>& loci, const ShearMetadata& metadata,
                                  const ExportStyle& style);

}  // namespace powdertwin::shear
