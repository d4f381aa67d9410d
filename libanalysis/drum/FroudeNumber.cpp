// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/FroudeNumber.h"

#include <cmath>
#include <stdexcept>

namespace powdertwin::drum {

double froudeNumber(double rpm, double radiusM, double g) {
  if (!std::isfinite(rpm) || rpm < 0) throw std::invalid_argument("drum speed must be a finite rpm >= 0");
  if (!std::isfinite(radiusM) || radiusM <= 0) throw std::invalid_argument("drum radius must be finite and > 0");
  const double omega = rpm * 2.0 * M_PI / 60.0;
  return omega * omega * radiusM / g;
}

std::string flowRegime(double fr) {
  if (fr < 1e-4) return "slumping";
  if (fr < 1e-2) return "rolling";
  if (fr < 0.1) return "cascading";
  if (fr < 1.0) return "cataracting";
  return "centrifuging";
}

}  // namespace powdertwin::drum
