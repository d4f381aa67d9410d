// SPDX-License-Identifier: Apache-2.0
#pragma once
// A virtual ring shear test with a known answer: a yield locus built from its steady-state
// Mohr circle (closed forms), and the time series an RST-01 would record for it (pre-shear to
// steady state, shears to failure with peak and steady value, re-pre-shear, sensor noise with
// a seed). The data recipe, the tests and the benchmark all build their exports from this.
#include <cstdint>
#include <vector>

#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

// The construction and everything the evaluation must return for it (SI units, radians).
struct LocusTruth {
  double sigmaPre = 0, tauPre = 0;      // pre-shear point, on the steady-state circle
  double phiLin = 0, slope = 0, cohesion = 0, tensileStrength = 0;
  double center = 0, radius = 0;        // steady-state circle
  double sigma1 = 0, sigma2 = 0, sigmaC = 0, ffc = 0, phiE = 0;
  double steadyRatio = 0.9;             // τ_steady / τ_peak of the shear points
  std::vector<double> shearFractions{0.2, 0.4, 0.6, 0.8};  // σ_sh / σ_pre

  double tauPeakAt(double sigma) const { return cohesion + slope * sigma; }
};

// Builds the locus for a pre-shear normal stress, a linearised friction angle and a target
// ffc. The pre-shear point sits on the steady-state circle at `preshearAngleDeg` from the
// σ-axis seen from the centre (90° = the circle's top; it must lie right of the tangent,
// i.e. below 90° + φlin). With sinφe = s: ffc = (1+s)(1−sinφ) / (2(s − sinφ)) is solved for s.
LocusTruth locusFromFlowability(double preshearStress, double phiLinDeg, double ffc, double steadyRatio = 0.9,
                                double preshearAngleDeg = 90.0);

struct SynthesisOptions {
  double sampleInterval = 1.0;     // s
  double tauNoise = 3.0;           // Pa, standard deviation of the shear-stress sensor
  double sigmaNoise = 2.0;         // Pa
  double firstPreshear = 90.0;     // s
  double preshear = 45.0;          // s, each re-pre-shear
  double shear = 30.0;             // s, each shear to failure
  double peakTime = 8.0;           // s from the start of a shear to its peak
  double preshearRise = 4.0;       // s, time constant of a pre-shear's approach to steady flow
  double unload = 4.0;             // s, shear stress back to zero
  double ramp = 2.0;               // s, normal load change
  double lidHeight = 0.012;        // m, at the start
  bool labelPhases = false;        // fill ShearSeries::phase
  bool finalPreshear = false;      // end every locus with a pre-shear

  // What a DEM twin of the cell adds (all off by default, and then the series is exactly the
  // one above, so the bundled data regenerate unchanged). Set sampleInterval to the twin's
  // output interval (e.g. 0.01 s) as well.
  double tauScatter = 0.0;          // relative sd of τ about its course (force-chain noise), e.g. 0.04
  double sigmaScatter = 0.0;        // relative sd of σ about its set value
  double scatterCorrelation = 0.0;  // s, correlation time of both scatters (0: independent samples)
  double normalOvershoot = 0.0;     // σ rises by this fraction as each shear starts (dilation against the servo)
  double overshootTime = 1.0;       // s, when that overshoot peaks; it decays on the same time scale
  double unloadCreep = 0.0;         // Pa, τ creeps back towards this while the load is lowered after a reversal
  double creepTime = 0.7;           // s, time constant of that creep
  double preshearOvershoot = 0.0;   // τ of each pre-shear peaks this fraction above τpre before steady flow
  double preshearPeakTime = 5.0;    // s, when that peak is reached; it decays on the same time scale

  // The steps of a tester's protocol as a DEM cell runs them (all off by default).
  double reliefSag = 0.0;           // σ sags by this fraction while τ is relieved (the drive reversing)
  double reloadCreep = 0.0;         // Pa, τ creeps towards this while the load is raised again; the pre-shear starts there
  double unloadOverlap = 0.0;       // s, the load starts falling this long before τ is relieved (a fast unload)
  double durationJitter = 0.0;      // relative sd of every phase's and step's duration (drawn from the seed)
};

// One series holding the loci one after another (a flow-function run when several). The
// twin's scatter draws from its own stream of `seed`, so the sensor noise stays the same with
// and without it.
ShearSeries synthesizeShearTest(const std::vector<LocusTruth>& loci, const SynthesisOptions& options, std::uint64_t seed);

}  // namespace powdertwin::shear
