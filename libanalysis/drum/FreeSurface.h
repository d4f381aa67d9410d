// SPDX-License-Identifier: Apache-2.0
#pragma once
// The bed's free surface: per image column where the bed's local packing density, seen in a
// square window about a particle diameter or two across, first reaches one half from above
// (the 0.5 iso-density line of the bed's largest connected region), and the angles and shape
// terms derived from it. On a straight edge the line is the edge itself (the window is
// point-symmetric), to a fraction of a pixel; a bumpy surface of grains gives its mean level, and
// a lone grain touching the bed raises it by a fraction of the grain's height. Grains in flight,
// a different few in every frame, are left out by the time-averaged surface (meanSurfaceShape).
//
// Angle convention: degrees from the horizontal, positive when the surface rises to the LEFT of
// the image (the bed climbing on the left, i.e. a drum turning clockwise as seen by the camera).
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/BedMask.h"
#include "libanalysis/drum/BedOccupancy.h"

namespace powdertwin::drum {

struct SurfaceProfile {
  // Full-image pixels: column centre x and the surface's y in that column (for a bed of whole
  // pixels the boundary between bed and empty rows, so a half-filled drum gives y = cy exactly).
  std::vector<double> x;
  std::vector<double> y;
};

// Half-width of the density window, in drum radii (0.06 R: 1.6 mm in the 27 mm drum, a window
// of about 1.6 particle diameters of the coarse-grained 2 mm spheres).
inline constexpr double kSurfaceWindowR = 0.06;

// The 0.5 iso-density line. Columns where it lies on the drum rim are left out (no free surface
// there: the bed reaches the wall), as are columns without bed.
SurfaceProfile freeSurfaceProfile(const cv::Mat& workMask, const BedModel& model, double windowR = kSurfaceWindowR);
// The same from the packed mask.
SurfaceProfile freeSurfaceProfile(const BitMask& workMask, const BedModel& model, double windowR = kSurfaceWindowR);
// Per column the top edge of the largest region's topmost pixel (what an eye reads off one
// frame; every grain in flight that touches the bed counts). Same columns left out.
SurfaceProfile topmostSurfaceProfile(const BitMask& workMask, const BedModel& model);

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

// The time-averaged surface: that of the pixels that were bed in at least half of the frames the
// occupancy counted (grains that cross a pixel now and then, a spray, do not make it bed).
SurfaceShape meanSurfaceShape(const BedOccupancy& occupancy, const BedModel& model, const SurfaceWindows& windows = {});

// Angle of the least-squares line through the profile points with |x - cx| <= halfWidth; NaN
// when fewer than 3 columns qualify.
double profileAngleDeg(const SurfaceProfile& profile, double cx, double halfWidth);

}  // namespace powdertwin::drum
