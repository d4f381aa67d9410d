// SPDX-License-Identifier: Apache-2.0
#pragma once
// Units a shear-test export may use, converted to SI at the reader's edge.
#include <optional>
#include <string>
#include <string_view>

namespace powdertwin::shear {

enum class Quantity { Time, Stress, Force, Length, Area, Density };

const char* quantityName(Quantity q);

// Factor that turns a value in `unit` into SI, or nothing when `unit` is not a unit of `q`.
// Accepts common spellings: s, min, h, ms; Pa, kPa, MPa, hPa, N/m²; N, kN, mN; m, mm, cm, µm;
// m², cm², mm²; kg/m³, g/cm³, g/ml, g/l.
std::optional<double> toSiFactor(Quantity q, std::string_view unit);

// The units accepted for q, for error messages ("s, min, h, ms").
std::string acceptedUnits(Quantity q);

}  // namespace powdertwin::shear
