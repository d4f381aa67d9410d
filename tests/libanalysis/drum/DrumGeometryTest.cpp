// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumGeometry.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"
#include "tests/support/TestFolder.h"

using namespace powdertwin::drum;

TEST(DrumGeometry, FindsTheInnerCircleWithinAPixel) {
  for (double fill : {0.3, 0.5, 0.7}) {
    drumtest::Bed bed;
    bed.cx = 196.4;
    bed.cy = 207.1;
    bed.r = 158.3;
    bed.fill = fill;
    drumtest::Look look;
    look.noise = 6;
    look.gradient = 0.3;
    const DrumGeometry d = findDrum(drumtest::drawFrame(bed, look));
    EXPECT_NEAR(d.cx, bed.cx, 1.0) << fill;
    EXPECT_NEAR(d.cy, bed.cy, 1.0) << fill;
    EXPECT_NEAR(d.r, bed.r, 1.0) << fill;
  }
}

TEST(DrumGeometry, BlankFrameIsAnInputError) {
  const cv::Mat blank(300, 300, CV_8U, cv::Scalar(128));
  EXPECT_THROW(findDrum(blank, "blank.png"), powdertwin::InputError);
}

TEST(DrumGeometry, CircleFitRejectsOutliers) {
  std::vector<cv::Point2d> pts;
  for (int k = 0; k < 100; ++k) {
    const double t = 2 * M_PI * k / 100;
    pts.emplace_back(50 + 30 * std::cos(t), 40 + 30 * std::sin(t));
  }
  for (int k = 0; k < 20; ++k) pts.emplace_back(50 + 5 * k % 7, 40 + 3 * (k % 5));  // junk inside
  const DrumGeometry d = fitCircle(pts);
  EXPECT_NEAR(d.cx, 50, 1e-6);
  EXPECT_NEAR(d.cy, 40, 1e-6);
  EXPECT_NEAR(d.r, 30, 1e-6);
}

TEST(DrumGeometry, CalibrationRoundTripAndErrors) {
  const auto dir = powdertwin::testing::testFolder();
  const auto f = dir / "drum.json";
  saveDrumCalibration(f, {201.25, 198.5, 171.75});
  const DrumGeometry d = loadDrumCalibration(f);
  EXPECT_DOUBLE_EQ(d.cx, 201.25);
  EXPECT_DOUBLE_EQ(d.cy, 198.5);
  EXPECT_DOUBLE_EQ(d.r, 171.75);
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << "{\n  \"cx\": 1,\n  \"cy\": oops\n}\n";
  try {
    loadDrumCalibration(bad);
    FAIL() << "no error";
  } catch (const powdertwin::InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 0u);
  }
  const auto missing = dir / "missing.json";
  std::ofstream(missing) << "{\"cx\": 1, \"cy\": 2}";
  EXPECT_THROW(loadDrumCalibration(missing), powdertwin::InputError);
  const auto negative = dir / "negative.json";
  std::ofstream(negative) << "{\"cx\": 1, \"cy\": 2, \"r\": -3}";
  EXPECT_THROW(loadDrumCalibration(negative), powdertwin::InputError);
  std::filesystem::remove_all(dir);
}
