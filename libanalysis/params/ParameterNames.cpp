// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/params/ParameterNames.h"

#include <algorithm>
#include <cmath>

#include "libdem/core/Errors.h"

namespace powdertwin::params {

namespace {

// Where each name lives in the set.
double* slot(ParameterSet& s, std::string_view name) {
  struct Entry {
    const char* name;
    double* value;
  };
  const Entry entries[] = {
      {"static_friction", &s.particleParticle.staticFriction},
      {"dynamic_friction", &s.particleParticle.dynamicFriction},
      {"rolling_friction", &s.particleParticle.rollingFriction},
      {"cohesion_energy_density", &s.particleParticle.cohesionEnergyDensity},
      {"restitution", &s.particleParticle.restitution},
      {"wall_friction", &s.wall.staticFriction},
      {"wall_dynamic_friction", &s.wall.dynamicFriction},
      {"wall_rolling_friction", &s.wall.rollingFriction},
      {"wall_cohesion_energy_density", &s.wall.cohesionEnergyDensity},
      {"wall_restitution", &s.wall.restitution},
      {"end_wall_friction", &s.endWalls.staticFriction},
      {"end_wall_dynamic_friction", &s.endWalls.dynamicFriction},
      {"end_wall_rolling_friction", &s.endWalls.rollingFriction},
      {"end_wall_cohesion_energy_density", &s.endWalls.cohesionEnergyDensity},
      {"end_wall_restitution", &s.endWalls.restitution},
      {"drag_alpha", &s.drag.alphaCG},
      {"youngs_modulus", &s.particles.youngsModulus},
      {"poisson_ratio", &s.particles.poissonRatio},
      {"density", &s.particles.density},
  };
  for (const Entry& e : entries)
    if (name == e.name) return e.value;
  return nullptr;
}

}  // namespace

const std::vector<ParameterInfo>& parameterCatalogue() {
  static const std::vector<ParameterInfo> catalogue{
      {"static_friction", "particle-particle static friction coefficient mu_s", "", 0.0, 2.0},
      {"dynamic_friction", "particle-particle dynamic (sliding) friction coefficient mu_d", "", 0.0, 2.0},
      {"rolling_friction", "particle-particle rolling friction coefficient mu_r", "", 0.0, 1.0},
      {"cohesion_energy_density", "particle-particle SJKR cohesion energy density k", "J/m^3", 0.0, 1e7},
      {"restitution", "particle-particle coefficient of restitution e", "", 0.01, 1.0},
      {"wall_friction", "particle-wall static friction (drum shell; shear trough and lid)", "", 0.0, 2.0},
      {"wall_dynamic_friction", "particle-wall dynamic friction", "", 0.0, 2.0},
      {"wall_rolling_friction", "particle-wall rolling friction", "", 0.0, 1.0},
      {"wall_cohesion_energy_density", "particle-wall cohesion energy density", "J/m^3", 0.0, 1e7},
      {"wall_restitution", "particle-wall coefficient of restitution", "", 0.01, 1.0},
      {"end_wall_friction", "particle-end-plate static friction (drum)", "", 0.0, 2.0},
      {"end_wall_dynamic_friction", "particle-end-plate dynamic friction", "", 0.0, 2.0},
      {"end_wall_rolling_friction", "particle-end-plate rolling friction", "", 0.0, 1.0},
      {"end_wall_cohesion_energy_density", "particle-end-plate cohesion energy density", "J/m^3", 0.0, 1e7},
      {"end_wall_restitution", "particle-end-plate coefficient of restitution", "", 0.01, 1.0},
      {"drag_alpha", "air drag coarse-graining factor alpha_CG (eq. 21)", "", 0.0, 1e4},
      {"youngs_modulus", "particle Young's modulus", "Pa", 1e3, 1e12},
      {"poisson_ratio", "particle Poisson ratio", "", 0.0, 0.49},
      {"density", "particle density", "kg/m^3", 1.0, 1e5},
      {"particles", "drum: the exact number of particles (scenes.drum.particles; 0: from the fill)", "", 0.0, 5e7},
  };
  return catalogue;
}

const ParameterInfo* findParameter(std::string_view name) {
  for (const ParameterInfo& p : parameterCatalogue())
    if (name == p.name) return &p;
  return nullptr;
}

std::string parameterNameList() {
  std::string out;
  for (const ParameterInfo& p : parameterCatalogue()) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

double getParameter(const ParameterSet& set, std::string_view name) {
  // The drum's particle count is a scene setting, kept in the set's drum section.
  if (name == kParticleCount) {
    const auto& d = set.scenes.contains("drum") ? set.scenes["drum"] : nlohmann::json();
    return d.is_object() && d.contains("particles") && d["particles"].is_number() ? d["particles"].get<double>() : 0.0;
  }
  double* v = slot(const_cast<ParameterSet&>(set), name);
  if (!v) throw dem::ParameterError("unknown parameter '" + std::string(name) + "' (known: " + parameterNameList() + ")");
  return *v;
}

ParameterSet withParameters(ParameterSet s, const std::vector<std::pair<std::string, double>>& values) {
  const auto given = [&](const char* name) {
    return std::any_of(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
  };
  struct Friction {
    const char* staticName;
    const char* dynamicName;
    ContactParameters* pair;
  };
  const Friction pairs[] = {{"static_friction", "dynamic_friction", &s.particleParticle},
                            {"wall_friction", "wall_dynamic_friction", &s.wall},
                            {"end_wall_friction", "end_wall_dynamic_friction", &s.endWalls}};
  std::vector<double> ratio;
  for (const Friction& f : pairs)
    ratio.push_back(f.pair->staticFriction > 0.0 ? f.pair->dynamicFriction / f.pair->staticFriction : 1.0);
  for (const auto& [name, value] : values) {
    if (name == kParticleCount) {
      s.scenes["drum"]["particles"] = static_cast<std::int64_t>(std::llround(std::max(0.0, value)));
      continue;
    }
    double* v = slot(s, name);
    if (!v) throw dem::ParameterError("unknown parameter '" + name + "' (known: " + parameterNameList() + ")");
    *v = value;
  }
  for (std::size_t k = 0; k < std::size(pairs); ++k)
    if (given(pairs[k].staticName) && !given(pairs[k].dynamicName))
      pairs[k].pair->dynamicFriction = ratio[k] * pairs[k].pair->staticFriction;
  return s;
}

}  // namespace powdertwin::params
