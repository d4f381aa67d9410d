// SPDX-License-Identifier: Apache-2.0
// The working image's blur against cv::GaussianBlur with the same size and sigma.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/LightBlur.h"

using namespace powdertwin::drum;

TEST(LightBlur, EqualsOpenCVGaussianBlur) {
  cv::RNG rng(3);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 7), cv::Size(9, 1), cv::Size(2, 2), cv::Size(3, 5),
                              cv::Size(64, 33), cv::Size(338, 338), cv::Size(303, 301)}) {
    for (int kind = 0; kind < 3; ++kind) {
      cv::Mat img(size, CV_8U);
      if (kind == 0) rng.fill(img, cv::RNG::UNIFORM, 0, 256);
      if (kind == 1) img.setTo(255);  // the largest sums
      if (kind == 2) {  // 0/255 steps
        rng.fill(img, cv::RNG::UNIFORM, 0, 2);
        img *= 255;
      }
      cv::Mat ref, mine;
      cv::GaussianBlur(img, ref, cv::Size(3, 3), 0.8);
      lightBlur(img, mine);
      EXPECT_EQ(cv::countNonZero(mine != ref), 0) << size << " kind " << kind;
    }
  }
  // A view is blurred as an image of its own, as cv::GaussianBlur with BORDER_ISOLATED does.
  cv::Mat big(100, 120, CV_8U);
  rng.fill(big, cv::RNG::UNIFORM, 0, 256);
  const cv::Mat view = big(cv::Rect(10, 20, 70, 50));
  cv::Mat ref, mine;
  cv::GaussianBlur(view, ref, cv::Size(3, 3), 0.8, 0.8, cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
  lightBlur(view, mine);
  EXPECT_EQ(cv::countNonZero(mine != ref), 0);
  EXPECT_THROW(lightBlur(big, big), std::invalid_argument);
}
