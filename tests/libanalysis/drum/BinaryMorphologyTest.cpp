// SPDX-License-Identifier: Apache-2.0
// Packed-mask morphology against OpenCV's own erode / dilate / morphologyEx with the same kernel
// and border: random masks, masks touching every border, widths around the 64-pixel word size,
// kernels wider than a word.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/BinaryMorphology.h"

using namespace powdertwin::drum;

namespace {

cv::Mat randomMask(cv::Size size, double density, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat m(size, CV_8U);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<uchar>(y, x) = rng.uniform(0.0, 1.0) < density ? 255 : 0;
  return m;
}

// Blobs (a thresholded smooth field) so openings and closings keep some structure.
cv::Mat blobMask(cv::Size size, std::uint64_t seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::Mat m;
  cv::compare(noise, 0.5, m, cv::CMP_GT);
  return m;
}

// The mask set along all four borders (and a pixel in each corner), empty inside.
cv::Mat borderMask(cv::Size size, int thickness) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  cv::rectangle(m, cv::Rect(0, 0, size.width, size.height), cv::Scalar(255), thickness);
  return m;
}

int differing(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

void expectSameAsOpenCV(const cv::Mat& mask, const cv::Mat& kernel) {
  const std::vector<cv::Size> parts = rectangleCover(kernel);
  ASSERT_FALSE(parts.empty()) << "kernel " << kernel.size();
  SCOPED_TRACE(::testing::Message() << "mask " << mask.cols << "x" << mask.rows << ", kernel " << kernel.cols << "x"
                                    << kernel.rows);
  const BitMask packed = packMask(mask);
  BitMask a, b, scratch;
  cv::Mat ref;

  erodeByRectangles(packed, parts, a, scratch);
  cv::erode(mask, ref, kernel);
  EXPECT_EQ(differing(unpackMask(a), ref), 0) << "erode";

  dilateByRectangles(packed, parts, a, scratch);
  cv::dilate(mask, ref, kernel);
  EXPECT_EQ(differing(unpackMask(a), ref), 0) << "dilate";

  // Opening then closing, as the bed's cleaning does.
  erodeByRectangles(packed, parts, a, scratch);
  dilateByRectangles(a, parts, b, scratch);
  cv::morphologyEx(mask, ref, cv::MORPH_OPEN, kernel);
  EXPECT_EQ(differing(unpackMask(b), ref), 0) << "open";
  dilateByRectangles(b, parts, a, scratch);
  erodeByRectangles(a, parts, b, scratch);
  cv::morphologyEx(ref, ref, cv::MORPH_CLOSE, kernel);
  EXPECT_EQ(differing(unpackMask(b), ref), 0) << "open then close";

  // The bits past the last column stay clear.
  for (const BitMask* m : {&a, &b})
    for (int y = 0; y < m->rows; ++y) EXPECT_EQ(m->row(y)[m->words - 1] & ~m->lastWordBits(), 0U);
}

std::vector<cv::Mat> kernels() {
  std::vector<cv::Mat> k;
  for (const int d : {3, 5, 7, 9, 13})
    k.push_back(cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, d)));
  k.push_back(cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 5)));
  k.push_back(cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 11)));
  k.push_back(cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 3)));
  k.push_back(cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(5, 5)));
  return k;
}

}  // namespace

TEST(BinaryMorphology, PackAndUnpackRoundTrip) {
  for (const int w : {1, 63, 64, 65, 130, 342}) {
    const cv::Mat m = randomMask(cv::Size(w, 7), 0.5, 11 + static_cast<std::uint64_t>(w));
    const BitMask p = packMask(m);
    EXPECT_EQ(p.words, (w + 63) / 64);
    EXPECT_EQ(differing(unpackMask(p), m), 0) << w;
    for (int y = 0; y < m.rows; ++y) {
      EXPECT_EQ(p.row(y)[p.words - 1] & ~p.lastWordBits(), 0U);
      for (int x = 0; x < w; ++x) EXPECT_EQ(p.at(x, y), m.at<uchar>(y, x) != 0);
    }
  }
}

TEST(BinaryMorphology, CoverOfTheEllipseIsItsRows) {
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  const std::vector<cv::Size> parts = rectangleCover(k);
  ASSERT_EQ(parts.size(), 2U);
  EXPECT_EQ(parts[0], cv::Size(1, 5));
  EXPECT_EQ(parts[1], cv::Size(5, 3));
  // Not a union of centred rectangles: an off-centre run, an even size.
  cv::Mat odd = cv::Mat::zeros(3, 3, CV_8U);
  odd.at<uchar>(0, 0) = 1;
  EXPECT_TRUE(rectangleCover(odd).empty());
  EXPECT_TRUE(rectangleCover(cv::Mat::ones(4, 4, CV_8U)).empty());
}

TEST(BinaryMorphology, RandomMasksMatchOpenCV) {
  std::uint64_t seed = 1;
  for (const cv::Size size : {cv::Size(1, 9), cv::Size(17, 23), cv::Size(64, 40), cv::Size(65, 31),
                              cv::Size(128, 20), cv::Size(131, 50), cv::Size(342, 342)})
    for (const cv::Mat& k : kernels()) {
      expectSameAsOpenCV(randomMask(size, 0.5, seed++), k);
      expectSameAsOpenCV(randomMask(size, 0.9, seed++), k);
      expectSameAsOpenCV(blobMask(size, seed++), k);
    }
}

TEST(BinaryMorphology, MasksOnTheBordersMatchOpenCV) {
  for (const cv::Size size : {cv::Size(10, 10), cv::Size(64, 12), cv::Size(70, 33), cv::Size(200, 129)})
    for (const cv::Mat& k : kernels()) {
      expectSameAsOpenCV(borderMask(size, 1), k);
      expectSameAsOpenCV(borderMask(size, 3), k);
      expectSameAsOpenCV(cv::Mat(size, CV_8U, cv::Scalar(255)), k);  // full: erosion keeps every pixel
      expectSameAsOpenCV(cv::Mat::zeros(size, CV_8U), k);
    }
}

TEST(BinaryMorphology, KernelsWiderThanAWordMatchOpenCV) {
  for (const int d : {65, 129, 141}) {
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, 9));
    expectSameAsOpenCV(randomMask(cv::Size(300, 40), 0.97, 5 + static_cast<std::uint64_t>(d)), k);
    expectSameAsOpenCV(blobMask(cv::Size(300, 40), 9), k);
    expectSameAsOpenCV(borderMask(cv::Size(200, 30), 2), k);
  }
}
