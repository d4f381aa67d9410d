// SPDX-License-Identifier: Apache-2.0
#pragma once
// Experiment versus simulation, both analysed the same way (DrumAnalysis):
//  - deviation of the time-averaged bed centroid per axis in %, (sim - exp) / exp x 100 of the
//    image-pixel coordinates, as the paper's Tables 5-7 report it; and the same shift in drum
//    radii, which does not depend on where the image origin lies;
//  - the area of pixels where the two time-averaged bed masks differ (experiment's pixels, the
//    simulation's mask mapped onto the experiment's drum circle when the cameras differ);
//  - the dynamic and flowing angle differences and the expansion of the simulated bed relative
//    to the experimental one (fill_sim / fill_exp - 1).
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumAnalysis.h"

namespace powdertwin::drum {

struct DrumComparison {
  // Centroids in the experiment's picture: the simulation's is carried there by the similarity
  // that takes its drum circle onto the experiment's (the identity for the same camera).
  cv::Point2d experimentPx, simulationPx;
  cv::Point2d deviationPercent;   // per axis, signed, of those pixel positions (paper Tables 5-7)
  cv::Point2d shiftR;             // simulation minus experiment, drum radii, x right, y down
  double mismatchAreaPx = 0.0;    // experiment-image pixels where exactly one mask is bed
  double mismatchFraction = 0.0;  // of the drum's disc
  double angleDifferenceDeg = 0.0;         // sim - exp
  double flowingAngleDifferenceDeg = 0.0;  // sim - exp
  double expansionDifference = 0.0;        // fill_sim / fill_exp - 1
};

// The simulation's time-averaged mask warped onto the experiment's image and drum circle.
cv::Mat simulationMaskOnExperiment(const DrumAnalysis& experiment, const DrumAnalysis& simulation);
// Any mask of the simulation's image (one frame's bed, CV_8U full size) warped the same way.
cv::Mat simulationMaskOnExperiment(const DrumAnalysis& experiment, const DrumGeometry& simulationDrum,
                                   const cv::Mat& simulationMask);

DrumComparison compareDrums(const DrumAnalysis& experiment, const DrumAnalysis& simulation);

nlohmann::json toJson(const DrumComparison& c);

}  // namespace powdertwin::drum
