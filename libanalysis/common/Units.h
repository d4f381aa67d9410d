// SPDX-License-Identifier: Apache-2.0
#pragma once
// Quantities with units in the files users write: "4700 kg/m^3", "5 MPa", "2 mm". Parameter
// files carry the unit of every dimensional value, so a modulus typed in MPa can never be
// read as Pa; inside, everything is SI. Dimensionless values stay plain numbers.
#include <optional>
#include <string>
#include <string_view>

namespace powdertwin::units {

enum class Dimension { Length, Time, Density, Pressure, EnergyDensity, Viscosity, AngularVelocity };

// The SI unit written for a dimension ("m", "s", "kg/m^3", "Pa", "J/m^3", "Pa s", "rad/s").
const char* siUnit(Dimension d);
// The units accepted for a dimension, for error messages ("m, mm, um, µm").
std::string acceptedUnits(Dimension d);

// Parses "<number> <unit>" (the space is optional) into SI; nothing when the text is not a
// finite number followed by a unit of that dimension.
std::optional<double> parseQuantity(std::string_view text, Dimension d);
// The factor from `unit` to SI, or nothing when the unit is not one of the dimension's.
std::optional<double> unitFactor(std::string_view unit, Dimension d);

// "4700 kg/m^3": the SI value with its SI unit, written so that it reads back exactly.
std::string formatQuantity(double si, Dimension d);

}  // namespace powdertwin::units
