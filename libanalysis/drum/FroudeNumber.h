// SPDX-License-Identifier: Apache-2.0
#pragma once
// Froude number of a rotating drum, Fr = ω² R / g (paper eq. 20), and the flow regime it
// indicates (Mellmann's map, boundaries taken where his ranges meet):
//   Fr < 1e-4 slumping, < 1e-2 rolling, < 0.1 cascading, < 1 cataracting, >= 1 centrifuging.
// Slipping depends on wall friction, not on Fr, so it is not predicted here.
#include <string>

namespace powdertwin::drum {

inline constexpr double kStandardGravity = 9.80665;

// rpm in revolutions per minute, radius in metres. Throws std::invalid_argument for
// non-finite or negative input.
double froudeNumber(double rpm, double radiusM, double g = kStandardGravity);
std::string flowRegime(double froude);

}  // namespace powdertwin::drum
