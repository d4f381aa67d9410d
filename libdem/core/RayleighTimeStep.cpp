// SPDX-License-Identifier: Apache-2.0
#include "libdem/core/RayleighTimeStep.h"

#include <cmath>
#include <numbers>

namespace powdertwin::dem {

double rayleighTimeStep(double radius, double density, double youngsModulus, double poissonRatio) {
  const double shear = youngsModulus / (2.0 * (1.0 + poissonRatio));
  return std::numbers::pi * radius * std::sqrt(density / shear) / (0.1631 * poissonRatio + 0.8766);
}

}  // namespace powdertwin::dem
