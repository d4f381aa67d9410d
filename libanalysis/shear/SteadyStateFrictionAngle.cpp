// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/SteadyStateFrictionAngle.h"

#include <cmath>

namespace powdertwin::shear {

double steadyStateFrictionAngle(const StressPoint& preshear) {
  if (!(preshear.sigma > 0)) return NAN;
  return std::atan(preshear.tau / preshear.sigma);
}

}  // namespace powdertwin::shear
