// SPDX-License-Identifier: Apache-2.0
// The packed per-frame path against plain OpenCV on the same frames: the bed mask against
// threshold + cv::morphologyEx, the moments against cv::moments, the free surface against
// cv::connectedComponentsWithStats, the occupancy counts against summed masks.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/BedMask.h"
#include "libanalysis/drum/BedMoments.h"
#include "libanalysis/drum/BedOccupancy.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/FreeSurface.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"

using namespace powdertwin::drum;

namespace {

// The segmentation written with OpenCV's generic calls.
cv::Mat referenceBed(const cv::Mat& gray, const BedModel& m) {
  const cv::Mat work = workingImage(gray, m);
  cv::Mat bed, tmp;
  cv::compare(work, m.threshold, bed, m.darkBed ? cv::CMP_LT : cv::CMP_GT);
  cv::bitwise_and(bed, m.inside, bed);
  cv::morphologyEx(bed, tmp, cv::MORPH_OPEN, m.kernel);
  cv::morphologyEx(tmp, bed, cv::MORPH_CLOSE, m.kernel);
  cv::bitwise_and(bed, m.inside, bed);
  return bed;
}

// Top pixel per column of the largest 8-connected region (lowest label on ties), -1 if none.
std::vector<int> referenceTops(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<int> top(static_cast<std::size_t>(mask.cols), -1);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  if (best == 0) return top;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (labels.at<int>(y, x) == best && top[static_cast<std::size_t>(x)] < 0) top[static_cast<std::size_t>(x)] = y;
  return top;
}

struct Scene {
  drumtest::Bed bed;
  drumtest::Look look;
};

std::vector<Scene> scenes() {
  std::vector<Scene> s;
  s.push_back({});
  Scene lab;
  lab.look.noise = 12;
  lab.look.gradient = 0.35;
  lab.look.jpegQuality = 50;
  lab.bed.angleDeg = 41;
  lab.bed.fill = 0.35;
  s.push_back(lab);
  Scene light = lab;
  light.look.lightBed = true;
  light.look.seed = 3;
  s.push_back(light);
  Scene clipped;  // the drum runs off the left and top of the frame: the crop is cut there
  clipped.bed.cx = 120;
  clipped.bed.cy = 140;
  clipped.look.noise = 20;
  s.push_back(clipped);
  Scene large;  // reduced by an integer factor before segmenting
  large.look.width = 1100;
  large.look.height = 900;
  large.bed.cx = 560.3;
  large.bed.cy = 441.7;
  large.bed.r = 400;
  large.look.noise = 15;
  s.push_back(large);
  return s;
}

// The scenes' frames, drawn once for all tests (drawing oversampled is the slow part).
const std::vector<std::pair<Scene, cv::Mat>>& sceneFrames() {
  static const std::vector<std::pair<Scene, cv::Mat>> frames = [] {
    std::vector<std::pair<Scene, cv::Mat>> f;
    for (const Scene& sc : scenes()) f.emplace_back(sc, drumtest::drawFrame(sc.bed, sc.look));
    return f;
  }();
  return frames;
}

}  // namespace

