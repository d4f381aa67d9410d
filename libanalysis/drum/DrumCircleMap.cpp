// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumCircleMap.h"

#include <cmath>

namespace powdertwin::drum {

cv::Matx23d drumCircleMap(const DrumGeometry& from, const DrumGeometry& to) {
  const double k = to.r / from.r;
  return {k, 0, to.cx - k * from.cx, 0, k, to.cy - k * from.cy};
}

cv::Mat ontoDrumCircle(const cv::Mat& picture, const DrumGeometry& from, cv::Size size, const DrumGeometry& to,
                       int interpolation) {
  if (picture.size() == size && std::abs(from.cx - to.cx) < 0.25 && std::abs(from.cy - to.cy) < 0.25 &&
      std::abs(from.r - to.r) < 0.25)
    return picture;
  cv::Mat out;
  cv::warpAffine(picture, out, drumCircleMap(from, to), size, interpolation, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

}  // namespace powdertwin::drum
