// SPDX-License-Identifier: Apache-2.0
// Centroid, area, fill and surface angles on synthetic frames with a known bed.
#include <gtest/gtest.h>

#include "libanalysis/drum/DrumAnalysis.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

struct Case {
  double fill, angle;
};

void expectMatches(const drumtest::Bed& bed, const drumtest::Look& look, bool findDrumToo) {
  const cv::Mat frame = drumtest::drawFrame(bed, look);
  DrumAnalysisOptions opt;
  if (!findDrumToo) opt.drum = DrumGeometry{bed.cx, bed.cy, bed.r};
  const DrumAnalysis a = analyzeFrames({frame}, 0.0, opt);
  const cv::Point2d truth = drumtest::trueCentroid(bed);
  SCOPED_TRACE(::testing::Message() << "fill " << bed.fill << " angle " << bed.angleDeg << " noise " << look.noise
                                    << " blur " << look.blur << " jpeg " << look.jpegQuality);
  EXPECT_NEAR(a.centroidPx.x, truth.x, 1.0);
  EXPECT_NEAR(a.centroidPx.y, truth.y, 1.0);
  EXPECT_NEAR(a.angleDeg, bed.angleDeg, 1.0);
  EXPECT_NEAR(a.flowingAngleDeg, bed.angleDeg, 1.5);
  EXPECT_NEAR(a.fillFraction, bed.fill, 0.01);
  EXPECT_NEAR(a.bedAreaPx, drumtest::trueArea(bed), 0.01 * drumtest::trueArea(bed));
  EXPECT_NEAR(a.centroidR.x, (truth.x - bed.cx) / bed.r, 1.0 / bed.r);
  // A straight surface has no S-shape.
  EXPECT_NEAR(a.maxDeviationR, 0.0, 0.02);
}

}  // namespace

TEST(BedMeasurement, CleanFramesAtSeveralFillsAndAngles) {
  for (const Case c : {Case{0.5, 35}, Case{0.5, 0}, Case{0.3, 25}, Case{0.65, -30}, Case{0.4, 45}, Case{0.55, 12}}) {
    drumtest::Bed bed;
    bed.fill = c.fill;
    bed.angleDeg = c.angle;
    expectMatches(bed, {}, false);
  }
}

TEST(BedMeasurement, LabDefectsNoiseBlurGradientJpeg) {
  drumtest::Look look;
  look.noise = 8;
  look.blur = 1.5;
  look.gradient = 0.35;
  look.jpegQuality = 60;
  for (const Case c : {Case{0.5, 38}, Case{0.35, 20}, Case{0.6, -15}}) {
    drumtest::Bed bed;
    bed.fill = c.fill;
    bed.angleDeg = c.angle;
    bed.cx = 205.3;
    bed.cy = 193.8;
    bed.r = 165.2;
    expectMatches(bed, look, true);
  }
}

TEST(BedMeasurement, LightBedOnDarkBackgroundIsDetected) {
  drumtest::Look look;
  look.lightBed = true;
  look.noise = 5;
  look.wall = 160;
  look.outside = 230;
  drumtest::Bed bed;
  bed.angleDeg = 30;
  const cv::Mat frame = drumtest::drawFrame(bed, look);
  DrumAnalysisOptions opt;
  opt.drum = DrumGeometry{bed.cx, bed.cy, bed.r};
  const DrumAnalysis a = analyzeFrames({frame}, 0.0, opt);
  EXPECT_FALSE(a.darkBed);
  const cv::Point2d truth = drumtest::trueCentroid(bed);
  EXPECT_NEAR(a.centroidPx.x, truth.x, 1.0);
  EXPECT_NEAR(a.centroidPx.y, truth.y, 1.0);
  EXPECT_NEAR(a.angleDeg, 30, 1.0);
  // Forcing the wrong polarity measures the empty part instead: the centroid moves up.
  opt.bed.polarity = BedPolarity::DarkOnLight;
  const DrumAnalysis wrong = analyzeFrames({frame}, 0.0, opt);
  EXPECT_LT(wrong.centroidPx.y, bed.cy);
}

