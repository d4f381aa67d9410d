// SPDX-License-Identifier: Apache-2.0
#pragma once
// The GranuDrum publishers' comparison of a photograph and a simulation: the area (mm^2) where
// two binary pictures differ inside the circle r^2 < f R^2 (f = 0.6) about the drum's centre.
//   experiment: the photograph inverted (powder bright), zero outside the drum, closed by a 7 x 7
//               square, powder where it exceeds 30;
//   simulation: its residence picture (ResidencePicture.h, 0-255), closed the same way, powder
//               where it exceeds 10.
// A video stands in for a photograph by its time-averaged bed: the fraction of frames each pixel
// was bed, scaled to 0-255 (powderBrightPicture). A picture made at another camera's drum circle
// is carried onto the experiment's first (DrumCircleMap.h, linear interpolation).
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumGeometry.h"

namespace powdertwin::drum {

struct ImageDifferenceSettings {
  double radiusSquaredFraction = 0.6;  // the mask: r^2 < f R^2
  int closingPx = 7;                   // square closing of both pictures (0 or 1: none)
  double photoThreshold = 30.0;        // powder-bright experiment picture: powder above this
  double residenceThreshold = 10.0;    // residence picture: powder above this
};

struct ImageDifference {
  double areaMm2 = 0.0;      // where exactly one of the two pictures is powder, inside the mask
  double areaPx = 0.0;
  double mmPerPx = 0.0;      // from the drum's known radius and its radius in the picture
  double maskAreaMm2 = 0.0;  // the mask's own area (pixels counted)
  cv::Mat experiment, simulation, difference;  // CV_8U 0/255, the experiment's picture size
};

// The experiment's picture with powder bright (CV_8U): a photograph (one image) inverted when
// its bed is dark; a video's bed occupancy x 255.
cv::Mat powderBrightPicture(const DrumAnalysis& experiment);

// A simulation video's or picture's stand-in for a residence picture: its powderBrightPicture
// carried onto the experiment's drum circle and picture size (linear interpolation). A trajectory
// is filmed at the experiment's geometry instead (twin/TrajectoryFilm.h), its residence picture
// made there.
cv::Mat residenceOnExperiment(const DrumAnalysis& experiment, const DrumAnalysis& simulation);

// `experimentBright` and `residence` are CV_8U of one size, the drum at `drum` in both;
// `drumRadiusM` the drum's inner radius. Throws std::invalid_argument for mismatched pictures.
ImageDifference imageDifference(const cv::Mat& experimentBright, const cv::Mat& residence, const DrumGeometry& drum,
                                double drumRadiusM, const ImageDifferenceSettings& settings = {});

nlohmann::json toJson(const ImageDifference& d, const ImageDifferenceSettings& settings);

}  // namespace powdertwin::drum
