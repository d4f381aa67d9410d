// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearColumns.h"

#include <charconv>
#include <stdexcept>
#include <vector>

#include "libanalysis/common/TextLines.h"

namespace powdertwin::shear {

namespace {

struct RoleInfo {
  ColumnRole role;
  const char* name;
  const char* keyword;
  std::optional<Quantity> quantity;
  std::vector<const char*> names;  // normalised spellings
};

const std::vector<RoleInfo>& roles() {
  static const std::vector<RoleInfo> r{
      {ColumnRole::Time, "time", "time", Quantity::Time, {"time", "t", "zeit", "messzeit", "elapsedtime", "timeelapsed", "dauer"}},
      {ColumnRole::NormalStress, "normal stress", "normal", Quantity::Stress,
       {"normalstress", "sigma", "σ", "σn", "sigman", "normalspannung", "normalstresssigma", "verticalstress"}},
      {ColumnRole::ShearStress, "shear stress", "shear", Quantity::Stress,
       {"shearstress", "tau", "τ", "schubspannung", "scherspannung", "shearstresstau", "τs"}},
      {ColumnRole::NormalForce, "normal force", "normal-force", Quantity::Force,
       {"normalforce", "normalkraft", "fn", "normalload", "auflast", "verticalforce"}},
      {ColumnRole::ShearForce, "shear force", "shear-force", Quantity::Force,
       {"shearforce", "scherkraft", "schubkraft", "fs", "tangentialforce", "zugkraft"}},
      {ColumnRole::LidHeight, "lid height", "height", Quantity::Length,
       {"lidheight", "height", "höhe", "hoehe", "deckelhöhe", "deckelhoehe", "lidposition", "h", "deckelposition"}},
      {ColumnRole::Phase, "phase", "phase", std::nullopt,
       {"phase", "step", "segment", "schritt", "status", "stage", "messschritt", "mode", "modus"}},
      {ColumnRole::PreshearSigma, "pre-shear normal stress", "sigma-pre", Quantity::Stress,
       {"σpre", "sigmapre", "σpreshear", "sigmapreshear", "σan", "sigmaan", "σanscheren", "preshearnormalstress", "σp"}},
      {ColumnRole::PreshearTau, "pre-shear shear stress", "tau-pre", Quantity::Stress,
       {"τpre", "taupre", "τpreshear", "taupreshear", "τan", "tauan", "τanscheren", "preshearshearstress", "τp"}},
      {ColumnRole::ShearSigma, "shear-point normal stress", "sigma-sh", Quantity::Stress,
       {"σsh", "sigmash", "σshear", "sigmashear", "σab", "sigmaab", "σabscheren", "shearnormalstress", "σs"}},
      {ColumnRole::ShearTau, "shear-point peak shear stress", "tau-sh", Quantity::Stress,
       {"τsh", "taush", "τshear", "taushear", "τab", "tauab", "τabscheren", "τpeak", "taupeak", "τshpeak", "taushpeak"}},
      {ColumnRole::ShearTauSteady, "steady shear stress after the peak", "tau-steady", Quantity::Stress,
       {"τsteady", "tausteady", "τshsteady", "taushsteady", "τabst", "tauabst", "τabstat", "τstat", "taustat", "τdyn", "taudyn"}},
      {ColumnRole::Test, "test", "test", std::nullopt, {"test", "run", "messung", "versuch", "series", "locus", "fließort", "fliessort"}},
  };
  return r;
}

const RoleInfo& info(ColumnRole role) {
  for (const auto& r : roles())
    if (r.role == role) return r;
  throw std::logic_error("unknown column role");
}

// Lower case (ASCII and the German capitals), without blanks, '_', '-', '.', ','.
std::string normalizeName(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == ' ' || c == '_' || c == '-' || c == '.' || c == ',' || c == '\t') continue;
    if (c == 0xC3 && i + 1 < s.size()) {
      const unsigned char d = static_cast<unsigned char>(s[i + 1]);
      if (d == 0x96 || d == 0x84 || d == 0x9C) {  // Ö Ä Ü -> ö ä ü
        out += static_cast<char>(0xC3);
        out += static_cast<char>(d + 0x20);
        ++i;
        continue;
      }
    }
    if (c == 0xCE && i + 1 < s.size()) {
      const unsigned char d = static_cast<unsigned char>(s[i + 1]);
      if (d == 0xA3) { out += "σ"; ++i; continue; }  // Σ
      if (d == 0xA4) { out += "τ"; ++i; continue; }  // Τ
    }
    out += static_cast<char>(c < 0x80 ? std::tolower(c) : c);
  }
  return out;
}

}  // namespace

