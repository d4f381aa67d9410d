// SPDX-License-Identifier: Apache-2.0
#pragma once
// The columns a shear-test export can hold, how labs name them (English and German), and
// the column-mapping option for layouts the names do not reveal.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "libanalysis/shear/ShearUnits.h"

namespace powdertwin::shear {

enum class ColumnRole {
  Time, NormalStress, ShearStress, NormalForce, ShearForce, LidHeight, Phase,
  // a typed table of evaluated points
  PreshearSigma, PreshearTau, ShearSigma, ShearTau, ShearTauSteady, Test,
};

const char* roleName(ColumnRole r);            // "shear stress"
const char* roleKeyword(ColumnRole r);         // "shear" (as in the mapping option)
std::optional<Quantity> roleQuantity(ColumnRole r);  // nothing for phase and test

struct ColumnHeader {
  std::string name;  // the header without its unit
  std::string unit;  // as written, "" when none
};

// Splits "Shear stress [kPa]", "Zeit (min)", "tau / kPa", "Höhe in mm" into name and unit.
ColumnHeader splitHeader(std::string_view header);

// The role a header names, or nothing for columns we do not use (row numbers, angles ...).
std::optional<ColumnRole> recognizeColumn(std::string_view headerName);

// --columns "time=1:s,normal=2:kPa,shear=3:kPa" or "shear=Tau_1:kPa": per role a 1-based
// column number or a header text, and optionally the unit (overriding the header's).
struct ColumnMapping {
  struct Entry {
    std::size_t index = 0;  // 1-based; 0 = by header
    std::string header;
    std::string unit;
  };
  std::map<ColumnRole, Entry> entries;
  bool empty() const { return entries.empty(); }
};

// Throws std::invalid_argument naming the bad part of the specification.
ColumnMapping parseColumnMapping(std::string_view spec);

}  // namespace powdertwin::shear
