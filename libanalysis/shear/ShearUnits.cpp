// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearUnits.h"

#include <string>
#include <utility>
#include <vector>

namespace powdertwin::shear {

namespace {

// Lower-case ASCII, drop blanks, unify superscripts and the micro sign.
std::string normalizeUnit(std::string_view u) {
  std::string s;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(u[i]);
    if (c == ' ' || c == '\t') continue;
    if (c == 0xC2 && i + 1 < u.size()) {
      const unsigned char d = static_cast<unsigned char>(u[i + 1]);
      if (d == 0xB2) { s += '2'; ++i; continue; }   // ²
      if (d == 0xB3) { s += '3'; ++i; continue; }   // ³
      if (d == 0xB5) { s += 'u'; ++i; continue; }   // µ (micro sign)
    }
    if (c == 0xCE && i + 1 < u.size() && static_cast<unsigned char>(u[i + 1]) == 0xBC) {  // μ (Greek mu)
      s += 'u';
      ++i;
      continue;
    }
    if (c == '^') continue;
    s += static_cast<char>(c < 0x80 ? std::tolower(c) : c);
  }
  return s;
}

const std::vector<std::pair<std::string, double>>& table(Quantity q) {
  static const std::vector<std::pair<std::string, double>> time{{"s", 1.0}, {"sec", 1.0}, {"min", 60.0}, {"h", 3600.0}, {"ms", 1e-3}};
  static const std::vector<std::pair<std::string, double>> stress{
      {"pa", 1.0}, {"kpa", 1e3}, {"mpa", 1e6}, {"hpa", 1e2}, {"n/m2", 1.0}, {"kn/m2", 1e3}};
  static const std::vector<std::pair<std::string, double>> force{{"n", 1.0}, {"kn", 1e3}, {"mn", 1e-3}};
  static const std::vector<std::pair<std::string, double>> length{{"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"um", 1e-6}};
  static const std::vector<std::pair<std::string, double>> area{{"m2", 1.0}, {"cm2", 1e-4}, {"mm2", 1e-6}};
  static const std::vector<std::pair<std::string, double>> density{
      {"kg/m3", 1.0}, {"g/cm3", 1e3}, {"g/ml", 1e3}, {"g/l", 1.0}, {"kg/l", 1e3}};
  switch (q) {
    case Quantity::Time: return time;
    case Quantity::Stress: return stress;
    case Quantity::Force: return force;
    case Quantity::Length: return length;
    case Quantity::Area: return area;
    case Quantity::Density: return density;
  }
  return time;
}

}  // namespace

const char* quantityName(Quantity q) {
  switch (q) {
    case Quantity::Time: return "time";
    case Quantity::Stress: return "stress";
    case Quantity::Force: return "force";
    case Quantity::Length: return "length";
    case Quantity::Area: return "area";
    case Quantity::Density: return "density";
  }
  return "?";
}

std::optional<double> toSiFactor(Quantity q, std::string_view unit) {
  const std::string u = normalizeUnit(unit);
  for (const auto& [name, factor] : table(q))
    if (u == name) return factor;
  return std::nullopt;
}

std::string acceptedUnits(Quantity q) {
  static const char* names[] = {"s, min, h, ms", "Pa, kPa, MPa, hPa, N/m²", "N, kN, mN", "m, mm, cm, µm", "m², cm², mm²",
                                "kg/m³, g/cm³, g/ml, g/l"};
  return names[static_cast<int>(q)];
}

}  // namespace powdertwin::shear
