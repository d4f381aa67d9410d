// SPDX-License-Identifier: Apache-2.0
#pragma once
// Is a stretch of the shear stress at steady state? A line is fitted through τ(t) over the
// stretch; its drift (the change of the line across the stretch) must be small against what
// the noise allows: |drift| ≤ max(4 standard errors of the drift, tolerance × |level|). The
// standard error comes from the scatter about the line (robust: 1.4826 × MAD, and never below
// the series' sensor noise) and is widened for correlated scatter (lag-1 autocorrelation of
// the residuals, as a DEM twin's force-chain noise has), so neither the sampling rate nor the
// noise's colour decides the answer. Segmentation runs it on the end of every pre-shear and on
// the steady part after every peak.
#include <cmath>
#include <cstddef>
#include <vector>

namespace powdertwin::shear {

struct SteadyStateCheck {
  bool tested = false;   // false when the source gave points, not a series (typed tables)
  bool reached = false;  // |drift| ≤ limit
  double level = NAN;    // Pa, mean τ over the stretch
  double drift = NAN;    // Pa, change of the fitted line from the start to the end of the stretch
  double limit = NAN;    // Pa, the largest |drift| that still counts as steady
  double noise = NAN;    // Pa, scatter of τ about the line
  double begin = NAN, end = NAN;  // s, the stretch tested

  // |drift| / limit: ≤ 1 at steady state (NaN when not tested).
  double criterion() const { return tested && limit > 0 ? std::abs(drift) / limit : NAN; }
};

// Tests samples [begin, end) of (time, tau). `sensorNoise` (Pa) is a floor for the scatter,
// `tolerance` the relative drift that counts as steady however small the noise.
SteadyStateCheck checkSteadyState(const std::vector<double>& time, const std::vector<double>& tau, std::size_t begin,
                                  std::size_t end, double sensorNoise, double tolerance);

}  // namespace powdertwin::shear
