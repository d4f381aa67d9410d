// The drum search on frames of the virtual camera whose empty drum is barely lighter or darker
// than the drum wall (a light bed on a dark drum, or a dim back light): the wall's outer edge is
// then the strongest circular edge, and the inner circle must still be found.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/drum/DrumGeometry.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

// A hexagonal layer of 2 mm spheres filling the drum below a surface tilted by angleDeg (rising
// to the left in the image), the bed covering about `fill` of the disc.
std::vector<DrumParticle> tiltedBed(double fill, double angleDeg, double R = 0.027, double d = 0.002) {
  const double a = angleDeg * M_PI / 180, nx = std::sin(a), nz = std::cos(a);  // up, out of the bed
  const double h = -drumtest::surfaceOffset(R, fill);  // bed: x nx + z nz <= h
  std::vector<DrumParticle> p;
  const double dz = d * std::sqrt(3.0) / 2;
  int row = 0;
  for (double z = -R + d / 2; z <= R; z += dz, ++row)
    for (double x = -R + (row % 2 ? d : d / 2); x <= R; x += d)
      if (std::hypot(x, z) <= R - d / 2 && x * nx + z * nz <= h - d / 2) p.push_back({x, 0.006, z, d / 2});
  return p;
}

struct Levels {
  double empty, powder, wall, outside;
};

}  // namespace

TEST(DrumRimContrast, InnerCircleFoundWhenTheWallsOuterEdgeIsStronger) {
  // empty vs wall differ by 20 gray levels, wall vs surroundings by 50.
  const Levels looks[] = {
      {60, 200, 80, 30},   // light bed on a dark drum: rim edge rises outward, outer edge falls
      {100, 30, 80, 30},   // dark bed, dim back light: both edges fall, the outer one more
      {60, 200, 80, 160},  // light bed, bright surroundings: both edges rise, the outer one more
  };
  int frame = 0, misses = 0;
  for (const Levels& lv : looks)
    for (double fill : {0.3, 0.5, 0.7})
      for (double angle : {0.0, 40.0}) {
        DrumCamera cam;
        cam.centrePx = {196.3 + 2 * (frame % 3), 203.8 - frame % 4};
        cam.drumRadiusPx = 158.0 + 3 * (frame % 5);
        cam.emptyLevel = lv.empty;
        cam.powderLevel = lv.powder;
        cam.wallLevel = lv.wall;
        cam.outsideLevel = lv.outside;
        cam.gradient = 0.3;
        cam.noiseSigma = 4;
        cam.blurSigmaPx = 0.8;
        cam.seed = 11;
        const DrumGeometry d = findDrum(renderDrumFrame(tiltedBed(fill, angle), cam, frame));
        const bool ok = std::abs(d.cx - cam.centrePx.x) < 1.0 && std::abs(d.cy - cam.centrePx.y) < 1.0 &&
                        std::abs(d.r - cam.drumRadiusPx) < 1.0;
        misses += ok ? 0 : 1;
        EXPECT_TRUE(ok) << "levels " << lv.empty << "/" << lv.powder << "/" << lv.wall << "/" << lv.outside
                        << " fill " << fill << " angle " << angle << ": found (" << d.cx << ", " << d.cy << ") r "
                        << d.r << ", drawn (" << cam.centrePx.x << ", " << cam.centrePx.y << ") r "
                        << cam.drumRadiusPx;
        ++frame;
      }
  EXPECT_EQ(misses, 0) << "of " << frame << " frames";
}

// A drum in a light mount ring (rings within rings: mount, dark rim, bright interior) whose bed
// climbs into the upper arc and touches the rim there (rolling resistance at speed): the Hough
// circle locks onto the mount, and the inner circle must still be the drum's, not the rim's outer
// edge (which would add the rim to the bed and steepen the angle).
TEST(DrumRimContrast, InnerCircleFoundInAMountRingWhenTheBedTouchesTheUpperArc) {
  const double cx = 231.0, cy = 214.5, r = 176.0, rim = 11.0, mount = 20.0;
  cv::Mat f(448, 448, CV_8U, cv::Scalar(34));
  cv::circle(f, cv::Point2d(cx, cy), static_cast<int>(r + rim + mount), cv::Scalar(150), cv::FILLED, cv::LINE_AA);
  cv::circle(f, cv::Point2d(cx, cy), static_cast<int>(r + rim), cv::Scalar(57), cv::FILLED, cv::LINE_AA);
  cv::circle(f, cv::Point2d(cx, cy), static_cast<int>(r), cv::Scalar(200), cv::FILLED, cv::LINE_AA);
  const double slope = std::tan(55.0 * M_PI / 180.0);
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) {
      const double dx = x - cx, dy = y - cy;
      if (std::hypot(dx, dy) < r && dy > dx * slope - 0.45 * r) f.at<std::uint8_t>(y, x) = 60;
    }
  cv::GaussianBlur(f, f, cv::Size(0, 0), 1.0);
  const DrumGeometry d = findDrum(f, "mount");
  EXPECT_NEAR(d.cx, cx, 1.5);
  EXPECT_NEAR(d.cy, cy, 1.5);
  EXPECT_NEAR(d.r, r, 1.5) << "the circle found is the rim's outer edge or the mount's";
}
