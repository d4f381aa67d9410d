// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/ResidencePicture.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {

ResidencePicture::ResidencePicture(const DrumCamera& camera)
    : camera_(camera), counts_(camera.image, CV_32S, cv::Scalar(0)), disc_(camera.image, CV_8U) {}

void ResidencePicture::add(const std::vector<DrumParticle>& particles) {
  constexpr int kShift = 4;  // sub-pixel centres and radii: 1/16 px
  constexpr double kOne = 1 << kShift;
  const double s = camera_.pxPerMetre();
  disc_.setTo(0);
  for (const auto& p : particles) {
    const double u = camera_.centrePx.x + p.x * s, v = camera_.centrePx.y - p.z * s, r = p.radius * s;
    if (!(std::isfinite(u) && std::isfinite(v) && r > 0)) continue;
    cv::circle(disc_, cv::Point(static_cast<int>(std::lround(u * kOne)), static_cast<int>(std::lround(v * kOne))),
               std::max(1, static_cast<int>(std::lround(r * kOne))), cv::Scalar(1), cv::FILLED, cv::LINE_8, kShift);
  }
  cv::add(counts_, disc_, counts_, cv::noArray(), CV_32S);
  ++frames_;
}

cv::Mat ResidencePicture::picture() const {
  if (frames_ == 0) return {};
  cv::Mat out;
  counts_.convertTo(out, CV_8U, 255.0 / static_cast<double>(frames_));  // rounds and saturates
  return out;
}

}  // namespace powdertwin::drum
