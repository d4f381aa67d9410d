// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/scenes/DrumScene.h"

namespace powdertwin::calibration {

namespace {

// The group of each drum observation in the objective.
const char* groupOf(const std::string& name) {
  if (name == "centroid_x_r" || name == "centroid_y_r") return "centroid";
  if (name == "angle_deg") return "angle";
  if (name == "mismatch") return "mismatch";
  if (name == "image_difference_mm2") return "image";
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

// The value and noise of a named feature of an analysis (not the distances).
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

double imageDifferenceScaleMm2(const DrumCondition& condition) {
  return 2.0 * std::sqrt(condition.comparison().radiusSquaredFraction) * condition.conditions().radius * 1e3 * 1.0;
}

DrumCondition::DrumCondition(std::filesystem::path video, double rpm, twin::DrumConditions conditions,
                             exchange::Backend backend, double reuseBedSeconds, std::shared_ptr<DrumBeds> beds,
                             std::vector<double> startSpeeds)
    : video_(std::move(video)),
      conditions_(conditions),
      backend_(std::move(backend)),
      reuseBedSeconds_(reuseBedSeconds),
      beds_(beds ? std::move(beds) : std::make_shared<DrumBeds>()),
      startSpeeds_(std::move(startSpeeds)) {
  conditions_.rpm = rpm;
  drum::DrumAnalysisOptions options;
  options.rpm = rpm;
  options.radiusM = conditions_.radius;
  measured_ = drum::analyzeDrum(video_.string(), options);
  features_ = drumFeatures(measured_);
  camera_ = twin::matchedCamera(measured_, conditions_.radius);
  const twin::Instrument* instrument = twin::findInstrument(conditions_.instrument);
  comparison_ = (instrument ? *instrument : twin::defaultInstrument()).comparison;
  measuredBright_ = drum::powderBrightPicture(measured_);
  if (measured_.fps > 0) conditions_.fps = measured_.fps;
  base_ = conditions_;
  observe(defaultObservations());
}

void DrumCondition::observe(std::vector<std::string> names) {
  // A photograph is compared as its publishers compare it, besides.
  if (photograph() && std::find(names.begin(), names.end(), "image_difference_mm2") == names.end())
    names.push_back("image_difference_mm2");
  observations_.clear();
  for (const auto& name : names) {
    const char* group = groupOf(name);
    if (!group) throw std::invalid_argument("drum condition: no observation '" + name + "'");
    if (name == "mismatch") {
      observations_.push_back({name, group, 0.0, kMismatchScale, true});
    } else if (name == "image_difference_mm2") {
      observations_.push_back({name, group, 0.0, imageDifferenceScaleMm2(*this), true});
    } else {
      const Measured v = featureOf(name, features_, measured_);
      observations_.push_back({name, group, v.value, v.noise, false});
    }
  }
}

std::shared_ptr<const Condition> DrumCondition::variant(const ConditionVariant& v) const {
  // The variant shares the store of beds: a bed's key holds the seed, fill and run it was made with.
  auto c = std::make_shared<DrumCondition>(*this);
  if (!v.observations.empty()) c->observe(v.observations);
  if (v.seed) c->conditions_.seed = *v.seed;
  if (v.fill) c->conditions_.fill = *v.fill;
  if (v.spinUp) c->conditions_.spinUp = *v.spinUp;
  if (v.record) c->conditions_.record = *v.record;
  return c;
}

std::string DrumCondition::variantKey() const {
  std::string key, own;
  for (const auto& o : observations_) key += o.name + ",";
  for (const auto& n : defaultObservations()) own += n + ",";
  if (photograph()) own += "image_difference_mm2,";
  if (key == own) key.clear();
  const nlohmann::json now = twin::toJson(conditions_), base = twin::toJson(base_);
  if (now != base) key += now.dump();
  return key;
}

nlohmann::json DrumCondition::simulationSetup() const {
  nlohmann::json j = {{"video", video_.string()}, {"conditions", twin::toJson(conditions_)},
                      {"backend", exchange::backendName(backend_.kind)}};
  if (reuseBedSeconds_ > 0) j["reuse_bed_s"] = reuseBedSeconds_;
  return j;
}

std::string DrumCondition::label() const {
  char rpm[32];
  std::snprintf(rpm, sizeof rpm, "%g", conditions_.rpm);
  return video_.filename().string() + " (" + rpm + " rpm)";
}

drum::ImageDifference DrumCondition::imageDifference(const cv::Mat& residence) const {
  return drum::imageDifference(measuredBright_, residence, measured_.drum, conditions_.radius, comparison_);
}

Simulated DrumCondition::simulate(const params::ParameterSet& set, int threads, const std::atomic<bool>* cancel) const {
  twin::DrumConditions c = conditions_;
  c.threads = threads;
  // A free particle count rides in the set's drum section.
  if (const double n = params::getParameter(set, params::kParticleCount); n > 0) c.particles = std::llround(n);
  twin::DrumTwinHooks hooks;
  hooks.cancel = cancel;

  // The beds: this speed's steady bed, or (its first simulation) the nearest fitted speed's or
  // the settled bed every speed shares.
  std::string from = "fill";
  DrumBeds::Claim own;
  if (reuseBedSeconds_ > 0 && exchange::isEmbeddedLocal(backend_)) {
    const auto spin = std::llround(c.spinUp / c.timeStep);
    const auto shortSpin = std::max<std::int64_t>(0, spin - std::llround(reuseBedSeconds_ / c.timeStep));
    const double signedRpm = c.clockwise ? c.rpm : -c.rpm;
    const auto turnFrom = [&](const std::filesystem::path& file, bool otherSpeed) {
      hooks.resume = [file, shortSpin, otherSpeed, signedRpm](dem::DrumScene& scene) {
        scene.sim.loadCheckpoint(file);
        if (otherSpeed) dem::startRotation(scene, signedRpm);
        return twin::DrumRunPoint{"spin-up", shortSpin};
      };
      hooks.recordUntilSteady = true;
    };
    own = beds_->steady(set, c);
    if (own.ready) {
      turnFrom(own.file, false);
      from = "steady bed";
    } else {
      if (!startSpeeds_.empty()) {
        double nearest = startSpeeds_.front();
        for (double v : startSpeeds_)
          if (std::fabs(std::log(v / c.rpm)) < std::fabs(std::log(nearest / c.rpm))) nearest = v;
        twin::DrumConditions o = c;
        o.rpm = nearest;
        const DrumBeds::Claim other = beds_->steady(set, o, false);
        if (other.ready) {
          turnFrom(other.file, true);
          char buf[64];
          std::snprintf(buf, sizeof buf, "steady bed at %g rpm", nearest);
          from = buf;
        }
      }
      if (!hooks.resume) {
        std::filesystem::path settled;
        try {
          settled = beds_->settled(set, c, cancel);
        } catch (...) {
          beds_->made(own, false);
          throw;
        }
        if (settled.empty()) {
          beds_->made(own, false);
          return {};
        }
        hooks.settled = [settled](dem::DrumScene& scene) { scene.sim.loadCheckpoint(settled); };
        from = "settled bed";
      }
      hooks.finished = [own](const dem::DrumScene& scene) { scene.sim.saveCheckpoint(own.file, own.metadata); };
    }
  }
  // Whatever happens to the run, a bed being made is made or given up, and the waiting told.
  struct Release {
    DrumBeds& beds;
    const DrumBeds::Claim& claim;
    bool done = false;
    ~Release() { beds.made(claim, done); }
  } release{*beds_, own};

  const twin::DrumTwinResult r = exchange::runDrumOn(backend_, set, c, camera_, hooks);
  Simulated s;
  s.wallSeconds = r.wallSeconds;
  if (r.cancelled) return s;
  release.done = true;
  const DrumFeatures f = drumFeatures(r.analysis);
  const drum::DrumComparison cmp = drum::compareDrums(measured_, r.analysis);
  const drum::ImageDifference image = imageDifference(r.residence);
  for (const auto& o : observations_) {
    if (o.name == "mismatch") {
      s.values.push_back(cmp.mismatchFraction);
      s.noise.push_back(0.0);
    } else if (o.name == "image_difference_mm2") {
      s.values.push_back(image.areaMm2);
      s.noise.push_back(0.0);
    } else {
      const Measured v = featureOf(o.name, f, r.analysis);
      s.values.push_back(v.value);
      s.noise.push_back(v.noise);
    }
  }
  s.detail = {{"features", toJson(f)},
              {"comparison", drum::toJson(cmp)},
              {"image_difference_mm2", image.areaMm2},
              {"drift", drum::toJson(r.drift)},
              {"particles", r.particles},
              {"steady_bed", own.ready ? "reused" : own.make ? "made" : "none"},
              {"started_from", from},
              {"steps", {{"settling", r.settlingSteps}, {"spin_up", r.spinUpSteps}, {"total", r.steps}}},
              {"recordings", r.recordings}};
  s.drum = r.analysis;
  s.residence = r.residence;
  return s;
}

}  // namespace powdertwin::calibration
