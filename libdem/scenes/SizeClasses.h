// SPDX-License-Identifier: Apache-2.0
#pragma once
// A discrete particle size distribution as the scenes take it: (diameter m, mass fraction)
// classes whose fractions add up to 1 (at one density, mass fractions are volume fractions).
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace powdertwin::dem {

using SizeClassList = std::vector<std::pair<double, double>>;

// Mean particle volume (m^3): class k holds f_k / v_k of the count.
double meanClassVolume(const SizeClassList& classes);
// The radius of each of n particles: counts by class from the mass fractions (rounding carried
// on), then shuffled by a Fisher-Yates on `uniform` (values in [0, 1)) so a bed starts mixed.
std::vector<double> drawClassRadii(std::int64_t n, const SizeClassList& classes, const std::function<double()>& uniform);

}  // namespace powdertwin::dem
