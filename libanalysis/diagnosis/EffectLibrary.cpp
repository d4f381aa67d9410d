// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/diagnosis/EffectLibrary.h"

#include <algorithm>
#include <cmath>

#include "libanalysis/calibration/ParameterSignatures.h"
#include "libanalysis/params/ParameterNames.h"

namespace powdertwin::diagnosis {

namespace {

Effect effect(const char* name, const char* parameter, double lower, double upper, const char* limitReason) {
  const calibration::ParameterSignature* s = calibration::signatureOf(parameter);
  return {name, parameter, lower, upper, s ? s->description : "", limitReason, false};
}

constexpr double kGravity = 9.81;

}  // namespace

const std::vector<Effect>& effectLibrary() {
  static const std::vector<Effect> effects{
      effect("air_drag", "drag_alpha", 0.0, 300.0, "the drag at 0.3 m/s equals the particle's weight"),
      effect("rolling_resistance", "rolling_friction", 0.0, 0.5, "a rolling coefficient of 1"),
      effect("wall_friction", "wall_friction", 0.05, 1.0, "a wall friction coefficient of 2"),
      effect("cohesion", "cohesion_energy_density", 0.0, 30000.0, "a granular Bond number of 10"),
      {"fill", "fill", 0.0, 0.0,
       "the twin's particle count: the bed's area at every speed, the centroid's distance from the axis", "", true},
  };
  return effects;
}

const Effect* findEffect(const std::string& name) {
  for (const auto& e : effectLibrary())
    if (e.name == name) return &e;
  return nullptr;
}

double physicalLimit(const Effect& e, const params::ParameterSet& set) {
  const auto& p = set.particles;
  const double volume = params::meanParticleVolume(p);
  const double radius = std::cbrt(3.0 * volume / (4.0 * M_PI));
  const double weight = p.density * volume * kGravity;
  if (e.parameter == "drag_alpha") {
    // F = alpha zeta rho pi/4 d^2 w^2/2, zeta = (1/3)(sqrt(72 nu/(w d)) + 1)^2, air at 20 C.
    const double d = 2.0 * radius, w = 0.3, nu = 1.5e-5, rho = 1.2;
    const double zeta = std::pow(std::sqrt(72.0 * nu / (w * d)) + 1.0, 2) / 3.0;
    return weight / (zeta * rho * M_PI / 4.0 * d * d * w * w / 2.0);
  }
  if (e.parameter == "cohesion_energy_density") {
    // Hertz between two equal spheres under the weight: F = 4/3 Y* sqrt(R*) delta^1.5.
    const double ystar = p.youngsModulus / (2.0 * (1.0 - p.poissonRatio * p.poissonRatio));
    const double rstar = radius / 2.0;
    const double delta = std::pow(weight / (4.0 / 3.0 * ystar * std::sqrt(rstar)), 2.0 / 3.0);
    return 10.0 * weight / (M_PI * rstar * delta);
  }
  if (e.parameter == "rolling_friction") return 1.0;
  if (e.parameter == "wall_friction") return 2.0;
  return e.upper;
}

}  // namespace powdertwin::diagnosis
