// SPDX-License-Identifier: Apache-2.0
#pragma once
// What calibration and diagnosis compare of a drum recording, per condition: the time-averaged
// centroid per axis (in drum radii, so it does not depend on the camera), the dynamic and
// flowing angles, the fill (bed area: expansion or compaction), the surface S-shape and the
// avalanche rate — each with the uncertainty of its time average estimated from the recording
// itself (block averages of the per-frame values, so the frames' correlation is accounted for).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/drum/DrumAnalysis.h"

namespace powdertwin::calibration {

struct Measured {
  double value = 0.0;
  double noise = 0.0;  // standard error of the time average
};

struct DrumFeatures {
  Measured centroidX, centroidY;  // drum radii, x right, y down (image axes)
  Measured angleDeg, flowingAngleDeg;
  Measured fill;
  Measured sShape;
  double avalancheRateHz = 0.0;
  long frames = 0;
};

// Noise floors: below these, a time average is not more certain than the analysis itself.
inline constexpr double kCentroidNoiseFloor = 0.002;  // R
inline constexpr double kAngleNoiseFloor = 0.2;       // deg
inline constexpr double kFillNoiseFloor = 0.002;

DrumFeatures drumFeatures(const drum::DrumAnalysis& a);

// Standard error of the mean of a correlated series: the scatter of `blocks` block means over
// sqrt(blocks) (NaN entries skipped); 0 for fewer than two usable blocks.
double blockStandardError(const std::vector<double>& series, int blocks = 5);

nlohmann::json toJson(const DrumFeatures& f);

}  // namespace powdertwin::calibration
