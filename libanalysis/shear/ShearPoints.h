// SPDX-License-Identifier: Apache-2.0
#pragma once
// The evaluated points of one yield locus: the steady-state (pre-shear) points and, for
// each shear to failure, its normal stress, its peak (incipient flow) and the steady value
// after the peak. Segmentation of a ShearSeries or a typed table of points produces this.
#include <cstddef>
#include <vector>

#include "libanalysis/shear/SteadyStateCheck.h"

namespace powdertwin::shear {

struct StressPoint {
  double sigma = 0.0;  // normal stress, Pa
  double tau = 0.0;    // shear stress, Pa
};

// The mean of several points (the pre-shears of one locus give its consolidation); zero for none.
inline StressPoint meanOf(const std::vector<StressPoint>& points) {
  StressPoint m;
  if (points.empty()) return m;
  for (const StressPoint& p : points) {
    m.sigma += p.sigma;
    m.tau += p.tau;
  }
  m.sigma /= static_cast<double>(points.size());
  m.tau /= static_cast<double>(points.size());
  return m;
}

struct ShearToFailure {
  double sigma = 0.0;      // normal stress during the shear, Pa
  double tauPeak = 0.0;    // incipient flow: the peak shear stress, Pa
  double tauSteady = 0.0;  // the mean over the final stretch after the peak, Pa; a steady value only with hasSteady
  bool hasSteady = false;  // only where τ levels off after the peak (steadyCheck reached)
  double timePeak = 0.0;   // s since the start of the series (0 when unknown)
  double timeSteady = 0.0; // s, middle of the window the steady value is the mean of
  StressPoint preshear;    // the pre-shear that consolidated the sample for this point
  SteadyStateCheck steadyCheck;  // the stretch after the peak (not tested for typed points)
};

struct ShearPoints {
  StressPoint preshear;                  // the locus's consolidation (consolidationPoint below)
  std::vector<StressPoint> preshears;    // every pre-shear's steady point, in order
  std::vector<double> preshearTimes;     // s, the time of each pre-shear's steady point (0 when unknown)
  std::vector<SteadyStateCheck> preshearChecks;  // per pre-shear: did τ reach steady state (tested = false for typed points)
  std::vector<ShearToFailure> points;    // shears to failure, in order

  // Pre-shears that were tested and did not reach steady state.
  std::size_t unsteadyPreshears() const {
    std::size_t n = 0;
    for (const auto& c : preshearChecks) n += c.tested && !c.reached ? 1 : 0;
    return n;
  }
};

// The consolidation of a locus: the mean of its pre-shears that reached steady state; of all
// of them when none was tested or none reached it (the locus is then flagged, not dropped).
inline StressPoint consolidationPoint(const ShearPoints& p) {
  std::vector<StressPoint> steady;
  for (std::size_t i = 0; i < p.preshears.size(); ++i)
    if (i >= p.preshearChecks.size() || !p.preshearChecks[i].tested || p.preshearChecks[i].reached)
      steady.push_back(p.preshears[i]);
  return meanOf(steady.empty() ? p.preshears : steady);
}

}  // namespace powdertwin::shear
