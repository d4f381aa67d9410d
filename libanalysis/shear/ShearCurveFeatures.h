// SPDX-License-Identifier: Apache-2.0
#pragma once
// Features of a shear curve's shape that the shear points do not carry, read off the paired
// phases of a comparison for the measured and the simulated curve alike: how far τ overshoots
// at the start of the first pre-shear, and how far each shear to failure's peak stands above
// the τ it flows at afterwards. A model that lacks an effect (cohesion, rolling resistance)
// shows it here before it shows in the points.
#include "libanalysis/shear/ShearCurveComparison.h"

namespace powdertwin::shear {

struct CurveFeatures {
  // (peak τ of the first pre-shear) / (its τ over the last fifth of the phase) − 1; NaN without one.
  double preshearOvershoot = 0.0;
  // Mean over the shears to failure of (peak τ) / (τ over the last fifth of the phase); NaN without any.
  double peakSteadyRatio = 0.0;
};

struct CurveFeaturePair {
  CurveFeatures measured, simulated;
};

// Peaks are taken on a running mean of five samples, so a single spike of noise is no peak.
CurveFeaturePair curveFeatures(const ShearCurveComparison& comparison);

}  // namespace powdertwin::shear
