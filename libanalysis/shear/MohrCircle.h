// SPDX-License-Identifier: Apache-2.0
#pragma once
// A Mohr stress circle in the σ–τ plane with its centre on the σ-axis.
#include "libanalysis/shear/ShearPoints.h"

namespace powdertwin::shear {

struct MohrCircle {
  double center = 0.0;  // Pa
  double radius = 0.0;  // Pa
  StressPoint tangent;  // where the circle touches the yield locus

  double sigma1() const { return center + radius; }  // major principal stress
  double sigma2() const { return center - radius; }  // minor principal stress
};

}  // namespace powdertwin::shear
