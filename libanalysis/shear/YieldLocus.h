// SPDX-License-Identifier: Apache-2.0
#pragma once
// The linearised yield locus τ = τc + tan(φlin)·σ, a least-squares line through the points
// of incipient flow of one consolidation (the pre-shear point is not part of the fit, as in
// Schulze's evaluation). σt, where the line meets the σ-axis, is the tensile strength.
#include <cmath>
#include <cstddef>
#include <vector>

#include "libanalysis/shear/ShearPoints.h"

namespace powdertwin::shear {

struct YieldLocus {
  double slope = 0.0;      // tan φlin
  double intercept = 0.0;  // cohesion τc, Pa
  // Standard errors from the residual scatter (NaN with only two points).
  double slopeError = NAN;
  double interceptError = NAN;
  double covariance = NAN;  // cov(slope, intercept)
  double rSquared = NAN;
  std::size_t pointCount = 0;

  double phiLin() const { return std::atan(slope); }        // rad
  double cohesion() const { return intercept; }             // τc, Pa
  double tensileStrength() const { return intercept / slope; }  // σt, Pa (positive for cohesive loci)
  double tauAt(double sigma) const { return intercept + slope * sigma; }
  // Standard error of the fitted line at σ, from the fit's covariance (NaN with two points).
  double tauError(double sigma) const {
    return std::sqrt(interceptError * interceptError + 2 * sigma * covariance + sigma * sigma * slopeError * slopeError);
  }
};

// Least squares (GSL) through (σ, τ) points. Throws std::invalid_argument for fewer than two
// points or for points that do not spread in σ, std::domain_error for a locus that does not
// rise with σ (no friction angle).
YieldLocus fitYieldLocus(const std::vector<StressPoint>& points);

// The yield locus of incipient flow: through each shear's peak.
YieldLocus fitYieldLocus(const ShearPoints& points);

// The locus through the steady values after the peaks (the "dynamic" locus); needs a steady
// value for every point.
YieldLocus fitSteadyShearLocus(const ShearPoints& points);

}  // namespace powdertwin::shear
