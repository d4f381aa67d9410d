// SPDX-License-Identifier: Apache-2.0
#pragma once
// The drum's inner circle in an image: centre (cx, cy) and radius r in pixels, with the image's
// origin at the centre of its top-left pixel, x to the right, y down (OpenCV's convention).
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace powdertwin::drum {

struct DrumGeometry {
  double cx = 0.0;
  double cy = 0.0;
  double r = 0.0;
  // False when findDrum fell back to its first (Hough) estimate: the rim's edge could not be
  // located along enough rays, so the circle may be off by a few per cent of its radius.
  bool refined = true;

  bool valid() const { return r > 0.0; }
  // Bounding box of the circle, clipped to an image of the given size.
  cv::Rect bounds(cv::Size image) const;
};

// Finds the inner circle of the drum in a gray frame: a Hough search on a reduced copy gives a
// first guess, then the rim edge is located along 720 rays and a circle fitted to it with
// outliers (rays where bed and wall have the same brightness) rejected. Of the wall ring's two
// concentric edges the inner one is taken, also where the outer one (wall to surroundings) is
// the stronger, as when the empty drum is about as dark as the wall. Throws InputError (naming
// `source`) when no circle is found.
DrumGeometry findDrum(const cv::Mat& gray, const std::string& source = "<image>");

// Least-squares circle through points (algebraic fit, then iteratively trimmed at 3 MADs).
DrumGeometry fitCircle(const std::vector<cv::Point2d>& points);

// Calibration files: {"cx": .., "cy": .., "r": ..} in pixels (other keys ignored).
DrumGeometry loadDrumCalibration(const std::filesystem::path& file);
void saveDrumCalibration(const std::filesystem::path& file, const DrumGeometry& drum);

}  // namespace powdertwin::drum
