// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/drum/DrumComparison.h"

#include <cmath>

#include "libanalysis/drum/DrumCircleMap.h"

namespace powdertwin::drum {

cv::Mat simulationMaskOnExperiment(const DrumAnalysis& e, const DrumAnalysis& s) {
  return simulationMaskOnExperiment(e, s.drum, s.meanMask());
}

cv::Mat simulationMaskOnExperiment(const DrumAnalysis& e, const DrumGeometry& sd, const cv::Mat& sim) {
  return ontoDrumCircle(sim, sd, e.imageSize, e.drum, cv::INTER_NEAREST);
}

DrumComparison compareDrums(const DrumAnalysis& e, const DrumAnalysis& s) {
  DrumComparison c;
  c.experimentPx = e.centroidPx;
  // The simulation's centroid in the experiment's picture, by the transform that takes its drum
  // circle onto the experiment's (the overlay's): the paper's deviation compares pixel positions,
  // which only means something in one frame. With the same camera this is the centroid itself.
  c.simulationPx = {e.drum.cx + s.centroidR.x * e.drum.r, e.drum.cy + s.centroidR.y * e.drum.r};
  auto pct = [](double sim, double exp) { return exp != 0 ? (sim - exp) / exp * 100.0 : std::nan(""); };
  c.deviationPercent = {pct(c.simulationPx.x, e.centroidPx.x), pct(c.simulationPx.y, e.centroidPx.y)};
  c.shiftR = s.centroidR - e.centroidR;
  cv::Mat diff;
  cv::bitwise_xor(e.meanMask(), simulationMaskOnExperiment(e, s), diff);
  c.mismatchAreaPx = cv::countNonZero(diff);
  c.mismatchFraction = c.mismatchAreaPx / (M_PI * e.drum.r * e.drum.r);
  c.angleDifferenceDeg = s.angleDeg - e.angleDeg;
  c.flowingAngleDifferenceDeg = s.flowingAngleDeg - e.flowingAngleDeg;
  c.expansionDifference = e.fillFraction > 0 ? s.fillFraction / e.fillFraction - 1.0 : std::nan("");
  return c;
}

nlohmann::json toJson(const DrumComparison& c) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"experiment_centroid_px", {c.experimentPx.x, c.experimentPx.y}},
          {"simulation_centroid_px", {c.simulationPx.x, c.simulationPx.y}},
          {"centroid_deviation_percent", {num(c.deviationPercent.x), num(c.deviationPercent.y)}},
          {"centroid_shift_r", {c.shiftR.x, c.shiftR.y}},
          {"mismatch_area_px", c.mismatchAreaPx},
          {"mismatch_fraction", c.mismatchFraction},
          {"angle_difference_deg", num(c.angleDifferenceDeg)},
          {"flowing_angle_difference_deg", num(c.flowingAngleDifferenceDeg)},
          {"expansion_difference", num(c.expansionDifference)}};
}

}  // namespace powdertwin::drum
