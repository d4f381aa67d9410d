// SPDX-License-Identifier: Apache-2.0
#pragma once
// Friction coefficients of a shear test per normal stress (the paper's Figure 4): static
// μs = τ_peak/σ (incipient flow), dynamic μd = τ_steady/σ (steady shear after the peak),
// for each shear point and as means over the points of one consolidation. The slopes of the
// peak and steady loci (tan φ, the paper's eq. 19) are given beside them.
#include <cmath>
#include <vector>

#include "libanalysis/shear/ShearPoints.h"

namespace powdertwin::shear {

struct PointFriction {
  double sigma = 0.0;           // Pa
  double staticCoefficient = 0.0;
  double dynamicCoefficient = NAN;  // NaN when the point has no steady value
};

struct FrictionCoefficients {
  std::vector<PointFriction> points;
  double staticMean = NAN;   // mean of μs over the shear points
  double dynamicMean = NAN;  // mean of μd over the shear points
  double preshear = NAN;     // τ_pre/σ_pre at steady-state flow
};

FrictionCoefficients frictionCoefficients(const ShearPoints& points);

}  // namespace powdertwin::shear
