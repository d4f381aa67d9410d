// SPDX-License-Identifier: Apache-2.0
#pragma once
// The small ring shear cell of the tests (10-20 mm, 8 + 8 bars 2 mm high, 1,200 spheres of 2 mm:
// a bed about 9 mm high) on a short protocol: two shear points at 0.4 and 0.8 of 3 kPa.
#include "libanalysis/twin/ShearTwin.h"

namespace powdertwin::twintest {

inline twin::ShearCellSetup smallCell() {
  twin::ShearCellSetup s;
  s.innerRadius = 0.010;
  s.outerRadius = 0.020;
  s.wallHeight = 0.024;
  s.floorBars = s.lidBars = 8;
  s.barHeight = 0.002;
  s.particles = 1200;
  s.sigmaPre = 3000.0;
  s.fractions = {0.4, 0.8};
  s.shearSpeed = 0.8;  // 12 mm/s at the mean radius, as the default cell at 0.5 rad/s
  s.preshearMax = 1.2;
  s.shearMax = 0.8;
  s.threads = 2;
  return s;
}

}  // namespace powdertwin::twintest
