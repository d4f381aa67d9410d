// SPDX-License-Identifier: Apache-2.0
// Calls into both installed libraries and prints what the package test checks.
#include <cstdio>

#include "libanalysis/shear/YieldLocus.h"
#include "libdem/core/RayleighTimeStep.h"
#include "powdertwin/Version.h"

int main() {
  using powdertwin::shear::StressPoint;
  // The locus tau = 500 Pa + 0.7 sigma through three exact points.
  const auto locus = powdertwin::shear::fitYieldLocus(
      std::vector<StressPoint>{{1000.0, 1200.0}, {2000.0, 1900.0}, {3000.0, 2600.0}});
  const double dt = powdertwin::dem::rayleighTimeStep(0.001, 4700.0, 5e6, 0.3);
  std::printf("version %s slope %.6f cohesion %.3f rayleigh %.3e\n", powdertwin::kVersion, locus.slope,
              locus.cohesion(), dt);
  return 0;
}
