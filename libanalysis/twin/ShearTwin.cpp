// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/ShearTwin.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "libanalysis/common/Units.h"
#include "libdem/core/Errors.h"

namespace powdertwin::twin {

using nlohmann::json;
using shear::ShearPhase;
using units::Dimension;

ShearCellSetup shearCellSetupFromJson(JsonFields f, ShearCellSetup s) {
  s.innerRadius = f.quantity("inner_radius", Dimension::Length, s.innerRadius);
  s.outerRadius = f.quantity("outer_radius", Dimension::Length, s.outerRadius);
  s.wallHeight = f.quantity("wall_height", Dimension::Length, s.wallHeight);
  s.floorBars = static_cast<int>(f.unsignedInteger("floor_bars", static_cast<std::uint64_t>(s.floorBars)));
  s.lidBars = static_cast<int>(f.unsignedInteger("lid_bars", static_cast<std::uint64_t>(s.lidBars)));
  s.barHeight = f.quantity("bar_height", Dimension::Length, s.barHeight);
  s.barWidth = f.quantity("bar_width", Dimension::Length, s.barWidth);
  s.particles = static_cast<std::int64_t>(f.unsignedInteger("particles", static_cast<std::uint64_t>(s.particles)));
  s.sigmaPre = f.quantity("sigma_pre", Dimension::Pressure, s.sigmaPre);
  if (const json* v = f.raw("fractions")) {
    if (!v->is_array() || v->empty()) f.fail("fractions", "a non-empty array of numbers in (0, 1)");
    s.fractions.clear();
    for (const json& x : *v) {
      if (!x.is_number() || !(x.get<double>() > 0.0 && x.get<double>() < 1.0))
        f.fail("fractions", "a non-empty array of numbers in (0, 1)");
      s.fractions.push_back(x.get<double>());
    }
  }
  s.shearSpeed = f.quantity("shear_speed", Dimension::AngularVelocity, s.shearSpeed);
  s.sampleInterval = f.quantity("sample_interval", Dimension::Time, s.sampleInterval);
  s.consolidation = f.quantity("consolidation", Dimension::Time, s.consolidation);
  s.preshearMin = f.quantity("preshear_min", Dimension::Time, s.preshearMin);
  s.preshearMax = f.quantity("preshear_max", Dimension::Time, s.preshearMax);
  s.steadyWindow = f.quantity("steady_window", Dimension::Time, s.steadyWindow);
  s.steadyTolerance = f.number("steady_tolerance", s.steadyTolerance);
  s.shearMin = f.quantity("shear_min", Dimension::Time, s.shearMin);
  s.shearMax = f.quantity("shear_max", Dimension::Time, s.shearMax);
  s.peakDrop = f.number("peak_drop", s.peakDrop);
  s.relaxation = f.quantity("relaxation", Dimension::Time, s.relaxation);
  s.timeStep = f.quantity("time_step", Dimension::Time, s.timeStep);
  s.settleTime = f.quantity("settle_time", Dimension::Time, s.settleTime);
  s.skin = f.quantity("skin", Dimension::Length, s.skin);
  s.seed = f.unsignedInteger("seed", s.seed);
  f.finish();
  return s;
}

ShearCellSetup shearCellSetup(const params::ParameterSet& set, ShearCellSetup base) {
  if (!set.scenes.contains("shear_cell")) return base;
  return shearCellSetupFromJson(
      JsonFields(set.scenes["shear_cell"], set.name.empty() ? "parameter set" : set.name, "scenes.shear_cell"), base);
}

json toJson(const ShearCellSetup& s) {
  using units::formatQuantity;
  return {{"inner_radius", formatQuantity(s.innerRadius, Dimension::Length)},
          {"outer_radius", formatQuantity(s.outerRadius, Dimension::Length)},
          {"wall_height", formatQuantity(s.wallHeight, Dimension::Length)},
          {"floor_bars", s.floorBars},
          {"lid_bars", s.lidBars},
          {"bar_height", formatQuantity(s.barHeight, Dimension::Length)},
          {"bar_width", formatQuantity(s.barWidth, Dimension::Length)},
          {"particles", s.particles},
          {"sigma_pre", formatQuantity(s.sigmaPre, Dimension::Pressure)},
          {"fractions", s.fractions},
          {"shear_speed", formatQuantity(s.shearSpeed, Dimension::AngularVelocity)},
          {"sample_interval", formatQuantity(s.sampleInterval, Dimension::Time)},
          {"consolidation", formatQuantity(s.consolidation, Dimension::Time)},
          {"preshear_min", formatQuantity(s.preshearMin, Dimension::Time)},
          {"preshear_max", formatQuantity(s.preshearMax, Dimension::Time)},
          {"steady_window", formatQuantity(s.steadyWindow, Dimension::Time)},
          {"steady_tolerance", s.steadyTolerance},
          {"shear_min", formatQuantity(s.shearMin, Dimension::Time)},
          {"shear_max", formatQuantity(s.shearMax, Dimension::Time)},
          {"peak_drop", s.peakDrop},
          {"relaxation", formatQuantity(s.relaxation, Dimension::Time)},
          {"time_step", formatQuantity(s.timeStep, Dimension::Time)},
          {"settle_time", formatQuantity(s.settleTime, Dimension::Time)},
          {"skin", formatQuantity(s.skin, Dimension::Length)},
          {"seed", s.seed}};
}

params::ParameterSet withShearCellSetup(params::ParameterSet set, const ShearCellSetup& s) {
  set.scenes["shear_cell"] = toJson(s);
  return set;
}

void matchMeasuredLoads(ShearCellSetup& setup, const shear::ShearMetadata& metadata, const shear::ShearPoints& locus) {
  // The set load, not the measured one: the instrument's servo holds the pre-shear a few per cent
  // off it, and so does the twin's.
  const double sigmaPre = metadata.preshearNormalStress.value_or(locus.preshear.sigma);
  if (!(sigmaPre > 0.0) || locus.points.empty())
    throw std::invalid_argument("the measured locus has no pre-shear or no shear point");
  setup.sigmaPre = sigmaPre;
  setup.fractions.clear();
  for (const auto& p : locus.points) setup.fractions.push_back(std::clamp(p.sigma / sigmaPre, 0.05, 1.0));
}

dem::ShearCellParameters shearCellParameters(const params::ParameterSet& set, const ShearCellSetup& s) {
  dem::ShearCellParameters p;
  p.innerRadius = s.innerRadius;
  p.outerRadius = s.outerRadius;
  p.wallHeight = s.wallHeight;
  p.floorBars = s.floorBars;
  p.lidBars = s.lidBars;
  p.barHeight = s.barHeight;
  p.barWidth = s.barWidth;
  p.particles = s.particles;
  p.sizeClasses.clear();
  for (const auto& c : set.particles.sizes) p.sizeClasses.emplace_back(c.diameter, c.massFraction);
  p.density = set.particles.density;
  p.youngsModulus = set.particles.youngsModulus;
  p.poissonRatio = set.particles.poissonRatio;
  p.particle = set.particleParticle;
  p.wall = set.wall;
  p.timeStep = s.timeStep;
  p.forceTimeStep = s.forceTimeStep;
  p.settleTime = s.settleTime;
  p.skin = s.skin;
  p.seed = s.seed;
  p.threads = s.threads;
  return p;
}

namespace {

void checkSetup(const ShearCellSetup& s) {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw dem::ParameterError("shear cell twin: " + what);
  };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  need(positive(s.sigmaPre), "sigma_pre must be a positive stress (Pa)");
  need(!s.fractions.empty(), "at least one shear fraction is needed");
  for (double f : s.fractions) need(std::isfinite(f) && f > 0.0 && f < 1.0, "every shear fraction must lie in (0, 1)");
  need(positive(s.shearSpeed) && s.shearSpeed <= 100.0, "shear speed must lie in (0, 100] rad/s");
  need(positive(s.sampleInterval) && s.sampleInterval >= s.timeStep, "the sample interval must be at least one time step");
  need(std::isfinite(s.consolidation) && s.consolidation >= 0.0, "consolidation must be >= 0 s");
  need(positive(s.steadyWindow), "the steady window must be positive (s)");
  need(s.steadyWindow >= 3.0 * s.sampleInterval, "the steady window must hold at least three samples");
  need(std::isfinite(s.preshearMin) && s.preshearMin >= 0.0, "preshear_min must be >= 0 s");
  need(positive(s.preshearMax) && s.preshearMax >= s.preshearMin, "preshear_max must be positive and >= preshear_min (s)");
  need(positive(s.steadyTolerance) && s.steadyTolerance < 1.0, "steady tolerance must lie in (0, 1)");
  need(positive(s.shearMax), "shear_max must be positive (s)");
  need(std::isfinite(s.shearMin) && s.shearMin >= 0.0 && s.shearMin <= s.shearMax,
       "shear_min must lie between 0 and shear_max (s)");
  need(positive(s.peakDrop) && s.peakDrop < 1.0, "peak drop must lie in (0, 1)");
  need(std::isfinite(s.relaxation) && s.relaxation >= 0.0, "relaxation must be >= 0 s");
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to), 0.0) /
         static_cast<double>(to - from);
}

}  // namespace

