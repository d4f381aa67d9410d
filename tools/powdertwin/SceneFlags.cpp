// SPDX-License-Identifier: Apache-2.0
#include "tools/powdertwin/SceneFlags.h"

#include "tools/powdertwin/ParameterFlags.h"

namespace powdertwin::cli {

namespace {
std::vector<std::string> instrumentList() {
  std::vector<std::string> names;
  for (const auto& i : twin::instruments()) names.push_back(i.name);
  return names;
}
}  // namespace

std::shared_ptr<SceneFlags> addSceneFlags(CLI::App& cmd, SceneFlagSet which) {
  auto f = std::make_shared<SceneFlags>();
  f->app = &cmd;
  const bool drum = which != SceneFlagSet::Shear, shear = which != SceneFlagSet::Drum;
  if (drum) {
    f->drumOnly = optionsAddedBy(cmd, [&] {
      auto& c = f->drum;
      cmd.add_option("--instrument", f->instrument,
                     "the drum instrument whose preset (radius, length, end walls, direction, camera) applies: " +
                         twin::instrumentNames() + " (default: " + twin::defaultInstrument().name +
                         "); the flags below override it")
          ->check(CLI::IsMember(instrumentList()));
      cmd.add_option("--rpm", c.rpm, "drum speed in rev/min")->capture_default_str();
      cmd.add_option("--spin-up", c.spinUp, "seconds of rotation before recording")->default_val(0.0);
      cmd.add_option("--seconds", c.record, "seconds recorded (after the spin-up)")->default_val(1.0);
      cmd.add_option("--fps", c.fps, "frames per second recorded")->capture_default_str();
      cmd.add_option("--length", c.length, "axial drum length in m")->capture_default_str();
      cmd.add_option("--radius", c.radius, "inner drum radius in m")->capture_default_str();
      cmd.add_option("--fill", c.fill, "bulk fill fraction")->capture_default_str();
      // The shear cell has its own --particles; with both scenes' flags it serves the drum too.
      if (!shear) cmd.add_option("--particles", c.particles, "an exact number of particles (instead of --fill)")->check(CLI::PositiveNumber);
      cmd.add_option("--settle-seconds", c.settleTime, "longest settling time in s")->capture_default_str();
    });
  }
  if (shear) {
    f->shearOnly = optionsAddedBy(cmd, [&] {
      auto& s = f->shear;
      cmd.add_option("--inner-radius", s.innerRadius, "inner radius of the annulus in m")->capture_default_str();
      cmd.add_option("--outer-radius", s.outerRadius, "outer radius of the annulus in m")->capture_default_str();
      cmd.add_option("--wall-height", s.wallHeight, "trough wall height in m")->capture_default_str();
      cmd.add_option("--floor-bars", s.floorBars, "radial bars on the trough floor")->capture_default_str();
      cmd.add_option("--lid-bars", s.lidBars, "radial bars under the lid")->capture_default_str();
      cmd.add_option("--bar-height", s.barHeight, "bar height in m")->capture_default_str();
      cmd.add_option("--bar-width", s.barWidth, "bar width (tangential) in m")->capture_default_str();
      cmd.add_option("--particles", s.particles, "number of spheres")->capture_default_str();
      cmd.add_option("--sigma-pre", s.sigmaPre, "pre-shear normal stress in Pa")->capture_default_str();
      cmd.add_option("--fractions", s.fractions, "shear normal stresses as fractions of sigma_pre (e.g. 0.2,0.4,0.6,0.8)")
          ->delimiter(',');
      cmd.add_option("--shear-speed", s.shearSpeed, "trough speed in rad/s")->capture_default_str();
      cmd.add_option("--sample-interval", s.sampleInterval, "seconds between recorded samples")->capture_default_str();
      cmd.add_option("--preshear-max", s.preshearMax, "longest pre-shear in s")->capture_default_str();
      cmd.add_option("--shear-min", s.shearMin, "shortest shear to failure in s (its peak is not judged passed before)")
          ->capture_default_str();
      cmd.add_option("--shear-max", s.shearMax, "longest shear to failure in s")->capture_default_str();
      cmd.add_option("--preshear-min", s.preshearMin, "shortest pre-shear in s")->capture_default_str();
      cmd.add_option("--peak-drop", s.peakDrop, "a shear to failure stops when tau has fallen this fraction below its peak")
          ->capture_default_str();
      cmd.add_option("--relaxation", s.relaxation, "least time at rest after a load change in s")->capture_default_str();
      cmd.add_option("--steady-tolerance", s.steadyTolerance, "pre-shear steady when two windows differ by less")
          ->capture_default_str();
    });
  }
  const char* dtHelp = which == SceneFlagSet::Both ? "time step in s (default: the scene's)" : "time step in s";
  auto* dt = cmd.add_option("--dt", f->timeStep, dtHelp);
  if (which == SceneFlagSet::Drum) dt->default_val(f->drum.timeStep);
  if (which == SceneFlagSet::Shear) dt->default_val(f->shear.timeStep);
  cmd.add_flag("--force-dt", f->forceTimeStep, "accept a time step above 20 % of the Rayleigh time");
  cmd.add_option("--seed", f->seed, "seed of the particle placement")->default_val(f->drum.seed);
  return f;
}

twin::DrumConditions resolveDrumConditions(const params::ParameterSet& set, const SceneFlags& f,
                                           const twin::DrumConditions& base) {
  twin::DrumConditions c = twin::drumConditions(set, base);
  const auto given = [&](const char* flag) { return f.app->get_option_no_throw(flag) && f.app->count(flag) > 0; };
  const twin::DrumConditions& o = f.drum;
  if (!f.instrument.empty()) c = twin::withInstrument(c, twin::instrument(f.instrument));
  if (given("--particles")) c.particles = o.particles > 0 ? o.particles : f.shear.particles;
  if (given("--radius")) c.radius = o.radius;
  if (given("--length")) c.length = o.length;
  if (given("--fill")) c.fill = o.fill;
  if (given("--rpm")) c.rpm = o.rpm;
  if (given("--spin-up")) c.spinUp = o.spinUp;
  if (given("--seconds")) c.record = o.record;
  if (given("--fps")) c.fps = o.fps;
  if (given("--settle-seconds")) c.settleTime = o.settleTime;
  if (given("--dt")) c.timeStep = f.timeStep;
  if (given("--seed")) c.seed = f.seed;
  c.forceTimeStep = f.forceTimeStep;
  return c;
}

twin::ShearCellSetup resolveShearSetup(const params::ParameterSet& set, const SceneFlags& f) {
  twin::ShearCellSetup s = twin::shearCellSetup(set);
  const auto given = [&](const char* flag) { return f.app->count(flag) > 0; };
  const twin::ShearCellSetup& o = f.shear;
  if (given("--inner-radius")) s.innerRadius = o.innerRadius;
  if (given("--outer-radius")) s.outerRadius = o.outerRadius;
  if (given("--wall-height")) s.wallHeight = o.wallHeight;
  if (given("--floor-bars")) s.floorBars = o.floorBars;
  if (given("--lid-bars")) s.lidBars = o.lidBars;
  if (given("--bar-height")) s.barHeight = o.barHeight;
  if (given("--bar-width")) s.barWidth = o.barWidth;
  if (given("--particles")) s.particles = o.particles;
  if (given("--sigma-pre")) s.sigmaPre = o.sigmaPre;
  if (given("--fractions")) s.fractions = o.fractions;
  if (given("--shear-speed")) s.shearSpeed = o.shearSpeed;
  if (given("--sample-interval")) s.sampleInterval = o.sampleInterval;
  if (given("--preshear-max")) s.preshearMax = o.preshearMax;
  if (given("--shear-min")) s.shearMin = o.shearMin;
  if (given("--shear-max")) s.shearMax = o.shearMax;
  if (given("--preshear-min")) s.preshearMin = o.preshearMin;
  if (given("--peak-drop")) s.peakDrop = o.peakDrop;
  if (given("--relaxation")) s.relaxation = o.relaxation;
  if (given("--steady-tolerance")) s.steadyTolerance = o.steadyTolerance;
  if (given("--dt")) s.timeStep = f.timeStep;
  if (given("--seed")) s.seed = f.seed;
  s.forceTimeStep = f.forceTimeStep;
  return s;
}

}  // namespace powdertwin::cli
