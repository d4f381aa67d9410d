// SPDX-License-Identifier: Apache-2.0
#pragma once
// Overlay pictures in the style of the paper's Figures 8-10: experiment bed light gray,
// simulation bed black, both outlines drawn (experiment orange, simulation blue, so each stays
// visible on the other's area), on a white drum.
#include <opencv2/core.hpp>

#include "libanalysis/drum/DrumGeometry.h"

namespace powdertwin::drum {

// Masks: CV_8U, 255 = bed, same size. Returns a BGR image of that size.
cv::Mat overlayBeds(const cv::Mat& experimentMask, const cv::Mat& simulationMask, const DrumGeometry& drum);

// Three panels side by side: experiment frame, simulation frame (each with its bed outline)
// and the overlay, with captions.
cv::Mat sideBySide(const cv::Mat& experimentFrame, const cv::Mat& experimentMask, const cv::Mat& simulationFrame,
                   const cv::Mat& simulationMask, const DrumGeometry& drum);

}  // namespace powdertwin::drum