const char* roleName(ColumnRole r) { return info(r).name; }
const char* roleKeyword(ColumnRole r) { return info(r).keyword; }
std::optional<Quantity> roleQuantity(ColumnRole r) { return info(r).quantity; }

ColumnHeader splitHeader(std::string_view h) {
  h = text::trim(h);
  ColumnHeader out;
  // "name [unit]" or "name (unit)" at the end.
  if (!h.empty() && (h.back() == ']' || h.back() == ')')) {
    const char open = h.back() == ']' ? '[' : '(';
    const auto at = h.rfind(open);
    if (at != std::string_view::npos) {
      out.unit = std::string(text::trim(h.substr(at + 1, h.size() - at - 2)));
      out.name = std::string(text::trim(h.substr(0, at)));
      return out;
    }
  }
  // "name / unit" (ISO 80000 style) and "name in unit".
  for (std::string_view sep : {std::string_view(" / "), std::string_view(" in ")}) {
    const auto at = h.rfind(sep);
    if (at != std::string_view::npos && at > 0) {
      out.name = std::string(text::trim(h.substr(0, at)));
      out.unit = std::string(text::trim(h.substr(at + sep.size())));
      return out;
    }
  }
  out.name = std::string(h);
  return out;
}

std::optional<ColumnRole> recognizeColumn(std::string_view headerName) {
  const std::string n = normalizeName(headerName);
  if (n.empty()) return std::nullopt;
  for (const auto& r : roles())
    for (const char* candidate : r.names)
      if (n == candidate) return r.role;
  return std::nullopt;
}

ColumnMapping parseColumnMapping(std::string_view spec) {
  ColumnMapping m;
  std::size_t start = 0;
  while (start <= spec.size()) {
    std::size_t end = spec.find(',', start);
    if (end == std::string_view::npos) end = spec.size();
    const std::string_view item = text::trim(spec.substr(start, end - start));
    start = end + 1;
    if (item.empty()) {
      if (end == spec.size()) break;
      continue;
    }
    const auto eq = item.find('=');
    if (eq == std::string_view::npos)
      throw std::invalid_argument("column mapping '" + std::string(item) + "': expected ROLE=COLUMN[:UNIT]");
    const std::string_view key = text::trim(item.substr(0, eq));
    std::string_view value = text::trim(item.substr(eq + 1));
    const RoleInfo* role = nullptr;
    for (const auto& r : roles())
      if (key == r.keyword) role = &r;
    if (!role) {
      std::string known;
      for (const auto& r : roles()) known += std::string(known.empty() ? "" : ", ") + r.keyword;
      throw std::invalid_argument("column mapping: unknown role '" + std::string(key) + "'; expected one of " + known);
    }
    ColumnMapping::Entry e;
    const auto colon = value.rfind(':');
    if (colon != std::string_view::npos) {
      e.unit = std::string(text::trim(value.substr(colon + 1)));
      value = text::trim(value.substr(0, colon));
      if (role->quantity && !toSiFactor(*role->quantity, e.unit))
        throw std::invalid_argument("column mapping: unit '" + e.unit + "' for " + role->name + " is not one of " +
                                    acceptedUnits(*role->quantity));
    }
    std::size_t index = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), index);
    if (ec == std::errc() && p == value.data() + value.size()) {
      if (index == 0) throw std::invalid_argument("column mapping: column numbers start at 1");
      e.index = index;
    } else {
      if (value.empty()) throw std::invalid_argument("column mapping: no column given for " + std::string(key));
      e.header = std::string(value);
    }
    m.entries[role->role] = e;
    if (end == spec.size()) break;
  }
  if (m.entries.empty()) throw std::invalid_argument("column mapping is empty: expected e.g. time=1:s,normal=2:kPa,shear=3:kPa");
  return m;
}

}  // namespace powdertwin::shear
