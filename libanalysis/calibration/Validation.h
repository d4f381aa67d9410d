// SPDX-License-Identifier: Apache-2.0
#pragma once
// How well a calibrated set predicts each drum measurement: the conditions it was fitted to and
// those it never saw (held out), each simulated with the set, compared as the publishers of the
// GranuDrum data compare (the image difference) and as the paper does (centroid shift, angle
// difference), with the overlay of the two pictures for a report.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "libanalysis/calibration/Condition.h"

namespace powdertwin::calibration {

struct ConditionCheck {
  std::string label;
  double rpm = 0.0;
  bool fitted = true;           // false: held out of the calibration
  bool failed = false;
  std::string error;
  double imageDifferenceMm2 = NAN;
  cv::Point2d centroidShiftR{NAN, NAN};  // simulation minus measurement, drum radii (image axes)
  double centroidShiftMm = NAN;          // its length
  double angleDifferenceDeg = NAN;       // simulation minus measurement
  double wallSeconds = 0.0;
  std::vector<std::string> warnings;     // the simulated bed's drift
  cv::Mat overlay;                       // BGR: the thresholded photograph and residence picture
};

// Simulates every condition with `set`, `parallel` at once. A failed simulation is reported in
// its entry, not thrown.
std::vector<ConditionCheck> checkConditions(const std::vector<std::shared_ptr<const DrumCondition>>& conditions,
                                            const std::vector<bool>& fitted, const params::ParameterSet& set,
                                            int parallel, const std::atomic<bool>* cancel = nullptr);

nlohmann::json toJson(const ConditionCheck& c);

}  // namespace powdertwin::calibration