ShearTwinResult runShearTwin(const params::ParameterSet& set, const ShearCellSetup& s, const ShearTwinHooks& hooks) {
  checkSetup(s);
  const auto t0 = std::chrono::steady_clock::now();
  dem::ShearCellScene scene = dem::buildShearCell(shearCellParameters(set, s));
  ShearTwinResult result;
  result.particles = scene.sim.particleCount();
  shear::ShearSeries& series = result.series;
  series.metadata.sample = set.name.empty() ? "shear cell twin" : set.name;
  series.metadata.cell = "RST-XS annular cell, DEM twin";
  series.metadata.shearArea = dem::shearCellArea(scene.params);
  series.metadata.preshearNormalStress = s.sigmaPre;
  series.metadata.other["Particles"] = std::to_string(result.particles);
  series.metadata.other["Shear speed"] = units::formatQuantity(s.shearSpeed, Dimension::AngularVelocity);

  const auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(); };
  // The longest the protocol may take, for the progress fraction.
  const double relieveMax = 0.3;
  const double budget = s.consolidation + (static_cast<double>(s.fractions.size()) + 1.0) * (s.preshearMax + relieveMax) +
                        static_cast<double>(s.fractions.size()) * (s.shearMax + relieveMax + 2.0 * s.relaxation);
  std::string phaseName = "settling";
  dem::RunControl settleControl;
  settleControl.cancel = hooks.cancel;
  if (hooks.progress) settleControl.progress = [&](std::int64_t, std::int64_t) { hooks.progress("settling", 0.0); };
  result.steps += dem::settleShearCell(scene, settleControl);
  if (cancelled()) return result.cancelled = true, result;

  dem::placeLid(scene, s.sigmaPre);
  const double dt = scene.sim.timeStep();
  const std::int64_t sampleSteps = std::max<std::int64_t>(1, std::llround(s.sampleInterval / dt));
  const double t00 = scene.sim.time();
  double lastState = -1e300;
  dem::RunControl control;
  control.cancel = hooks.cancel;
  // One sample interval; false when cancelled.
  const auto advance = [&](ShearPhase label) {
    const dem::RunResult r = scene.sim.run(sampleSteps, control);
    result.steps += r.steps;
    if (r.cancelled) return false;
    ShearSample sample{scene.sim.time() - t00, dem::lidNormalStress(scene), dem::lidShearStress(scene),
                       dem::lidHeight(scene), label};
    series.time.push_back(sample.time);
    series.normalStress.push_back(sample.normalStress);
    series.shearStress.push_back(sample.shearStress);
    series.lidHeight.push_back(sample.lidHeight);
    series.phase.push_back(label);
    if (hooks.onSample) hooks.onSample(sample);
    if (hooks.onState && hooks.stateInterval > 0.0 && sample.time - lastState >= hooks.stateInterval - 0.5 * dt) {
      hooks.onState(scene.sim.snapshot());
      lastState = sample.time;
    }
    if (hooks.progress) hooks.progress(phaseName, std::min(1.0, sample.time / budget));
    return true;
  };
  // At rest after a load change: at least `relaxation`, then until the normal stress (mean of
  // the last five samples) is within 3 % of the target, for at most three times as long.
  const auto settleLoad = [&](double target) {
    const double start = scene.sim.time();
    const double least = start + s.relaxation - 0.5 * dt, most = start + 3.0 * s.relaxation;
    while (scene.sim.time() < most) {
      if (!advance(ShearPhase::Unknown)) return false;
      const std::size_t k = std::min<std::size_t>(series.size(), 5);
      const double sigma = mean(series.normalStress, series.size() - k, series.size());
      if (scene.sim.time() >= least && std::fabs(sigma - target) <= 0.03 * target) break;
    }
    return true;
  };

  // Consolidation: the servo brings the lid down and holds sigma_pre; done when the lid rests
  // at the load (after at least 0.05 s) or the time is up.
  phaseName = "consolidation";
  {
    const double end = scene.sim.time() + s.consolidation;
    while (scene.sim.time() < end) {
      if (!advance(ShearPhase::Unknown)) return result.cancelled = true, result;
      const double speed = scene.sim.wall(scene.lid).motion.velocity.norm();
      const double error = std::fabs(series.normalStress.back() - s.sigmaPre) / s.sigmaPre;
      if (series.time.back() >= 0.05 && speed < 0.02 * scene.params.servoSpeed && error < 0.05) break;
    }
    // A lid that never found the bed, or a bed that cannot bear the load, makes every point
    // after meaningless: refuse it here rather than report a locus of noise.
    const std::size_t k = std::min<std::size_t>(series.size(), 5);
    const double held = mean(series.normalStress, series.size() - k, series.size());
    if (!(held >= 0.5 * s.sigmaPre && held <= 2.0 * s.sigmaPre)) {
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "shear cell: the lid's servo did not reach its load: after the consolidation's %.3g s the lid "
                    "holds %.4g Pa of the %.4g Pa pre-shear stress (lid %.3g mm above the floor, moving at %.3g mm/s, "
                    "servo top speed %.3g mm/s). Give a longer consolidation (consolidation) or more particles "
                    "(particles), so that the bed fills the cell up to the lid",
                    s.consolidation, held, s.sigmaPre, 1e3 * dem::lidHeight(scene),
                    1e3 * scene.sim.wall(scene.lid).motion.velocity.norm(), 1e3 * scene.params.servoSpeed);
      throw dem::ParameterError(msg);
    }
  }

  // Reverses the trough until the shear stress is relieved (below 5 % of tauRef), then stops it.
  const auto relieve = [&](double tauRef) {
    dem::setTroughSpeed(scene, -s.shearSpeed);
    const double end = scene.sim.time() + relieveMax;
    while (scene.sim.time() < end) {
      if (!advance(ShearPhase::Unknown)) return false;
      if (series.shearStress.back() <= 0.05 * std::fabs(tauRef)) break;
    }
    dem::setTroughSpeed(scene, 0.0);
    return true;
  };
  const std::size_t window = static_cast<std::size_t>(std::llround(s.steadyWindow / s.sampleInterval));
  const auto preshear = [&](int number) {
    phaseName = "pre-shear " + std::to_string(number);
    dem::setNormalStress(scene, s.sigmaPre);
    dem::setTroughSpeed(scene, s.shearSpeed);
    PreshearReport report;
    report.start = scene.sim.time() - t00;
    const std::size_t first = series.size();
    const double end = scene.sim.time() + s.preshearMax - 0.5 * dt;
    while (scene.sim.time() < end) {
      if (!advance(ShearPhase::PreShear)) return false;
      const std::size_t n = series.size() - first;
      if (n < 2 * window) continue;
      const double now = mean(series.shearStress, series.size() - window, series.size());
      const double before = mean(series.shearStress, series.size() - 2 * window, series.size() - window);
      report.tau = now;
      report.drift = std::fabs(now - before) / std::max(std::fabs(now), 1e-9);
      report.steady = report.drift <= s.steadyTolerance;
      if (report.steady && series.time.back() - report.start >= s.preshearMin) break;
    }
    report.end = scene.sim.time() - t00;
    result.preshears.push_back(report);
    result.overlaps = combined(result.overlaps, particleOverlaps(scene.sim.snapshot()));
    return relieve(report.tau);
  };
  const auto shearToFailure = [&](int number, double fraction) {
    phaseName = "shear " + std::to_string(number) + " (" + std::to_string(fraction).substr(0, 4) + ")";
    dem::setNormalStress(scene, fraction * s.sigmaPre);
    if (!settleLoad(fraction * s.sigmaPre)) return false;
    dem::setTroughSpeed(scene, s.shearSpeed);
    const std::size_t first = series.size();
    const double end = scene.sim.time() + s.shearMax - 0.5 * dt;
    double peak = -1e300, peakTime = 0.0;
    while (scene.sim.time() < end) {
      if (!advance(ShearPhase::ShearToFailure)) return false;
      const std::size_t n = series.size() - first;
      const std::size_t k = std::min<std::size_t>(n, 3);
      const double smooth = mean(series.shearStress, series.size() - k, series.size());
      if (smooth > peak) peak = smooth, peakTime = series.time.back();
      // Not before shear_min: with rolling resistance τ climbs through dips of a few per cent to a
      // later peak, which a stop at the first dip would miss.
      if (series.time.back() - series.time[first] >= s.shearMin - 0.5 * dt && peak > 0.0 &&
          smooth < (1.0 - s.peakDrop) * peak && series.time.back() - peakTime >= 0.05)
        break;
    }
    if (!relieve(peak)) return false;
    dem::setNormalStress(scene, s.sigmaPre);
    return settleLoad(s.sigmaPre);
  };

  int number = 1;
  for (double f : s.fractions) {
    if (!preshear(number) || !shearToFailure(number, f)) return result.cancelled = true, result;
    ++number;
  }
  if (!preshear(number)) return result.cancelled = true, result;

  result.simulatedSeconds = scene.sim.time() - t00;
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace powdertwin::twin
