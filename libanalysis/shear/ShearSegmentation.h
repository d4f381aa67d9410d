// SPDX-License-Identifier: Apache-2.0
#pragma once
// Segmentation: finds in a ShearSeries each pre-shear (steady-state flow at the consolidation
// stress) and each shear to failure (a lower normal stress, a peak = incipient flow, then a
// steady value), and groups them into one ShearPoints per yield locus. Several loci in one
// series (pre-shear levels changing) and series with or without phase labels are handled.
// Every threshold is a duration in seconds or a fraction, never a sample count, so an
// instrument's 1 Hz export and a DEM twin's 100 Hz series are cut alike; the normal-stress
// levels are found on a running median, so scatter, the overshoot of σ as a shear starts and
// the load ramps neither split nor hide a phase.
#include <stdexcept>
#include <vector>

#include "libanalysis/shear/ShearPoints.h"
#include "libanalysis/shear/ShearSeries.h"

namespace powdertwin::shear {

struct SegmentationOptions {
  // Normal stress levels closer than this fraction are one level (the instrument holds σ to
  // well under 1 %; the protocol steps are ≥ 10 %).
  double levelTolerance = 0.04;
  // Shortest stretch at one normal stress that counts as a phase (s); shorter ones are load
  // ramps, overshoots or spikes.
  double minPlateauDuration = 4.0;
  // σ is smoothed by a running median over this window (s) before its levels are found. A
  // median keeps the steps and ramps of the load and removes what is shorter than half the
  // window: spikes, scatter and the overshoot of σ as a shear starts (a DEM twin's lasts ~2 s).
  double smoothingWindow = 6.0;
  // τ is averaged over this window (s) before its peak is taken (a single sample at 1 Hz:
  // the recorded maximum, as the instrument software reports it).
  double peakWindow = 1.0;
  // The steady value is the mean over this final fraction of a phase's steady part.
  double steadyFraction = 0.25;
  // Steady state: the drift of τ over that final part within max(4 standard errors, this
  // fraction of τ) (see SteadyStateCheck.h).
  double steadyTolerance = 0.01;
  // A steady value after a peak needs at least this long after the peak (s).
  double minSteadyDuration = 2.0;
  // The durations above are an instrument's, whose phases last about a minute. A DEM twin runs
  // the same protocol a hundred times faster; every duration is multiplied by this factor.
  // 0 (the default): taken from the series, segmentationTimeScale().
  double timeScale = 0.0;
};

// The factor for a series' durations: 1 for an instrument's (phases of ten seconds or more); for
// faster series the median length of its labelled phases (without labels a tenth of its length)
// over an instrument's kInstrumentPhaseSeconds, never so small that the shortest window holds
// fewer than three samples.
inline constexpr double kInstrumentPhaseSeconds = 40.0;
double segmentationTimeScale(const ShearSeries& series);

// The standard deviation of a signal's white noise, from its second differences (robust: a
// median, so slow trends, steps and a few jumps do not count).
double whiteNoiseLevel(const std::vector<double>& samples);

// One phase of a test in which the sample is sheared: the samples from the first to the last with
// τ at least half the phase's maximum (the unloaded start and the unloading left out).
struct PhaseSpan {
  ShearPhase phase = ShearPhase::Unknown;  // PreShear or ShearToFailure
  std::size_t begin = 0, end = 0;          // samples [begin, end)
  std::size_t peak = 0;                    // shears: the peak of τ averaged over the peak window; pre-shears: begin
  double sigma = 0.0;                      // Pa, the phase's normal-stress level
  // The phase with its share of the load changes around it (each split where σ passes halfway
  // between the two levels, or where the labels change): [phaseBegin, phaseEnd) ⊇ [begin, end).
  std::size_t phaseBegin = 0, phaseEnd = 0;
};

// The sheared phases of a series in order, as segmentShearSeries finds them (same options, same
// errors for a series too short to hold a test).
std::vector<PhaseSpan> shearPhaseSpans(const ShearSeries& series, const SegmentationOptions& options = {});

// Throws std::invalid_argument with what is missing (too few samples, no pre-shear, no
// shear points, a locus with fewer than two shear points).
std::vector<ShearPoints> segmentShearSeries(const ShearSeries& series, const SegmentationOptions& options = {});

}  // namespace powdertwin::shear
