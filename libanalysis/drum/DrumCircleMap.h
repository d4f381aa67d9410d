// SPDX-License-Identifier: Apache-2.0
#pragma once
// A picture of a drum carried onto another picture's drum circle: the similarity (a scale about
// the circle's centre and a shift) that takes one circle onto the other, so that a simulation
// filmed by another camera lands where the experiment's drum is. One transform for every
// picture; the interpolation follows what the picture holds: nearest neighbour for a mask (it
// stays 0/255), linear for a grey picture (a residence picture, a bed occupancy).
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/DrumGeometry.h"

namespace powdertwin::drum {

// The matrix taking image points of the circle `from` onto the circle `to`.
cv::Matx23d drumCircleMap(const DrumGeometry& from, const DrumGeometry& to);

// `picture` (the drum at `from`) in a picture of `size` with the drum at `to`; outside the
// carried picture zero. The picture itself when both circles agree within a quarter pixel and
// the sizes match.
cv::Mat ontoDrumCircle(const cv::Mat& picture, const DrumGeometry& from, cv::Size size, const DrumGeometry& to,
                       int interpolation = cv::INTER_NEAREST);

}  // namespace powdertwin::drum
