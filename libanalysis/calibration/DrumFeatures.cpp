// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/DrumFeatures.h"

#include <algorithm>
#include <cmath>

#include "libanalysis/common/BlockStandardError.h"

namespace powdertwin::calibration {

double blockStandardError(const std::vector<double>& series, int blocks) {
  return stats::blockStandardError(series, blocks);
}

DrumFeatures drumFeatures(const drum::DrumAnalysis& a) {
  std::vector<double> cx, cy, angle, flowing, fill, shape;
  for (const auto& f : a.perFrame) {
    const bool bed = f.moments.valid();
    cx.push_back(bed ? f.moments.centroidR.x : NAN);
    cy.push_back(bed ? f.moments.centroidR.y : NAN);
    fill.push_back(bed ? f.moments.fillFraction : NAN);
    const bool surface = f.surface.valid;
    angle.push_back(surface ? f.surface.angleDeg : NAN);
    flowing.push_back(surface ? f.surface.flowingAngleDeg : NAN);
    shape.push_back(surface ? f.surface.sShape : NAN);
  }
  DrumFeatures d;
  d.frames = a.frames;
  d.centroidX = {a.centroidR.x, std::max(kCentroidNoiseFloor, blockStandardError(cx))};
  d.centroidY = {a.centroidR.y, std::max(kCentroidNoiseFloor, blockStandardError(cy))};
  d.angleDeg = {a.angleDeg, std::max(kAngleNoiseFloor, blockStandardError(angle))};
  d.flowingAngleDeg = {a.flowingAngleDeg, std::max(kAngleNoiseFloor, blockStandardError(flowing))};
  d.fill = {a.fillFraction, std::max(kFillNoiseFloor, blockStandardError(fill))};
  d.sShape = {a.sShape, std::max(0.005, blockStandardError(shape))};
  d.avalancheRateHz = a.avalanches.frequencyHz;
  return d;
}

nlohmann::json toJson(const DrumFeatures& f) {
  const auto m = [](const Measured& x) { return nlohmann::json{{"value", x.value}, {"noise", x.noise}}; };
  return {{"centroid_x_r", m(f.centroidX)}, {"centroid_y_r", m(f.centroidY)}, {"angle_deg", m(f.angleDeg)},
          {"flowing_angle_deg", m(f.flowingAngleDeg)}, {"fill", m(f.fill)}, {"s_shape", m(f.sShape)},
          {"avalanche_rate_hz", f.avalancheRateHz}, {"frames", f.frames}};
}

}  // namespace powdertwin::calibration
