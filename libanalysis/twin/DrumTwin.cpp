// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/DrumTwin.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <numeric>

#include "libanalysis/common/Units.h"
#include "libanalysis/drum/ResidencePicture.h"
#include "libdem/core/Errors.h"
#include "libdem/sim/FrameRecording.h"

namespace powdertwin::twin {

using nlohmann::json;
using units::Dimension;

DrumConditions withInstrument(DrumConditions c, const Instrument& i) {
  c.instrument = i.name;
  c.radius = i.radius;
  c.length = i.length;
  c.endWallsTurn = i.endWallsTurn;
  c.clockwise = i.clockwise;
  return c;
}

drum::DrumCamera conditionsCamera(const DrumConditions& c) {
  const Instrument* i = findInstrument(c.instrument);
  drum::DrumCamera cam = i ? i->camera : defaultInstrument().camera;
  cam.drumRadiusM = c.radius;
  return cam;
}

DrumConditions drumConditionsFromJson(JsonFields f, DrumConditions c) {
  if (f.has("instrument")) {
    const std::string name = f.string("instrument", c.instrument);
    const Instrument* i = findInstrument(name);
    if (!i) f.fail("instrument", "unknown instrument '" + name + "' (known: " + instrumentNames() + ")");
    c = withInstrument(c, *i);
  }
  c.radius = f.quantity("radius", Dimension::Length, c.radius);
  c.length = f.quantity("length", Dimension::Length, c.length);
  c.endWallsTurn = f.boolean("end_walls_turn", c.endWallsTurn);
  c.clockwise = f.boolean("clockwise", c.clockwise);
  c.fill = f.number("fill", c.fill);
  c.packingFraction = f.number("packing_fraction", c.packingFraction);
  const std::uint64_t particles = f.unsignedInteger("particles", static_cast<std::uint64_t>(c.particles));
  if (particles > 50'000'000) f.fail("particles", "expected at most 50 million particles (0: from the fill)");
  c.particles = static_cast<std::int64_t>(particles);
  c.rpm = f.number("rpm", c.rpm);
  c.spinUp = f.quantity("spin_up", Dimension::Time, c.spinUp);
  c.record = f.quantity("record", Dimension::Time, c.record);
  c.fps = f.number("fps", c.fps);
  c.timeStep = f.quantity("time_step", Dimension::Time, c.timeStep);
  c.settleTime = f.quantity("settle_time", Dimension::Time, c.settleTime);
  c.skin = f.quantity("skin", Dimension::Length, c.skin);
  c.seed = f.unsignedInteger("seed", c.seed);
  f.finish();
  return c;
}

DrumConditions drumConditions(const params::ParameterSet& set, DrumConditions base) {
  if (!set.scenes.contains("drum")) return base;
  return drumConditionsFromJson(JsonFields(set.scenes["drum"], set.name.empty() ? "parameter set" : set.name,
                                           "scenes.drum"),
                                base);
}

json toJson(const DrumConditions& c) {
  using units::formatQuantity;
  return {{"instrument", c.instrument},
          {"radius", formatQuantity(c.radius, Dimension::Length)},
          {"length", formatQuantity(c.length, Dimension::Length)},
          {"end_walls_turn", c.endWallsTurn},
          {"clockwise", c.clockwise},
          {"fill", c.fill},
          {"packing_fraction", c.packingFraction},
          {"particles", c.particles},
          {"rpm", c.rpm},
          {"spin_up", formatQuantity(c.spinUp, Dimension::Time)},
          {"record", formatQuantity(c.record, Dimension::Time)},
          {"fps", c.fps},
          {"time_step", formatQuantity(c.timeStep, Dimension::Time)},
          {"settle_time", formatQuantity(c.settleTime, Dimension::Time)},
          {"skin", formatQuantity(c.skin, Dimension::Length)},
          {"seed", c.seed}};
}

dem::DrumParameters drumParameters(const params::ParameterSet& set, const DrumConditions& c) {
  dem::DrumParameters p;
  p.radius = c.radius;
  p.length = c.length;
  const auto& sizes = set.particles.sizes;
  if (sizes.size() == 1) {
    p.particleDiameter = sizes.front().diameter;
  } else {
    for (const auto& s : sizes) p.sizeClasses.emplace_back(s.diameter, s.massFraction);
    p.particleDiameter = std::cbrt(6.0 / 3.14159265358979323846 * params::meanParticleVolume(set.particles));
  }
  p.density = set.particles.density;
  p.youngsModulus = set.particles.youngsModulus;
  p.poissonRatio = set.particles.poissonRatio;
  p.particle = set.particleParticle;
  p.cylinder = set.wall;
  p.endWalls = set.endWalls;
  p.drag.alphaCG = set.drag.alphaCG;
  p.drag.airDensity = set.drag.airDensity;
  p.drag.airViscosity = set.drag.airViscosity;
  p.airTurnsWithDrum = set.drag.frame == params::AirFrame::Drum;
  p.fill = c.fill;
  p.packingFraction = c.packingFraction;
  p.particleCount = c.particles;
  p.endWallsTurn = c.endWallsTurn;
  p.timeStep = c.timeStep;
  p.forceTimeStep = c.forceTimeStep;
  p.threads = c.threads;
  p.seed = c.seed;
  p.settleTime = c.settleTime;
  p.skin = c.skin;
  return p;
}

params::ParameterSet withDrumConditions(params::ParameterSet set, const DrumConditions& c) {
  set.scenes["drum"] = toJson(c);
  return set;
}

drum::DrumCamera defaultTwinCamera(double drumRadiusM) {
  drum::DrumCamera cam;
  cam.drumRadiusM = drumRadiusM;
  return cam;
}

drum::DrumCamera matchedCamera(const drum::DrumAnalysis& lab, double drumRadiusM) {
  drum::DrumCamera cam = defaultTwinCamera(drumRadiusM);
  cam.image = lab.imageSize;
  cam.centrePx = {lab.drum.cx, lab.drum.cy};
  // The rim keeps its proportion to the drum (14 px at 170 px by default).
  cam.rimWidthPx = cam.rimWidthPx / cam.drumRadiusPx * lab.drum.r;
  cam.drumRadiusPx = lab.drum.r;
  if (!lab.darkBed) std::swap(cam.emptyLevel, cam.powderLevel);
  return cam;
}

namespace {

void checkConditions(const DrumConditions& c) {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw dem::ParameterError("drum twin: " + what);
  };
  need(std::isfinite(c.rpm) && std::fabs(c.rpm) <= 1e4, "rpm must be a number within +-10000");
  need(std::isfinite(c.spinUp) && c.spinUp >= 0.0, "spin-up must be >= 0 s");
  need(std::isfinite(c.record) && c.record > 0.0, "the recorded time must be positive (s)");
  need(std::isfinite(c.fps) && c.fps > 0.0 && c.fps <= 1e5, "fps must lie in (0, 100000]");
}

}  // namespace