TEST(BedMask, WorkingImageIsTheBlurredCropAsAnImageOfItsOwn) {
  for (const auto& [sc, gray] : sceneFrames()) {
    const BedModel m = calibrateBed(gray, DrumGeometry{sc.bed.cx, sc.bed.cy, sc.bed.r});
    cv::Mat own = gray(m.roi).clone();  // a copy: its border is its own
    if (m.factor > 1)
      cv::resize(own, own, cv::Size(m.roi.width / m.factor, m.roi.height / m.factor), 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(own, own, cv::Size(3, 3), 0.8);
    EXPECT_EQ(cv::countNonZero(workingImage(gray, m) != own), 0) << gray.cols << "x" << gray.rows;
  }
}

TEST(BedMask, PackedPathEqualsOpenCVMorphology) {
  for (const auto& [sc, gray] : sceneFrames()) {
    const BedModel m = calibrateBed(gray, DrumGeometry{sc.bed.cx, sc.bed.cy, sc.bed.r});
    SCOPED_TRACE(::testing::Message() << "frame " << gray.cols << "x" << gray.rows << ", drum at " << sc.bed.cx
                                      << "," << sc.bed.cy);
    ASSERT_FALSE(m.kernelParts.empty());
    const cv::Mat ref = referenceBed(gray, m);
    ASSERT_GT(cv::countNonZero(ref), 1000);
    EXPECT_EQ(cv::countNonZero(segmentBed(gray, m) != ref), 0);
    BedWorkspace ws;
    BitMask packed;
    for (int again = 0; again < 2; ++again) {  // the reused workspace gives the same mask
      segmentBed(gray, m, ws, packed);
      EXPECT_EQ(cv::countNonZero(unpackMask(packed) != ref), 0);
    }
    // A model without the derived parts takes OpenCV's generic path, with the same result.
    BedModel plain = m;
    plain.kernelParts.clear();
    plain.insideBits = {};
    EXPECT_EQ(cv::countNonZero(segmentBed(gray, plain) != ref), 0);
  }
}

TEST(BedMask, PackedMomentsAndSurfaceEqualOpenCV) {
  for (const auto& [sc, gray] : sceneFrames()) {
    const BedModel m = calibrateBed(gray, DrumGeometry{sc.bed.cx, sc.bed.cy, sc.bed.r});
    const cv::Mat mask = referenceBed(gray, m);
    // Specks and a second region, so that the largest region has to be chosen.
    cv::Mat noisy = mask.clone();
    cv::circle(noisy, cv::Point(noisy.cols / 2, noisy.rows / 5), 6, cv::Scalar(255), cv::FILLED);
    noisy.at<uchar>(noisy.rows / 3, noisy.cols / 3) = 255;
    for (const cv::Mat& mk : {mask, noisy}) {
      const BitMask packed = packMask(mk);
      const cv::Moments mo = cv::moments(mk, true);
      const BedMoments b = bedMoments(packed, m);
      EXPECT_EQ(static_cast<double>(b.pixels), mo.m00);
      const cv::Point2d c = m.toImage(mo.m10 / mo.m00, mo.m01 / mo.m00);
      EXPECT_DOUBLE_EQ(b.centroidPx.x, c.x);
      EXPECT_DOUBLE_EQ(b.centroidPx.y, c.y);

      const std::vector<int> top = referenceTops(mk);
      std::vector<double> xs, ys;
      const DrumGeometry& d = m.workDrum;
      for (int u = 0; u < mk.cols; ++u) {
        const int v = top[static_cast<std::size_t>(u)];
        if (v < 0 || std::hypot(u - d.cx, v - 0.5 - d.cy) >= d.r - 1.0) continue;
        const cv::Point2d pt = m.toImage(u, v - 0.5);
        xs.push_back(pt.x);
        ys.push_back(pt.y);
      }
      const SurfaceProfile p = topmostSurfaceProfile(packed, m);
      ASSERT_GT(xs.size(), 50U);
      EXPECT_EQ(p.x, xs);
      EXPECT_EQ(p.y, ys);
    }
  }
}

TEST(BedOccupancy, CountsEqualSummedMasks) {
  cv::RNG rng(17);
  const cv::Size size(131, 37);
  cv::Mat sum = cv::Mat::zeros(size, CV_32S);
  BedOccupancy occ;
  EXPECT_TRUE(occ.counts().empty());
  for (int f = 0; f < 300; ++f) {  // past 256: the counters need nine bit planes
    cv::Mat m(size, CV_8U);
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    cv::compare(m, f % 7 == 0 ? 10 : 100, m, cv::CMP_GT);  // some pixels set in most frames
    m.row(3).setTo(255);                                      // one row set in every frame
    occ.add(packMask(m));
    cv::Mat one;
    m.convertTo(one, CV_32S, 1.0 / 255);
    sum += one;
  }
  EXPECT_EQ(occ.frames(), 300);
  EXPECT_EQ(cv::countNonZero(occ.counts() != sum), 0);
  EXPECT_EQ(occ.counts().at<int>(3, 100), 300);
  // Scaled straight into a view of a larger image: the same floats as converting the counts.
  cv::Mat converted, big = cv::Mat::zeros(size.height + 4, size.width + 6, CV_32F);
  occ.counts().convertTo(converted, CV_32F, 255.0);
  cv::Mat view = big(cv::Rect(3, 2, size.width, size.height));
  occ.scaledCounts(255.0f, view);
  EXPECT_EQ(view.data, big.ptr(2) + 3 * sizeof(float));  // written in place
  EXPECT_EQ(cv::countNonZero(view != converted), 0);
  EXPECT_EQ(cv::countNonZero(big), cv::countNonZero(converted));  // nothing outside the view
  EXPECT_THROW(occ.add(packMask(cv::Mat::zeros(5, 5, CV_8U))), std::invalid_argument);
}

TEST(BedOccupancy, AnalysisOccupancyAndLastMaskEqualAccumulatedMasks) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 5; ++i) {
    drumtest::Bed bed;
    bed.angleDeg = 25 + 4 * i;
    drumtest::Look look;
    look.noise = 6;
    look.seed = 20 + static_cast<unsigned>(i);
    frames.push_back(drumtest::drawFrame(bed, look));
  }
  DrumAnalysisOptions opt;
  opt.drum = DrumGeometry{199.5, 199.5, 170};
  const DrumAnalysis a = analyzeFrames(frames, 25.0, opt);
  const BedModel m = calibrateBed(a.referenceFrame, *opt.drum);  // the frame the analysis calibrated on
  cv::Mat occ = cv::Mat::zeros(m.inside.size(), CV_32F), last;
  for (const cv::Mat& f : frames) {
    last = referenceBed(f, m);
    cv::accumulate(last, occ, last);
  }
  occ /= 255.0 * 5;
  cv::Mat full = cv::Mat::zeros(frames[0].size(), CV_32F);
  occ.copyTo(full(m.roi));
  EXPECT_EQ(cv::countNonZero(a.occupancy != full), 0);
  EXPECT_EQ(cv::countNonZero(a.lastMask != maskToImage(last, m, frames[0].size())), 0);
}
