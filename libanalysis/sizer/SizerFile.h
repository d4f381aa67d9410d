// SPDX-License-Identifier: Apache-2.0
#pragma once
// A particle sizer's export (a Canty Solidsizer, a Camsizer, a sieve-free image sizer): one
// particle a row, a header naming the columns, sizes in µm or mm. Read as the shear reader reads
// a tester's export: UTF-8 (with or without a byte-order mark) or Latin-1, tab, semicolon or
// comma between columns, a decimal point or a decimal comma, and a clear error naming the line
// and the column of a cell that is not a size.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace powdertwin::sizer {

struct SizerReadOptions {
  // The column holding the sizes, by its header (with or without its unit: "xFmax" or
  // "xFmax [µm]") or by its number from 1. Empty: the one column that is not a running index.
  std::string column;
  // The sizes' unit ("um" or "mm"); empty: the unit the header names, else µm (and a note).
  std::string unit;
};

struct SizerMeasurement {
  std::string file;
  std::string column;            // the header of the column read ("" without a header)
  std::size_t columnNumber = 0;  // 1-based
  std::string unit;              // "um" or "mm", as applied
  std::string unitFrom;          // "header", "option" or "default"
  std::vector<double> sizes;     // m, in the file's order
  std::string encoding, delimiter;
  char decimalSeparator = '.';
  std::vector<std::string> notes;
};

// Throws InputError naming the file (and the line and column) for anything that is not a
// table of positive sizes.
SizerMeasurement readSizerFile(const std::filesystem::path& file, const SizerReadOptions& options = {});

}  // namespace powdertwin::sizer
