// SPDX-License-Identifier: Apache-2.0
#pragma once
// How well a simulated shear test follows a measured one over its whole course, as the R² of
// the paper's Table 4: every measured sample against the simulated value at the same moment of
// the protocol. An instrument's phases last a minute and a twin's a second, so "the same moment"
// is found phase by phase: the k-th sheared phase of each is paired (pre-shear with pre-shear,
// shear with shear), and time within a phase is mapped linearly between the phases' starts and
// ends, and for a shear to failure also through its peak, so that a peak is compared with a peak.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/shear/ShearSegmentation.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

struct PhaseAgreement {
  ShearPhase phase = ShearPhase::Unknown;
  double sigmaMeasured = 0.0, sigmaSimulated = 0.0;  // Pa, the phases' normal-stress levels
  double tauMeasured = 0.0, tauSimulated = 0.0;      // Pa, mean τ over the compared samples
  double rmsDifference = 0.0;                        // Pa
  std::size_t samples = 0;                           // measured samples compared
  std::size_t first = 0;                             // index of its first sample in the comparison's samples
};

struct ShearCurveComparison {
  // 1 − Σ(τm − τs)² / Σ(τm − mean τm)² over every compared sample of every paired phase (NaN when
  // nothing could be compared or the measured τ does not vary).
  double r2 = 0.0;
  double rmsDifference = 0.0;  // Pa, over the same samples
  std::size_t samples = 0;
  // What noise alone costs: the white noise of the compared measured and simulated τ (Pa, per
  // sample) and the variance and mean square of the measured τ (Pa²). Two series differing only
  // by noise reach R² ≈ 1 − (noise_m² + noise_s²) / variance.
  double tauNoiseMeasured = 0.0, tauNoiseSimulated = 0.0;
  double tauVariance = 0.0, tauMeanSquare = 0.0;
  std::size_t measuredPhases = 0, simulatedPhases = 0;
  std::vector<PhaseAgreement> phases;  // the paired phases, in order
  // The compared samples: the measured time (s) and both τ (Pa), for an overlay.
  std::vector<double> time, tauMeasured, tauSimulated;
  std::vector<std::string> warnings;   // phases left unpaired, loads that differ
};

// Throws std::invalid_argument (from segmentation) when either series is too short to hold a
// test. `measured` and `simulated` are segmented with their own time scales.
ShearCurveComparison compareShearCurves(const ShearSeries& measured, const ShearSeries& simulated,
                                        const SegmentationOptions& options = {});

// The series up to the first pre-shear at another load than its first one (more than 10 % off):
// the first yield locus of a test that holds several, as a twin runs it.
ShearSeries firstLocusSeries(const ShearSeries& series, const SegmentationOptions& options = {});

// r2, rms_difference_pa, samples, measured_phases, simulated_phases, phases (phase, sigma_measured_pa,
// sigma_simulated_pa, tau_measured_pa, tau_simulated_pa, rms_difference_pa, samples), warnings;
// what is not defined is null. The samples themselves are left out.
nlohmann::json toJson(const ShearCurveComparison& comparison);

}  // namespace powdertwin::shear