std::vector<drum::DrumParticle> cameraParticles(const dem::Snapshot& s) {
  std::vector<drum::DrumParticle> out(s.position.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {s.position[i].x(), s.position[i].y(), s.position[i].z(), s.radius[i]};
  return out;
}

cv::Mat renderTwinFrame(const dem::Snapshot& state, const drum::DrumCamera& camera, long index) {
  return drum::renderDrumFrame(cameraParticles(state), camera, index);
}

drum::DrumAnalysis analyzeTwinFrames(const std::vector<cv::Mat>& gray, const DrumConditions& c,
                                     const drum::DrumCamera& camera, const std::string& source) {
  drum::DrumAnalysisOptions options;
  options.drum = camera.drum();
  options.rpm = c.rpm;
  options.radiusM = c.radius;
  return drum::analyzeFrames(gray, c.fps, options, source);
}

std::string spinUpWarning(const DrumConditions& c) {
  const double turned = std::fabs(c.rpm) * 6.0 * c.spinUp;  // degrees
  if (turned >= 90.0 || c.rpm == 0.0) return "";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the spin-up is short for %g rpm: the drum turns %.0f deg in %.3g s; a bed from rest needs about a "
                "quarter turn (--spin-up %.2f s or more)",
                c.rpm, turned, c.spinUp, 90.0 / (std::fabs(c.rpm) * 6.0));
  return buf;
}

