// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/UnconfinedYieldCircle.h"

#include <cmath>

namespace powdertwin::shear {

MohrCircle unconfinedYieldCircle(const YieldLocus& locus) {
  MohrCircle circle;
  if (!(locus.intercept > 0)) return circle;
  const double phi = locus.phiLin();
  const double s = std::sin(phi), co = std::cos(phi);
  // Centre c = radius (through the origin); tangency: c = c sinφ + τc cosφ.
  circle.center = locus.intercept * co / (1.0 - s);
  circle.radius = circle.center;
  circle.tangent = {circle.center - circle.radius * s, circle.radius * co};
  return circle;
}

}  // namespace powdertwin::shear
