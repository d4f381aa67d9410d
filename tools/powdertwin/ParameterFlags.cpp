// SPDX-License-Identifier: Apache-2.0
#include "tools/powdertwin/ParameterFlags.h"

#include <iostream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/core/Errors.h"

namespace powdertwin::cli {

std::shared_ptr<ParameterFlags> addParameterFlags(CLI::App& cmd, bool drum) {
  auto f = std::make_shared<ParameterFlags>();
  f->app = &cmd;
  cmd.add_option("--params", f->paramsFile, "parameter set P.json (docs/parameters.md); flags override it");
  cmd.add_option("--diameters", f->diameters, "particle diameters in m, equal mass fractions (e.g. 0.0018,0.0022)")
      ->delimiter(',');
  cmd.add_option("--density", f->density, "particle density in kg/m^3");
  cmd.add_option("--youngs-modulus", f->youngsModulus, "Young's modulus in Pa");
  cmd.add_option("--poisson-ratio", f->poissonRatio, "Poisson ratio");
  cmd.add_option("--restitution", f->restitution, "coefficient of restitution (every pair)");
  cmd.add_option("--static-friction", f->staticFriction, "particle-particle static friction mu_s");
  cmd.add_option("--dynamic-friction", f->dynamicFriction, "particle-particle dynamic friction mu_d (<= mu_s)");
  cmd.add_option("--wall-friction", f->wallFriction,
                 drum ? "particle-shell friction (static = dynamic)" : "particle-trough and particle-lid friction");
  cmd.add_option("--rolling-friction", f->rollingFriction, "particle-particle rolling friction mu_r (0 = off)");
  cmd.add_option("--rolling-model", f->rollingModel, "rolling resistance model")->check(CLI::IsMember({"epsd2", "cdt"}));
  cmd.add_option("--cohesion", f->cohesion, "particle-particle SJKR cohesion energy density in J/m^3");
  cmd.add_option("--wall-cohesion", f->wallCohesion, "particle-wall cohesion energy density in J/m^3");
  if (drum) {
    f->drumOnly = optionsAddedBy(cmd, [&] {
      cmd.add_option("--end-wall-friction", f->endWallFriction, "particle-end-plate friction (static = dynamic)");
      cmd.add_option("--drag-alpha", f->dragAlpha, "air drag coarse-graining factor alpha_CG (0 = off)");
      cmd.add_option("--air-frame", f->airFrame, "air at rest in the lab, or turning with the drum")
          ->check(CLI::IsMember({"lab", "drum"}));
    });
  }
  return f;
}

params::ParameterSet resolveParameters(const ParameterFlags& f) {
  std::vector<std::string> warnings;
  params::ParameterSet s = f.paramsFile.empty() ? params::plainModel() : params::readParameterSet(f.paramsFile, &warnings);
  // Flags a command does not have (the shear cell has no end walls) count as not given.
  const auto given = [&](const char* flag) {
    const CLI::Option* o = f.app->get_option_no_throw(flag);
    return o != nullptr && o->count() > 0;
  };
  if (given("--diameters")) {
    s.particles.sizes.clear();
    s.particles.fractionsByNumber = false;
    for (double d : f.diameters) s.particles.sizes.push_back({d, 1.0 / static_cast<double>(f.diameters.size())});
  }
  if (given("--density")) s.particles.density = f.density;
  if (given("--youngs-modulus")) s.particles.youngsModulus = f.youngsModulus;
  if (given("--poisson-ratio")) s.particles.poissonRatio = f.poissonRatio;
  if (given("--restitution"))
    for (auto* c : {&s.particleParticle, &s.wall, &s.endWalls}) c->restitution = f.restitution;
  if (given("--static-friction")) {
    // A static coefficient alone moves the dynamic one with it (their ratio kept).
    const double ratio = s.particleParticle.staticFriction > 0 ? s.particleParticle.dynamicFriction / s.particleParticle.staticFriction : 1.0;
    s.particleParticle.staticFriction = f.staticFriction;
    s.particleParticle.dynamicFriction = ratio * f.staticFriction;
  }
  if (given("--dynamic-friction")) s.particleParticle.dynamicFriction = f.dynamicFriction;
  if (given("--wall-friction")) s.wall.staticFriction = s.wall.dynamicFriction = f.wallFriction;
  if (given("--end-wall-friction")) s.endWalls.staticFriction = s.endWalls.dynamicFriction = f.endWallFriction;
  if (given("--rolling-friction")) s.particleParticle.rollingFriction = f.rollingFriction;
  if (given("--rolling-model")) {
    const auto m = f.rollingModel == "cdt" ? dem::RollingModel::CDT : dem::RollingModel::EPSD2;
    for (auto* c : {&s.particleParticle, &s.wall, &s.endWalls}) c->rolling = m;
  }
  if (given("--cohesion")) s.particleParticle.cohesionEnergyDensity = f.cohesion;
  if (given("--wall-cohesion")) s.wall.cohesionEnergyDensity = f.wallCohesion;
  if (given("--drag-alpha")) s.drag.alphaCG = f.dragAlpha;
  if (given("--air-frame")) s.drag.frame = f.airFrame == "drum" ? params::AirFrame::Drum : params::AirFrame::Lab;
  try {
    warnings = params::validate(s);
  } catch (const dem::ParameterError& e) {
    throw InputError(f.paramsFile.empty() ? "command line" : f.paramsFile + " with the command line", e.what());
  }
  for (const auto& w : warnings) std::cerr << "powdertwin: warning: " << w << "\n";
  return s;
}

}  // namespace powdertwin::cli
