// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <stdexcept>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/drum/DrumComparison.h"

namespace powdertwin::calibration {

namespace {

// The group of each drum observation in the objective.
const char* groupOf(const std::string& name) {
  if (name == "centroid_x_r" || name == "centroid_y_r") return "centroid";
  if (name == "angle_deg") return "angle";
  if (name == "mismatch") return "mismatch";
  if (name == "fill") return "fill";
  if (name == "flowing_angle_deg") return "flowing_angle";
  if (name == "s_shape") return "s_shape";
  if (name == "avalanche_rate_hz") return "avalanches";
  return nullptr;
}

// Avalanches are counted: the noise of a rate is sqrt(n) events (at least one) over the recorded time.
double avalancheNoise(const drum::DrumAnalysis& a) {
  const double seconds = a.fps > 0 && a.frames > 1 ? static_cast<double>(a.frames - 1) / a.fps : 1.0;
  return std::sqrt(std::max(1.0, a.avalanches.frequencyHz * seconds)) / seconds;
}

// The value and noise of a named feature of an analysis.
Measured featureOf(const std::string& name, const DrumFeatures& f, const drum::DrumAnalysis& a) {
  if (name == "centroid_x_r") return f.centroidX;
  if (name == "centroid_y_r") return f.centroidY;
  if (name == "angle_deg") return f.angleDeg;
  if (name == "fill") return f.fill;
  if (name == "flowing_angle_deg") return f.flowingAngleDeg;
  if (name == "s_shape") return f.sShape;
  if (name == "avalanche_rate_hz") return {f.avalancheRateHz, avalancheNoise(a)};
  throw std::invalid_argument("drum condition: no observation '" + name + "'");
}

}  // namespace

const std::vector<std::string>& DrumCondition::defaultObservations() {
  static const std::vector<std::string> names{"centroid_x_r", "centroid_y_r", "angle_deg", "mismatch"};
  return names;
}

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
  base_ = conditions_;
  observe(defaultObservations());
}

void DrumCondition::observe(const std::vector<std::string>& names) {
  observations_.clear();
  for (const auto& name : names) {
    const char* group = groupOf(name);
    if (!group) throw std::invalid_argument("drum condition: no observation '" + name + "'");
    if (name == "mismatch") {
      observations_.push_back({name, group, 0.0, kMismatchScale, true});
    } else {
      const Measured m = featureOf(name, features_, measured_);
      observations_.push_back({name, group, m.value, m.noise, false});
    }
  }
}

std::shared_ptr<const Condition> DrumCondition::variant(const ConditionVariant& v) const {
  auto c = std::make_shared<DrumCondition>(*this);
  if (!v.observations.empty()) c->observe(v.observations);
  if (v.seed) c->conditions_.seed = *v.seed;
  if (v.fill) c->conditions_.fill = *v.fill;
  if (v.spinUp) c->conditions_.spinUp = *v.spinUp;
  if (v.record) c->conditions_.record = *v.record;
  return c;
}

std::string DrumCondition::variantKey() const {
  std::string key;
  for (const auto& o : observations_) key += o.name + ",";
  if (key == "centroid_x_r,centroid_y_r,angle_deg,mismatch,") key.clear();
  const nlohmann::json now = twin::toJson(conditions_), base = twin::toJson(base_);
  if (now != base) key += now.dump();
  return key;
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
  for (const auto& o : observations_) {
    if (o.name == "mismatch") {
      s.values.push_back(cmp.mismatchFraction);
      s.noise.push_back(0.0);
    } else {
      const Measured m = featureOf(o.name, f, r.analysis);
      s.values.push_back(m.value);
      s.noise.push_back(m.noise);
    }
  }
  s.detail = {{"features", toJson(f)}, {"comparison", drum::toJson(cmp)}};
  s.drum = r.analysis;
  return s;
}

}  // namespace powdertwin::calibration
