// SPDX-License-Identifier: Apache-2.0
#include "libdem/core/ParticleSet.h"

#include <numbers>

namespace powdertwin::dem {

void ParticleSet::add(std::int64_t pid, int mat, double r, double density, const Vec3& x, const Vec3& v,
                      const Vec3& w) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  id.push_back(pid);
  material.push_back(static_cast<std::uint16_t>(mat));
  radius.push_back(r);
  mass.push_back(m);
  invMass.push_back(1.0 / m);
  invInertia.push_back(1.0 / (0.4 * m * r * r));
  position.push_back(x);
  velocity.push_back(v);
  angularVelocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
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
  permuteArray(radius, newToOld, sd);
  permuteArray(mass, newToOld, sd);
  permuteArray(invMass, newToOld, sd);
  permuteArray(invInertia, newToOld, sd);
  std::vector<Vec3> sv;
  permuteArray(position, newToOld, sv);
  permuteArray(velocity, newToOld, sv);
  permuteArray(angularVelocity, newToOld, sv);
  permuteArray(force, newToOld, sv);
  permuteArray(torque, newToOld, sv);
}

std::size_t ParticleSet::memoryBytes() const {
  return id.capacity() * sizeof(std::int64_t) + material.capacity() * sizeof(std::uint16_t) +
         (radius.capacity() + mass.capacity() + invMass.capacity() + invInertia.capacity()) * sizeof(double) +
         (position.capacity() + velocity.capacity() + angularVelocity.capacity() + force.capacity() +
          torque.capacity()) * sizeof(Vec3);
}

}  // namespace powdertwin::dem
