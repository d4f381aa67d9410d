// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/ImageDifference.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "libanalysis/drum/DrumCircleMap.h"

namespace powdertwin::drum {

namespace {

cv::Mat disc(cv::Size size, const DrumGeometry& d, double radiusPx) {
  cv::Mat m(size, CV_8U, cv::Scalar(0));
  for (int y = 0; y < m.rows; ++y) {
    auto* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) {
      const double dx = x - d.cx, dy = y - d.cy;
      if (dx * dx + dy * dy < radiusPx * radiusPx) row[x] = 255;
    }
  }
  return m;
}

cv::Mat closedAbove(const cv::Mat& picture, int closingPx, double threshold) {
  cv::Mat closed = picture;
  if (closingPx > 1)
    cv::morphologyEx(picture, closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {closingPx, closingPx}));
  cv::Mat out;
  cv::threshold(closed, out, threshold, 255, cv::THRESH_BINARY);
  return out;
}

}  // namespace

cv::Mat powderBrightPicture(const DrumAnalysis& a) {
  cv::Mat out;
  if (a.frames == 1 && !a.referenceFrame.empty()) {
    if (a.darkBed)
      cv::subtract(cv::Scalar(255), a.referenceFrame, out);
    else
      out = a.referenceFrame.clone();
    return out;
  }
  a.occupancy.convertTo(out, CV_8U, 255.0);
  return out;
}

cv::Mat residenceOnExperiment(const DrumAnalysis& experiment, const DrumAnalysis& simulation) {
  return ontoDrumCircle(powderBrightPicture(simulation), simulation.drum, experiment.imageSize, experiment.drum,
                        cv::INTER_LINEAR);
}

ImageDifference imageDifference(const cv::Mat& experiment, const cv::Mat& residence, const DrumGeometry& drum,
                                double drumRadiusM, const ImageDifferenceSettings& s) {
  if (experiment.type() != CV_8U || residence.type() != CV_8U || experiment.size() != residence.size())
    throw std::invalid_argument("image difference: the two pictures must be 8-bit gray of one size");
  if (!(drum.r > 0.0 && drumRadiusM > 0.0)) throw std::invalid_argument("image difference: no drum circle or radius");
  ImageDifference d;
  d.mmPerPx = drumRadiusM * 1e3 / drum.r;
  // The experiment: zero outside the drum, then closed and thresholded.
  cv::Mat inside = disc(experiment.size(), drum, drum.r);
  cv::Mat e = cv::Mat::zeros(experiment.size(), CV_8U);
  experiment.copyTo(e, inside);
  d.experiment = closedAbove(e, s.closingPx, s.photoThreshold);
  d.simulation = closedAbove(residence, s.closingPx, s.residenceThreshold);
  const cv::Mat mask = disc(experiment.size(), drum, drum.r * std::sqrt(s.radiusSquaredFraction));
  cv::Mat x;
  cv::bitwise_xor(d.experiment, d.simulation, x);
  d.difference = cv::Mat::zeros(experiment.size(), CV_8U);
  x.copyTo(d.difference, mask);
  d.areaPx = cv::countNonZero(d.difference);
  d.areaMm2 = d.areaPx * d.mmPerPx * d.mmPerPx;
  d.maskAreaMm2 = cv::countNonZero(mask) * d.mmPerPx * d.mmPerPx;
  return d;
}

nlohmann::json toJson(const ImageDifference& d, const ImageDifferenceSettings& s) {
  return {{"image_difference_mm2", d.areaMm2},
          {"image_difference_px", d.areaPx},
          {"mm_per_px", d.mmPerPx},
          {"mask_area_mm2", d.maskAreaMm2},
          {"mask_radius_squared_fraction", s.radiusSquaredFraction},
          {"closing_px", s.closingPx},
          {"photo_threshold", s.photoThreshold},
          {"residence_threshold", s.residenceThreshold}};
}

}  // namespace powdertwin::drum
