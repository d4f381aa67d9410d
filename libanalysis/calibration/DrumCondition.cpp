// SPDX-License-Identifier: Apache-2.0
#include <cmath>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/drum/DrumComparison.h"

namespace powdertwin::calibration {

DrumCondition::DrumCondition(std::filesystem::path video, double rpm, twin::DrumConditions conditions,
                             exchange::Backend backend)
    : video_(std::move(video)), conditions_(conditions), backend_(std::move(backend)) {
  conditions_.rpm = rpm;
  drum::DrumAnalysisOptions options;
  options.rpm = rpm;
  options.radiusM = conditions_.radius;
  measured_ = drum::analyzeDrum(video_.string(), options);
  features_ = drumFeatures(measured_);
  camera_ = twin::matchedCamera(measured_, conditions_.radius);
  if (measured_.fps > 0) conditions_.fps = measured_.fps;
  observations_ = {{"centroid_x_r", "centroid", features_.centroidX.value, features_.centroidX.noise, false},
                   {"centroid_y_r", "centroid", features_.centroidY.value, features_.centroidY.noise, false},
                   {"angle_deg", "angle", features_.angleDeg.value, features_.angleDeg.noise, false},
                   {"mismatch", "mismatch", 0.0, kMismatchScale, true}};
}

nlohmann::json DrumCondition::simulationSetup() const {
  return {{"video", video_.string()}, {"conditions", twin::toJson(conditions_)}, {"backend", exchange::backendName(backend_.kind)}};
}

std::string DrumCondition::label() const {
  char rpm[32];
  std::snprintf(rpm, sizeof rpm, "%g", conditions_.rpm);
  return video_.filename().string() + " (" + rpm + " rpm)";
}

Simulated DrumCondition::simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const {
  twin::DrumConditions c = conditions_;
  c.threads = threads;
  twin::DrumTwinHooks hooks;
  hooks.cancel = cancel;
  const twin::DrumTwinResult r = exchange::runDrumOn(backend_, set, c, camera_, hooks);
  Simulated s;
  s.wallSeconds = r.wallSeconds;
  if (r.cancelled) return s;
  const DrumFeatures f = drumFeatures(r.analysis);
  const drum::DrumComparison cmp = drum::compareDrums(measured_, r.analysis);
  s.values = {f.centroidX.value, f.centroidY.value, f.angleDeg.value, cmp.mismatchFraction};
  s.noise = {f.centroidX.noise, f.centroidY.noise, f.angleDeg.noise, 0.0};
  s.detail = {{"features", toJson(f)}, {"comparison", drum::toJson(cmp)}};
  s.drum = r.analysis;
  return s;
}

}  // namespace powdertwin::calibration
