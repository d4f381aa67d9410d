// SPDX-License-Identifier: Apache-2.0
// Experiment versus simulation deviations and the overlay picture.
#include <gtest/gtest.h>

#include "libanalysis/drum/DrumCircleMap.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/drum/DrumOverlay.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

DrumAnalysis analyse(const drumtest::Bed& bed, const drumtest::Look& look = {}) {
  DrumAnalysisOptions opt;
  opt.drum = DrumGeometry{bed.cx, bed.cy, bed.r};
  return analyzeFrames({drumtest::drawFrame(bed, look)}, 0.0, opt);
}

// Pixels (centres) where exactly one of the two analytic beds lies.
double trueMismatch(const drumtest::Bed& a, const drumtest::Bed& b) {
  const double ha = drumtest::surfaceOffset(a.r, a.fill), hb = drumtest::surfaceOffset(b.r, b.fill);
  const cv::Point2d na = drumtest::normal(a.angleDeg), nb = drumtest::normal(b.angleDeg);
  double n = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      const double px = x - a.cx, py = y - a.cy;
      if (px * px + py * py > a.r * a.r) continue;
      n += ((px * na.x + py * na.y >= ha) != (px * nb.x + py * nb.y >= hb)) ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST(DrumComparison, IdenticalBedsDoNotDiffer) {
  drumtest::Bed bed;
  const DrumAnalysis e = analyse(bed);
  const DrumComparison c = compareDrums(e, e);
  EXPECT_DOUBLE_EQ(c.deviationPercent.x, 0.0);
  EXPECT_DOUBLE_EQ(c.mismatchAreaPx, 0.0);
  EXPECT_DOUBLE_EQ(c.angleDifferenceDeg, 0.0);
  EXPECT_DOUBLE_EQ(c.expansionDifference, 0.0);
}

TEST(DrumComparison, SteeperAndFullerSimulation) {
  drumtest::Bed exp, sim;
  exp.angleDeg = 30;
  sim.angleDeg = 40;
  sim.fill = 0.55;
  drumtest::Look noisy;
  noisy.noise = 6;
  noisy.gradient = 0.2;
  const DrumAnalysis e = analyse(exp, noisy), s = analyse(sim);
  const DrumComparison c = compareDrums(e, s);
  const cv::Point2d te = drumtest::trueCentroid(exp), ts = drumtest::trueCentroid(sim);
  EXPECT_NEAR(c.deviationPercent.x, (ts.x - te.x) / te.x * 100, 0.6);
  EXPECT_NEAR(c.deviationPercent.y, (ts.y - te.y) / te.y * 100, 0.6);
  EXPECT_NEAR(c.shiftR.x, (ts.x - te.x) / exp.r, 1.5 / exp.r);
  EXPECT_NEAR(c.angleDifferenceDeg, 10.0, 1.0);
  EXPECT_NEAR(c.expansionDifference, 0.55 / 0.5 - 1, 0.02);
  const double tm = trueMismatch(exp, sim);
  EXPECT_NEAR(c.mismatchAreaPx, tm, 0.03 * tm + 50);
}

TEST(DrumComparison, DifferentCamerasAreMappedOntoTheExperimentDrum) {
  drumtest::Bed exp, sim;
  exp.angleDeg = 32;
  sim = exp;
  sim.cx = 180.0;
  sim.cy = 210.0;
  sim.r = 150.0;  // same bed, seen by another camera
  const DrumComparison c = compareDrums(analyse(exp), analyse(sim));
  EXPECT_LT(c.mismatchFraction, 0.01);
  EXPECT_NEAR(c.shiftR.x, 0.0, 0.01);
  EXPECT_NEAR(c.shiftR.y, 0.0, 0.01);
  EXPECT_NEAR(c.angleDifferenceDeg, 0.0, 1.0);
  // The paper's deviation is formed in the experiment's picture: the other camera's offset
  // (its drum 20 px left of and smaller than the experiment's) is no deviation of the bed.
  EXPECT_NEAR(c.deviationPercent.x, 0.0, 1.0);
  EXPECT_NEAR(c.deviationPercent.y, 0.0, 1.0);
  EXPECT_NEAR(c.simulationPx.x, c.experimentPx.x, 1.5);
  EXPECT_NEAR(c.simulationPx.y, c.experimentPx.y, 1.5);
}

// One frame's mask of the other camera lands on the experiment's drum as the time average does:
// the same bed seen by both cameras then differs in a thin rim of pixels only.
TEST(DrumComparison, OneMaskOfAnotherCameraIsMappedTheSameWay) {
  drumtest::Bed exp, sim;
  exp.angleDeg = 32;
  sim = exp;
  sim.cx = 180.0;
  sim.cy = 210.0;
  sim.r = 150.0;
  const DrumAnalysis e = analyse(exp), s = analyse(sim);
  const cv::Mat viaAnalysis = simulationMaskOnExperiment(e, s);
  const cv::Mat viaMask = simulationMaskOnExperiment(e, s.drum, s.meanMask());
  ASSERT_EQ(viaMask.size(), e.imageSize);
  EXPECT_EQ(cv::countNonZero(viaAnalysis != viaMask), 0);
  cv::Mat diff;
  cv::bitwise_xor(viaMask, e.meanMask(), diff);
  EXPECT_LT(cv::countNonZero(diff), 0.01 * M_PI * exp.r * exp.r);
  // The same camera: the mask comes back unchanged.
  const cv::Mat own = e.meanMask();
  EXPECT_EQ(simulationMaskOnExperiment(e, e.drum, own).data, own.data);
}

// A grey picture (a residence picture) is carried by the same transform as a mask, with linear
// interpolation: a grey disc of the other camera's drum lands on the experiment's circle with its
// level kept inside and its edge graded, where the mask's nearest neighbour keeps 0 and 255 only.
TEST(DrumCircleMap, GreyPicturesAndMasksShareOneTransform) {
  const DrumGeometry from{180.0, 210.0, 150.0}, to{199.5, 199.5, 170.0};
  cv::Mat grey = cv::Mat::zeros(400, 400, CV_8U);
  cv::circle(grey, {180, 210}, 100, cv::Scalar(120), cv::FILLED);
  const cv::Mat linear = ontoDrumCircle(grey, from, {400, 400}, to, cv::INTER_LINEAR);
  const cv::Mat nearest = ontoDrumCircle(grey, from, {400, 400}, to, cv::INTER_NEAREST);
  // The disc's centre maps onto the other circle's centre, its radius scales by 170/150.
  const cv::Point2d c = drumCircleMap(from, to) * cv::Vec3d(180.0, 210.0, 1.0);
  EXPECT_NEAR(c.x, 199.5, 1e-9);
  EXPECT_NEAR(c.y, 199.5, 1e-9);
  EXPECT_EQ(linear.at<uchar>(199, 199), 120);
  EXPECT_EQ(linear.at<uchar>(199, 199 + 100), 120);  // inside 113 px
  EXPECT_EQ(linear.at<uchar>(199, 199 + 125), 0);
  const double area = cv::countNonZero(nearest);
  EXPECT_NEAR(area, M_PI * 113.3 * 113.3, 0.02 * area);
  // Graded levels only along the linear picture's edge.
  int graded = 0, gradedNearest = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      graded += linear.at<uchar>(y, x) > 0 && linear.at<uchar>(y, x) < 120;
      gradedNearest += nearest.at<uchar>(y, x) > 0 && nearest.at<uchar>(y, x) < 120;
    }
  EXPECT_GT(graded, 300);
  EXPECT_EQ(gradedNearest, 0);
  // The same circle: the picture itself.
  EXPECT_EQ(ontoDrumCircle(grey, from, {400, 400}, from, cv::INTER_LINEAR).data, grey.data);
}

TEST(DrumOverlay, ColoursFollowThePaper) {
  drumtest::Bed exp, sim;
  exp.angleDeg = 20;
  sim.angleDeg = 45;
  const DrumAnalysis e = analyse(exp), s = analyse(sim);
  const cv::Mat img = overlayBeds(e.meanMask(), s.meanMask(), e.drum);
  ASSERT_EQ(img.type(), CV_8UC3);
  // Deep in both beds: black. Upper left inside the steeper simulated bed only: black.
  // Right of centre just below the experiment's surface but above the simulation's: light gray.
  EXPECT_EQ(img.at<cv::Vec3b>(330, 200), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(150, 70), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(280, 320), cv::Vec3b(200, 200, 200));
  EXPECT_EQ(img.at<cv::Vec3b>(60, 200), cv::Vec3b(255, 255, 255));  // empty drum
  const cv::Mat three = sideBySide(e.referenceFrame, e.meanMask(), s.referenceFrame, s.meanMask(), e.drum);
  EXPECT_EQ(three.cols, 3 * img.cols);
  EXPECT_EQ(three.rows, img.rows);
}
