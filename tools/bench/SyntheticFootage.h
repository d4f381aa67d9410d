// SPDX-License-Identifier: Apache-2.0
#pragma once
// Footage of a drum for the benchmarks: a bed of 2 mm spheres below a surface whose angle swings
// a little from frame to frame, seen by the virtual camera with a lab's gradient, noise and blur.
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumCamera.h"

namespace powdertwin::benchfootage {

inline std::vector<drum::DrumParticle> bed(double surfaceDeg) {
  std::vector<drum::DrumParticle> p;
  const double R = 0.027, d = 0.002, t = surfaceDeg * M_PI / 180;
  for (double y = 0.001; y < 0.012; y += d)
    for (double z = -R; z <= R; z += d * 0.87)
      for (double x = -R; x <= R; x += d) {
        const double xs = x + (std::lround(z / (d * 0.87)) % 2 ? d / 2 : 0);
        if (std::hypot(xs, z) > R - d / 2) continue;
        if (-xs * std::sin(t) - z * std::cos(t) < 0) continue;  // above the surface
        p.push_back({xs, y, z, d / 2});
      }
  return p;
}

inline drum::DrumCamera camera(cv::Size size) {
  drum::DrumCamera cam;
  cam.image = size;
  cam.centrePx = {(size.width - 1) / 2.0, (size.height - 1) / 2.0};
  cam.drumRadiusPx = 0.42 * std::min(size.width, size.height);
  cam.rimWidthPx = 0.03 * std::min(size.width, size.height);
  cam.gradient = 0.3;
  cam.noiseSigma = 4;
  cam.blurSigmaPx = 0.8;
  cam.colour = true;
  return cam;
}

// Frame i (BGR): the surface at 32 +- 3 degrees.
inline cv::Mat frame(const drum::DrumCamera& cam, int i) {
  return drum::renderDrumFrame(bed(32 + 3 * std::sin(i * 0.7)), cam, i);
}

}  // namespace powdertwin::benchfootage
