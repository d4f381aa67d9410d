// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/params/ParameterSet.h"

#include <cmath>
#include <numbers>

#include "libdem/core/Errors.h"

namespace powdertwin::params {

ParameterSet plainModel() {
  ParameterSet s;
  s.name = "plain model";
  return s;
}

double meanParticleVolume(const ParticleParameters& p) {
  // Mass fractions at one density are volume fractions: the number of class k is
  // proportional to f_k / v_k, so the mean volume is 1 / sum(f_k / v_k).
  double inverse = 0.0, total = 0.0;
  for (const SizeClass& c : p.sizes) {
    const double v = std::numbers::pi / 6.0 * c.diameter * c.diameter * c.diameter;
    inverse += c.massFraction / v;
    total += c.massFraction;
  }
  return total / inverse;
}

std::vector<double> numberFractions(const ParticleParameters& p) {
  std::vector<double> n;
  double total = 0.0;
  for (const SizeClass& c : p.sizes) {
    n.push_back(c.massFraction / (c.diameter * c.diameter * c.diameter));
    total += n.back();
  }
  for (double& v : n) v /= total;
  return n;
}

std::vector<double> massFractionsFromNumbers(const std::vector<double>& diameters, const std::vector<double>& numbers) {
  std::vector<double> m;
  double total = 0.0;
  for (std::size_t k = 0; k < diameters.size() && k < numbers.size(); ++k) {
    m.push_back(numbers[k] * diameters[k] * diameters[k] * diameters[k]);
    total += m.back();
  }
  for (double& v : m) v /= total;
  return m;
}

namespace {

void need(bool ok, const std::string& key, const std::string& expected) {
  if (!ok) throw dem::ParameterError("'" + key + "': " + expected);
}
bool finite(double v) { return std::isfinite(v); }

void validatePair(const ContactParameters& c, const std::string& prefix) {
  need(finite(c.restitution) && c.restitution > 0.0 && c.restitution <= 1.0, prefix + ".restitution",
       "the coefficient of restitution must lie in (0, 1]");
  need(finite(c.staticFriction) && c.staticFriction >= 0.0, prefix + ".static_friction",
       "the static friction coefficient must be >= 0");
  need(finite(c.dynamicFriction) && c.dynamicFriction >= 0.0, prefix + ".dynamic_friction",
       "the dynamic friction coefficient must be >= 0");
  need(c.dynamicFriction <= c.staticFriction, prefix + ".dynamic_friction",
       "the dynamic friction coefficient must not exceed the static one (" + std::to_string(c.staticFriction) + ")");
  need(finite(c.rollingFriction) && c.rollingFriction >= 0.0, prefix + ".rolling_friction",
       "the rolling friction coefficient must be >= 0");
  need(finite(c.cohesionEnergyDensity) && c.cohesionEnergyDensity >= 0.0, prefix + ".cohesion_energy_density",
       "the cohesion energy density must be >= 0 J/m^3");
}

}  // namespace

std::vector<std::string> validate(const ParameterSet& s) {
  const ParticleParameters& p = s.particles;
  need(!p.sizes.empty(), "particles.size_distribution", "at least one size class is needed");
  double fractions = 0.0;
  for (std::size_t k = 0; k < p.sizes.size(); ++k) {
    const std::string key = "particles.size_distribution[" + std::to_string(k) + "]";
    need(finite(p.sizes[k].diameter) && p.sizes[k].diameter > 0.0, key + ".diameter", "the diameter must be positive");
    need(finite(p.sizes[k].massFraction) && p.sizes[k].massFraction > 0.0, key + ".mass_fraction",
         "the mass fraction must be positive");
    fractions += p.sizes[k].massFraction;
  }
  need(std::fabs(fractions - 1.0) <= 1e-6, "particles.size_distribution",
       "the mass fractions must add up to 1 (they add up to " + std::to_string(fractions) + ")");
  need(finite(p.coarseGrainingFactor) && p.coarseGrainingFactor >= 1.0, "particles.coarse_graining_factor",
       "the coarse-graining factor d_sim/d_real must be >= 1");
  need(finite(p.density) && p.density > 0.0, "particles.density", "the density must be positive");
  need(finite(p.youngsModulus) && p.youngsModulus > 0.0, "particles.youngs_modulus",
       "Young's modulus must be positive");
  need(finite(p.poissonRatio) && p.poissonRatio > -1.0 && p.poissonRatio < 0.5, "particles.poisson_ratio",
       "the Poisson ratio must lie in (-1, 0.5)");
  validatePair(s.particleParticle, "contacts.particle_particle");
  validatePair(s.wall, "contacts.particle_wall");
  validatePair(s.endWalls, "contacts.particle_end_walls");
  const DragParameters& d = s.drag;
  need(finite(d.alphaCG) && d.alphaCG >= 0.0, "air_drag.alpha_cg", "alpha_CG must be >= 0 (0 = no drag)");
  need(finite(d.airDensity) && d.airDensity > 0.0, "air_drag.air_density", "the air density must be positive");
  need(finite(d.airViscosity) && d.airViscosity > 0.0, "air_drag.air_viscosity",
       "the air viscosity must be positive");

  std::vector<std::string> warnings;
  if (p.youngsModulus < 5e6 || p.youngsModulus > 1e9)
    warnings.push_back("'particles.youngs_modulus' = " + std::to_string(p.youngsModulus) +
                       " Pa lies outside 5e6-1e9 Pa: LIGGGHTS refuses such a deck unless forced");
  return warnings;
}

}  // namespace powdertwin::params
