// SPDX-License-Identifier: Apache-2.0
// The checks that refuse a set-up or stop a run with a message: the time step against the
// Rayleigh time, particles placed inside each other, and a run that diverges.
#include "libdem/sim/Simulation.h"

#include <algorithm>
#include <sstream>

#include "libdem/core/Errors.h"
#include "libdem/core/RayleighTimeStep.h"

namespace powdertwin::dem {

double Simulation::rayleighTimeStep() const {
  double best = 1e300;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Material& m = materials_.material(particles_.material[i]);
    best = std::min(best, dem::rayleighTimeStep(particles_.radius(i), m.density, m.youngsModulus, m.poissonRatio));
  }
  return best;
}

void Simulation::validateTimeStep() const {
  if (settings_.forceTimeStep || particles_.size() == 0) return;
  const double tr = rayleighTimeStep();
  const double frac = settings_.timeStep / tr;
  if (frac > settings_.maxRayleighFraction) {
    std::ostringstream s;
    s.precision(4);
    s << "time step " << settings_.timeStep << " s is " << 100.0 * frac << " % of the Rayleigh time "
      << tr << " s (eq. 17, smallest particle); the limit is " << 100.0 * settings_.maxRayleighFraction
      << " %: use a time step of at most " << settings_.maxRayleighFraction * tr
      << " s, or force it (--force-dt) if you know the run is stable";
    throw ParameterError(s.str());
  }
}

void Simulation::checkInitialOverlaps() const {
  const double limit = settings_.maxInitialOverlap;
  const ParticleSet& P = particles_;
  if (!(limit > 0.0) || list_.start.size() != P.size() + 1) return;
  double worst = limit;
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbour[k];
      const double overlap = P.radius(i) + P.radius(j) - (P.position(i) - P.position(j)).norm();
      const double fraction = overlap / std::min(P.radius(i), P.radius(j));
      if (fraction > worst) worst = fraction, a = i, b = j;
    }
  if (worst <= limit) return;
  const Vec3 at = 0.5 * (P.position(a) + P.position(b));
  std::ostringstream s;
  s.precision(3);
  s << "particles " << P.id[a] << " and " << P.id[b] << " overlap by " << 100.0 * worst
    << " % of the smaller radius before the first step, at (" << at.x() << ", " << at.y() << ", " << at.z()
    << ") m; the limit is " << 100.0 * limit
    << " %: the stored elastic energy would throw them apart. Place the particles further apart (a looser "
       "lattice, fewer particles or a smaller fill)";
  throw ParameterError(s.str());
}

void Simulation::reportDivergence(std::size_t i) const {
  const ParticleSet& P = particles_;
  std::ostringstream s;
  s.precision(4);
  const Vec3 v = P.velocity(i);
  s << "run stopped at step " << step_ << " (t = " << time_ << " s): particle " << P.id[i];
  if (!v.allFinite() || !P.angularVelocity(i).allFinite() || !P.position(i).allFinite()) {
    s << " has a non-finite (NaN) velocity";
  } else {
    s << " moves at " << v.norm() << " m/s, above the runaway limit of " << settings_.maxSpeed << " m/s";
  }
  s << " (position " << P.position(i).x() << ", " << P.position(i).y() << ", " << P.position(i).z()
    << " m); the time step is " << 100.0 * settings_.timeStep / rayleighTimeStep()
    << " % of the Rayleigh time";
  throw DivergenceError(s.str(), step_, P.id[i]);
}

}  // namespace powdertwin::dem
