// SPDX-License-Identifier: Apache-2.0
#pragma once
// Area and centroid of the bed's pixels (the paper's "average black pixel position").
#include <opencv2/core.hpp>

#include "libanalysis/drum/BedMask.h"

namespace powdertwin::drum {

struct BedMoments {
  long pixels = 0;          // bed pixels in the working image
  double areaPx = 0.0;      // bed area in full-image pixels
  double fillFraction = 0;  // bed area / drum disc area
  cv::Point2d centroidPx;   // full-image pixels, origin at the top-left pixel's centre, y down
  // Centroid relative to the drum centre in drum radii, x right, y down (same axes as the image).
  cv::Point2d centroidR;
  bool valid() const { return pixels > 0; }
};

BedMoments bedMoments(const cv::Mat& workMask, const BedModel& model);
// The same from the packed mask (whole words at a time: most are all bed or all empty).
BedMoments bedMoments(const BitMask& workMask, const BedModel& model);

}  // namespace powdertwin::drum
