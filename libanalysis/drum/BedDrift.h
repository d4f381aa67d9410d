// SPDX-License-Identifier: Apache-2.0
#pragma once
// Is a recorded bed steady? The change of the bed's centroid and dynamic angle over the
// recording, from a straight line fitted to the per-frame values against time: a bed still
// settling into its rotation (a spin-up too short for the speed) drifts; a steady one only
// scatters about its mean.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/drum/DrumAnalysis.h"

namespace powdertwin::drum {

struct BedDrift {
  double seconds = 0.0;          // time spanned by the frames fitted
  long frames = 0;               // frames with a bed (centroid) / a surface (angle)
  double centroidXR = 0.0, centroidYR = 0.0;  // change over the recording, drum radii (image axes)
  double angleDeg = 0.0;                      // change over the recording
  double centroidXSe = 0.0, centroidYSe = 0.0, angleSe = 0.0;  // standard errors of those changes
  bool steady = true;
  std::vector<std::string> warnings;
};

// A change counts as drift when it exceeds both its floor (0.005 R, 0.5 deg: the scatter of a
// steady bed's avalanches) and three standard errors. Fewer than four frames: steady, no verdict.
BedDrift bedDrift(const DrumAnalysis& analysis);

nlohmann::json toJson(const BedDrift& d);

}  // namespace powdertwin::drum
