// SPDX-License-Identifier: Apache-2.0
#pragma once
// Spheres as a structure of arrays: one array per quantity, indexed alike. The engine keeps
// the arrays sorted by neighbour-search cell for locality; id is the stable identity.
#include <cstdint>
#include <vector>

#include "libdem/core/Vec3.h"

namespace powdertwin::dem {

struct ParticleSet {
  std::vector<std::int64_t> id;
  std::vector<std::uint16_t> material;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> invMass;
  std::vector<double> invInertia;  // solid sphere: I = 2/5 m r^2
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angularVelocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;

  std::size_t size() const { return id.size(); }
  void add(std::int64_t pid, int mat, double r, double density, const Vec3& x, const Vec3& v, const Vec3& w);
  // Reorders every array: new index k takes old index newToOld[k].
  void permute(const std::vector<std::uint32_t>& newToOld);
  std::size_t memoryBytes() const;
};

// Applies a permutation to any per-particle array.
template <class T>
void permuteArray(std::vector<T>& a, const std::vector<std::uint32_t>& newToOld, std::vector<T>& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < newToOld.size(); ++k) scratch[k] = a[newToOld[k]];
  a.swap(scratch);
}

}  // namespace powdertwin::dem
