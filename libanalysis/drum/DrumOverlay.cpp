// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumOverlay.h"

#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace powdertwin::drum {
namespace {

const cv::Scalar kExperimentOutline(0, 140, 255);  // orange (BGR)
const cv::Scalar kSimulationOutline(255, 90, 0);   // blue

void outline(cv::Mat& img, const cv::Mat& mask, const cv::Scalar& colour, int thickness) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(img, contours, -1, colour, thickness, cv::LINE_AA);
}

cv::Mat framed(const cv::Mat& frame, const cv::Mat& mask, const cv::Scalar& colour, int thickness) {
  cv::Mat bgr;
  if (frame.channels() == 1)
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = frame.clone();
  outline(bgr, mask, colour, thickness);
  return bgr;
}

void caption(cv::Mat& img, const std::string& text) {
  const double scale = std::max(0.4, img.cols / 700.0);
  cv::putText(img, text, cv::Point(8, static_cast<int>(22 * scale + 4)), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(img, text, cv::Point(8, static_cast<int>(22 * scale + 4)), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat overlayBeds(const cv::Mat& e, const cv::Mat& s, const DrumGeometry& drum) {
  if (e.size() != s.size() || e.type() != CV_8UC1 || s.type() != CV_8UC1)
    throw std::invalid_argument("overlayBeds: masks must be 8-bit and of the same size");
  cv::Mat img(e.size(), CV_8UC3, cv::Scalar(120, 120, 120));
  cv::circle(img, cv::Point2d(drum.cx, drum.cy), static_cast<int>(std::lround(drum.r)), cv::Scalar(255, 255, 255),
             cv::FILLED, cv::LINE_AA);
  img.setTo(cv::Scalar(200, 200, 200), e);
  img.setTo(cv::Scalar(0, 0, 0), s);
  const int t = std::max(1, static_cast<int>(drum.r / 120));
  outline(img, e, kExperimentOutline, t);
  outline(img, s, kSimulationOutline, t);
  cv::circle(img, cv::Point2d(drum.cx, drum.cy), static_cast<int>(std::lround(drum.r)), cv::Scalar(60, 60, 60), t,
             cv::LINE_AA);
  return img;
}

cv::Mat sideBySide(const cv::Mat& ef, const cv::Mat& em, const cv::Mat& sf, const cv::Mat& sm, const DrumGeometry& drum) {
  if (ef.size() != em.size() || sf.size() != sm.size() || em.size() != sm.size())
    throw std::invalid_argument("sideBySide: frames and masks must share one size");
  const int t = std::max(1, static_cast<int>(drum.r / 120));
  cv::Mat a = framed(ef, em, kExperimentOutline, t), b = framed(sf, sm, kSimulationOutline, t);
  cv::Mat c = overlayBeds(em, sm, drum);
  caption(a, "experiment");
  caption(b, "simulation");
  caption(c, "overlay");
  cv::Mat out;
  cv::hconcat(std::vector<cv::Mat>{a, b, c}, out);
  return out;
}

}  // namespace powdertwin::drum
