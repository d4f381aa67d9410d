// SPDX-License-Identifier: Apache-2.0
// What the bed holds: kinetic, rotational and elastic energy, and the number of contacts.
#include "libdem/sim/Simulation.h"

#include <cmath>
#include <variant>

namespace powdertwin::dem {

double Simulation::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    e += 0.5 * particles_.mass(i) * particles_.velocity(i).squaredNorm();
  return e;
}

double Simulation::rotationalEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.invInertia(i) > 0.0)
      e += 0.5 * particles_.angularVelocity(i).squaredNorm() / particles_.invInertia(i);
  return e;
}

double Simulation::normalElasticEnergy() const {
  // Hertz: F = 4/3 Y* sqrt(R*) delta^1.5, U = 8/15 Y* sqrt(R*) delta^2.5.
  const ParticleSet& P = particles_;
  const auto resolved = materials_.resolve();
  const auto nm = static_cast<std::size_t>(materials_.size());
  double e = 0.0;
  const auto hertz = [](double y, double reff, double delta) {
    return 8.0 / 15.0 * y * std::sqrt(reff) * std::pow(delta, 2.5);
  };
  if (list_.start.size() == P.size() + 1)
    for (std::size_t i = 0; i < P.size(); ++i)
      for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
        const std::uint32_t j = list_.neighbour[k];
        const double rs = P.radius(i) + P.radius(j);
        const double dist = (P.position(i) - P.position(j)).norm();
        if (dist < rs)
          e += hertz(resolved[P.material[i] * nm + P.material[j]].effectiveYoung,
                     P.radius(i) * P.radius(j) / rs, rs - dist);
      }
  for (const auto& w : walls_) {
    const auto* mesh = std::get_if<TriangleMesh>(&w.geometry);
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double y = resolved[P.material[i] * nm + static_cast<std::size_t>(w.material)].effectiveYoung;
      if (mesh) {
        MeshContact c[kMaxMeshContacts];
        const int k = mesh->grid ? meshContacts(*mesh, P.position(i), P.radius(i), c) : 0;
        for (int q = 0; q < k; ++q) e += hertz(y, P.radius(i), P.radius(i) - c[q].distance);
      } else if (const WallHit h = touchWall(w, P.position(i), P.radius(i)); h.hit) {
        e += hertz(y, P.radius(i), P.radius(i) - h.distance);
      }
    }
  }
  return e;
}

std::size_t Simulation::contactCount() const {
  const ParticleSet& P = particles_;
  std::size_t c = 0;
  if (list_.start.size() != P.size() + 1) return 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::uint32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbour[k];
      const double rs = P.radius(i) + P.radius(j);
      if ((P.position(i) - P.position(j)).squaredNorm() < rs * rs) ++c;
    }
  return c;
}

}  // namespace powdertwin::dem