DrumTwinResult runDrumTwin(const params::ParameterSet& set, const DrumConditions& c, const drum::DrumCamera& camera,
                           const DrumTwinHooks& hooks) {
  checkConditions(c);
  const auto t0 = std::chrono::steady_clock::now();
  dem::DrumScene scene = dem::buildDrum(drumParameters(set, c));
  DrumTwinResult result;
  result.particles = scene.sim.particleCount();
  const double dt = c.timeStep;
  // Progress and checkpoints of a phase whose first `offset` steps ran before (a resumed run).
  const auto phase = [&](const char* name, std::int64_t offset = 0, bool saves = false) {
    dem::RunControl rc;
    rc.cancel = hooks.cancel;
    rc.progressInterval = 250;
    const bool keep = saves && hooks.checkpoint;
    if (hooks.progress || hooks.watch || keep)
      rc.progress = [&hooks, &scene, name, offset, keep](std::int64_t done, std::int64_t total) {
        if (hooks.progress)
          hooks.progress(name, static_cast<double>(done) / static_cast<double>(std::max<std::int64_t>(1, total)));
        if (hooks.watch) hooks.watch(scene.sim, name);
        if (keep) hooks.checkpoint(scene.sim, DrumRunPoint{name, offset + done}, false);
      };
    return rc;
  };
  const auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(); };

  DrumRunPoint at;
  if (hooks.restore) {
    hooks.restore(scene);
    at.phase = "recording";
  } else if (hooks.resume) {
    at = hooks.resume(scene);
    if (at.phase != "settling" && scene.params.airTurnsWithDrum) dem::turnAirWithDrum(scene, c.clockwise ? c.rpm : -c.rpm);
  }
  const auto stopBeforeRecording = [&](const char* name, std::int64_t steps) {
    if (hooks.checkpoint) hooks.checkpoint(scene.sim, DrumRunPoint{name, steps}, true);
    result.cancelled = true;
  };
  const auto spin = static_cast<std::int64_t>(std::llround(c.spinUp / dt));
  std::int64_t spinSteps = 0;  // of the spin-up, run now
  if (at.phase == "settling") {
    if (hooks.settled) {
      hooks.settled(scene);
    } else {
      const std::int64_t n = dem::settleDrum(scene, phase("settling", 0, true), at.steps);
      result.steps += n;
      result.settlingSteps = n;
      if (cancelled()) return stopBeforeRecording("settling", at.steps + n), result;
    }
    if (cancelled()) return result.cancelled = true, result;
    dem::startRotation(scene, c.clockwise ? c.rpm : -c.rpm);
    at = {"spin-up", 0};
  }
  std::int64_t spunBefore = 0;  // of the spin-up, run before this run started (a resumed run)
  if (at.phase == "spin-up") {
    const std::int64_t from = std::min(at.steps, spin);
    spunBefore = from;
    spinSteps = scene.sim.run(spin - from, phase("spin-up", from, true)).steps;
    result.steps += spinSteps;
    if (cancelled()) return stopBeforeRecording("spin-up", from + spinSteps), result;
    at = {"recording", 0};
  }
  if (hooks.checkpoint && !hooks.restore) hooks.checkpoint(scene.sim, DrumRunPoint{"recording", 0}, true);
  scene.sim.prepare();

  // Frames of the camera every videoSteps, states every stateSteps: the loop stops at every
  // multiple of their greatest common divisor and serves whichever is due.
  const auto videoSteps = std::max<std::int64_t>(1, std::llround(1.0 / (c.fps * dt)));
  const auto stateSteps =
      hooks.onState && hooks.stateInterval > 0.0 ? std::max<std::int64_t>(1, std::llround(hooks.stateInterval / dt)) : 0;
  const std::int64_t every = stateSteps > 0 ? std::gcd(videoSteps, stateSteps) : videoSteps;
  const auto total = static_cast<std::int64_t>(std::llround(c.record / dt));
  std::int64_t recorded = 0;  // steps of every recording
  for (;;) {
    const std::int64_t start = scene.sim.stepCount();
    std::vector<cv::Mat> gray;
    drum::ResidencePicture residence(camera);
    long index = 0;
    const dem::RunResult r = dem::runFrames(scene.sim, total, every, phase("recording"), [&](const dem::Snapshot& s) {
      const std::int64_t done = s.step - start;
      if (done % videoSteps == 0) {
        cv::Mat frame = renderTwinFrame(s, camera, index);
        if (hooks.onFrame) hooks.onFrame(frame, index);
        gray.push_back(drum::toGray8(frame));
        residence.add(cameraParticles(s));
        ++index;
      }
      if (stateSteps > 0 && done % stateSteps == 0) hooks.onState(s);
    });
    result.steps += r.steps;
    recorded += r.steps;
    result.frames = index;
    result.endTime = scene.sim.time();
    result.simulatedSeconds = static_cast<double>(spinSteps + recorded) * dt;
    if (r.cancelled) return result.cancelled = true, result;
    result.analysis = analyzeTwinFrames(gray, c, camera);
    result.residence = residence.picture();
    result.drift = drum::bedDrift(result.analysis);
    // A drifting recording turns into spin-up while the whole spin-up allows it.
    if (!hooks.recordUntilSteady || result.drift.steady || spunBefore + spinSteps + r.steps > spin) break;
    spinSteps += r.steps;
    recorded -= r.steps;
    ++result.recordings;
  }
  result.spinUpSteps = spinSteps;
  if (hooks.finished) hooks.finished(scene);
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace powdertwin::twin
