// SPDX-License-Identifier: Apache-2.0
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <condition_variable>
#include <mutex>

#include "libanalysis/calibration/Condition.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/params/ParameterNames.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::calibration {

// The steady bed the first simulation left (a checkpoint in a folder of its own, removed with
// the condition), and what it fits: the particles and the conditions.
struct DrumCondition::SteadyBed {
  enum class State { None, Making, Ready };
  std::mutex mutex;
  std::condition_variable changed;
  State state = State::None;
  std::string key;
  std::filesystem::path folder;
  ~SteadyBed() {
    std::error_code ec;
    if (!folder.empty()) std::filesystem::remove_all(folder, ec);
  }
  std::filesystem::path file() {
    if (folder.empty()) {
      std::string pattern = (std::filesystem::temp_directory_path() / "powdertwin-steady-bed-XXXXXX").string();
      if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a folder for the steady bed");
      folder = pattern;
    }
    return folder / "bed.checkpoint";
  }
};

namespace {

// A steady bed serves a set with the same particles (sizes, density, stiffness) at the same
// conditions; the contact parameters may differ.
std::string bedKey(const params::ParameterSet& set, const twin::DrumConditions& c) {
  return params::toJson(set)["particles"].dump() + twin::toJson(c).dump();
}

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
                             exchange::Backend backend, double reuseBedSeconds)
    : video_(std::move(video)),
      conditions_(conditions),
      backend_(std::move(backend)),
      reuseBedSeconds_(reuseBedSeconds),
      bed_(std::make_shared<SteadyBed>()) {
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
  auto c = std::make_shared<DrumCondition>(*this);
  c->bed_ = std::make_shared<SteadyBed>();  // a steady bed of its own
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

  // The steady bed: take it, wait for it, or make it.
  bool making = false;
  if (reuseBedSeconds_ > 0 && exchange::isEmbeddedLocal(backend_)) {
    const std::string key = bedKey(set, c);
    std::unique_lock lock(bed_->mutex);
    bed_->changed.wait(lock, [&] { return bed_->state != SteadyBed::State::Making; });
    const std::filesystem::path file = bed_->file();
    if (bed_->state == SteadyBed::State::Ready && bed_->key == key) {
      const auto spin = std::llround(c.spinUp / c.timeStep);
      const auto from = std::max<std::int64_t>(0, spin - std::llround(reuseBedSeconds_ / c.timeStep));
      hooks.resume = [file, from](dem::DrumScene& scene) {
        scene.sim.loadCheckpoint(file);
        return twin::DrumRunPoint{"spin-up", from};
      };
    } else if (bed_->state == SteadyBed::State::None) {
      bed_->state = SteadyBed::State::Making;
      bed_->key = key;
      making = true;
      hooks.finished = [file](const dem::DrumScene& scene) { scene.sim.saveCheckpoint(file, "steady bed"); };
    }
  }
  // Whatever happens to the run, a bed being made is made or given up, and the waiting told.
  struct Release {
    SteadyBed* bed;
    bool making;
    bool done = false;
    ~Release() {
      if (!making) return;
      {
        const std::lock_guard lock(bed->mutex);
        bed->state = done ? SteadyBed::State::Ready : SteadyBed::State::None;
      }
      bed->changed.notify_all();
    }
  } release{bed_.get(), making};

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
              {"steady_bed", hooks.resume ? "reused" : making ? "made" : "none"}};
  s.drum = r.analysis;
  s.residence = r.residence;
  return s;
}

}  // namespace powdertwin::calibration
