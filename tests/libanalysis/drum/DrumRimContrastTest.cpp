// SPDX-License-Identifier: Apache-2.0
// The drum search on frames of the virtual camera whose empty drum is barely lighter or darker
// than the drum wall (a light bed on a dark drum, or a dim back light): the wall's outer edge is
// then the strongest circular edge, and the inner circle must still be found.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/drum/DrumGeometry.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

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
        const DrumGeometry d = findDrum(renderDrumFrame(drumtest::tiltedBed(fill, angle), cam, frame));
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

// Lab footage of a drum in a light mount ring (rings within rings: mount, dark rim, bright
// interior) whose bed climbs into the upper arc and touches the rim there (rolling resistance at
// 98 rpm, data/drum/lab-a_98rpm.mp4, drawn with the drum's inner circle at (231.0, 214.5) px,
// radius 176 px): the Hough circle locks onto the mount, and the circle found must still be the
// drum's, not the rim's outer edge (which would add the rim to the bed and steepen the angle).
TEST(DrumRimContrast, InnerCircleFoundInAMountRingWhenTheBedTouchesTheUpperArc) {
  const std::string video = std::string(POWDERTWIN_SOURCE_DIR) + "/data/drum/lab-a_98rpm.mp4";
  DrumAnalysisOptions options;
  options.maxFrames = 5;
  const DrumAnalysis a = analyzeDrum(video, options);
  EXPECT_NEAR(a.drum.cx, 231.0, 1.0);
  EXPECT_NEAR(a.drum.cy, 214.5, 1.0);
  EXPECT_NEAR(a.drum.r, 176.0, 1.0) << "the circle found is the rim's outer edge or the mount's";
}

// A thin rim (3 to 6 px) darker or lighter than both the drum and its surroundings: its two
// edges are of opposite sign and a few pixels apart, and either may be the stronger. The inner
// one is the drum's wall; the outer one would make every length in drum radii too short by the
// rim's width (2 % for 4 px at 170 px) and add the rim to a light bed.
TEST(DrumRimContrast, InnerCircleFoundInsideAThinRim) {
  const Levels looks[] = {
      {60, 200, 20, 60},    // light bed on a dark drum, a darker rim, surroundings like the drum
      {200, 70, 25, 60},    // dark bed, dark rim, dim surroundings
      {200, 70, 25, 150},   // dark bed, dark rim, a light mount around it
      {60, 200, 130, 60},   // light bed, a light rim on a dark drum
  };
  int frame = 0, misses = 0;
  for (const Levels& lv : looks)
    for (double rim : {3.0, 4.0, 6.0}) {
      DrumCamera cam;
      cam.centrePx = {201.2 + frame % 3, 197.6 + frame % 2};
      cam.drumRadiusPx = 168.0 + frame % 4;
      cam.rimWidthPx = rim;
      cam.emptyLevel = lv.empty;
      cam.powderLevel = lv.powder;
      cam.wallLevel = lv.wall;
      cam.outsideLevel = lv.outside;
      cam.noiseSigma = 4;
      cam.blurSigmaPx = 1.2;
      cam.seed = 5;
      const DrumGeometry d = findDrum(renderDrumFrame(drumtest::tiltedBed(0.55, 38.0), cam, frame));
      const bool ok = std::abs(d.cx - cam.centrePx.x) < 0.5 && std::abs(d.cy - cam.centrePx.y) < 0.5 &&
                      std::abs(d.r - cam.drumRadiusPx) < 0.7;
      misses += ok ? 0 : 1;
      EXPECT_TRUE(ok) << "levels " << lv.empty << "/" << lv.powder << "/" << lv.wall << "/" << lv.outside << " rim "
                      << rim << " px: found (" << d.cx << ", " << d.cy << ") r " << d.r << ", drawn ("
                      << cam.centrePx.x << ", " << cam.centrePx.y << ") r " << cam.drumRadiusPx;
      ++frame;
    }
  EXPECT_EQ(misses, 0) << "of " << frame << " frames";
}
