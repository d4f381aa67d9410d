// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/DrumFeatures.h"

#include <algorithm>
#include <cmath>

namespace powdertwin::calibration {

double blockStandardError(const std::vector<double>& series, int blocks) {
  std::vector<double> v;
  for (double x : series)
    if (std::isfinite(x)) v.push_back(x);
  if (blocks < 2 || v.size() < static_cast<std::size_t>(2 * blocks)) {
    // Too short for blocks: the plain standard error, which underestimates correlated noise.
    if (v.size() < 2) return 0.0;
    double m = 0, s = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  }
  std::vector<double> means;
  const std::size_t n = v.size();
  for (int b = 0; b < blocks; ++b) {
    const std::size_t lo = n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks);
    const std::size_t hi = n * static_cast<std::size_t>(b + 1) / static_cast<std::size_t>(blocks);
    double s = 0;
    for (std::size_t i = lo; i < hi; ++i) s += v[i];
    means.push_back(s / static_cast<double>(hi - lo));
  }
  double m = 0, s = 0;
  for (double x : means) m += x;
  m /= static_cast<double>(blocks);
  for (double x : means) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(blocks - 1) / static_cast<double>(blocks));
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