TEST(BedMeasurement, LargeFrameIsReducedButStaysWithinAPixel) {
  drumtest::Look look;
  look.width = 1280;
  look.height = 960;
  look.noise = 6;
  drumtest::Bed bed;
  bed.cx = 640.2;
  bed.cy = 470.7;
  bed.r = 440.0;
  bed.angleDeg = 33;
  const cv::Mat frame = drumtest::drawFrame(bed, look);
  const DrumAnalysis a = analyzeFrames({frame}, 0.0, {});
  const cv::Point2d truth = drumtest::trueCentroid(bed);
  EXPECT_NEAR(a.drum.r, bed.r, 1.0);
  EXPECT_NEAR(a.centroidPx.x, truth.x, 1.0);
  EXPECT_NEAR(a.centroidPx.y, truth.y, 1.0);
  EXPECT_NEAR(a.angleDeg, 33, 1.0);
}

TEST(BedMeasurement, TimeAverageOfAMovingSurface) {
  std::vector<cv::Mat> frames;
  double sx = 0, sy = 0, sa = 0;
  for (int i = 0; i < 6; ++i) {
    drumtest::Bed bed;
    bed.angleDeg = 28 + 2 * i;
    const cv::Point2d c = drumtest::trueCentroid(bed);
    sx += c.x / 6;
    sy += c.y / 6;
    sa += bed.angleDeg / 6;
    frames.push_back(drumtest::drawFrame(bed));
  }
  DrumAnalysisOptions opt;
  opt.drum = DrumGeometry{199.5, 199.5, 170};
  const DrumAnalysis a = analyzeFrames(frames, 25.0, opt);
  EXPECT_EQ(a.frames, 6);
  EXPECT_NEAR(a.centroidPx.x, sx, 1.0);
  EXPECT_NEAR(a.centroidPx.y, sy, 1.0);
  EXPECT_NEAR(a.angleDeg, sa, 1.0);
  EXPECT_NEAR(a.angleStdDeg, std::sqrt(14.0), 0.3);  // sample std of 28, 30, ..., 38
}

TEST(BedMeasurement, NothingFoundIsNullInTheJsonAndSaid) {
  // An empty drum: light inside, the rim and the background dark, no powder.
  cv::Mat frame(400, 400, CV_8U, cv::Scalar(30));
  cv::circle(frame, cv::Point(200, 200), 184, cv::Scalar(90), cv::FILLED);
  cv::circle(frame, cv::Point(200, 200), 170, cv::Scalar(215), cv::FILLED);
  DrumAnalysisOptions o;
  o.drum = DrumGeometry{199.5, 199.5, 170.0};
  o.rpm = 44;
  o.radiusM = 0.027;
  const DrumAnalysis a = analyzeFrames({frame, frame, frame}, 25.0, o);
  const nlohmann::json j = toJson(a, true);
  EXPECT_EQ(a.bedFrames, 0);
  EXPECT_TRUE(j["centroid_r"].is_null()) << j["centroid_r"];
  EXPECT_TRUE(j["centroid_mm"].is_null());
  EXPECT_TRUE(j["fill_fraction"].is_null());
  EXPECT_TRUE(j["angle_deg"].is_null());
  EXPECT_TRUE(j["surface"]["curvature"].is_null());
  EXPECT_TRUE(j["per_frame"][0]["centroid_px"].is_null());
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(j["warnings"][0].get<std::string>().find("no bed found in any frame"), std::string::npos) << j["warnings"];
  // A bed that is found gives numbers and no warning.
  const DrumAnalysis b = analyzeFrames({drumtest::drawFrame(drumtest::Bed{})}, 25.0, o);
  const nlohmann::json k = toJson(b);
  EXPECT_TRUE(k["centroid_r"].is_array());
  EXPECT_TRUE(k["angle_deg"].is_number());
  EXPECT_TRUE(k["warnings"].empty()) << k["warnings"];
  EXPECT_TRUE(k["drum"]["refined"].get<bool>());
}
