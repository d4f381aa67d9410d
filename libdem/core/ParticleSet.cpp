// SPDX-License-Identifier: Apache-2.0
#include "libdem/core/ParticleSet.h"

#include <numbers>

namespace powdertwin::dem {

void ParticleSet::add(std::int64_t pid, int mat, double r, double density, const Vec3& x, const Vec3& v,
                      const Vec3& w) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  id.push_back(pid);
  material.push_back(static_cast<std::uint16_t>(mat));
  positionRadius.push_back(makeQuad(x, r));
  velocityMass.push_back(makeQuad(v, m));
  spinInverseInertia.push_back(makeQuad(w, 1.0 / (0.4 * m * r * r)));
  forceQuad.emplace_back();
  torqueQuad.emplace_back();
  invMass.push_back(1.0 / m);
}

void ParticleSet::permute(const std::vector<std::uint32_t>& newToOld) {
  {
    std::vector<std::int64_t> s;
    permuteArray(id, newToOld, s);
  }
  {
    std::vector<std::uint16_t> s;
    permuteArray(material, newToOld, s);
  }
  std::vector<double> sd;
  permuteArray(invMass, newToOld, sd);
  std::vector<Quad> sq;
  permuteArray(positionRadius, newToOld, sq);
  permuteArray(velocityMass, newToOld, sq);
  permuteArray(spinInverseInertia, newToOld, sq);
  permuteArray(forceQuad, newToOld, sq);
  permuteArray(torqueQuad, newToOld, sq);
}

std::size_t ParticleSet::memoryBytes() const {
  return id.capacity() * sizeof(std::int64_t) + material.capacity() * sizeof(std::uint16_t) +
         invMass.capacity() * sizeof(double) +
         (positionRadius.capacity() + velocityMass.capacity() + spinInverseInertia.capacity() + forceQuad.capacity() +
          torqueQuad.capacity()) * sizeof(Quad);
}

}  // namespace powdertwin::dem
