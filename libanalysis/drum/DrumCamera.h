// SPDX-License-Identifier: Apache-2.0
#pragma once
// The virtual lab camera: renders particle positions into a frame exactly as the camera in the
// lab sees the drum's transparent end, so that footage of a DEM run and footage of the real
// drum go through the same analysis.
//
// World frame (as in the DEM drum scene): drum axis along y, centre line x = z = 0, gravity -z.
// The camera looks along +y from y < 0 (orthographic): image x = cx + x·s, image y = cy − z·s,
// s = drumRadiusPx / drumRadiusM. A drum turning with ω > 0 about +y then turns clockwise in the
// image and the bed climbs on the left.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumGeometry.h"

namespace powdertwin::drum {

struct DrumParticle {
  double x = 0, y = 0, z = 0;  // centre, m
  double radius = 0;           // m
};

struct DrumCamera {
  cv::Size image{400, 400};
  cv::Point2d centrePx{199.5, 199.5};
  double drumRadiusM = 0.027;
  double drumRadiusPx = 170.0;
  double rimWidthPx = 14.0;     // the drum wall seen edge-on around the inner circle
  // Gray levels before illumination: empty drum (back light through the end walls), powder,
  // drum wall, surroundings.
  double emptyLevel = 215, powderLevel = 50, wallLevel = 95, outsideLevel = 30;
  // Lab imperfections (all 0 = ideal camera).
  double gradient = 0.0;            // illumination change across the drum diameter, fraction
  double gradientDirectionDeg = 35; // direction of increasing light, image axes
  double noiseSigma = 0.0;          // sensor noise, gray levels
  double blurSigmaPx = 0.0;         // optics / motion blur
  bool colour = false;              // BGR with a slight warm tint instead of gray
  std::uint64_t seed = 1;           // noise seed (frame index is mixed in)

  double pxPerMetre() const { return drumRadiusPx / drumRadiusM; }
  DrumGeometry drum() const { return {centrePx.x, centrePx.y, drumRadiusPx}; }
};

// One frame (CV_8UC1, or CV_8UC3 when camera.colour) of the particles at one instant.
cv::Mat renderDrumFrame(const std::vector<DrumParticle>& particles, const DrumCamera& camera, long frameIndex = 0);

}  // namespace powdertwin::drum
