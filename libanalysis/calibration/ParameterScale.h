// SPDX-License-Identifier: Apache-2.0
#pragma once
// The free parameters' box mapped to the unit cube: the design, the response surface and the
// minimiser work in unit coordinates, so that a friction and a cohesion energy density weigh
// alike.
#include <algorithm>
#include <vector>

#include "libanalysis/calibration/CalibrationConfig.h"

namespace powdertwin::calibration {

struct ParameterScale {
  std::vector<FreeParameter> free;
  std::vector<double> toUnit(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) u[k] = (x[k] - free[k].lower) / (free[k].upper - free[k].lower);
    return u;
  }
  // Clipped into the box.
  std::vector<double> toPhysical(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t k = 0; k < u.size(); ++k)
      x[k] = free[k].lower + std::clamp(u[k], 0.0, 1.0) * (free[k].upper - free[k].lower);
    return x;
  }
};

}  // namespace powdertwin::calibration
