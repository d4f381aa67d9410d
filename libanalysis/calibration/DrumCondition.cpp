// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <cstdio>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/scenes/DrumScene.h"

namespace powdertwin::calibration {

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
  observations_ = {{"centroid_x_r", "centroid", features_.centroidX.value, features_.centroidX.noise, false},
                   {"centroid_y_r", "centroid", features_.centroidY.value, features_.centroidY.noise, false},
                   {"angle_deg", "angle", features_.angleDeg.value, features_.angleDeg.noise, false},
                   {"mismatch", "mismatch", 0.0, kMismatchScale, true}};
  // A photograph is compared as its publishers compare it, besides.
  if (photograph())
    observations_.push_back({"image_difference_mm2", "image", 0.0, imageDifferenceScaleMm2(*this), true});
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
  s.values = {f.centroidX.value, f.centroidY.value, f.angleDeg.value, cmp.mismatchFraction};
  s.noise = {f.centroidX.noise, f.centroidY.noise, f.angleDeg.noise, 0.0};
  if (photograph()) {
    s.values.push_back(image.areaMm2);
    s.noise.push_back(0.0);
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
