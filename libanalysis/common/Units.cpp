// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/Units.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace powdertwin::units {

namespace {

struct Unit {
  const char* name;
  double factor;
};

const std::vector<Unit>& units(Dimension d) {
  static const std::vector<Unit> length{{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"µm", 1e-6}};
  static const std::vector<Unit> time{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"µs", 1e-6}, {"min", 60.0}};
  static const std::vector<Unit> density{{"kg/m^3", 1.0}, {"kg/m3", 1.0}, {"kg/m³", 1.0}, {"g/cm^3", 1e3},
                                         {"g/cm3", 1e3}, {"g/cm³", 1e3}};
  static const std::vector<Unit> pressure{{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  static const std::vector<Unit> energy{{"J/m^3", 1.0}, {"J/m3", 1.0}, {"J/m³", 1.0}, {"kJ/m^3", 1e3},
                                        {"kJ/m3", 1e3}, {"kJ/m³", 1e3}, {"MJ/m^3", 1e6}, {"MJ/m3", 1e6}};
  static const std::vector<Unit> viscosity{{"Pa s", 1.0}, {"Pa*s", 1.0}, {"Pa·s", 1.0}, {"mPa s", 1e-3},
                                           {"mPa*s", 1e-3}, {"mPa·s", 1e-3}};
  static const std::vector<Unit> angular{{"rad/s", 1.0}, {"rpm", 2.0 * 3.14159265358979323846 / 60.0},
                                         {"deg/s", 3.14159265358979323846 / 180.0}};
  switch (d) {
    case Dimension::Length: return length;
    case Dimension::Time: return time;
    case Dimension::Density: return density;
    case Dimension::Pressure: return pressure;
    case Dimension::EnergyDensity: return energy;
    case Dimension::Viscosity: return viscosity;
    case Dimension::AngularVelocity: return angular;
  }
  return length;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

const char* siUnit(Dimension d) { return units(d).front().name; }

std::string acceptedUnits(Dimension d) {
  std::string out;
  for (const Unit& u : units(d)) {
    if (!out.empty()) out += ", ";
    out += u.name;
  }
  return out;
}

std::optional<double> unitFactor(std::string_view unit, Dimension d) {
  unit = trim(unit);
  for (const Unit& u : units(d))
    if (unit == u.name) return u.factor;
  return std::nullopt;
}

std::optional<double> parseQuantity(std::string_view text, Dimension d) {
  text = trim(text);
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr == text.data() || !std::isfinite(v)) return std::nullopt;
  const auto factor = unitFactor(std::string_view(ptr, static_cast<std::size_t>(end - ptr)), d);
  if (!factor) return std::nullopt;
  return v * *factor;
}

std::string formatQuantity(double si, Dimension d) {
  // The shortest text that reads back to the same double ("4700", "1.81e-05", "0.002").
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, si);
  return std::string(buf, r.ptr) + " " + siUnit(d);
}

}  // namespace powdertwin::units
