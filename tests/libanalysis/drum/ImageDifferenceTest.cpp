// SPDX-License-Identifier: Apache-2.0
// The GranuDrum publishers' image difference on hand-made pairs of pictures whose differing
// area is known: a rectangle's edge bands (counted exactly), a band across the mask's circle
// (against the circle's closed-form segment areas), and the residence picture's counting.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/ImageDifference.h"
#include "libanalysis/drum/ResidencePicture.h"

using namespace powdertwin::drum;

namespace {

// The GranuDrum's photograph geometry: 406 px spanning the 84 mm inner diameter.
const DrumGeometry kDrum{202.5, 202.5, 203.0};
constexpr double kRadiusM = 0.042;
constexpr double kMmPerPx = 42.0 / 203.0;

// A photograph: empty drum 247, white outside, a dark wall ring at the edge; powder (25) where
// `powder` is set. Returned inverted, as the comparison takes it (powder bright).
cv::Mat invertedPhoto(const cv::Mat& powder) {
  cv::Mat photo(406, 406, CV_8U, cv::Scalar(254));
  cv::circle(photo, {202, 202}, 203, cv::Scalar(247), cv::FILLED);
  cv::circle(photo, {202, 202}, 201, cv::Scalar(90), 2);  // the wall: outside the mask, never counted
  photo.setTo(25, powder);
  cv::Mat inverted;
  cv::subtract(cv::Scalar(255), photo, inverted);
  return inverted;
}

// Area of the disc of radius rho between the heights a < b (measured from its centre).
double bandArea(double rho, double a, double b) {
  const auto F = [rho](double y) {
    y = std::clamp(y, -rho, rho);
    return y * std::sqrt(rho * rho - y * y) + rho * rho * std::asin(y / rho);
  };
  return F(b) - F(a);
}

}  // namespace

TEST(ImageDifference, RectanglesDifferByTheirEdgeBands) {
  cv::Mat powder(406, 406, CV_8U, cv::Scalar(0));
  powder(cv::Rect(150, 260, 50, 40)).setTo(255);
  cv::Mat residence(406, 406, CV_8U, cv::Scalar(0));
  residence(cv::Rect(160, 260, 50, 40)).setTo(200);
  // Below the residence threshold (10): not powder. Above it: powder, and not in the photo.
  residence(cv::Rect(250, 150, 20, 20)).setTo(9);
  residence(cv::Rect(250, 200, 20, 10)).setTo(11);
  const ImageDifference d = imageDifference(invertedPhoto(powder), residence, kDrum, kRadiusM);
  // 10 x 40 px on each side of the overlap, and the 20 x 10 px patch.
  EXPECT_EQ(d.areaPx, 2 * 10 * 40 + 20 * 10);
  EXPECT_NEAR(d.mmPerPx, kMmPerPx, 1e-12);
  EXPECT_NEAR(d.areaMm2, 1000 * kMmPerPx * kMmPerPx, 1e-9);
  // The mask r^2 < 0.6 R^2 holds about pi 0.6 R^2.
  EXPECT_NEAR(d.maskAreaMm2, M_PI * 0.6 * 42.0 * 42.0, 0.005 * M_PI * 0.6 * 42.0 * 42.0);
}

TEST(ImageDifference, ABandAcrossTheMaskMatchesTheCirclesSegments) {
  // Photo: powder below y = 230 (pixel rows 230 and down); simulation: below y = 250; they
  // differ in the band of rows 230..249, which the mask r < sqrt(0.6) R cuts to a circle's band.
  cv::Mat powder(406, 406, CV_8U, cv::Scalar(0));
  powder.rowRange(230, 406).setTo(255);
  cv::Mat residence(406, 406, CV_8U, cv::Scalar(0));
  residence.rowRange(250, 406).setTo(255);
  const ImageDifference d = imageDifference(invertedPhoto(powder), residence, kDrum, kRadiusM);
  const double rho = std::sqrt(0.6) * kDrum.r;
  const double expected = bandArea(rho, 229.5 - kDrum.cy, 249.5 - kDrum.cy) * kMmPerPx * kMmPerPx;
  EXPECT_NEAR(d.areaMm2, expected, 0.01 * expected);
  // The same pictures the other way round differ by the same area; identical ones by none.
  EXPECT_DOUBLE_EQ(imageDifference(residence, invertedPhoto(powder), kDrum, kRadiusM, {0.6, 7, 10, 30}).areaPx, d.areaPx);
  EXPECT_EQ(imageDifference(invertedPhoto(powder), powder, kDrum, kRadiusM).areaPx, 0);
}

TEST(ImageDifference, TheClosingFillsGapsNarrowerThanItsSquare) {
  // A photographed bed with a 3 px crack is one bed after the 7 x 7 closing.
  cv::Mat powder(406, 406, CV_8U, cv::Scalar(0));
  powder.rowRange(220, 406).setTo(255);
  powder(cv::Rect(100, 260, 200, 3)).setTo(0);
  cv::Mat residence(406, 406, CV_8U, cv::Scalar(0));
  residence.rowRange(220, 406).setTo(255);
  EXPECT_EQ(imageDifference(invertedPhoto(powder), residence, kDrum, kRadiusM).areaPx, 0);
  EXPECT_GT(imageDifference(invertedPhoto(powder), residence, kDrum, kRadiusM, {0.6, 1, 30, 10}).areaPx, 500);
}

TEST(ResidencePicture, CountsTheFramesEachPixelWasCovered) {
  DrumCamera cam;  // 400 px, r 170 px for 27 mm
  ResidencePicture r(cam);
  const double s = cam.pxPerMetre();
  // A sphere of 10 px radius at the centre in both frames, one 40 px to the right in one.
  r.add({{0, 0, 0, 10 / s}, {40 / s, 0, 0, 10 / s}});
  r.add({{0, 0, 0, 10 / s}});
  const cv::Mat p = r.picture();
  ASSERT_EQ(p.size(), cam.image);
  EXPECT_EQ(p.at<std::uint8_t>(200, 200), 255);
  EXPECT_EQ(p.at<std::uint8_t>(200, 240), 128);
  EXPECT_EQ(p.at<std::uint8_t>(100, 100), 0);
  // The disc's area is pi r^2 within a pixel's ring.
  EXPECT_NEAR(cv::countNonZero(p == 255), M_PI * 100, 2 * M_PI * 10);
}
