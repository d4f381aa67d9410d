// SPDX-License-Identifier: Apache-2.0
// The virtual camera's projection and that its frames go through the same analysis.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"

using namespace powdertwin::drum;

namespace {

// A dense hexagonal layer of 2 mm spheres filling the drum below z = zTop (every layer the same
// in y), so the projected bed is a known circular segment.
std::vector<DrumParticle> bedBelow(double zTop, double R = 0.027, double d = 0.002) {
  std::vector<DrumParticle> p;
  const double dz = d * std::sqrt(3.0) / 2;
  int row = 0;
  for (double z = -R + d / 2; z <= zTop - d / 2 + 1e-12; z += dz, ++row)
    for (double x = -R + (row % 2 ? d : d / 2); x <= R; x += d)
      if (std::hypot(x, z) <= R - d / 2) p.push_back({x, 0.006, z, d / 2});
  return p;
}

}  // namespace

TEST(DrumCamera, ProjectsAlongPlusYWithZUp) {
  DrumCamera cam;
  // One particle at x = +10 mm, z = -10 mm must appear right of and below the centre.
  const cv::Mat f = renderDrumFrame({{0.010, 0.004, -0.010, 0.001}}, cam);
  cv::Mat dark;
  cv::compare(f, 130, dark, cv::CMP_LT);
  cv::Mat inside = cv::Mat::zeros(f.size(), CV_8U);
  cv::circle(inside, cv::Point(200, 200), 165, 255, cv::FILLED);
  dark &= inside;
  const cv::Moments m = cv::moments(dark, true);
  const double s = cam.pxPerMetre();
  EXPECT_NEAR(m.m10 / m.m00, cam.centrePx.x + 0.010 * s, 0.3);
  EXPECT_NEAR(m.m01 / m.m00, cam.centrePx.y + 0.010 * s, 0.3);
  EXPECT_NEAR(m.m00, M_PI * std::pow(0.001 * s, 2), 0.1 * M_PI * std::pow(0.001 * s, 2));
}

TEST(DrumCamera, RenderedBedIsMeasuredByTheSameAnalysis) {
  DrumCamera cam;
  cam.gradient = 0.3;
  cam.noiseSigma = 5;
  cam.blurSigmaPx = 0.9;
  cam.colour = true;
  const auto particles = bedBelow(0.0);
  const cv::Mat frame = renderDrumFrame(particles, cam);
  ASSERT_EQ(frame.type(), CV_8UC3);
  const DrumAnalysis a = analyzeFrames({frame}, 0.0, {});
  EXPECT_NEAR(a.drum.cx, cam.centrePx.x, 1.0);
  EXPECT_NEAR(a.drum.cy, cam.centrePx.y, 1.0);
  EXPECT_NEAR(a.drum.r, cam.drumRadiusPx, 1.0);
  // Flat bed up to the centre line (top row of spheres ends just below z = 0).
  EXPECT_NEAR(a.angleDeg, 0.0, 1.0);
  EXPECT_NEAR(a.centroidPx.x, cam.centrePx.x, 1.0);
  EXPECT_GT(a.centroidPx.y, cam.centrePx.y + 0.35 * cam.drumRadiusPx);
  // Less than half: the hexagonal rows leave gaps along the rim and the top row ends below z = 0.
  EXPECT_GT(a.fillFraction, 0.40);
  EXPECT_LT(a.fillFraction, 0.50);
}

TEST(DrumCamera, SameSeedSameNoise) {
  DrumCamera cam;
  cam.noiseSigma = 4;
  const auto p = bedBelow(-0.005);
  const cv::Mat a = renderDrumFrame(p, cam, 3), b = renderDrumFrame(p, cam, 3), c = renderDrumFrame(p, cam, 4);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}
