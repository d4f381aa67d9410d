// SPDX-License-Identifier: Apache-2.0
#pragma once
// The bed's free surface: per image column the topmost pixel of the bed's largest connected
// region, and the angles and shape terms derived from it.
//
// Angle convention: degrees from the horizontal, positive when the surface rises to the LEFT of
// the image (the bed climbing on the left, i.e. a drum turning clockwise as seen by the camera).
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/BedMask.h"

namespace powdertwin::drum {

struct SurfaceProfile {
  // Full-image pixels: column centre x and the top edge y of the bed in that column (the
  // upper boundary of its topmost pixel, so a half-filled drum gives y = cy exactly).
  std::vector<double> x;
  std::vector<double> y;
};

// Columns whose topmost bed pixel touches the drum rim are left out (no free surface there).
SurfaceProfile freeSurfaceProfile(const cv::Mat& workMask, const BedModel& model);
// The same from the packed mask.
SurfaceProfile freeSurfaceProfile(const BitMask& workMask, const BedModel& model);

struct SurfaceShape {
  bool valid = false;
  double angleDeg = 0.0;         // least-squares line over the angle window
  double flowingAngleDeg = 0.0;  // least-squares line over the central chord
  // Cubic h(u) = c0 + c1 u + c2 u² + c3 u³ fitted over the shape window, h and u in drum radii
  // (u = (x - cx)/R to the right, h = (cy - y)/R up). c2 > 0: concave (dished) surface;
  // c3 != 0: the S-shape of a cascading bed.
  double curvature = 0.0;        // c2
  double sShape = 0.0;           // c3
  double maxDeviationR = 0.0;    // largest distance of the profile from the window's line, in R
  int columns = 0;               // profile columns inside the angle window
};

struct SurfaceWindows {
  double angleWindow = 0.5;     // fraction of the diameter, centred on the drum axis
  double flowingChord = 0.2;    // fraction of the diameter (D/5, as GranuDrum)
  double shapeWindow = 0.8;     // fraction of the diameter for the cubic
};

SurfaceShape surfaceShape(const SurfaceProfile& profile, const DrumGeometry& drum, const SurfaceWindows& windows = {});

// Angle of the least-squares line through the profile points with |x - cx| <= halfWidth; NaN
// when fewer than 3 columns qualify.
double profileAngleDeg(const SurfaceProfile& profile, double cx, double halfWidth);

}  // namespace powdertwin::drum
