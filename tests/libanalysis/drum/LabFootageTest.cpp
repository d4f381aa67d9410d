// SPDX-License-Identifier: Apache-2.0
// The drum analysis on what a lab camera adds to a bed of known shape: radial vignetting, a
// light mount ring around a dark rim with the bed up to the top, specular highlights on a dark bed, colour footage with a coloured powder, a bad first frame and
// an exposure that drifts while recording. Every case is checked against the closed-form
// centroid, area and angle of SyntheticDrum.h.
#include <gtest/gtest.h>

#include "libanalysis/drum/DrumAnalysis.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

drumtest::Bed offCentreBed(double angle = 33) {
  drumtest::Bed bed;
  bed.cx = 207.4;
  bed.cy = 191.6;
  bed.r = 163.0;
  bed.angleDeg = angle;
  return bed;
}

void expectBed(const DrumAnalysis& a, const drumtest::Bed& bed, double tolerancePx = 1.0) {
  const cv::Point2d truth = drumtest::trueCentroid(bed);
  EXPECT_NEAR(a.drum.cx, bed.cx, 1.0);
  EXPECT_NEAR(a.drum.cy, bed.cy, 1.0);
  EXPECT_NEAR(a.drum.r, bed.r, 1.0);
  EXPECT_NEAR(a.centroidPx.x, truth.x, tolerancePx);
  EXPECT_NEAR(a.centroidPx.y, truth.y, tolerancePx);
  EXPECT_NEAR(a.fillFraction, bed.fill, 0.01);
  EXPECT_NEAR(a.angleDeg, bed.angleDeg, 1.0);
}

}  // namespace

TEST(LabFootage, RadialVignettingIsNoPlane) {
  // The light falls to 45 % at the rim: the empty drum's rim is darker than the bed's centre.
  for (const double v : {0.35, 0.55}) {
    SCOPED_TRACE(::testing::Message() << "vignetting " << v);
    drumtest::Look look;
    look.vignetting = v;
    look.noise = 4;
    look.blur = 1.0;
    const drumtest::Bed bed = offCentreBed();
    expectBed(analyzeFrames({drumtest::drawFrame(bed, look)}, 0.0), bed);
  }
}

TEST(LabFootage, ALightMountRingAroundTheRimWithTheBedNearTheTop) {
  // The drum off the image centre, a dark rim in a light mount ring; the bed fills 80 % (its
  // surface near the upper arc) and 50 %.
  for (const double fill : {0.5, 0.8}) {
    SCOPED_TRACE(::testing::Message() << "fill " << fill);
    drumtest::Look look;
    look.mount = 185;
    look.wall = 55;
    look.noise = 4;
    look.blur = 1.0;
    drumtest::Bed bed = offCentreBed(fill > 0.7 ? 20 : 33);
    bed.fill = fill;
    bed.cx = 214.0;  // room for the ring in the 400 px frame
    bed.cy = 200.5;
    bed.r = 150.0;
    expectBed(analyzeFrames({drumtest::drawFrame(bed, look)}, 0.0), bed);
  }
}

TEST(LabFootage, SpecularHighlightsOnADarkBedAreNotHoles) {
  drumtest::Look look;
  look.highlights = 60;
  look.highlightRadius = 1.6;
  look.noise = 4;
  const drumtest::Bed bed = offCentreBed(38);
  expectBed(analyzeFrames({drumtest::drawFrame(bed, look)}, 0.0), bed);
}

TEST(LabFootage, ColourFootageOfAColouredPowder) {
  drumtest::Look look;
  look.noise = 5;
  look.blur = 0.8;
  const drumtest::Bed bed = offCentreBed(30);
  // An orange powder on a cream background, and a yellow one on white (little luminance contrast).
  for (const auto& [powder, empty] : {std::pair{cv::Vec3d(40, 110, 210), cv::Vec3d(205, 225, 235)},
                                      std::pair{cv::Vec3d(40, 215, 230), cv::Vec3d(238, 242, 242)}}) {
    SCOPED_TRACE(::testing::Message() << "powder " << powder << " on " << empty);
    const cv::Mat frame = drumtest::drawColourFrame(bed, look, powder, empty);
    ASSERT_EQ(frame.type(), CV_8UC3);
    expectBed(analyzeFrames({frame}, 0.0), bed);
  }
}

TEST(LabFootage, ABadFirstFrameDoesNotSpoilTheRun) {
  const drumtest::Bed bed = offCentreBed();
  drumtest::Look look;
  look.noise = 4;
  for (const int level : {250, 5}) {  // a flash, a dropped (black) frame
    SCOPED_TRACE(::testing::Message() << "first frame all " << level);
    std::vector<cv::Mat> frames{cv::Mat(400, 400, CV_8U, cv::Scalar(level))};
    for (int i = 0; i < 6; ++i) {
      look.seed = 11 + i;
      frames.push_back(drumtest::drawFrame(bed, look));
    }
    const DrumAnalysis a = analyzeFrames(frames, 25.0);
    EXPECT_EQ(a.frames, 7);
    EXPECT_EQ(a.bedFrames, 6) << "the bad frame has no bed; the others do";
    expectBed(a, bed);
  }
}

TEST(LabFootage, ExposureDriftingWhileRecording) {
  // An auto-exposure that darkens the picture by 40 % over the run.
  const drumtest::Bed bed = offCentreBed();
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 9; ++i) {
    drumtest::Look look;
    look.noise = 4;
    look.seed = 21 + i;
    look.gain = 1.0 - 0.05 * i;
    frames.push_back(drumtest::drawFrame(bed, look));
  }
  const DrumAnalysis a = analyzeFrames(frames, 25.0);
  expectBed(a, bed);
  for (const auto& f : a.perFrame) {
    ASSERT_TRUE(f.moments.valid()) << "frame " << f.index;
    EXPECT_NEAR(f.moments.fillFraction, bed.fill, 0.01) << "frame " << f.index;
  }
}
