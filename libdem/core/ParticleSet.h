// SPDX-License-Identifier: Apache-2.0
#pragma once
// Spheres as a structure of arrays, indexed alike. The engine keeps the arrays sorted by
// neighbour-search cell for locality; id is the stable identity.
// Each 3-vector shares a 32-byte Quad with the scalar the same loops read beside it: position
// with radius, velocity with mass, angular velocity with the inverse moment of inertia. Force
// and torque carry a zero fourth entry, so a whole Quad can be added to them (and the kick
// v += dt/2 F/m leaves the mass in velocity's fourth entry as it is).
#include <cstdint>
#include <vector>

#include "libdem/core/Quad.h"
#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct ParticleSet {
  std::vector<std::int64_t> id;
  std::vector<std::uint16_t> material;
  std::vector<Quad> positionRadius;           // x, y, z, r
  std::vector<Quad> velocityMass;             // vx, vy, vz, m
  std::vector<Quad> spinInverseInertia;       // wx, wy, wz, 1/I (solid sphere I = 2/5 m r^2; 0: locked)
  std::vector<Quad> forceQuad, torqueQuad;    // fourth entry 0
  std::vector<double> invMass;

  std::size_t size() const { return id.size(); }
  void add(std::int64_t pid, int mat, double r, double density, const Vec3& x, const Vec3& v, const Vec3& w);
  // Reorders every array: new index k takes old index newToOld[k].
  void permute(const std::vector<std::uint32_t>& newToOld);
  std::size_t memoryBytes() const;

  Eigen::Map<Vec3> position(std::size_t i) { return positionRadius[i].xyz(); }
  Eigen::Map<const Vec3> position(std::size_t i) const { return positionRadius[i].xyz(); }
  double radius(std::size_t i) const { return positionRadius[i].w(); }
  Eigen::Map<Vec3> velocity(std::size_t i) { return velocityMass[i].xyz(); }
  Eigen::Map<const Vec3> velocity(std::size_t i) const { return velocityMass[i].xyz(); }
  double mass(std::size_t i) const { return velocityMass[i].w(); }
  Eigen::Map<Vec3> angularVelocity(std::size_t i) { return spinInverseInertia[i].xyz(); }
  Eigen::Map<const Vec3> angularVelocity(std::size_t i) const { return spinInverseInertia[i].xyz(); }
  double invInertia(std::size_t i) const { return spinInverseInertia[i].w(); }
  double& invInertia(std::size_t i) { return spinInverseInertia[i].w(); }
  Eigen::Map<Vec3> force(std::size_t i) { return forceQuad[i].xyz(); }
  Eigen::Map<const Vec3> force(std::size_t i) const { return forceQuad[i].xyz(); }
  Eigen::Map<Vec3> torque(std::size_t i) { return torqueQuad[i].xyz(); }
  Eigen::Map<const Vec3> torque(std::size_t i) const { return torqueQuad[i].xyz(); }
};

// Applies a permutation to any per-particle array.
template <class T>
void permuteArray(std::vector<T>& a, const std::vector<std::uint32_t>& newToOld, std::vector<T>& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < newToOld.size(); ++k) scratch[k] = a[newToOld[k]];
  a.swap(scratch);
}

}  // namespace powdertwin::dem
